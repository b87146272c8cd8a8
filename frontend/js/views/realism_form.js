// The robot as built in the scenario form: a robot preset (GET /api/robots) with "as built", the controller's
// rate and delay, the sensors, the actuator and the plant engine (wmrlab.scenario.realism, scenario.engine).
// Every container carries data-field="<the API's dotted field path>", so a 422 message lands by its field;
// a blank field is left out and takes the service's default (or the preset's, as built), shown as placeholder.

import { h } from "../dom.js";
import { num } from "../format.js";
import { defaultShown, field, filledTable } from "./form_fields.js";

const MOTOR_FIELDS = [
  ["resistance", "R_a [Ω]"], ["inductance", "L_a [H]"], ["torque_constant", "k_m [N·m/A]"],
  ["back_emf_constant", "k_b [V·s/rad]"], ["gear_ratio", "N_g"], ["voltage_limit", "V_max [V]"],
  ["current_limit", "I_max [A]"],
];
const INTEGER = new Set(["control.delay", "sensors.encoder_ticks", "seed"]);

export class RealismForm {
  /** `robots`: the presets (GET /api/robots); `input(path, placeholder)` makes a text input like the form's;
   * `defaults`: a scenario's left-out fields (GET /api/defaults, its `scenario`). */
  constructor(robots, input, parse, defaults = {}) {
    this.robots = Object.fromEntries(robots.map((r) => [r.name, r]));
    this.defaults = defaults;
    this.parse = parse;
    this.onPreset = () => {};
    this.inputs = {};
    const add = (path, label, hint, placeholder = defaultShown(defaults, path)) => {
      this.inputs[path] = input(path, placeholder);
      return field(path, label, this.inputs[path], hint);
    };
    this.preset = h("select", { name: "robot", "aria-label": "robot preset" },
      h("option", { value: "" }, "none: the robot table (Table 3.1)"),
      robots.map((r) => h("option", { value: r.name }, `${r.label} (${r.name})`)));
    this.asBuilt = h("input", { type: "checkbox", name: "as_built" });
    this.builtNote = h("div", { class: "hint", "data-note": "as-built" });
    this.actuator = h("select", { name: "actuator.type" }, h("option", { value: "" }, "default"),
      h("option", { value: "ideal" }, "ideal torque sources (the thesis)"), h("option", { value: "dc_motor" }, "DC motor per wheel"));
    this.motorBox = h("div", { class: "field-row", "data-part": "motor" }, MOTOR_FIELDS.map(([k, label]) => add(`actuator.${k}`, label)));
    this.engine = h("select", { name: "plant.engine" }, h("option", { value: "wmrlab" }, "wmrlab (its own equations)"),
      h("option", { value: "mujoco" }, "MuJoCo (a generated model)"));
    this.node = h("fieldset", { class: "realism-form", "data-field": "realism" }, h("legend", {}, "The robot as built"),
      h("div", { class: "field-row" },
        field("robot", "robot preset", this.preset),
        h("div", { class: "field", "data-field": "as_built" }, h("label", { class: "inline" }, this.asBuilt, " as built: its motors, controller rate and encoders"), this.builtNote)),
      h("div", { class: "field-row", "data-field": "control" },
        add("control.rate", "control rate [Hz]", "blank: continuous, as the thesis; dt then divides 1/rate", "continuous"),
        add("control.delay", "delay [samples]")),
      h("div", { class: "field-row", "data-field": "sensors" },
        add("sensors.encoder_ticks", "encoder ticks/rev", "needs a control rate", "exact"),
        h("div", { class: "field-row", "data-field": "sensors.pose_noise" },
          add("sensors.pose_noise.0", "σ_x [m]"), add("sensors.pose_noise.1", "σ_y [m]"), add("sensors.pose_noise.2", "σ_θ [rad]")),
        add("seed", "seed", "draws the pose noise")),
      h("div", { class: "field-row", "data-field": "actuator" }, field("actuator.type", "actuator", this.actuator)),
      this.motorBox,
      h("div", { class: "field-row" }, field("plant.engine", "plant engine", this.engine, "the physics that simulates the robot")));
    this.preset.addEventListener("change", () => this.refresh());
    this.asBuilt.addEventListener("change", () => this.refresh());
    this.actuator.addEventListener("change", () => this.refresh());
    this.refresh();
  }

