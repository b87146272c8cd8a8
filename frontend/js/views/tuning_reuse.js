// "Use these gains on another scenario" on a tuning's page: a scenario preset (or the tuning's own scenario),
// optionally on a robot preset as built, simulated with the tuning's best gains. The job names the tuning
// (POST /api/jobs {kind: "simulate", tuning}), so its runs are labelled with it, never as custom gains.

import { get, post } from "../api.js";
import { robotCatalog } from "../catalog.js";
import { controllerLabel } from "../controllers.js";
import { h, notice, replace } from "../dom.js";
import { scenarioName } from "./presets.js";

const PER_CONTROLLER = ["controller", "gains", "name"];

function withoutController(doc) {
  return Object.fromEntries(Object.entries(doc || {}).filter(([k]) => !PER_CONTROLLER.includes(k)));
}

/** The section's node; `own` is the tuning's (first) scenario, `navigate` opens the job it submits. */
export async function tuningReuse(tuning, own, navigate) {
  const [data, robots] = await Promise.all([get("/presets").catch(() => []), robotCatalog().catch(() => [])]);
  const presets = (Array.isArray(data) ? data : data.presets ?? data.items ?? []).filter((p) => p.kind === "scenario");
  const seen = new Set();
  const choices = [{ key: "own", title: "the tuning's own scenario", doc: withoutController(own), name: scenarioName(own.name, tuning.controller) }];
  for (const p of presets) {
    const doc = withoutController(p.document);
    const key = JSON.stringify(doc);
    if (seen.has(key) || (p.document || {}).gains) continue;
    seen.add(key);
    choices.push({ key: p.path, title: scenarioName(p.name, p.controller) || p.path, doc, name: scenarioName(p.name, p.controller) });
  }
  const scenario = h("select", { name: "reuse-scenario", "aria-label": "scenario" }, choices.map((c) => h("option", { value: c.key }, c.title)));
  const robot = h("select", { name: "reuse-robot", "aria-label": "robot" }, h("option", { value: "" }, "the scenario's robot"),
    robots.map((r) => h("option", { value: r.name }, `${r.label} as built`)));
  const status = h("span", { class: "muted" });
  const button = h("button", { type: "button", "data-action": "reuse-gains", disabled: !tuning.best_gains },
    `Run ${controllerLabel(tuning.controller)} with these gains`);
  button.addEventListener("click", async () => {
    const choice = choices.find((c) => c.key === scenario.value);
    const body = { ...choice.doc };
    if (robot.value) {
      // the robot preset as built replaces the scenario's robot and its layers
      for (const k of ["robot", "plant", "control", "sensors", "actuator", "as_built", "robot_preset", "dt"]) delete body[k];
      Object.assign(body, { robot: robot.value, as_built: true });
    }
    const where = [choice.name || choice.title, robot.value ? `${robot.value} as built` : null].filter(Boolean).join(", ");
    body.name = `${where} · gains of tuning ${tuning.id}`.slice(0, 200);
    button.disabled = true;
    replace(status, "submitting…");
    try {
      const job = await post("/jobs", { kind: "simulate", scenario: body, tuning: tuning.id });
      navigate(`/jobs/${job.id}`);
    } catch (err) {
      replace(status, notice("error", err.message));
      button.disabled = false;
    }
  });
  return h("div", { class: "tuning-reuse", "data-part": "reuse" },
    h("div", { class: "field-row" },
      h("label", { class: "field" }, h("span", { class: "label" }, "scenario"), scenario),
      h("label", { class: "field" }, h("span", { class: "label" }, "robot"), robot)),
    h("div", { class: "form-actions" }, button, status),
    h("p", { class: "muted small" }, "The runs are labelled with this tuning (“tuned, tuning ", String(tuning.id), "”) in the runs table and when compared."));
}
