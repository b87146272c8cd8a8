// Turning the new-experiment form into jobs: one simulate job (a scenario, its controllers and the gains
// typed in for each, {controller: {gain: value}}), or one tune job per controller.

import { ApiError, post } from "../api.js";
import { controllerLabel } from "../controllers.js";
import { showFieldErrors } from "./field_errors.js";

const PREFIXES = ["body.scenario.", "scenario.", "body.spec.scenario.", "spec.scenario.", "spec.scenarios.0.", "body.spec.", "spec.", "body."];

function strip(field) {
  for (const p of PREFIXES) if (field.startsWith(p)) return field.slice(p.length);
  return field;
}

/**
 * Place the API's messages: a tuning's gains and bounds in its controller's table, a simulation's
 * `gains.<controller>.<gain>` in that controller's table, the rest by their field.
 */
function showErrors(err, controller, { form, gains }) {
  const errors = err.fieldErrors.map((e) => ({ ...e, field: strip(e.field) }));
  const placed = new Set();
  for (const c of Object.keys(gains.catalog)) {
    const own = errors.filter((e) => e.field.startsWith(`gains.${c}.`)).map((e) => ({ ...e, field: `gains.${e.field.slice(`gains.${c}.`.length)}` }));
    errors.filter((e) => e.field.startsWith(`gains.${c}.`)).forEach((e) => placed.add(e));
    if (own.length) showFieldErrors(gains.table(c).node, own);
  }
  if (controller) {
    const own = errors.filter((e) => !placed.has(e) && /^(gains|bounds)\./.test(e.field));
    own.forEach((e) => placed.add(e));
    if (own.length) showFieldErrors(gains.table(controller).node, own);
  }
  const rest = errors.filter((e) => !placed.has(e));
  if (rest.length) showFieldErrors(form, rest);
}

async function submit(body, controller, ctx) {
  try {
    return await post("/jobs", body);
  } catch (err) {
    if (err instanceof ApiError && err.status === 422 && err.fieldErrors.length) {
      showErrors(err, controller, ctx);
      return null;
    }
    throw err;
  }
}

/**
 * Submit what the form describes; resolve with {jobs, rejected}. When the service rejects a request its
 * messages are shown by the fields, and nothing more is submitted for the remaining controllers.
 */
export async function submitExperiment({ scenario, gains, tuning, controllers, tune, form }) {
  const base = scenario.value();
  const ctx = { form, gains };
  if (!controllers.length) return { jobs: [], rejected: true };
  if (tune) {
    const settings = tuning.value();
    const jobs = [];
    for (const controller of controllers) {
      // Several controllers: each tuned run named for its own, as wmrlab.jobs.run_names names simulations.
      const name = base.name && controllers.length > 1 ? `${controllerLabel(controller)}, ${base.name}`.slice(0, 200) : base.name;
      const spec = { controller, ...settings, bounds: gains.bounds(controller), scenario: { ...base, controller, name } };
      const job = await submit({ kind: "tune", spec }, controller, ctx);
      if (!job) return { jobs, rejected: true };
      jobs.push(job);
    }
    return { jobs, rejected: false };
  }
  const perController = {};
  for (const c of controllers) {
    const own = gains.gains(c);
    if (Object.keys(own).length) perController[c] = own;
  }
  const body = { kind: "simulate", scenario: base, controllers };
  if (Object.keys(perController).length) body.gains = perController;
  const job = await submit(body, null, ctx);
  return { jobs: job ? [job] : [], rejected: !job };
}
