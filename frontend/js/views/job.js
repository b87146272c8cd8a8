// One job: /jobs/{id}[?group=12,13,14] — its state live; a simulation's runs; a tuning's convergence via SSE,
// its best gains, time left, cancel, and when done one click to run and compare tuned vs thesis gains.

import { ApiError, get, post, query } from "../api.js";
import { controllerColour, controllerLabel } from "../controllers.js";
import { layersLine } from "../layers.js";
import { runTitle } from "../runs_data.js";
import { deletedNotice, storedRuns } from "../run_presence.js";
import { h, link, notice, replace, section } from "../dom.js";
import { disturbanceLabel, num, pose, timestamp } from "../format.js";
import { compilingText, etaText, isTerminal, jobLine, pollJob, progressBar, progressFraction, setProgress, statusBadge, streamJob } from "../jobs.js";
import { purge } from "../plots.js";
import { stateBadge, torqueFlag, verdictNotice } from "../verdicts.js";
import { tableDownloads } from "./downloads.js";
import { campaignJobBody } from "./campaign.js";
import { ConvergencePlot, generationOf } from "./convergence.js";
import { gainsVersusThesis, runTunedAndThesis } from "./gains_compare.js";

export function runIdsOf(job) {
  return job.run_ids || [];
}

export function tuningIdOf(job) {
  return job.tuning_id ?? null;
}

/** The tuned controller, its (first) scenario and settings, from the job's normalised tuning spec. */
export function tuneRequestOf(job) {
  const spec = (job.payload && job.payload.spec) || {};
  const scenario = ((spec.scenarios || [])[0] || {}).scenario || {};
  return { spec, controller: spec.controller || (job.controllers || [])[0], scenario };
}

export async function render(root, { params, query: search, navigate, markSection = () => {} }) {
  const id = Number(params.id);
  document.title = `wmrlab · job ${id}`;
  let job;
  try {
    job = await get(`/jobs/${id}`);
  } catch (err) {
    root.append(h("h1", {}, `Job ${id}`), notice("error", err instanceof ApiError && err.status === 404 ? `There is no job ${id}.` : err.message));
    return undefined;
  }
  const stops = [];
  const head = jobHead(job, () => cancel(id, head));
  root.append(head.node);
  const group = (search.get("group") || "").split(",").filter((s) => /^\d+$/.test(s)).map(Number);
  if (group.length > 1) {
    const panel = groupPanel(group, navigate);
    root.append(panel.node);
    stops.push(panel.stop);
  }
  // A campaign's job belongs to the campaigns; every other job to the jobs.
  markSection(job.kind === "campaign" ? "campaigns" : "jobs");
  const body = job.kind === "tune" ? tuneBody(job, navigate) : job.kind === "campaign" ? campaignJobBody(job) : simulateBody(job);
  root.append(body.node);
  if (body.start) body.start();  // figures are drawn once they are in the page, at its width
  if (body.stop) stops.push(body.stop);
  stops.push(pollJob(id, (fresh) => {
    head.update(fresh);
    body.update(fresh);
  }, { interval: job.kind === "tune" ? 1000 : 500 }));
  return () => stops.forEach((stop) => stop());
}

function jobHead(job, onCancel) {
  const badge = h("span", {});
  const bar = progressBar(progressFraction(job));
  const meta = h("p", { class: "muted small" });
  const compiling = h("p", { class: "muted small", "data-compiling": "" });
  const error = h("div", {});
  const cancelButton = h("button", { type: "button", class: "danger", "data-action": "cancel", onclick: onCancel }, "Cancel job");
  const node = h("div", { class: "job-head" },
    h("div", { class: "view-head" }, h("h1", {}, `Job ${job.id} `, h("span", { class: "muted" }, job.kind), " ", badge), h("div", { class: "actions" }, cancelButton)),
    bar, compiling, meta, error);
  const update = (j) => {
    replace(badge, statusBadge(j.status));
    setProgress(bar, j.status === "succeeded" ? 1 : progressFraction(j));
    meta.textContent = `created ${timestamp(j.created_at)} · started ${timestamp(j.started_at)} · finished ${timestamp(j.finished_at)}`
      + (j.attempts ? ` · attempt ${j.attempts}` : "");
    compiling.textContent = compilingText(j) || "";
    compiling.hidden = !compilingText(j);
    cancelButton.hidden = isTerminal(j);
    replace(error, j.status === "failed" ? notice("error", `Failed: ${j.error || "no reason given"}`)
      : j.status === "cancelled" ? notice("warn", "Cancelled.") : null);
  };
  update(job);
  return { node, update };
}

async function cancel(id, head) {
  try {
    head.update(await post(`/jobs/${id}/cancel`, {}));
  } catch (err) {
    window.alert(err.message);
  }
}

