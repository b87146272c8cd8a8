// What the service says about its registries and defaults, each fetched once per page load (a failed fetch is
// tried again on the next call): the controllers with their labels, colours and gains (GET /api/controllers),
// the reference trajectories (GET /api/trajectories), the robot presets (GET /api/robots) and what a scenario's
// and a tuning's left-out fields are (GET /api/defaults).

import { get } from "./api.js";
import { setControllers } from "./controllers.js";

function once(load) {
  let pending = null;
  return () => {
    if (!pending) {
      pending = load().catch((err) => {
        pending = null;
        throw err;
      });
    }
    return pending;
  };
}

/** {controller: {name, label, colour, gains: [{name, symbol, unit, thesis, bounds: [lo, hi]}], ...}} */
export const controllerCatalog = once(() => get("/controllers").then((data) => {
  const list = Array.isArray(data) ? data : data.controllers;
  setControllers(list);
  const out = {};
  for (const c of list) out[c.name] = c;
  return out;
}));

/** The catalog's controllers in registry order (built-ins first). */
export function orderedControllers(catalog) {
  return Object.keys(catalog);
}

/** [{type, description, adjective, parameters: [{name, label, unit, kind, default, example, ...}]}] */
export const trajectoryCatalog = once(() => get("/trajectories"));

/** [{name, label, robot, motor, control_rate, encoder_ticks, max_speed, as_built, as_built_words}] */
export const robotCatalog = once(() => get("/robots"));

/** {scenario: {duration, dt, robot: {mass, …}, …}, tuning: {population, generations, …}}; null: off. */
export const serviceDefaults = once(() => get("/defaults"));
