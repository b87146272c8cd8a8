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
const OFF = "—";  // a layer that is off: the thesis's loop

/** The runs table's realism cells: the value in the column's units, "—" where the layer is off. */
function layerCell(name, text, off) {
  return h("td", { class: ["nowrap", off && "muted"], "data-layer": name, title: off ? "off, as in the thesis" : null }, off ? OFF : text);
}

function noiseText(noise) {
  return `${num(noise[0], 3)} m, ${num(noise[1], 3)} m, ${num(noise[2], 3)} rad`;
}

/** Every optional column: {key, label, sort?: API sort key, numeric?, cell(run) -> td}. */
export const OPTIONAL_COLUMNS = [
  plain("controller", "controller", (run) => h("td", {}, h("span", { class: "swatch", style: { background: controllerColour(run.controller) } }), " ", controllerLabel(run.controller))),
  plain("trajectory", "trajectory", (run) => h("td", {}, trajectoryLabel(trajectoryOf(run)))),
  plain("initial_pose", "initial pose", (run) => h("td", { class: "nowrap" }, pose(initialPoseOf(run)))),
  plain("disturbance_amplitude", "τ_d [N·m]", (run) => h("td", { class: "nowrap" }, run.disturbance_amplitude !== undefined ? num(run.disturbance_amplitude, 3) : disturbanceLabel(disturbanceOf(run))), { sort: "disturbance_amplitude", numeric: true }),
  plain("duration", "duration [s]", (run) => h("td", { class: "num" }, num(run.duration)), { sort: "duration", numeric: true }),
  plain("control", "control rate [Hz]", (run) => layerCell("control", `${num(run.layers?.control_rate)}${run.layers?.control_delay ? `, delay ${run.layers.control_delay} samples` : ""}`, !run.layers?.control_rate), { title: "the controller's sample rate and command delay; — continuous, as the thesis" }),
  plain("encoders", "encoders [ticks/rev]", (run) => layerCell("encoders", String(run.layers?.encoder_ticks), !run.layers?.encoder_ticks), { title: "wheel encoder ticks per revolution; — exact speeds, as the thesis" }),
  plain("pose_noise", "pose noise σ [m, m, rad]", (run) => layerCell("pose_noise", run.layers?.pose_noise ? noiseText(run.layers.pose_noise) : "", !run.layers?.pose_noise), { title: "standard deviations of the measured pose; — exact, as the thesis" }),
  plain("actuator", "actuator", (run) => layerCell("actuator", actuatorText(run.layers), run.layers?.actuator !== "dc_motor"), { title: "DC motors per wheel; — ideal torque sources, as the thesis" }),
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
