// The runs table's filters, all applied by the API: free text over name, tags and notes (`q`), controller,
// trajectory, tag, job, and one range of a metric or of the duration (`range=KEY:MIN:MAX`).

import { controllerLabel, controllerNames } from "../controllers.js";
import { h } from "../dom.js";
import { METRICS, metricHeader } from "../format.js";

export const PAGE_SIZES = [25, 50, 100, 200];
export const FILTERS = ["q", "controller", "trajectory", "tag", "job"];
const RANGE_KEYS = [...METRICS.map((m) => [m.key, metricHeader(m.key)]), ["duration", "duration [s]"]];

/** {key, min, max} of a `range` parameter, or null. */
export function parseRange(text) {
  const parts = (text || "").split(":");
  if (parts.length !== 3 || !RANGE_KEYS.some(([k]) => k === parts[0])) return null;
  return { key: parts[0], min: parts[1], max: parts[2] };
}

export function filterForm(state, go, trajectoryTypes) {
  const range = parseRange(state.range) || { key: "rms_epose", min: "", max: "" };
  const q = h("input", { name: "q", type: "search", value: state.q, placeholder: "name, tag or notes", size: 22, "aria-label": "Search name, tags and notes" });
  const controller = h("select", { name: "controller" }, h("option", { value: "" }, "all"),
    controllerNames().map((c) => h("option", { value: c, selected: state.controller === c }, controllerLabel(c))));
  const trajectory = h("select", { name: "trajectory" }, h("option", { value: "" }, "all"),
    trajectoryTypes.map((t) => h("option", { value: t, selected: state.trajectory === t }, t)));
  const tag = h("input", { name: "tag", type: "text", value: state.tag, placeholder: "tag", size: 10 });
  const job = h("input", { name: "job", type: "number", min: 1, value: state.job, placeholder: "job id", style: { width: "6.5em" } });
  const rangeKey = h("select", { name: "range_key", "aria-label": "Range of" },
    RANGE_KEYS.map(([k, label]) => h("option", { value: k, selected: range.key === k }, label)));
  const low = h("input", { name: "range_min", type: "number", step: "any", value: range.min, placeholder: "min", style: { width: "7em" }, "aria-label": "minimum" });
  const high = h("input", { name: "range_max", type: "number", step: "any", value: range.max, placeholder: "max", style: { width: "7em" }, "aria-label": "maximum" });
  const limit = h("select", { name: "limit" }, PAGE_SIZES.map((n) => h("option", { value: n, selected: state.limit === n }, `${n} per page`)));
  const form = h("form", { class: "filters", role: "search" },
    h("label", {}, "Search ", q),
    h("label", {}, "Controller ", controller), h("label", {}, "Trajectory ", trajectory),
    h("label", {}, "Tag ", tag), h("label", {}, "Job ", job),
    h("span", { class: "range-filter", "data-field": "range" }, rangeKey, " from ", low, " to ", high),
    limit,
    h("button", { type: "submit" }, "Filter"),
    h("button", { type: "button", class: "link", onclick: () => go({ q: "", controller: "", trajectory: "", tag: "", job: "", tuning: "", range: "", offset: 0 }) }, "clear"));
  form.addEventListener("submit", (event) => {
    event.preventDefault();
    const changes = { offset: 0, limit: Number(limit.value) };
    for (const name of FILTERS) changes[name] = form.elements[name].value.trim();
    const [min, max] = [low.value.trim(), high.value.trim()];
    changes.range = min || max ? `${rangeKey.value}:${min}:${max}` : "";
    go(changes);
  });
  return form;
}
