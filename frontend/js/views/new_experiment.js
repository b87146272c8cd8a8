// New experiment: /new — a preset or a hand-written scenario, one controller or all registered, optionally
// GA-tuned first. A scenario preset leaves the controller choice alone; runs are named per controller.
// Validation messages from the API appear next to the field they name. ?identification=5 takes a stored
// identification's robot (identified_robot.js), kept when a scenario preset is loaded.

import { get, query } from "../api.js";
import { controllerCatalog, orderedControllers, robotCatalog, serviceDefaults, trajectoryCatalog } from "../catalog.js";
import { controllerColour, controllerLabel } from "../controllers.js";
import { h, notice, replace, section } from "../dom.js";
import { isTerminal, jobLine } from "../jobs.js";
import { submitExperiment } from "./experiment_submit.js";
import { clearFieldErrors } from "./field_errors.js";
import { GainsForm } from "./gains_form.js";
import { identifiedRobot } from "./identified_robot.js";
import { presetPicker, scenarioName } from "./presets.js";
import { ScenarioForm } from "./scenario_form.js";
import { TuningForm } from "./tuning_form.js";

export async function render(root, { navigate, query: search }) {
  document.title = "wmrlab · new experiment";
  const catalog = await controllerCatalog();
  const controllers = orderedControllers(catalog);
  const [trajectories, robots, defaults] = await Promise.all([trajectoryCatalog(), robotCatalog(), serviceDefaults()]);
  const scenario = new ScenarioForm(trajectories, robots, defaults.scenario);
  const gains = new GainsForm(catalog);
  const tuning = new TuningForm(defaults.tuning);
  const identified = search.get("identification") ? await identifiedRobot(search.get("identification"), scenario) : null;

  const boxes = Object.fromEntries(controllers.map((c) => [c, h("input", { type: "checkbox", name: "controllers", value: c, checked: true })]));
  const tune = h("input", { type: "checkbox", name: "tune" });
  const chosen = () => controllers.filter((c) => boxes[c].checked);
  const refresh = () => {
    gains.show(chosen(), tune.checked);
    tuning.node.hidden = !tune.checked;
    const names = chosen().map(controllerLabel).join(", ");
    submit.textContent = tune.checked ? `Tune and run ${names}` : `Run ${names}`;
    submit.disabled = chosen().length === 0;
  };
  const only = (list) => () => {
    for (const c of controllers) boxes[c].checked = list.includes(c);
    refresh();
  };
  for (const box of Object.values(boxes)) box.addEventListener("change", refresh);
  tune.addEventListener("change", refresh);

  const submit = h("button", { type: "submit", class: "primary", "data-action": "submit" }, "Run");
  const status = h("div", { class: "submit-status" });
  const form = h("form", { class: "experiment-form", novalidate: true },
    h("div", { class: "field", "data-field": "controllers" },
      h("span", { class: "label" }, "Controllers "),
      controllers.map((c) => h("label", { class: "inline" }, boxes[c], " ",
        h("span", { class: "swatch", style: { background: controllerColour(c) } }), " ", controllerLabel(c))),
      " ", h("button", { type: "button", class: "link", onclick: only(controllers) }, "all"),
      controllers.map((c) => h("button", { type: "button", class: "link", onclick: only([c]) }, `only ${controllerLabel(c)}`))),
    identified ? identified.node : null,
    scenario.node,
    h("fieldset", {}, h("legend", {}, "Gains"),
      h("label", { class: "inline" }, tune, " Tune each controller by GA first, then run it with the tuned gains"),
      tuning.node, gains.node,
      h("div", { class: "hint" }, "Blank gains take the thesis's GA values (Tables 5.1, 5.2, 5.9); blank bounds take Table 4.1's.")),
    h("div", { class: "form-actions" }, submit, status));

  form.addEventListener("submit", async (event) => {
    event.preventDefault();
    clearFieldErrors(form);
    submit.disabled = true;
    replace(status, h("span", { class: "muted" }, "submitting…"));
    try {
      const { jobs, rejected } = await submitExperiment({ scenario, gains, tuning, controllers: chosen(), tune: tune.checked, form });
      if (!rejected) {
        const ids = jobs.map((j) => j.id);
        navigate(`/jobs/${ids[0]}${ids.length > 1 ? query({ group: ids }) : ""}`);
        return;
      }
      replace(status, notice("error", "The service rejected the experiment; see the messages by the fields.",
        jobs.length ? h("div", {}, "Already submitted: ", jobs.map(jobLine)) : null));
    } catch (err) {
      replace(status, notice("error", err.message));
    }
    submit.disabled = false;
  });

  const load = (preset) => {
    const isTuning = preset.kind === "tuning";
    // A tuning file may name its scenario by path; its normalised form has every scenario inline.
    const spec = isTuning ? preset.normalised || {} : {};
    const sc = isTuning ? ((spec.scenarios || [])[0] || {}).scenario || {} : preset.document || {};
    const controller = preset.controller || (isTuning ? spec.controller : sc.controller);
    // A scenario preset sets the scenario only: the controllers stay as chosen, and its name loses its own
    // controller's label (each run's name starts with its controller's, see wmrlab.jobs.run_names).
    scenario.load({ ...sc, name: scenarioName(sc.name, controller) });
    if (identified) identified.apply();
    if (isTuning && controller && boxes[controller]) only([controller])();
    // Gains only from a file that sets them (a tuning's bounds, a scenario's own gains): typed ones stay.
    if (controller && catalog[controller] && (isTuning || sc.gains)) {
      gains.load(controller, isTuning ? {} : sc.gains || {}, isTuning ? (preset.document || {}).bounds || {} : {});
    }
    tune.checked = isTuning;
    if (isTuning) tuning.load(spec);
    refresh();
    replace(status, h("span", { class: "muted" }, isTuning ? `loaded tuning ${preset.path}` : `loaded scenario ${scenarioName(sc.name, controller) || preset.path}`));
  };

  const recent = recentJobs();
  root.append(
    h("div", { class: "view-head" }, h("h1", {}, "New experiment")),
    h("div", { class: "two-columns" },
      h("aside", { class: "side" }, await presetPicker(load, search.get("preset")), recent.node),
      h("div", { class: "main-column" }, section(null, form))));
  refresh();
  return recent.stop;
}

/** The latest jobs with their state, refreshed while any of them is still queued or running. */
function recentJobs() {
  const list = h("div", { class: "recent-jobs" }, h("p", { class: "muted" }, "Loading…"));
  let timer = null;
  let stopped = false;
  const load = async () => {
    try {
      const data = await get(`/jobs${query({ limit: 10 })}`);
      const jobs = Array.isArray(data) ? data : data.items ?? data.jobs ?? [];
      if (stopped) return;
      replace(list, jobs.length ? jobs.slice(0, 10).map(jobLine) : h("p", { class: "muted" }, "No jobs yet."));
      if (jobs.some((j) => !isTerminal(j))) timer = setTimeout(load, 1500);
    } catch (err) {
      if (!stopped) replace(list, notice("error", err.message));
    }
  };
  load();
  const stop = () => {
    stopped = true;
    clearTimeout(timer);
  };
  return { node: section("Recent jobs", list), stop };
}
