// The compare view's grouping: every run its own line, or each group of runs as its mean ± 1σ (a controller's
// runs on one reference, or on one scenario); the figures come grouped from the service (GET /api/figures
// ?group=…), the same definitions the export renders.

import { h } from "../dom.js";

export const GROUPINGS = [
  [null, "every run"],
  ["controller", "group mean ± 1σ per controller and reference"],
  ["scenario", "group mean ± 1σ per controller and scenario"],
];

/** Pressed buttons for the groupings; `onChange(grouping)` redraws. Offered from three runs on. */
export function groupingControls(initial, onChange) {
  let current = initial;
  const buttons = GROUPINGS.map(([value, text]) => h("button", {
    type: "button", "data-group": value || "none", "aria-pressed": String(value === current),
    onclick: async () => {
      if (value === current) return;
      current = value;
      buttons.forEach((b, i) => b.setAttribute("aria-pressed", String(GROUPINGS[i][0] === current)));
      await onChange(current);
    },
  }, text));
  return { node: h("div", { class: "figure-tools", "data-control": "grouping" }, h("span", { class: "muted small" }, "Lines:"), buttons,
    h("span", { class: "muted small" }, "a band is one sample standard deviation of the group's runs at each instant; the path stays per run.")),
  value: () => current };
}
