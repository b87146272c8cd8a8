// The compare view's failures in words (GET /api/runs/{id}/verdicts, the rules `wmrlab simulate` prints) and
// where its time axes start: after the start transient, unless a run diverged before that (then at 0).

import { controllerLabel } from "../controllers.js";
import { h, section } from "../dom.js";
import { num } from "../format.js";
import { stateBadge } from "../verdicts.js";

/** One list per run that has verdicts, its state badge first; null when every run is fine. */
export function verdictsSection(items, verdicts) {
  const failing = items.filter((item, i) => verdicts[i].verdicts.length);
  if (!failing.length) return null;
  return section("Verdicts: why runs failed, and what they asked beyond the robot",
    failing.map((item) => h("div", { class: "run-verdicts", "data-verdicts": item.run.id },
      h("p", {}, h("span", { class: "swatch", style: { background: item.style.colour } }), " ",
        h("strong", {}, `${controllerLabel(item.run.controller)} #${item.run.id}`), " ", stateBadge(item.run)),
      h("ul", {}, verdicts[items.indexOf(item)].verdicts.map((v) => h("li", { "data-verdict": v.kind }, v.text))))),
    h("p", { class: "muted small" }, "Diverged and lost runs are not ranked: no best is marked for them in the metrics."));
}

/**
 * The default start of the time axes, {start, note}: min(1 s, a tenth of the horizon) after the start
 * transient, or 0 when a run diverged before then (its whole short life would be out of view).
 */
export function windowStart(items, horizon) {
  const transient = Math.min(1, horizon / 10);
  const early = items.filter((i) => i.run.diverged && Number(i.run.diverged_at) < transient);
  if (!early.length) return { start: transient, label: `from t = ${num(transient)} s (after the start transient)`, note: null };
  const names = early.map((i) => `${controllerLabel(i.run.controller)} #${i.run.id} at ${num(i.run.diverged_at, 3)} s`).join(", ");
  return {
    start: 0,
    label: "from t = 0 s",
    note: `The time axes start at 0, not after the start transient (${num(transient)} s): ${early.length > 1 ? "runs" : "a run"} diverged before then (${names}).`,
  };
}
