// What the service says about each controller: label, colour, its gains with the thesis's values, units,
// symbols and the default tuning bounds (GET /api/controllers), fetched once per page load.

import { get } from "./api.js";
import { setControllers } from "./controllers.js";

let pending = null;

/** {controller: {name, label, colour, gains: [{name, symbol, unit, thesis, bounds: [lo, hi]}], ...}} */
export function controllerCatalog() {
  if (!pending) {
    pending = get("/controllers").then((data) => {
      const list = Array.isArray(data) ? data : data.controllers;
      setControllers(list);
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

/** The catalog's controllers in registry order (built-ins first). */
export function orderedControllers(catalog) {
  return Object.keys(catalog);
}

let trajectoriesPending = null;

/** [{type, description, adjective, parameters: [{name, label, unit, kind, default, example, ...}]}] */
export function trajectoryCatalog() {
  if (!trajectoriesPending) {
    trajectoriesPending = get("/trajectories").catch((err) => {
      trajectoriesPending = null;
      throw err;
    });
  }
  return trajectoriesPending;
}

let robotsPending = null;

/** [{name, label, robot, motor, control_rate, encoder_ticks, max_speed, as_built, as_built_words}] */
export function robotCatalog() {
  if (!robotsPending) {
    robotsPending = get("/robots").catch((err) => {
      robotsPending = null;
      throw err;
    });
  }
  return robotsPending;
}
