// Gains per selected controller (blank = the thesis's GA value) and, when tuning, each gain's search bounds.

import { controllerColour, controllerLabel } from "../controllers.js";
import { h } from "../dom.js";
import { num } from "../format.js";
import { parseNumber } from "./scenario_form.js";

export class GainsForm {
  constructor(catalog) {
    this.catalog = catalog;
    this.tables = {};
    this.node = h("div", { class: "gains-form" });
    this.tuning = false;
  }

  table(controller) {
    if (this.tables[controller]) return this.tables[controller];
    const info = this.catalog[controller];
    const inputs = {};
    const bounds = {};
    const rows = info.gains.map((g) => {
      // each input names its controller, gain and unit for a screen reader (the row header alone is not read)
      const what = `${controllerLabel(controller)} gain ${g.name}${g.unit && g.unit !== "1" ? ` [${g.unit}]` : ""}`;
      inputs[g.name] = h("input", { type: "text", name: `gains.${g.name}`, placeholder: num(g.thesis, 6), size: 9, inputmode: "decimal", autocomplete: "off",
        "aria-label": `${what}, blank: ${num(g.thesis, 6)}` });
      bounds[g.name] = [0, 1].map((i) => h("input", { type: "text", name: `bounds.${g.name}.${i}`, placeholder: String(g.bounds[i]), size: 6, inputmode: "decimal", autocomplete: "off",
        "aria-label": `${what}, ${i ? "upper" : "lower"} tuning bound` }));
      return h("tr", {},
        h("th", { scope: "row" }, g.name),
        h("td", { class: "field", "data-field": `gains.${g.name}` }, inputs[g.name]),
        h("td", { class: "field bounds-cell", "data-field": `bounds.${g.name}` }, bounds[g.name][0], " … ", bounds[g.name][1]));
    });
    const node = h("div", { class: "gains-table", "data-controller": controller },
      h("h3", {}, h("span", { class: "swatch", style: { background: controllerColour(controller) } }), " ", controllerLabel(controller)),
      h("table", { class: "data compact" },
        h("thead", {}, h("tr", {}, h("th", {}, "gain"), h("th", {}, "value"), h("th", { class: "bounds-cell" }, "tuning bounds [lo … hi]"))),
        h("tbody", {}, rows)));
    this.tables[controller] = { node, inputs, bounds };
    return this.tables[controller];
  }

  show(controllers, tuning) {
    this.tuning = tuning;
    this.node.classList.toggle("tuning", tuning);
    this.node.replaceChildren(...controllers.map((c) => this.table(c).node));
    if (!controllers.length) this.node.append(h("p", { class: "muted" }, "Choose at least one controller."));
  }

  /** The gains typed in for `controller` (the rest take the thesis's values). */
  gains(controller) {
    const out = {};
    for (const [name, el] of Object.entries(this.table(controller).inputs)) {
      const v = parseNumber(el.value);
      if (v !== undefined) out[name] = v;
    }
    return out;
  }

  /** The bounds typed in for `controller`: {gain: [lo, hi]} for every gain with either end given. */
  bounds(controller) {
    const out = {};
    const info = Object.fromEntries(this.catalog[controller].gains.map((g) => [g.name, g]));
    for (const [name, [lo, hi]] of Object.entries(this.table(controller).bounds)) {
      const a = parseNumber(lo.value);
      const b = parseNumber(hi.value);
      if (a === undefined && b === undefined) continue;
      out[name] = [a ?? info[name].bounds[0], b ?? info[name].bounds[1]];
    }
    return out;
  }

  load(controller, gains = {}, bounds = {}) {
    const t = this.table(controller);
    for (const [name, el] of Object.entries(t.inputs)) el.value = gains[name] !== undefined ? String(gains[name]) : "";
    for (const [name, [lo, hi]] of Object.entries(t.bounds)) {
      lo.value = bounds[name] ? String(bounds[name][0]) : "";
      hi.value = bounds[name] ? String(bounds[name][1]) : "";
    }
  }
}