  /** The preset's figures as placeholders; the motor fields only where a DC motor runs. */
  refresh() {
    const preset = this.robots[this.preset.value];
    this.asBuilt.disabled = !preset;
    if (!preset) this.asBuilt.checked = false;
    const built = preset && this.asBuilt.checked ? preset.as_built : {};
    this.builtNote.textContent = preset ? `adds ${preset.as_built_words}` : "needs a robot preset";
    this.inputs["control.rate"].placeholder = built.control ? num(built.control.rate) : "continuous";
    this.inputs["sensors.encoder_ticks"].placeholder = built.sensors ? String(built.sensors.encoder_ticks) : "exact";
    const motor = preset ? preset.motor : null;
    for (const [k] of MOTOR_FIELDS) {
      this.inputs[`actuator.${k}`].placeholder = motor ? num(motor[k], 4) : defaultShown(this.defaults, `actuator.${k}`);
    }
    this.actuator.options[0].textContent = built.actuator ? "as built: DC motors" : "ideal (default)";
    const motors = this.actuator.value === "dc_motor" || (this.actuator.value === "" && Boolean(built.actuator));
    this.motorBox.hidden = !motors;
    this.onPreset(preset || null);
  }

  /** The preset's name when one is chosen (the robot table is then the preset's body). */
  presetName() {
    return this.preset.value || null;
  }

  load(scenario) {
    for (const el of Object.values(this.inputs)) el.value = "";
    const preset = scenario.robot_preset || (typeof scenario.robot === "string" ? scenario.robot : "");
    this.preset.value = this.robots[preset] ? preset : "";
    this.asBuilt.checked = Boolean(scenario.as_built) && Boolean(this.robots[preset]);
    const put = (path, value) => {
      if (this.inputs[path] && value !== undefined && value !== null) this.inputs[path].value = String(value);
    };
    for (const [k, v] of Object.entries(scenario.control || {})) put(`control.${k}`, v);
    const sensors = scenario.sensors || {};
    put("sensors.encoder_ticks", sensors.encoder_ticks);
    (sensors.pose_noise || []).forEach((v, i) => put(`sensors.pose_noise.${i}`, v));
    put("seed", scenario.seed);
    const actuator = scenario.actuator || {};
    this.actuator.value = actuator.type || "";
    if (actuator.type === "dc_motor") for (const [k] of MOTOR_FIELDS) put(`actuator.${k}`, actuator[k]);
    this.engine.value = (scenario.plant || {}).engine === "mujoco" ? "mujoco" : "wmrlab";
    this.refresh();
  }

  /** A DC motor per wheel with `motor`'s constants (a table of MOTOR_FIELDS), or, with null, the default
   * actuator with blank motor fields. */
  useMotor(motor) {
    this.actuator.value = motor ? "dc_motor" : "";
    for (const [k] of MOTOR_FIELDS) this.inputs[`actuator.${k}`].value = motor && motor[k] != null ? String(motor[k]) : "";
    this.refresh();
  }

  /** Add the filled-in layers to `out` (a scenario request body whose robot and plant tables are set). */
  apply(out) {
    const read = (path) => {
      const v = this.parse(this.inputs[path].value);
      return INTEGER.has(path) && typeof v === "number" && Number.isInteger(v) ? Math.trunc(v) : v;
    };
    const table = (prefix, keys) => filledTable(read, prefix, keys);
    if (this.presetName()) {
      out.robot = this.presetName();
      if (this.asBuilt.checked) out.as_built = true;
    }
    const control = table("control", ["rate", "delay"]);
    if (control) out.control = control;
    const sensors = {};
    const ticks = read("sensors.encoder_ticks");
    if (ticks !== undefined) sensors.encoder_ticks = ticks;
    const noise = [0, 1, 2].map((i) => read(`sensors.pose_noise.${i}`));
    if (noise.some((v) => v !== undefined)) sensors.pose_noise = noise.map((v) => (v === undefined ? 0 : v));
    if (Object.keys(sensors).length) out.sensors = sensors;
    const seed = read("seed");
    if (seed !== undefined) out.seed = seed;
    if (this.actuator.value) {
      const motor = this.actuator.value === "dc_motor" ? table("actuator", MOTOR_FIELDS.map(([k]) => k)) : undefined;
      out.actuator = { type: this.actuator.value, ...(motor || {}) };
    } else if (!this.motorBox.hidden) {
      const motor = table("actuator", MOTOR_FIELDS.map(([k]) => k));  // as built, with some limits of its own
      if (motor) out.actuator = { type: "dc_motor", ...motor };
    }
    if (this.engine.value === "mujoco") out.plant = { ...(out.plant || {}), engine: "mujoco" };
    return out;
  }
}
