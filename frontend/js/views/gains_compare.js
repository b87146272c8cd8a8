// Tuned gains beside the thesis's, and the one-click "run both and compare".

import { post } from "../api.js";
import { controllerCatalog } from "../catalog.js";
import { controllerLabel } from "../controllers.js";
import { h } from "../dom.js";
import { num } from "../format.js";
import { isTerminal, waitForJob } from "../jobs.js";

export async function gainsVersusThesis(controller, gains) {
  const catalog = await controllerCatalog();
  const info = catalog[controller];
  const rows = (info ? info.gains : Object.keys(gains || {}).map((name) => ({ name }))).map((g) => {
    const tuned = gains ? gains[g.name] : undefined;
    const change = tuned !== undefined && g.thesis ? (100 * (tuned - g.thesis)) / g.thesis : null;
    return h("tr", {}, h("th", { scope: "row" }, g.name), h("td", { class: "num" }, num(tuned, 6)),
      h("td", { class: "num" }, num(g.thesis, 6)), h("td", { class: "num muted" }, change === null ? "—" : `${change >= 0 ? "+" : ""}${change.toFixed(1)} %`),
      h("td", { class: "num muted" }, g.bounds ? `${g.bounds[0]} … ${g.bounds[1]}` : ""));
  });
  return h("table", { class: "data compact", "data-table": "best-gains" },
    h("thead", {}, h("tr", {}, h("th", {}, "gain"), h("th", { class: "num" }, "tuned"), h("th", { class: "num" }, "thesis"), h("th", { class: "num" }, "change"), h("th", { class: "num" }, "default bounds"))),
    h("tbody", {}, rows));
}

/**
 * For each {controller, scenario, gains, label}: simulate the scenario with the tuned gains and with the
 * thesis's gains, wait for the jobs, and resolve with all run ids (tuned first, then thesis, per controller).
 */
export async function runTunedAndThesis(items, onStatus) {
  const jobs = [];
  for (const item of items) {
    const scenario = { ...item.scenario, controller: item.controller };
    const base = scenario.name || `${controllerLabel(item.controller)}`;
    jobs.push(await post("/jobs", { kind: "simulate", scenario: { ...scenario, name: `${base} · tuned gains`, gains: item.gains }, controllers: [item.controller] }));
    jobs.push(await post("/jobs", { kind: "simulate", scenario: { ...scenario, name: `${base} · thesis gains`, gains: {} }, controllers: [item.controller] }));
  }
  onStatus(`simulating: jobs ${jobs.map((j) => j.id).join(", ")}`);
  const done = await Promise.all(jobs.map((j) => (isTerminal(j) ? j : waitForJob(j.id))));
  const failed = done.filter((j) => j.status !== "succeeded");
  if (failed.length) throw new Error(`job ${failed[0].id} ${failed[0].status}${failed[0].error ? `: ${failed[0].error}` : ""}`);
  return done.flatMap((j) => j.run_ids || (j.result && j.result.run_ids) || []);
}
