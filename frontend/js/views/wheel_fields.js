// The robot table's wheel entries (wmrlab.scenario.robot): each wheel's inertia about its axle, the gear
// friction [Coulomb, viscous] and the friction's smoothing. Table 3.1's robot has none (zero inertia and
// friction); a robot preset or an identification sets them. Every container carries data-field="<the API's
// dotted field path>" (the friction's two numbers "robot.wheel_friction.0" and ".1" inside
// "robot.wheel_friction"), so a 422 message lands by its own field.

import { h } from "../dom.js";
import { num } from "../format.js";
import { field } from "./form_fields.js";

/** The robot table's keys these fields hold. */
export const WHEEL_KEYS = ["wheel_inertia", "wheel_friction", "friction_smoothing"];

export class WheelFields {
  /** `prefix`: the table's field path ("robot"); `input(path, placeholder)` makes a text input like the
   * form's; `parse(text)` reads one (undefined when blank); `defaults`: the robot table a scenario without one
   * gets (GET /api/defaults, its `scenario.robot`: Table 3.1's robot). */
  constructor(prefix, input, parse, defaults) {
    this.prefix = prefix;
    this.defaults = defaults;
    this.parse = parse;
    this.inputs = {};
    const add = (path, label, hint) => {
      this.inputs[path] = input(path, "");
      return field(path, label, this.inputs[path], hint);
    };
    this.node = h("div", { class: "field-row", "data-part": "wheels" },
      add(`${prefix}.wheel_inertia`, "J_w [kg·m²]", "each wheel and its gear about the axle"),
      h("div", { class: "field-row", "data-field": `${prefix}.wheel_friction` },
        add(`${prefix}.wheel_friction.0`, "Coulomb c [N·m]", "gear friction c·tanh(φ̇/ω_ε) + b·φ̇"),
        add(`${prefix}.wheel_friction.1`, "viscous b [N·m·s/rad]")),
      add(`${prefix}.friction_smoothing`, "ω_ε [rad/s]"));
    this.showPreset(null);
  }

  /** The paths of the inputs, in order: key "wheel_friction" has two (".0", ".1"). */
  paths(key) {
    return key === "wheel_friction" ? [0, 1].map((i) => `${this.prefix}.${key}.${i}`) : [`${this.prefix}.${key}`];
  }

  /** A preset's body (`preset.robot`) as placeholders, its fields not typed over; with null, the defaults. */
  showPreset(preset) {
    const figures = preset ? preset.robot : this.defaults;
    for (const key of WHEEL_KEYS) {
      const values = [figures[key] ?? this.defaults[key]].flat();
      this.paths(key).forEach((path, i) => {
        this.inputs[path].placeholder = num(values[i], 4);
        this.inputs[path].disabled = Boolean(preset);
      });
    }
  }

  /** Fill the fields from a robot table (blank where it has no entry). */
  put(table) {
    for (const key of WHEEL_KEYS) {
      const values = table[key] === undefined || table[key] === null ? [] : [table[key]].flat();
      this.paths(key).forEach((path, i) => {
        this.inputs[path].value = values[i] === undefined ? "" : String(values[i]);
      });
    }
  }

  /** The filled-in entries {key: value}; a friction with one number blank takes 0 for it. */
  value() {
    const out = {};
    for (const key of WHEEL_KEYS) {
      const values = this.paths(key).map((path) => this.parse(this.inputs[path].value));
      if (values.every((v) => v === undefined)) continue;
      out[key] = key === "wheel_friction" ? values.map((v) => (v === undefined ? 0 : v)) : values[0];
    }
    return out;
  }
}
