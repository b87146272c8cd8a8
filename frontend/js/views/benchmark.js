// A fair benchmark: /benchmarks/{id}[?optimizer=best&controller=bsc_npid&scenario=linear-origin] — its
// progress live while its job runs (a cell per event), its statistical results in words, the leaderboard of
// the cells finished so far (median and IQR over seeds, significant wins marked), the optimizers' ranks,
// anytime curves, downloads, and each leaderboard cell one click from its best tuned gains simulated in the
// compare view.

import { ApiError, get, post, query } from "../api.js";
import { controllerColour, controllerLabel } from "../controllers.js";
import { append, h, link, notice, replace, section } from "../dom.js";
import { duration, timestamp } from "../format.js";
import { cancelJob, isTerminal, pollJob, progressBar, runThenCompare, setProgress, statusBadge, streamJob } from "../jobs.js";
import { purge } from "../plots.js";
import { drawAnytime, drawRanks } from "./benchmark_figures.js";
import { drawFronts } from "./pareto_figure.js";
import { leaderboard, optimizerLabel, optimizerTable } from "./benchmark_tables.js";

export async function render(root, { params, query: search, navigate }) {
  const id = Number(params.id);
  document.title = `wmrlab · benchmark ${id}`;
  let benchmark;
  try {
    benchmark = await get(`/benchmarks/${id}`);
  } catch (err) {
    root.append(h("h1", {}, `Benchmark ${id}`), notice(err instanceof ApiError && err.status === 404 ? "info" : "error",
      err instanceof ApiError && err.status === 404 ? [`No benchmark ${id} is stored. `, link("/benchmarks/new", "Start a benchmark"), ", POST /api/benchmarks with a spec, or run ",
        h("code", {}, "wmrlab benchmark SPEC"), " without the service."] : err.message));
    return undefined;
  }
  const spec = benchmark.spec;
  const choice = { optimizer: search.get("optimizer") || "best", controller: search.get("controller") || spec.controllers[spec.controllers.length - 1],
    scenario: search.get("scenario") || spec.scenarios[0] };
  const badge = h("span", {});
  const bar = progressBar(benchmark.total ? benchmark.done / benchmark.total : null);
  const line = h("p", { class: "muted small benchmark-progress" });
  const error = h("div", {});
  const cancelButton = h("button", { type: "button", class: "danger", "data-action": "cancel", onclick: () => cancel() }, "Cancel benchmark");
  const results = h("div", { "data-results": "pending" });
  const figure = h("div", { class: "figure fig-medium", "data-figure": "anytime" });
  const ranksFigure = h("div", { class: "figure", "data-figure": "ranks" });
  const paretoFigure = h("div", { class: "figure fig-medium", "data-figure": "pareto" });
  const stops = [];
  const head = (b) => {
    replace(badge, statusBadge(b.status));
    setProgress(bar, b.total ? b.done / b.total : null);
    cancelButton.hidden = isTerminal(b);
    replace(error, b.status === "failed" ? notice("error", `Failed: ${b.error || "no reason given"}`)
      : b.status === "cancelled" ? notice("warn", `Cancelled after ${b.done} of ${b.total} tunings; the finished ones are kept below.`) : null);
  };
  append(root, [
    h("div", { class: "view-head" }, h("h1", {}, `Benchmark ${id}`, benchmark.name ? `: ${benchmark.name}` : "", " ", badge),
      h("div", { class: "actions" }, cancelButton)),
    h("p", { class: "muted small" }, `${spec.controllers.length} controllers × ${spec.scenarios.length} scenarios × ${spec.optimizers.length} optimizers × ${spec.seeds} seeds at ${spec.budget} simulations per tuning (${spec.objective.toUpperCase()})`,
      " · created ", timestamp(benchmark.created_at), benchmark.elapsed ? ` · computed in ${duration(benchmark.elapsed)}` : "",
      benchmark.job_id ? [" · ", link(`/jobs/${benchmark.job_id}`, `job ${benchmark.job_id}`)] : null),
    bar, line, error, results]);
  head(benchmark);

  const cancel = () => cancelJob(benchmark.job_id);
  const remember = () => history.replaceState(null, "", `/benchmarks/${id}${query(choice)}`);
  const select = (key, values, label) => h("select", { "data-control": key, onchange: (e) => { choice[key] = e.target.value; remember(); show(benchmark); } },
    values.map((v) => h("option", { value: v, selected: v === choice[key] }, label(v))));

  const show = async (fresh) => {
    benchmark = fresh;
    head(benchmark);
    purge(figure);
    purge(ranksFigure);
    purge(paretoFigure);
    const report = benchmark.report;
    if (!report) {
      replace(results, h("p", { class: "muted" }, "The leaderboard appears as the first tunings finish."));
      return;
    }
    const fronts = (report.pareto || []).filter((f) => f.scenario === choice.scenario && f.front && f.front.length);
    const downloads = h("p", { class: "small" }, "Download: ", ["leaderboard", "optimizers", "controllers"].flatMap((table) =>
      ["csv", "latex"].map((fmt) => h("a", { href: `/api/benchmarks/${id}/export${query({ table, format: fmt })}`, download: "", class: "download", "data-download": `${table}-${fmt}` },
        `${table} (${fmt === "latex" ? "LaTeX" : "CSV"})`))).flatMap((a, i) => (i ? [" · ", a] : [a])));
    replace(results,
      section("In words", findingsList(report.findings || [])),
      section("Leaderboard", h("div", { class: "figure-tools" }, h("label", { class: "inline" }, "Optimizer ",
        select("optimizer", ["best", ...spec.optimizers.map((o) => o.type)], (v) => (v === "best" ? "each controller's best" : optimizerLabel(v))))),
      leaderboard(report, spec, choice.optimizer, (summary, button) => openBest(id, summary, button, navigate)),
      h("p", { class: "muted small" }, `median ± IQR of ${spec.objective.toUpperCase()} over seeds; bold: the lowest median of a scenario; ★: a significant win (Wilcoxon signed-rank over optimizer × seed, Holm-corrected, α = ${spec.alpha}); click a median to simulate its best gains and compare.`)),
      section("Optimizers", optimizerTable(report.optimizer_tests), report.optimizer_tests ? ranksFigure : null),
      section("Anytime curves", h("div", { class: "figure-tools" },
        h("label", { class: "inline" }, "Controller ", select("controller", spec.controllers, controllerLabel)), " ",
        h("label", { class: "inline" }, "Scenario ", select("scenario", spec.scenarios, (v) => v))), figure),
      fronts.length ? section("Pareto fronts", paretoFigure, h("p", { class: "muted small" },
        `NSGA-II at ${spec.budget} simulations (seed ${spec.first_seed}) on ${choice.scenario}: ${spec.objective.toUpperCase()} against ${spec.pareto.replace("_", " ")}; the scenario is the one chosen above.`)) : null,
      downloads);
    await drawAnytime(figure, id, choice.controller, choice.scenario);
    if (report.optimizer_tests) await drawRanks(ranksFigure, id);
    if (fronts.length) {
      await drawFronts(paretoFigure, fronts.map((f) => ({ label: controllerLabel(f.controller), colour: controllerColour(f.controller),
        objective: f.objective, against: f.against, front: f.front })), `Pareto fronts on ${choice.scenario}`);
    }
    results.dataset.results = "ready";
  };

  if (!isTerminal(benchmark) && benchmark.job_id) {
    line.textContent = benchmark.status === "queued" ? "queued: waiting for a worker" : "running…";
    let refreshed = 0;
    const stream = streamJob(benchmark.job_id, async (type, data) => {
      if (type !== "progress" || !data || !data.total) return;
      setProgress(bar, data.done / data.total);
      line.textContent = `${data.done} of ${data.total} tunings · last ${data.cell} · elapsed ${duration(data.elapsed)}`;
      if (Date.now() - refreshed > 3000) {
        refreshed = Date.now();
        await show(await get(`/benchmarks/${id}`));
      }
    });
    stops.push(() => stream.close());
    stops.push(pollJob(benchmark.job_id, async (job) => {
      if (!isTerminal(job)) return;
      stream.close();
      line.textContent = "";
      await show(await get(`/benchmarks/${id}`));
    }, { interval: 1000 }));
  }
  await show(benchmark);
  return () => {
    stops.forEach((stop) => stop());
    purge(figure);
    purge(ranksFigure);
    purge(paretoFigure);
  };
}

/** One plain sentence per statistical result (wmrlab.benchmark.findings), the significant ones marked. */
function findingsList(findings) {
  if (!findings.length) return h("p", { class: "muted" }, "No test yet: the tests need two or more tunings to compare.");
  return h("ul", { class: "findings", "data-role": "findings" }, findings.map((f) => h("li", {
    "data-finding": f.kind, "data-significant": f.significant ? "yes" : "no", class: f.significant ? "win" : null }, f.text)));
}

/** Simulate a leaderboard cell's best gains as a stored run, then open it in the compare view. */
function openBest(id, summary, button, navigate) {
  const cell = { controller: summary.controller, scenario: summary.scenario, optimizer: summary.optimizer };
  return runThenCompare(button, () => post(`/benchmarks/${id}/best-run`, cell), navigate);
}
