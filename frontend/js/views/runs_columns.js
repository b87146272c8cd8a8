// The columns of the runs table: the leading three (tick, run, name) always shown and sticky; every other one
// can be hidden with the column chooser, whose choice is remembered in localStorage.

import { controllerColour, controllerLabel } from "../controllers.js";
import { h, link } from "../dom.js";
import { disturbanceLabel, METRICS, metricHeader, num, pose, timestamp, trajectoryLabel } from "../format.js";
import { disturbanceOf, initialPoseOf, metricsOf, runTitle, tagsOf, trajectoryOf } from "../runs_data.js";
import { stateBadge, torqueFlag } from "../verdicts.js";

const STORAGE_KEY = "wmrlab.runs.hidden-columns";

/** "100 Hz" (and its delay) or "continuous", as the thesis's loop. */
export function controlText(layers) {
  if (!layers || !layers.control_rate) return "continuous";
  return `${num(layers.control_rate)} Hz${layers.control_delay ? `, delay ${layers.control_delay}` : ""}`;
}

export function sensorsText(layers) {
  if (!layers) return "exact";
  const parts = [];
  if (layers.encoder_ticks) parts.push(`encoders ${layers.encoder_ticks}/rev`);
  if (layers.pose_noise) parts.push(`pose noise σ [${layers.pose_noise.map((s) => num(s, 3)).join(", ")}]`);
  return parts.length ? parts.join(", ") : "exact";
}

export function actuatorText(layers) {
  return layers && layers.actuator === "dc_motor" ? "DC motors" : "ideal";
}

const plain = (key, label, cell, extra = {}) => ({ key, label, cell, ...extra });

/** Every optional column: {key, label, sort?: API sort key, numeric?, cell(run) -> td}. */
export const OPTIONAL_COLUMNS = [
  plain("controller", "controller", (run) => h("td", {}, h("span", { class: "swatch", style: { background: controllerColour(run.controller) } }), " ", controllerLabel(run.controller))),
  plain("trajectory", "trajectory", (run) => h("td", {}, trajectoryLabel(trajectoryOf(run)))),
  plain("initial_pose", "initial pose", (run) => h("td", { class: "nowrap" }, pose(initialPoseOf(run)))),
  plain("disturbance_amplitude", "τ_d [N·m]", (run) => h("td", { class: "nowrap" }, run.disturbance_amplitude !== undefined ? num(run.disturbance_amplitude, 3) : disturbanceLabel(disturbanceOf(run))), { sort: "disturbance_amplitude", numeric: true }),
  plain("duration", "duration [s]", (run) => h("td", { class: "num" }, num(run.duration)), { sort: "duration", numeric: true }),
  plain("control", "control", (run) => h("td", { class: "nowrap", "data-layer": "control" }, controlText(run.layers)), { title: "controller rate and command delay (the thesis: continuous)" }),
  plain("sensors", "sensors", (run) => h("td", { class: "nowrap", "data-layer": "sensors" }, sensorsText(run.layers)), { title: "wheel encoders and pose noise (the thesis: exact)" }),
  plain("actuator", "actuator", (run) => h("td", { class: "nowrap", "data-layer": "actuator" }, actuatorText(run.layers)), { title: "ideal torque sources (the thesis) or DC motors" }),
  plain("tags", "tags", (run) => h("td", { class: "tags" }, tagsOf(run).map((t) => h("span", { class: "tag" }, t)))),
  plain("job", "job", (run) => h("td", {}, run.job_id ? link(`/jobs/${run.job_id}`, String(run.job_id)) : "—"), { sort: "job_id", numeric: true }),
  ...METRICS.map((m) => plain(m.key, metricHeader(m.key), (run) => h("td", { class: "num" }, num(metricsOf(run)[m.key]), m.key === "peak_torque" ? [" ", torqueFlag(run)] : null), { sort: m.key, numeric: true, metric: true })),
  plain("state", "state", (run) => h("td", {}, stateBadge(run)), { title: "diverged; lost tracking (not diverged, but far off at the end); or tracks" }),
  plain("created_at", "created", (run) => h("td", { class: "nowrap muted" }, timestamp(run.created_at)), { sort: "created_at" }),
];

/** The leading cells of a row: its tick, its id and its name (with its notes), sticky when scrolling sideways. */
export function leadingCells(run, box) {
  return [
    h("td", { class: "sticky sticky-tick" }, box),
    h("td", { class: "num sticky sticky-id" }, String(run.id)),
    h("td", { class: "name sticky sticky-name" }, h("span", { class: ["run-name", !run.name && "muted"] }, runTitle(run)),
      run.notes ? h("div", { class: "muted small run-notes" }, run.notes) : null),
  ];
}

export function hiddenColumns() {
  try {
    const stored = JSON.parse(localStorage.getItem(STORAGE_KEY) || "[]");
    return new Set(Array.isArray(stored) ? stored.filter((k) => typeof k === "string") : []);
  } catch {
    return new Set();
  }
}

function saveHidden(hidden) {
  localStorage.setItem(STORAGE_KEY, JSON.stringify([...hidden]));
}

export function visibleColumns() {
  const hidden = hiddenColumns();
  return OPTIONAL_COLUMNS.filter((c) => !hidden.has(c.key));
}

/** The column chooser: a checkbox per optional column; `onChange()` after each change (already saved). */
export function columnChooser(onChange) {
  const hidden = hiddenColumns();
  const boxes = OPTIONAL_COLUMNS.map((c) => {
    const box = h("input", { type: "checkbox", name: c.key, checked: !hidden.has(c.key) });
    box.addEventListener("change", () => {
      if (box.checked) hidden.delete(c.key);
      else hidden.add(c.key);
      saveHidden(hidden);
      onChange();
    });
    return h("label", { class: "inline", "data-column": c.key }, box, c.label);
  });
  const showAll = h("button", { type: "button", class: "link", onclick: () => {
    hidden.clear();
    saveHidden(hidden);
    for (const label of boxes) label.querySelector("input").checked = true;
    onChange();
  } }, "show all");
  return h("details", { class: "column-chooser", "data-role": "columns" }, h("summary", {}, "Columns"),
    h("div", { class: "column-list" }, boxes), showAll);
}
