// A stored identification as the new experiment's robot (/new?identification=5): its identified [robot] table
// fills the scenario's robot fields (no preset: the table replaces the base robot), its wheel inertia, friction
// and smoothing included, and identified DC motors fill the actuator's. Each value can be changed in its field,
// where a 422 on it lands. A line says what was identified, with a way to clear it; a scenario preset loaded
// afterwards keeps it.

import { ApiError, get } from "../api.js";
import { h, notice, replace } from "../dom.js";
import { num } from "../format.js";

/** The identified DC motor of a record's `motors`, or null (no motor currents in the log). */
function identifiedMotor(item) {
  const motor = item.motors && item.motors.motor;
  return motor && (motor.type || "dc_motor") === "dc_motor" ? motor : null;
}

function words(robot, motor) {
  const parts = [`m_t ${num(robot.mass, 4)} kg`, `I ${num(robot.inertia, 4)} kg·m²`, `d ${num(robot.com_offset, 4)} m`];
  if (robot.wheel_inertia !== undefined) parts.push(`wheel inertia ${num(robot.wheel_inertia, 4)} kg·m²`);
  if (Array.isArray(robot.wheel_friction)) {
    parts.push(`friction ${num(robot.wheel_friction[0], 4)} N·m + ${num(robot.wheel_friction[1], 4)} N·m·s/rad`);
  }
  if (motor) parts.push(`DC motors R_a ${num(motor.resistance, 4)} Ω, k_m ${num(motor.torque_constant, 4)} N·m/A`);
  return parts.join(", ");
}

/**
 * The summary's node and `apply()`, which (again) puts identification `id`'s robot into `scenario` (a
 * ScenarioForm) unless it was cleared.
 */
export async function identifiedRobot(id, scenario) {
  let item;
  try {
    item = await get(`/identifications/${encodeURIComponent(id)}`);
  } catch (err) {
    const text = err instanceof ApiError && err.status === 404 ? `There is no identification ${id}.` : err.message;
    return { node: notice("error", text), apply() {} };
  }
  const motor = identifiedMotor(item);
  let active = true;
  const node = h("div", { class: "notice notice-info", role: "status", "data-part": "identified-robot", "data-identification": item.id });
  const clear = () => {
    active = false;
    scenario.useRobot(null);
    node.hidden = true;
  };
  // a robot preset chosen afterwards replaces the identified robot (its motors too)
  scenario.realism.preset.addEventListener("change", () => {
    if (active && scenario.realism.presetName()) clear();
  });
  const apply = () => {
    if (!active) return;
    scenario.useRobot(item.robot, motor);
    replace(node, `robot from identification ${item.id}`, item.name ? ` (${item.name})` : null, ": ", words(item.robot, motor),
      motor ? "; in the robot and DC motor fields below, to change" : "; in the robot fields below, to change",
      " · ", h("button", { type: "button", class: "link", "data-action": "clear-identified-robot", onclick: clear }, "clear"));
    node.hidden = false;
  };
  apply();
  return { node, apply };
}
