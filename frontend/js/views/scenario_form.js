// The scenario form (the fields of wmrlab.scenario.ScenarioSpec). Every field container carries
// data-field="<the API's dotted field path>", so a 422 message lands next to its field. A blank field is
// left out of the request and takes the service's default (shown as the placeholder).

import { h } from "../dom.js";
import { num } from "../format.js";
import { RealismForm } from "./realism_form.js";
import { defaultShown, field, filledTable } from "./form_fields.js";
import { WHEEL_KEYS, WheelFields } from "./wheel_fields.js";

const ROBOT_FIELDS = [
  ["mass", "m_t [kg]"], ["inertia", "I [kg·m²]"], ["wheel_radius", "r [m]"], ["half_track", "L [m]"],
  ["com_offset", "d [m]"], ["torque_limit", "τ_max [N·m]"],
];

/** "1.5", "pi/2", "2π/3", "-pi" → number; anything else comes back unchanged for the API to reject. */
export function parseNumber(text) {
  const s = String(text).trim();
  if (s === "") return undefined;
  if (/^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$/.test(s)) return Number(s);
  const m = /^([-+]?)(\d*\.?\d*)\s*\*?\s*(?:pi|π)\s*(?:\/\s*(\d+\.?\d*))?$/i.exec(s);
  if (m) {
    const factor = m[2] === "" ? 1 : Number(m[2]);
    const value = (m[1] === "-" ? -1 : 1) * factor * Math.PI / (m[3] ? Number(m[3]) : 1);
    if (Number.isFinite(value)) return value;
  }
  return s;
}

function input(name, placeholder, value, extra = {}) {
  return h("input", { type: "text", name, placeholder: placeholder === "" ? "off" : String(placeholder), value: value ?? "", autocomplete: "off", inputmode: "decimal", size: 9, ...extra });
}

export class ScenarioForm {
  /** `trajectories`: the registry's reference types (GET /api/trajectories), their parameters and equations;
   * `robots`: the robot presets (GET /api/robots); `defaults`: a scenario's left-out fields (GET /api/defaults,
   * its `scenario`), the blank fields' placeholders. */
  constructor(trajectories, robots = [], defaults = {}) {
    this.trajectories = Object.fromEntries(trajectories.map((t) => [t.type, t]));
    this.trajectoryType = h("select", { name: "trajectory.type" }, trajectories.map((t) => h("option", { value: t.type }, t.type)));
    this.trajectoryBox = h("div", { class: "field-row" });
    this.trajectoryNote = h("div", { class: "hint" });
    this.trajectoryType.addEventListener("change", () => this.showTrajectory({}));
    this.inputs = {};
    this.carried = {};  // robot table entries the form has no field for (useRobot), sent as they are
    const shown = (path) => defaultShown(defaults, path);
    const blank = (path, placeholder) => input(path, placeholder, "");
    this.wheels = new WheelFields("robot", blank, parseNumber, defaults.robot || {});
    const add = (path, label, hint, extra) => {
      this.inputs[path] = input(path, shown(path), "", extra);
      return field(path, label, this.inputs[path], hint);
    };
    this.realism = new RealismForm(robots, blank, parseNumber, defaults);
    this.dynamics = h("select", { name: "dynamics" }, h("option", { value: "appendix" }, "appendix (A1, default)"), h("option", { value: "text" }, "text (eq. 3.88)"));
    this.node = h("div", { class: "scenario-form" },
      h("div", { class: "field-row" }, add("name", "Name", "each run's name starts with its controller's", { placeholder: "optional", size: 36, inputmode: "text", maxlength: 200 })),
      h("fieldset", {}, h("legend", {}, "Reference trajectory"),
        h("div", { class: "field-row" }, field("trajectory.type", "type", this.trajectoryType)), this.trajectoryBox, this.trajectoryNote),
      h("fieldset", {}, h("legend", {}, "Horizon and start"),
        h("div", { class: "field-row" },
          add("duration", "duration [s]", "20π ≈ 62.83 s is one eight"), add("dt", "dt [s]", "fixed-step RK4")),
        h("div", { class: "field-row", "data-field": "initial_pose" },
          add("initial_pose.0", "x₀ [m]"), add("initial_pose.1", "y₀ [m]"), add("initial_pose.2", "θ₀ [rad]", "accepts pi/2, 2pi/3")),
        h("div", { class: "field-row", "data-field": "initial_velocity" },
          add("initial_velocity.0", "v₀ [m/s]"), add("initial_velocity.1", "ω₀ [rad/s]"))),
      h("fieldset", {}, h("legend", {}, "Disturbance τ_d = A·sin(f t) on both wheels"),
        h("div", { class: "field-row" }, add("disturbance.amplitude", "A [N·m]", "the thesis uses 4"), add("disturbance.frequency", "f [rad/s]"))),
      this.realism.node,
      this.robotBox = h("details", {}, h("summary", {}, "Robot (nominal model, Table 3.1)"),
        h("div", { class: "field-row" }, ROBOT_FIELDS.map(([k, label]) => add(`robot.${k}`, label, k === "torque_limit" ? "blank: no saturation; thesis lists 20.45" : null))),
        this.wheels.node),
      h("details", {}, h("summary", {}, "Plant (the simulated robot, where it differs: model uncertainty)"),
        h("div", { class: "field-row" }, ROBOT_FIELDS.map(([k, label]) => add(`plant.${k}`, label, null, { placeholder: "= robot" })))),
      h("details", {}, h("summary", {}, "Controller internals"),
        h("div", { class: "field-row" },
          add("npid_delta", "Δ of NPID", "eq. 4.68"), add("derivative_filter", "N [rad/s]", "filtered derivative"),
          field("dynamics", "dynamics", this.dynamics))),
    );
    this.showTrajectory({});
    // A preset gives the body: the robot table shows its figures and is not typed over.
    this.realism.onPreset = (preset) => {
      for (const [k] of ROBOT_FIELDS) {
        const el = this.inputs[`robot.${k}`];
        el.disabled = Boolean(preset);
        el.placeholder = preset ? (preset.robot[k] === null || preset.robot[k] === undefined ? "off" : num(preset.robot[k], 4)) : shown(`robot.${k}`);
      }
      this.wheels.showPreset(preset);
    };
    this.realism.refresh();
  }

