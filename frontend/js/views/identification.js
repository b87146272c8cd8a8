// A stored identification: /identifications/{id} — the estimates with their confidence intervals (or why the
// log does not give one), what the torques never separate, the held-out prediction of the identified robot
// against the base, the residual plot (the server's figure), the identified robot (simulated on any scenario from
// /new) and its file, delete.

import { ApiError, get } from "../api.js";
import { confirmDeletion } from "../deletion.js";
import { append, h, notice, section } from "../dom.js";
import { num, timestamp } from "../format.js";
import { plot, purge } from "../plots.js";

function table(heads, rows, attributes = {}) {
  return h("div", { class: "table-wrap" }, h("table", { class: "data compact", ...attributes },
    h("thead", {}, h("tr", {}, heads.map((head) => h("th", {}, head)))), h("tbody", {}, rows)));
}

function estimatesTable(item, name = "estimates") {
  const percent = Math.round(100 * item.confidence);
  return table(["parameter", "meaning", "value", `${percent} % interval`, "unit", "identified"], item.estimates.map((e) => h("tr", { "data-estimate": e.name },
    h("td", {}, h("code", {}, e.name)), h("td", {}, e.meaning), h("td", { class: "num" }, num(e.value, 6)),
    h("td", { class: "num" }, e.identified ? `[${num(e.low, 6)}, ${num(e.high, 6)}]` : "—"), h("td", {}, e.unit),
    h("td", {}, e.identified ? "yes" : h("span", { class: "muted" }, `no: ${e.note}`)))), { "data-table": name });
}

function heldoutTable(item) {
  const held = item.heldout;
  const refined = item.refinement && item.refinement.heldout;
  const rows = [["identified", "identified robot", held.identified], ["base", `base (${item.base})`, held.base],
    ["refined", "refined by simulation error", refined]]
    .filter(([, , figures]) => figures)
    .map(([key, label, f]) => h("tr", { "data-row": key }, h("td", {}, label),
      [f.rms_v, f.rms_omega, f.rms_pose, f.rms_theta].map((value) => h("td", { class: "num" }, num(value)))));
  return table(["", "RMS v [m/s]", "RMS ω [rad/s]", "RMS pose [m]", "RMS heading [rad]"], rows, { "data-table": "heldout" });
}

function robotTable(robot) {
  return table(["quantity", "value"], Object.entries(robot).map(([key, value]) => h("tr", {},
    h("td", {}, h("code", {}, key)), h("td", { class: "num" }, Array.isArray(value) ? value.map((v) => num(v, 6)).join(", ") : num(value, 6)))));
}

/** The motors' constants, from a log with the motors' currents: their estimates, notes and identified motor. */
function motorsSection(motors) {
  return section("The motors", estimatesTable(motors, "motor-estimates"),
    motors.notes && motors.notes.length ? h("ul", {}, motors.notes.map((note) => h("li", {}, note))) : null,
    motors.motor ? h("details", {}, h("summary", {}, "The identified motor"), robotTable(motors.motor)) : null);
}

function logLine(item) {
  const log = item.log || {};
  return `${item.source}: ${num(log.duration)} s at ${num(log.rate)} Hz, ${log.samples} samples, ${log.gaps} gaps, `
    + `${log.outliers} outliers; wheel speeds from its ${log.speeds_from || "—"} · base robot ${item.base} · `
    + `${item.fit.dynamics || "appendix"} equations · stored ${timestamp(item.created_at)}`;
}

export async function render(root, { params, navigate }) {
  const id = Number(params.id);
  document.title = `wmrlab · identification ${id}`;
  let item;
  try {
    item = await get(`/identifications/${id}`);
  } catch (err) {
    root.append(h("h1", {}, `Identification ${id}`), notice("error", err instanceof ApiError && err.status === 404 ? `There is no identification ${id}.` : err.message));
    return undefined;
  }
  const figure = h("div", { class: "figure fig-medium", "data-figure": "residuals" });
  const remove = h("button", { type: "button", class: "danger", "data-action": "delete", onclick: async () => {
    if (await confirmDeletion(`/identifications/${id}`, { title: `Delete identification ${id}?` })) navigate("/identifications");
  } }, "Delete");
  const download = h("a", { href: `/api/identifications/${id}/robot.toml`, download: `identification-${id}.toml`, "data-action": "download-robot" }, "Download the robot file");
  append(root, [
    h("div", { class: "view-head" }, h("h1", {}, `Identification ${id} `, item.name ? h("span", { class: "muted" }, item.name) : null)),
    h("p", { class: "muted small", "data-role": "log" }, logLine(item)),
    section("Estimates", estimatesTable(item)),
    section("Not from this log", h("ul", { "data-role": "notes" }, item.notes.map((note) => h("li", {}, note)))),
    section(`Held-out prediction (from ${num(item.heldout.from)} s)`, heldoutTable(item)),
    section("Residuals", figure),
    item.motors && Array.isArray(item.motors.estimates) ? motorsSection(item.motors) : null,
    section("The identified robot", robotTable(item.robot),
      h("p", {}, h("a", { href: `/new?identification=${id}`, "data-nav": true, class: "button primary", "data-action": "simulate-robot" },
        "Simulate with this robot"), " — a new experiment on any scenario, with this robot", item.motors && item.motors.motor ? " and its motors" : null, "."),
      h("p", {}, download, " — a scenario names it as ", h("code", {}, 'robot = "myrobot.toml"'), "."),
      h("details", {}, h("summary", {}, "The robot file"), h("pre", { class: "json", "data-role": "robot-file" }, item.robot_file))),
    h("div", { class: "form-actions" }, remove),
  ]);  // dom.js's append leaves out a section the record has not (no motors); Node.append writes "null"
  await plot(figure, item.residual_figure.data, item.residual_figure.layout);
  return () => purge(figure);
}
