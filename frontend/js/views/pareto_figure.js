// Pareto fronts of NSGA-II tunings as the exports define them (wmrlab/reports/figures/pareto_fronts.py): a
// tuning's is served whole (GET /api/figures/tunings/{id}/pareto); fronts a page holds (a benchmark's) fill the
// served empty figure (GET /api/figures/pareto), one front's look per front.

import { get, query } from "../api.js";
import { plot, plotlyText } from "../plots.js";

/** A stored tuning's front, as `wmrlab export figure --tuning ID --kind pareto` writes it. */
export async function drawTuningFront(div, tuningId) {
  const { data, layout } = await get(`/figures/tunings/${tuningId}/pareto`);
  div.dataset.traces = String(data.length);
  await plot(div, data, layout);
}

/** fronts: [{label, colour, objective, against, front: [{gains, <objective>, <against>}]}] */
export async function drawFronts(div, fronts, title) {
  const first = fronts[0] || { objective: "itae", against: "control_energy" };
  const { data: [look], layout } = await get(`/figures/pareto${query({ objective: first.objective, against: first.against, title })}`);
  const traces = fronts.map((f) => ({
    ...look, name: plotlyText(f.label), line: { ...look.line, color: f.colour },
    x: f.front.map((p) => p[f.objective]), y: f.front.map((p) => p[f.against]),
    text: f.front.map((p) => Object.entries(p.gains).map(([k, v]) => `${plotlyText(k)} ${v.toPrecision(4)}`).join("<br>")),
  }));
  div.dataset.traces = String(traces.length);
  await plot(div, traces, layout);
}
