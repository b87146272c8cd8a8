// A stored tuning: /tunings/{id} — its spec, per-generation history and best gains beside the thesis's.

import { ApiError, get, query } from "../api.js";
import { controllerLabel } from "../controllers.js";
import { h, link, notice, replace, section } from "../dom.js";
import { num, timestamp } from "../format.js";
import { plot, purge } from "../plots.js";
import { generationOf } from "./convergence.js";
import { figureExport } from "./figure_export.js";
import { drawTuningFront } from "./pareto_figure.js";
import { gainsVersusThesis, runTunedAndThesis } from "./gains_compare.js";
import { tuningReuse } from "./tuning_reuse.js";
import { validationSection } from "./tuning_validation.js";
import { controllerDownloads } from "./controller_downloads.js";
import { physicalBoundLines } from "./physical_bound.js";

function scenarioOfSpec(spec) {
  if (spec.scenario && typeof spec.scenario === "object") return spec.scenario;
  const first = Array.isArray(spec.scenarios) ? spec.scenarios[0] : null;
  return (first && (first.scenario || first)) || {};
}

export async function render(root, { params, navigate }) {
  const id = Number(params.id);
  document.title = `wmrlab · tuning ${id}`;
  let tuning;
  try {
    tuning = await get(`/tunings/${id}`);
  } catch (err) {
    root.append(h("h1", {}, `Tuning ${id}`), notice("error", err instanceof ApiError && err.status === 404 ? `There is no tuning ${id}.` : err.message));
    return undefined;
  }
  const spec = tuning.spec || {};
  const controller = tuning.controller || spec.controller;
  const producedRuns = h("span", { "data-produced": "runs" });
  if (tuning.job_id) {  // the runs its job stored: the best gains on each of the tuning's scenarios
    get(`/jobs/${tuning.job_id}`).then((job) => {
      const ids = job.run_ids || [];
      if (ids.length) replace(producedRuns, " · produced ", ids.map((rid, i) => [i ? ", " : "", link(`/compare${query({ runs: [rid] })}`, `run ${rid}`)]));
    }).catch(() => {});
  }
  const history = (tuning.history || []).map(generationOf).filter(Boolean);
  const figure = h("div", { class: "figure fig-medium", "data-figure": "convergence" });
  const status = h("span", { class: "muted" });
  const button = h("button", { type: "button", class: "primary", "data-action": "run-compare", disabled: !tuning.best_gains },
    `Run ${controllerLabel(controller)} with tuned and thesis gains, then compare`);
  button.addEventListener("click", async () => {
    button.disabled = true;
    try {
      const runs = await runTunedAndThesis([{ controller, scenario: scenarioOfSpec(spec), gains: tuning.best_gains }], (t) => (status.textContent = ` ${t}`));
      navigate(`/compare${query({ runs })}`);
    } catch (err) {
      status.textContent = ` ${err.message}`;
      button.disabled = false;
    }
  });
  root.append(
    h("div", { class: "view-head" }, h("h1", {}, `Tuning ${id} `, h("span", { class: "muted" }, controllerLabel(controller)))),
    h("p", { class: "muted small" },
      `objective ${(spec.objective || "itae").toUpperCase()} · population ${spec.population ?? "—"} · generation ${history.length ? history[history.length - 1].generation : "—"}${spec.generations ? ` of ${spec.generations}` : ""}`
      + ` · seed ${spec.seed ?? tuning.seed ?? "—"} · stopped by ${tuning.stopped_by ?? "—"} · finished ${timestamp(tuning.finished_at)}`,
      tuning.job_id ? [" · ", link(`/jobs/${tuning.job_id}`, `job ${tuning.job_id}`)] : null, producedRuns),
    section("Convergence", figureExport({ tuning: id, kinds: ["convergence"] }), figure),
    section(`Best gains (${(spec.objective || "itae").toUpperCase()} ${num(tuning.best_objective)})`, await gainsVersusThesis(controller, tuning.best_gains, spec.bounds),
      physicalBoundLines(tuning),
      h("div", { class: "form-actions" }, button, status),
      tuning.best_gains ? h("p", { class: "small" }, controllerDownloads({ tuning: id })) : null),
    section("Use these gains on another scenario", await tuningReuse({ ...tuning, id, controller }, scenarioOfSpec(spec), navigate)),
    validationSection(tuning, id),
  );
  // The stored history is drawn from the server's definition, the one its export renders.
  const served = await get(`/figures/tunings/${id}`);
  await plot(figure, served.data, served.layout);
  const front = tuning.result && tuning.result.front;
  const frontFigure = h("div", { class: "figure fig-medium", "data-figure": "pareto" });
  if (front && front.length) {  // an NSGA-II tuning: its Pareto front
    root.append(section(`Pareto front (${front.length} non-dominated gain sets)`, frontFigure));
    await drawTuningFront(frontFigure, id);  // the server's definition, the one its export renders
  }
  return () => {
    purge(figure);
    purge(frontFigure);
  };
}
