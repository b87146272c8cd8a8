// The pieces every form builds its fields from. A field's container carries data-field="<the API's dotted
// field path>", so that a 422 message lands next to it (field_errors.js).

import { h } from "../dom.js";
import { num } from "../format.js";

/** A labelled control (with an optional hint under it) in a container named by the API's field `path`. */
export function field(path, label, control, hint) {
  return h("div", { class: "field", "data-field": path }, h("label", {}, h("span", { class: "label" }, label), control),
    hint ? h("div", { class: "hint" }, hint) : null);
}

/** The table {key: value} of the filled-in fields `prefix.key` (`read(path)` is undefined for a blank one), or
 * undefined when none is filled in. */
export function filledTable(read, prefix, keys) {
  const table = {};
  for (const key of keys) {
    const value = read(`${prefix}.${key}`);
    if (value !== undefined) table[key] = value;
  }
  return Object.keys(table).length ? table : undefined;
}

/** The service's default at the dotted field `path` of `defaults` (GET /api/defaults) as a placeholder: "off"
 * where it is null (that layer or limit is off), blank where the defaults have no such entry. */
export function defaultShown(defaults, path) {
  let value = defaults;
  for (const part of path.split(".")) {
    if (value === null) return "off";
    value = value === undefined ? undefined : value[part];
  }
  if (value === undefined) return "";
  return value === null ? "off" : num(value, 6);
}
