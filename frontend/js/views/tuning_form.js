// The GA settings of a tuning spec (wmrlab.tuning.TuningSpec); bounds live in the gains table.

import { h } from "../dom.js";
import { parseNumber } from "./scenario_form.js";
import { defaultShown, field } from "./form_fields.js";

const OBJECTIVES = [["itae", "ITAE (eq. 4.70)"], ["iae", "IAE"], ["ise", "ISE"], ["rms_epose", "RMS e_pose"]];

export class TuningForm {
  /** `defaults`: a tuning spec's left-out settings (GET /api/defaults, its `tuning`), the blank fields'
   * placeholders. */
  constructor(defaults = {}) {
    const text = (name, placeholder = defaultShown(defaults, name)) => h("input", { type: "text", name, placeholder, size: 7, inputmode: "decimal", autocomplete: "off" });
    this.objective = h("select", { name: "objective" }, OBJECTIVES.map(([v, label]) => h("option", { value: v }, label)));
    this.mutation = h("select", { name: "mutation.type" },
      h("option", { value: "gaussian" }, "bounded Gaussian (default)"), h("option", { value: "pygad_random" }, "pygad random (thesis-like)"));
    this.inputs = {
      population: text("population"), generations: text("generations"), seed: text("seed", "random"),  // null: drawn per tuning
      "stop.stall_generations": text("stop.stall_generations"), "stop.time_budget": text("stop.time_budget"),
    };
    this.node = h("fieldset", { class: "tuning-form" }, h("legend", {}, "GA tuning (Table 4.1 defaults)"),
      h("div", { class: "field-row" },
        field("objective", "objective", this.objective),
        field("population", "population", this.inputs.population),
        field("generations", "generations", this.inputs.generations),
        field("seed", "seed", this.inputs.seed, "same seed, same result"),
        field("mutation", "mutation", this.mutation)),
      h("div", { class: "field-row" },
        field("stop.stall_generations", "stop after no improvement for", this.inputs["stop.stall_generations"], "generations"),
        field("stop.time_budget", "time budget [s]", this.inputs["stop.time_budget"])));
  }

  /** The spec's settings for one controller (its scenario and bounds are added by the caller). */
  value() {
    const out = { objective: this.objective.value };
    for (const key of ["population", "generations", "seed"]) {
      const v = parseNumber(this.inputs[key].value);
      if (v !== undefined) out[key] = v;
    }
    if (this.mutation.value !== "gaussian") out.mutation = { type: this.mutation.value };
    const stop = {};
    for (const key of ["stall_generations", "time_budget"]) {
      const v = parseNumber(this.inputs[`stop.${key}`].value);
      if (v !== undefined) stop[key] = v;
    }
    if (Object.keys(stop).length) out.stop = stop;
    return out;
  }

  load(spec) {
    this.objective.value = spec.objective || "itae";
    for (const key of ["population", "generations", "seed"]) this.inputs[key].value = spec[key] ?? "";
    this.mutation.value = (spec.mutation && spec.mutation.type) || "gaussian";
    for (const key of ["stall_generations", "time_budget"]) this.inputs[`stop.${key}`].value = (spec.stop && spec.stop[key]) ?? "";
  }
}
