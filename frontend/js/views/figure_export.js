// Export the figures of a view for a paper: SVG, PDF or PNG at a journal column width, rendered server-side
// from the same definitions the page draws (GET /api/export/figure); the view's time window and grouping go along.

import { query } from "../api.js";
import { h } from "../dom.js";
import { num } from "../format.js";

const FORMATS = [["svg", "SVG (vector)"], ["pdf", "PDF (vector, fonts embedded)"], ["png", "PNG (300 dpi)"]];
const WIDTHS = [["single", "single column, 88.9 mm"], ["double", "double column, 181.9 mm"]];
const KIND_LABELS = { path: "path x–y", errors: "pose errors", velocities: "velocities", torques: "torques", convergence: "convergence" };

function choice(name, label, options, selected) {
  return h("label", {}, `${label} `, h("select", { name },
    options.map(([value, text]) => h("option", { value, selected: value === selected }, text))));
}

/** The export bar: which figure (or all of the view as a .zip), format and width; `timeAxes` (a TimeAxisGroup)
 * gives the time window in view, `group()` the compare view's grouping (null: every run). */
export function figureExport({ runs = null, tuning = null, kinds, timeAxes = null, group = null }) {
  const window = () => (timeAxes ? timeAxes.range : null);
  const kindOptions = [...kinds.map((k) => [k, KIND_LABELS[k] || k]), ...(kinds.length > 1 ? [["all", "all figures of this view (.zip)"]] : [])];
  const form = h("form", { class: "figure-export", "data-export": "figure" },
    h("span", { class: "muted small" }, "Export for a paper:"),
    choice("kind", "figure", kindOptions, kinds.length > 1 ? "all" : kinds[0]),
    choice("format", "format", FORMATS, "svg"),
    choice("width", "width", WIDTHS, "double"));
  const note = h("span", { class: "muted small", "data-export-window": "" });
  const link = h("a", { class: "button", href: "#", download: "", "data-action": "export-figure" }, "Download");
  const update = () => {
    const data = new FormData(form);
    const range = window();
    const params = { kind: data.get("kind"), format: data.get("format"), width: data.get("width") };
    if (runs) params.runs = runs;
    if (tuning) params.tuning = tuning;
    if (group && group()) params.group = group();
    if (range) {
      params.t0 = Math.max(0, Number(range[0]));
      params.t1 = Number(range[1]);
    }
    link.href = `/api/export/figure${query(params)}`;
    // The path always spans the whole run (a paper's figure); the time figures keep the window in view.
    const windowed = range ? `time window ${num(params.t0, 4)} s – ${num(params.t1, 4)} s, as in view` : "whole run";
    note.textContent = params.kind === "path" ? "whole run" : range && params.kind === "all" ? `${windowed}; the path: whole run` : windowed;
  };
  form.addEventListener("change", update);
  form.addEventListener("submit", (event) => event.preventDefault());
  // The window follows zooming, so the address is made when the link is pressed.
  link.addEventListener("click", update);
  link.addEventListener("focus", update);
  form.append(link, note);
  if (timeAxes) timeAxes.onRange(update);
  update();
  return form;
}