  showTrajectory(values) {
    const type = this.trajectoryType.value;
    this.trajectoryBox.replaceChildren();
    for (const key of Object.keys(this.inputs)) if (key.startsWith("trajectory.") && key !== "trajectory.type") delete this.inputs[key];
    for (const p of this.trajectories[type].parameters) {
      const path = `trajectory.${p.name}`;
      const expression = p.kind === "expression";
      this.inputs[path] = input(path, expression ? p.example : p.default, values[p.name] ?? "", expression ? { size: 28, inputmode: "text" } : {});
      this.trajectoryBox.append(field(path, `${p.label} [${p.unit}]`, this.inputs[path]));
    }
    this.trajectoryNote.textContent = this.trajectories[type].description;
  }

  isExpression(path) {
    const parameters = this.trajectories[this.trajectoryType.value].parameters;
    return path.startsWith("trajectory.") && parameters.some((p) => `trajectory.${p.name}` === path && p.kind === "expression");
  }

  /** The robot table `robot` (with no preset): its figures in the robot and wheel fields, any entry the form
   * has no field for carried as it is; `motor`, a DC motor's constants or null, in the actuator's fields.
   * useRobot(null) blanks them all (a chosen preset stays). */
  useRobot(robot, motor = null) {
    const table = robot || {};
    for (const [k] of ROBOT_FIELDS) this.inputs[`robot.${k}`].value = table[k] === undefined || table[k] === null ? "" : String(table[k]);
    this.wheels.put(table);
    this.carried = Object.fromEntries(Object.entries(table).filter(([k, v]) => !ROBOT_FIELDS.some(([f]) => f === k) && !WHEEL_KEYS.includes(k) && v !== null));
    if (robot) this.realism.preset.value = "";
    this.realism.useMotor(motor);
    this.robotBox.open = Boolean(robot);
  }

  /** Fill the form from a scenario document (a preset or a stored run's scenario). */
  load(scenario) {
    for (const el of Object.values(this.inputs)) el.value = "";
    this.carried = {};
    const t = scenario.trajectory || {};
    this.trajectoryType.value = this.trajectories[t.type] ? t.type : this.trajectoryType.options[0].value;
    this.showTrajectory(t);
    const put = (path, value) => {
      if (this.inputs[path] && value !== undefined && value !== null) this.inputs[path].value = String(value);
    };
    for (const key of ["name", "duration", "dt", "npid_delta", "derivative_filter"]) put(key, scenario[key]);
    (scenario.initial_pose || []).forEach((v, i) => put(`initial_pose.${i}`, v));
    (scenario.initial_velocity || []).forEach((v, i) => put(`initial_velocity.${i}`, v));
    for (const [k, v] of Object.entries(scenario.disturbance || {})) put(`disturbance.${k}`, v);
    const preset = scenario.robot_preset || typeof scenario.robot === "string";
    if (!preset) for (const [k, v] of Object.entries(scenario.robot || {})) put(`robot.${k}`, v);
    this.wheels.put(preset ? {} : scenario.robot || {});
    for (const [k, v] of Object.entries(scenario.plant || {})) put(`plant.${k}`, v);
    this.dynamics.value = scenario.dynamics || "appendix";
    this.realism.load(scenario);
  }

  /** The scenario as a request body: only the fields that were filled in (no controller, no gains). */
  value() {
    const out = {};
    const read = (path) => {
      const el = this.inputs[path];
      return el ? (path === "name" || this.isExpression(path) ? (el.value.trim() || undefined) : parseNumber(el.value)) : undefined;
    };
    const name = read("name");
    if (name !== undefined) out.name = name;
    for (const key of ["duration", "dt", "npid_delta", "derivative_filter"]) {
      const v = read(key);
      if (v !== undefined) out[key] = v;
    }
    const vector = (base, n) => {
      const values = Array.from({ length: n }, (_, i) => read(`${base}.${i}`));
      if (values.every((v) => v === undefined)) return undefined;
      return values.map((v) => (v === undefined ? 0 : v));
    };
    const pose = vector("initial_pose", 3);
    if (pose) out.initial_pose = pose;
    const velocity = vector("initial_velocity", 2);
    if (velocity) out.initial_velocity = velocity;
    out.trajectory = { type: this.trajectoryType.value };
    for (const p of this.trajectories[this.trajectoryType.value].parameters) {
      const v = read(`trajectory.${p.name}`);
      if (v !== undefined) out.trajectory[p.name] = v;
    }
    const table = (prefix, keys) => filledTable(read, prefix, keys);
    const disturbance = table("disturbance", ["amplitude", "frequency"]);
    if (disturbance) out.disturbance = disturbance;
    const robot = { ...table("robot", ROBOT_FIELDS.map(([k]) => k)), ...this.wheels.value(), ...this.carried };
    if (Object.keys(robot).length) out.robot = robot;
    const plant = table("plant", ROBOT_FIELDS.map(([k]) => k));
    if (plant) out.plant = plant;
    if (this.dynamics.value !== "appendix") out.dynamics = this.dynamics.value;
    return this.realism.apply(out);
  }
}
