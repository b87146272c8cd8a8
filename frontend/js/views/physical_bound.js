// The physical bound beside a tuning under torque limits: "physical bound ≥ 0.304 m; these gains are 1.55× it".

import { h } from "../dom.js";

// One line per scenario of the tuning's result that has a bound (none without torque limits).
export function physicalBoundLines(tuning) {
  const entries = (tuning.result && tuning.result.metrics) || [];
  const lines = entries.filter((e) => e.physical_bound && e.physical_bound.rms_epose != null).map((e) => {
    const bound = e.physical_bound.rms_epose;
    const rms = e.metrics && e.metrics.rms_epose;
    const ratio = bound > 0 && Number.isFinite(rms) ? `; these gains are ${(rms / bound).toFixed(2)}× it` : "";
    const where = entries.length > 1 ? `${e.name}: ` : "";
    const limit = `under τ_max ${e.physical_bound.torque_limit} N·m`;
    return h("p", { class: "small", "data-physical-bound": String(bound) },
      `${where}physical bound ≥ ${bound.toFixed(3)} m (no controller does better ${limit})${ratio}`);
  });
  return lines.length ? lines : null;
}
