// The figures of a campaign view as the exports define them (wmrlab/reports/figures/campaign_*.py): a metric
// against the swept quantity, heat maps of a 2-D grid, box plots per controller, the metric against each drawn
// parameter. GET /api/figures/campaigns/{id} serves them whole, with the look the page's toggles choose; the
// page draws what it is sent, as `wmrlab export figure --campaign` writes it.

import { get, query } from "../api.js";
import { num } from "../format.js";
import { plot } from "../plots.js";

/** The campaign's figures of `metric` ({figures: {kind: {data, layout}}, rows}); `kinds` "all" or a kind. */
export function servedFigures(campaignId, { kinds = "all", metric, relative, log, shared } = {}) {
  return get(`/figures/campaigns/${campaignId}${query({ kinds, metric, relative: relative || undefined,
    log: log || undefined, shared: shared || undefined })}`);
}

/** Draw one served figure in `div`. */
export function drawFigure(div, figure) {
  return plot(div, figure.data, figure.layout);
}

/** Fetch one kind again with another look (`relative`, `log`, `shared`) and redraw it. */
export async function redraw(div, campaignId, kind, look) {
  const { figures } = await servedFigures(campaignId, { ...look, kinds: kind });
  await drawFigure(div, figures[kind]);
}

export function describeBand(band, quantities) {
  const unit = ((quantities || []).find((q) => q.name === band.quantity) || {}).unit || "";
  return (c) => (c.leaves_at === null ? "inside over the whole sweep" : `${num(c.leaves_at)} ${unit}`.trim());
}
