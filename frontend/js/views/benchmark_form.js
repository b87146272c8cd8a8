// Starting a benchmark: /benchmarks/new — controllers, scenarios (the shipped suites', the scenario presets and
// the user's own: a stored run's scenario or a pasted JSON table with a name), optimizers, budget and seeds; its
// cost estimated on the server (POST /api/benchmarks/estimate) before POST /api/benchmarks starts it.

import { ApiError, get, post } from "../api.js";
import { append, h, notice, replace, section } from "../dom.js";
import { duration, num } from "../format.js";
import { optimizerLabel } from "./benchmark_tables.js";
import { clearFieldErrors, showFieldErrors } from "./field_errors.js";
import { field } from "./form_fields.js";

const DEFAULT_OPTIMIZERS = ["ga", "de", "random"];
const SUITE_TITLES = { default: "Default suite (the thesis's references and more, 5 s at 5 ms)", machine: "Machine suite (robots as built at their controller rates)" };

const box = (group, value, label, checked) => h("label", { class: "inline check" },
  h("input", { type: "checkbox", name: group, value, checked }), " ", label);

const count = (n) => Number(n).toLocaleString("en");

const checked = (form, group) => [...form.querySelectorAll(`input[name="${group}"]:checked`)].map((i) => i.value);

export async function render(root, { navigate }) {
  document.title = "wmrlab · start a benchmark";
  const choices = await get("/benchmarks/choices");
  const own = []; // inline scenario tables, each with its name
  const ownList = h("ul", { class: "plain", "data-role": "own-scenarios" });
  const ownField = h("div", { class: "field", "data-field": "own" });
  const showOwn = () => replace(ownList, own.map((table, i) => h("li", { "data-own": table.name }, h("code", {}, table.name), " ",
    h("button", { type: "button", class: "link", "data-action": "remove-own", onclick: () => { own.splice(i, 1); showOwn(); } }, "remove"))));
  const addOwn = (table) => {
    clearFieldErrors(ownField);
    if (!table || typeof table !== "object" || Array.isArray(table) || typeof table.name !== "string" || !table.name.trim()) {
      showFieldErrors(ownField, [{ field: "own", message: "a scenario table with a name (the name its cells show)" }]);
      return;
    }
    own.push(table);
    showOwn();
  };
  const runId = h("input", { type: "text", name: "run", size: 6, inputmode: "numeric", placeholder: "run id", "aria-label": "stored run id" });
  const pasted = h("textarea", { name: "scenario-json", rows: 4, cols: 60, placeholder: '{"name": "my robot", "robot": "turtlebot3_burger", "as_built": true}', "aria-label": "scenario table as JSON" });
  const addRun = async () => {
    try {
      const run = await get(`/runs/${Number(runId.value)}`);
      addOwn({ ...run.scenario, name: `${run.name || "run"} (run ${run.id})` });
    } catch (err) {
      showFieldErrors(ownField, [{ field: "own", message: err.message }]);
    }
  };
  const addPasted = () => {
    try {
      addOwn(JSON.parse(pasted.value));
    } catch (err) {
      showFieldErrors(ownField, [{ field: "own", message: `not JSON: ${err.message}` }]);
    }
  };
  append(ownField, [h("div", { class: "field-row" }, runId, h("button", { type: "button", "data-action": "add-run", onclick: addRun }, "Add a stored run's scenario")),
    h("div", { class: "field-row" }, pasted, h("button", { type: "button", "data-action": "add-json", onclick: addPasted }, "Add this scenario")), ownList]);

  const number = (name, value) => h("input", { type: "text", name, value: String(value), size: 7, inputmode: "numeric", autocomplete: "off" });
  const inputs = { name: h("input", { type: "text", name: "name", size: 30, placeholder: "optional" }), budget: number("budget", 100), population: number("population", 20), seeds: number("seeds", 3) };
  const estimate = h("div", { "data-role": "estimate", "aria-live": "polite" });
  const status = h("div", {});
  const form = h("form", { class: "benchmark-form", novalidate: true, onsubmit: (e) => { e.preventDefault(); start(); } },
    section("Controllers", h("div", { "data-field": "controllers" }, choices.controllers.map((c) => box("controllers", c.name, c.label, choices.default_controllers.includes(c.name))))),
    section("Scenarios", h("div", { "data-field": "scenarios" },
      Object.entries(choices.suites).map(([suite, names], i) => h("details", { open: i === 0 }, h("summary", {}, `${SUITE_TITLES[suite] || suite}: ${names.length}`),
        h("div", { class: "check-grid" }, names.map((n) => box("scenarios", n, n, i === 0 && (n === "linear-origin" || n === "circle")))))),
      h("details", {}, h("summary", {}, `Scenario presets: ${choices.presets.length}`),
        h("div", { class: "check-grid" }, choices.presets.map((p) => box("scenarios", p.name, p.title ? `${p.name.replace("preset:", "")} (${p.title})` : p.name, false))))),
      h("h3", {}, "Your own scenarios"), ownField),
    section("Optimizers", h("div", { "data-field": "optimizers" }, choices.optimizers.map((o) => box("optimizers", o, optimizerLabel(o), DEFAULT_OPTIMIZERS.includes(o))))),
    section("Budget and seeds", h("div", { class: "field-row" },
      field("budget", "simulations per tuning", inputs.budget, "the same for every optimizer"), field("population", "batch (population)", inputs.population),
      field("seeds", "seeds", inputs.seeds, "tunings per controller × scenario × optimizer"), field("name", "name", inputs.name))),
    h("div", { class: "actions" }, h("button", { type: "button", "data-action": "estimate", onclick: () => estimateCost() }, "Estimate the cost"), " ",
      h("button", { type: "submit", class: "primary", "data-action": "start-benchmark" }, "Start the benchmark")),
    estimate, status);

  const spec = () => {
    const out = { controllers: checked(form, "controllers"), scenarios: [...checked(form, "scenarios"), ...own], optimizers: checked(form, "optimizers") };
    for (const key of ["budget", "population", "seeds"]) out[key] = Number(inputs[key].value);
    return out;
  };
  const failed = (err) => {
    if (!(err instanceof ApiError && err.status === 422 && err.fieldErrors.length)) {
      replace(status, notice("error", err.message));
      return;
    }
    // spec.scenarios.2.dt: on the scenarios, naming the scenario and its field
    const names = spec().scenarios.map((s) => (typeof s === "string" ? s : s.name));
    showFieldErrors(form, err.fieldErrors.map((e) => {
      const path = e.field.replace(/^(body\.)?spec\./, "");
      const at = /^scenarios\.(\d+)\.?(.*)$/.exec(path);
      return at ? { ...e, field: "scenarios", message: `${names[Number(at[1])] ?? "a scenario"}${at[2] ? ` (${at[2]})` : ""}: ${e.message}` } : { ...e, field: path };
    }));
  };
  const estimateCost = async () => {
    clearFieldErrors(form);
    replace(status);
    replace(estimate, h("p", { class: "muted" }, "Estimating: timing a batch of each scenario and a short tuning of each optimizer on the server…"));
    try {
      const c = await post("/benchmarks/estimate", { spec: spec() });
      const wall = c.cpu_seconds / Math.max(1, c.cores);
      replace(estimate, notice("info", h("span", { "data-role": "estimate-text" },
        `${count(c.tunings)} tunings, ${count(c.simulations)} simulations, ${num(c.steps / 1e6, 3)} million simulated steps (${num(100 * c.steps / c.max_steps, 2)} % of this service's limit): `
        + `about ${duration(c.cpu_seconds)} of CPU time, ${duration(wall)} on this server's ${c.cores} core${c.cores > 1 ? "s" : ""} if they are idle — measured here just now, an estimate.`)));
    } catch (err) {
      replace(estimate);
      failed(err);
    }
  };
  const start = async () => {
    clearFieldErrors(form);
    replace(status);
    const button = form.querySelector("[data-action=start-benchmark]");
    button.disabled = true;
    try {
      const body = await post("/benchmarks", { spec: spec(), name: inputs.name.value.trim() || null });
      navigate(`/benchmarks/${body.benchmark_id}`);
    } catch (err) {
      failed(err);
      button.disabled = false;
    }
  };
  root.append(h("h1", {}, "Start a benchmark"),
    h("p", { class: "lede muted" }, "Every chosen controller is tuned by every chosen optimizer at the same budget, once per seed, on every chosen scenario; the leaderboard and the tests in words follow as the tunings finish."),
    form);
  return undefined;
}