function groupPanel(ids, navigate) {
  const lines = h("div", {});
  const action = h("div", {});
  const jobs = new Map();
  const render = () => {
    replace(lines, ids.map((i) => (jobs.has(i) ? jobLine(jobs.get(i)) : h("div", { class: "muted" }, `job ${i}…`))));
    const all = ids.map((i) => jobs.get(i));
    if (all.every((j) => j && j.status === "succeeded") && !action.childNodes.length) {
      replace(action, all[0].kind === "tune"
        ? compareButton(() => Promise.all(all.map((j) => get(`/jobs/${j.id}`).then(tunedItem))), navigate, "Run every tuned controller and its thesis gains, then compare")
        : h("button", { type: "button", class: "primary", onclick: () => navigate(`/compare${query({ runs: all.flatMap(runIdsOf) })}`) }, "Compare all runs"));
    }
  };
  const stops = ids.map((i) => pollJob(i, (j) => {
    jobs.set(i, j);
    render();
  }, { interval: 1200 }));
  render();
  return { node: section("Jobs of this experiment", lines, action), stop: () => stops.forEach((s) => s()) };
}

/** The runs a finished simulation stored (or found stored already), and the other runs of its scenario. */
async function simulationResults(job) {
  const { runs, missing } = await storedRuns(runIdsOf(job));
  const ids = runs.map((r) => r.id);
  const hashes = [...new Set(runs.map((r) => r.scenario_hash))];
  const siblings = hashes.length === 1
    ? (await get(`/runs${query({ scenario_hash: hashes[0], limit: 50 })}`)).items.filter((r) => !ids.includes(r.id))
    : [];
  const reused = new Set(job.reused_run_ids || []);
  const table = h("table", { class: "data compact", "data-table": "job-runs" },
    h("thead", {}, h("tr", {}, ["run", "controller", "name", "layers", "RMS e_pose [m]", "ITAE", "peak |τ| [N·m]", "state", ""].map((t) => h("th", {}, t)))),
    h("tbody", {}, runs.map((r) => h("tr", { "data-run": r.id },
      h("td", { class: "num" }, String(r.id)),
      h("td", { class: "nowrap" }, h("span", { class: "swatch", style: { background: controllerColour(r.controller) } }), " ", controllerLabel(r.controller)),
      h("td", {}, runTitle(r)),
      h("td", { class: "small" }, layersLine(r)),
      h("td", { class: "num" }, num(r.metrics.rms_epose)), h("td", { class: "num" }, num(r.metrics.itae)),
      h("td", { class: "num" }, num(r.metrics.peak_torque), " ", torqueFlag(r)),
      h("td", {}, stateBadge(r)),
      h("td", { class: "muted small" }, reused.has(r.id) ? "stored before (same hash), not recomputed" : "")))));
  const all = [...ids, ...siblings.map((r) => r.id)];
  return h("div", {},
    deletedNotice(missing),
    verdictNotice(runs),
    h("p", { class: "small" }, "Download ", tableDownloads({ job: job.id })),
    h("ul", { class: "run-links" }, ids.map((rid) => h("li", { "data-run": rid }, link(`/runs?job=${job.id}`, `run ${rid}`)))),
    table,
    h("div", { class: "form-actions" },
      ids.length > 1 ? link(`/compare${query({ runs: ids })}`, h("span", { class: "button primary" }, `Compare these ${ids.length} runs`)) : null,
      siblings.length ? link(`/compare${query({ runs: all.slice(0, 12) })}`, h("span", { class: "button" },
        `Compare with the ${siblings.length} other stored run${siblings.length > 1 ? "s" : ""} of this scenario`)) : null,
      ids.length === 1 ? link(`/compare${query({ runs: ids })}`, h("span", { class: "button primary" }, "Plot this run")) : null,
      ids.length === 1 && !siblings.length ? h("span", { class: "muted" }, "Pick others in the ", link("/runs", "runs table"), " to compare it with.") : null));
}

function simulateBody(job) {
  const runs = h("div", {}, h("p", { class: "muted" }, "The runs appear here when the job has finished."));
  let shown = false;
  const update = async (j) => {
    if (shown || j.status !== "succeeded") return;
    shown = true;
    try {
      replace(runs, await simulationResults(j));
    } catch (err) {
      replace(runs, notice("error", err.message));
    }
  };
  update(job);
  const first = ((job.payload || {}).runs || [])[0];
  const scenario = (first && first.scenario) || {};
  const name = job.name || scenario.name;
  return {
    node: section("Simulation",
      h("p", {}, `Controllers: ${(job.controllers || []).map(controllerLabel).join(", ") || "—"}`),
      name ? h("p", {}, "Name: ", h("span", { class: "job-name" }, name)) : null,
      scenario.trajectory ? h("p", { class: "muted" }, `${scenario.trajectory.type} reference · ${num(scenario.duration)} s · dt ${num(scenario.dt)} s · from ${pose(scenario.initial_pose)} · τ_d ${disturbanceLabel(scenario.disturbance)}`) : null,
      runs),
    update,
  };
}

