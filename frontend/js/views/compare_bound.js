// The physical bound beside each compared run under torque limits (GET /api/compare/bound):
// "#12 BSC: bound ≥ 0.304 m; this run is 1.56× the bound". Nothing when no run is under a limit.

import { h } from "../dom.js";

export function boundLines(bound) {
  const rows = ((bound && bound.runs) || []).filter((r) => r.bound && r.bound.rms_epose != null);
  if (!rows.length) return null;
  return h("div", { "data-physical-bounds": "" }, rows.map((r) => h("p", { class: "small", "data-run-bound": r.id,
    "data-physical-bound": String(r.bound.rms_epose), title: `no controller does better under τ_max ${r.bound.torque_limit} N·m` },
  `#${r.id}: ${r.text}`)));
}
