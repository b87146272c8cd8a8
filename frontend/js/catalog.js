// What the service says about each controller: its gains with the thesis's values and the default tuning
// bounds (GET /api/controllers), fetched once per page load.

import { get } from "./api.js";
import { CONTROLLER_ORDER } from "./controllers.js";

let pending = null;

/** {controller: {label, gains: [{name, thesis, bounds: [lo, hi]}]}} */
export function controllerCatalog() {
  if (!pending) {
    pending = get("/controllers").then((data) => {
      const list = Array.isArray(data) ? data : data.controllers;
      const out = {};
      for (const c of list) out[c.name] = c;
      return out;
    }).catch((err) => {
      pending = null;
      throw err;
    });
  }
  return pending;
}

export function orderedControllers(catalog) {
  return CONTROLLER_ORDER.filter((c) => catalog[c]);
}