/** What "run tuned vs thesis" needs for a finished tune job: its tuning's best gains and the stored tuned run. */
async function tunedItem(job) {
  const { controller, scenario } = tuneRequestOf(job);
  const tuning = await get(`/tunings/${tuningIdOf(job)}`);
  return { controller, scenario, gains: tuning.best_gains, tunedRunId: runIdsOf(job)[0], tuning };
}

function compareButton(items, navigate, label) {
  const status = h("span", { class: "muted" });
  const button = h("button", { type: "button", class: "primary", "data-action": "run-compare" }, label);
  button.addEventListener("click", async () => {
    button.disabled = true;
    try {
      const runs = await runTunedAndThesis(await items(), (text) => (status.textContent = ` ${text}`));
      navigate(`/compare${query({ runs })}`);
    } catch (err) {
      status.textContent = ` ${err.message}`;
      button.disabled = false;
    }
  });
  return h("div", { class: "form-actions" }, button, status);
}

function tuneBody(job, navigate) {
  const request = tuneRequestOf(job);
  const objective = request.spec.objective || "itae";
  const total = request.spec.generations || (request.spec.stop && request.spec.stop.generations) || null;
  const figure = h("div", { class: "figure fig-medium", "data-figure": "convergence" });
  const convergence = new ConvergencePlot(figure, objective.toUpperCase(), total);
  const line = h("p", { class: "tuning-line" }, "waiting for the first generation…");
  const gainsBox = h("div", {}, h("p", { class: "muted" }, "The best gains appear with the first generation."));
  const done = h("div", {});
  const scale = h("button", { type: "button", class: "link", onclick: () => convergence.toggleScale() }, "log/linear");
  let last = null;

  const onGeneration = async (data) => {
    const row = generationOf(data);
    if (!row) return;
    await convergence.add([row]);
    if (last && last.generation > row.generation) return;
    last = { ...data, ...row };
    line.textContent = `generation ${row.generation}${total ? ` of ${total}` : ""} · best ${num(row.best)} · mean ${num(row.mean)} · ${etaText(data.elapsed, data.eta)}`;
    if (data.best_gains) replace(gainsBox, await gainsVersusThesis(request.controller, data.best_gains, request.spec.bounds));
  };
  let stream = null;
  const start = () => {
    convergence.draw([]);
    stream = streamJob(job.id, (type, data) => {
      if (data && generationOf(data)) onGeneration(data);
      if (type === "end") stream.close();
    });
  };

  // The stream replays every stored generation and ends by itself ("end"); once the job has finished the
  // stored history fills in anything the stream has not delivered.
  let finished = false;
  const update = async (j) => {
    if (finished || !isTerminal(j) || tuningIdOf(j) === null) return;
    finished = true;
    let item;
    try {
      item = await tunedItem(j);
    } catch (err) {
      const deleted = err instanceof ApiError && err.status === 404 && err.path.startsWith("/tunings/");
      replace(done, deleted ? notice("warn", `Its tuning ${tuningIdOf(j)} was deleted; this job's record stays.`) : notice("error", err.message));
      return;
    }
    await convergence.add(item.tuning.history.map(generationOf).filter(Boolean));
    if (j.status !== "succeeded") return;
    current.remove();
    replace(done, section("Tuned gains",
      h("p", {}, `Best ${objective.toUpperCase()} ${num(item.tuning.best_objective)} · stopped by ${item.tuning.stopped_by ?? "—"} · `,
        link(`/tunings/${item.tuning.id}`, `tuning ${item.tuning.id}`),
        // The runs the tuning produced: its best gains simulated on each of its scenarios.
        runIdsOf(j).length ? [" · produced ", runIdsOf(j).map((rid, i) => [i ? ", " : "",
          h("span", { "data-tuned-run": rid }, link(`/compare${query({ runs: [rid] })}`, `run ${rid}`))])] : null),
      await gainsVersusThesis(item.controller, item.gains, request.spec.bounds),
      compareButton(async () => [item], navigate, `Run ${controllerLabel(item.controller)} with tuned and thesis gains, then compare`)));
  };
  const current = section("Current best gains", gainsBox);
  return {
    node: h("div", {},
      section(`GA tuning of ${controllerLabel(request.controller)}`, line, figure, h("p", { class: "small" }, scale)),
      current, done),
    start: () => {
      start();
      update(job);
    },
    update,
    stop: () => {
      if (stream) stream.close();
      purge(figure);
    },
  };
}
