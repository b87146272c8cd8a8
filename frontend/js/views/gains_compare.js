// Tuned gains beside the thesis's, and the one-click "run both and compare".

import { post } from "../api.js";
import { controllerCatalog } from "../catalog.js";
import { controllerLabel } from "../controllers.js";
import { h } from "../dom.js";
import { num } from "../format.js";
import { isTerminal, waitForJob } from "../jobs.js";

/** Tuned gains beside the thesis's; `bounds` are the tuning's search bounds (Table 4.1's where not given). */
export async function gainsVersusThesis(controller, gains, bounds = {}) {
  const catalog = await controllerCatalog();
  const info = catalog[controller];
  const rows = (info ? info.gains : Object.keys(gains || {}).map((name) => ({ name }))).map((g) => {
    const tuned = gains ? gains[g.name] : undefined;
    const change = tuned !== undefined && g.thesis ? (100 * (tuned - g.thesis)) / g.thesis : null;
    const range = bounds[g.name] || g.bounds;
    const atBound = range && tuned !== undefined && (tuned <= range[0] || tuned >= range[1]);
    return h("tr", {}, h("th", { scope: "row" }, g.name),
      h("td", { class: "num", title: atBound ? "at a bound of the search range" : null }, num(tuned, 6), atBound ? " ⟂" : ""),
      h("td", { class: "num" }, num(g.thesis, 6)), h("td", { class: "num muted" }, change === null ? "—" : `${change >= 0 ? "+" : ""}${change.toFixed(1)} %`),
      h("td", { class: "num muted" }, range ? `${range[0]} … ${range[1]}` : ""));
  });
  return h("div", {}, h("table", { class: "data compact", "data-table": "best-gains" },
    h("thead", {}, h("tr", {}, h("th", {}, "gain"), h("th", { class: "num" }, "tuned"), h("th", { class: "num" }, "thesis"), h("th", { class: "num" }, "change"), h("th", { class: "num" }, "search bounds"))),
    h("tbody", {}, rows)),
  h("p", { class: "muted small" }, "⟂ marks a gain at a bound of its search range: wider bounds may find better gains."));
}

/**
 * For each {controller, scenario, gains, tunedRunId?}: the run with the tuned gains (the tuning job stores it;
 * simulated here only when it is missing) and a run with the thesis's gains; resolve with the run ids,
 * tuned then thesis, per controller.
 */
export async function runTunedAndThesis(items, onStatus) {
  const jobs = [];
  for (const item of items) {
    const scenario = { ...item.scenario, controller: item.controller };
    const base = scenario.name || controllerLabel(item.controller);
    const simulate = (gains, name) => post("/jobs", { kind: "simulate", scenario: { ...scenario, name, gains }, controllers: [item.controller] });
    if (!item.tunedRunId) jobs.push(await simulate(item.gains, `${base} · tuned gains`));
    jobs.push(await simulate({}, `${base} · thesis gains`));
  }
  onStatus(`simulating: jobs ${jobs.map((j) => j.id).join(", ")}`);
  const done = await Promise.all(jobs.map((j) => (isTerminal(j) ? j : waitForJob(j.id))));
  const failed = done.filter((j) => j.status !== "succeeded");
  if (failed.length) throw new Error(`job ${failed[0].id} ${failed[0].status}${failed[0].error ? `: ${failed[0].error}` : ""}`);
  const runOf = (job) => (job.run_ids || (job.result && job.result.run_ids) || [])[0];
  // The jobs were submitted in the order [tuned (when missing), thesis] per item.
  let j = 0;
  return items.flatMap((item) => {
    const tuned = item.tunedRunId ? item.tunedRunId : runOf(done[j++]);
    const thesis = runOf(done[j++]);
    return [tuned, thesis];
  });
}
