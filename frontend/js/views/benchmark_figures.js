// A benchmark's figures as the Python figure definitions draw them (wmrlab/reports/figures/benchmark.py), served
// by GET /api/benchmarks/{id}/figures/{kind}: the anytime curves of one controller on one scenario (the median
// best-so-far objective over seeds against simulations spent, its 25–75 % band, one line per optimizer) and the
// optimizers' mean ranks over the problems.

import { get, query } from "../api.js";
import { plot } from "../plots.js";

export async function drawAnytime(div, benchmarkId, controller, scenario) {
  const { data, layout } = await get(`/benchmarks/${benchmarkId}/figures/anytime${query({ controller, scenario })}`);
  div.dataset.traces = String(data.length / 3);
  await plot(div, data, layout);
}

export async function drawRanks(div, benchmarkId) {
  const { data, layout } = await get(`/benchmarks/${benchmarkId}/figures/ranks`);
  div.dataset.traces = String(data.length);
  await plot(div, data, layout);
}
