// Compare two or more runs: /compare?runs=12,13,14 — tables as in Tables 5.10–5.15 and linked figures.

import { get, query } from "../api.js";
import { controllerLabel, runStyles } from "../controllers.js";
import { h, link, notice, replace, section } from "../dom.js";
import { annotateMetricHeadings } from "../metric_info.js";
import { layersLine } from "../layers.js";
import { verdictNotice } from "../verdicts.js";
import { deletedNotice, storedRuns } from "../run_presence.js";
import { siblingGroups, siblingLinks } from "./compare_siblings.js";
import { verdictsSection, windowStart } from "./compare_verdicts.js";
import { differencesTable } from "./differences_table.js";
import { seriesDownloads, tableDownloads } from "./downloads.js";
import { runControllerDownloads } from "./controller_downloads.js";
import { figureExport } from "./figure_export.js";
import { disturbanceLabel, num, pose, trajectoryLabel } from "../format.js";
import { plot, plotly, purge, TimeAxisGroup } from "../plots.js";
import { disturbanceOf, initialPoseOf, runTitle, trajectoryOf } from "../runs_data.js";
import { gainsTable, improvementTable, metricTable } from "./compare_tables.js";
import { groupingControls } from "./compare_groups.js";
import { boundLines } from "./compare_bound.js";

// The figures are defined once, server-side (GET /api/figures), and drawn here as served; the same definitions
// are rendered to SVG, PDF and PNG by GET /api/export/figure. The API cuts a series into buckets and keeps each
// channel's minimum and maximum in every bucket, so every trace gets up to 3000 points with its peaks kept.
export const MAX_POINTS = 3000;
const FIGURES = [["path", 620], ["errors", 620], ["velocities", 440], ["torques", 440], ["machine", 620]];

export function parseRunIds(query) {
  const raw = query.get("runs") || "";
  const ids = raw.split(",").map((s) => s.trim()).filter(Boolean);
  const bad = ids.filter((s) => !/^\d+$/.test(s));
  return { ids: [...new Set(ids.filter((s) => /^\d+$/.test(s)).map(Number))], bad };
}

export async function render(root, { query: search }) {
  const started = performance.now();
  const parsed = parseRunIds(search);
  const { bad } = parsed;
  const { missing } = await storedRuns(parsed.ids);
  const ids = parsed.ids.filter((id) => !missing.includes(id));
  document.title = `wmrlab · compare ${ids.join(", ")}`;
  root.append(h("h1", {}, "Compare runs"));
  if (bad.length) root.append(notice("error", `Not a run id: ${bad.join(", ")}. The address takes ?runs=12,13,14.`));
  if (missing.length) root.append(deletedNotice(missing));
  if (ids.length < 1) {
    root.append(notice("info", "Pick two or more runs in the ", link("/runs", "runs table"), " and press Compare."));
    return undefined;
  }
  if (ids.length === 1) root.append(notice("info", "One run on its own; pick more in the ", link("/runs", "runs table"), " to compare it with others."));
  const status = h("p", { class: "muted" }, `Loading runs ${ids.join(", ")}…`);
  root.append(status);

  const grouping = ["controller", "scenario"].includes(search.get("group")) && ids.length >= 3 ? search.get("group") : null;
  const figuresOf = (group, kinds = "all") => get(`/figures${query({ runs: ids, kinds, max_points: MAX_POINTS, group })}`);
  const [, compare, runs, served, verdicts, bound] = await Promise.all([
    plotly(),
    get(`/compare${query({ runs: ids })}`),
    Promise.all(ids.map((id) => get(`/runs/${id}`))),
    figuresOf(grouping),
    Promise.all(ids.map((id) => get(`/runs/${id}/verdicts`))),
    get(`/compare/bound${query({ runs: ids })}`).catch(() => null),
  ]);
  const styles = runStyles(runs);
  const items = runs.map((run, i) => ({ run, style: styles[i] }));

  status.remove();
  const warning = verdictNotice(runs);
  if (warning) root.append(warning);
  const siblings = await siblingLinks(ids, siblingGroups(search)).catch(() => null);
  if (siblings) root.append(siblings);
  root.append(runChips(items, compare.labels || {}));
  const failures = verdictsSection(items, verdicts);
  if (failures) root.append(failures);
  root.append(section("What differs", differencesTable(compare, items)));
  root.append(section("Metrics", durationWarning(runs, compare.metrics), metricTable(compare, items), boundLines(bound),
    h("p", { class: "small" }, "Download ", tableDownloads({ runs: ids }), "; ", seriesDownloads(ids)),
    h("p", { class: "small" }, runControllerDownloads(ids))));
  annotateMetricHeadings(root).catch(() => {});
  const improvement = improvementTable(compare, items);
  if (improvement) root.append(section("Improvement (as in Tables 5.10–5.15)", improvement));
  root.append(section("Gains", gainsTable(items)));

  const group = new TimeAxisGroup();
  const horizon = Math.max(...items.map((i) => Number(i.run.scenario?.duration) || 0));
  const timeWindow = windowStart(items, horizon);
  const after = timeWindow.start;
  // By default the time axes start after the start transient, whose spike would flatten every panel; the
  // pressed button says so, and "whole run" brings the spike back.
  const wholeRun = h("button", { type: "button", "data-action": "whole-run", "aria-pressed": "false", onclick: () => group.apply(null) }, "whole run");
  const afterStart = h("button", { type: "button", "data-action": "after-start", "aria-pressed": "true", onclick: () => group.apply([after, horizon]) },
    timeWindow.label);
  group.onRange((range) => {
    const isAfter = Boolean(range) && range[0] === after && range[1] === horizon;
    afterStart.setAttribute("aria-pressed", String(isAfter));
    wholeRun.setAttribute("aria-pressed", String(!range));
  });
  root.append(h("div", { class: "figure-tools" }, h("span", { class: "muted small" }, "Time axis:"),
    wholeRun, afterStart,
    h("span", { class: "muted small" }, "Zooming any time axis zooms all of them and fits each panel's y axis to what is in view; double-click resets.")));
  if (timeWindow.note) root.append(h("p", { class: "small", "data-note": "window-start" }, timeWindow.note));
  // The motors' figure only when a compared run has DC motors.
  const shown = FIGURES.filter(([name]) => served.figures[name] && served.figures[name].data.length);
  // Many runs: each group's mean ± 1σ instead of every run, in the time figures (and their export).
  const lines = ids.length >= 3 ? groupingControls(grouping, async (value) => {
    history.replaceState(null, "", `/compare${query({ runs: ids, group: value })}`);
    const fresh = await figuresOf(value, shown.filter(([name]) => name !== "path").map(([name]) => name).join(","));
    for (const div of divs.filter((d) => d.dataset.figure !== "path")) {
      const { data: traces, layout } = fresh.figures[div.dataset.figure];
      await plot(div, traces, layout);
    }
    await group.apply(group.range);
    figures.dataset.grouping = value || "none";
  }) : null;
  if (lines) root.append(lines.node);
  root.append(figureExport({ runs: ids, kinds: shown.map(([name]) => name), timeAxes: group, group: lines ? lines.value : null }));
  const figures = h("div", { class: "figures", "data-grouping": grouping || "none" });
  root.append(figures);
  const divs = [];
  for (const [name, height] of shown) {
    const { data: traces, layout } = served.figures[name];
    // Room for a legend of many runs (about four entries per line) below the plot.
    const entries = traces.filter((t) => t.showlegend !== false).length;
    const div = h("div", { class: "figure", "data-figure": name, style: { height: `${height + 22 * Math.max(0, Math.ceil(entries / 4) - 1)}px` } });
    figures.append(div);
    divs.push(div);
    await plot(div, traces, layout);
    if (name !== "path") group.add(div);
  }
  if (horizon > 0) await group.apply([after, horizon]);
  const elapsed = performance.now() - started;
  root.dataset.renderMs = String(Math.round(elapsed));
  root.dataset.readyAt = String(Math.round(performance.now()));
  root.dataset.ready = "true";
  const samples = served.figures.errors.data.filter((t) => t.meta?.role === "run" && t.meta.panel === "e_x [m]").map((t) => t.x.length);
  root.append(h("p", { class: "muted small" },
    `${items.length} runs; series downsampled by the service (every bucket's minimum and maximum kept), ${samples.join(", ")} samples per trace; drawn in ${(elapsed / 1000).toFixed(2)} s.`));
  return () => {
    group.purge();
    for (const div of divs) purge(div);
  };
}

function runChips(items, labels) {
  return h("div", { class: "chips" }, items.map(({ run, style }) => h("div", { class: "chip", "data-run": run.id },
    h("span", { class: "swatch", style: { background: style.colour } }),
    h("strong", { class: "chip-label" }, labels[String(run.id)] || style.label), " · ",
    h("span", { class: "chip-name" }, runTitle(run)),
    h("span", { class: "muted" },
      ` · #${run.id} · ${trajectoryLabel(trajectoryOf(run))} · from ${pose(initialPoseOf(run))} · τ_d ${disturbanceLabel(disturbanceOf(run))}`),
    run.scenario && run.scenario.duration ? h("span", { class: "muted" }, ` · ${num(run.scenario.duration, 4)} s`) : null,
    h("span", { class: "muted small chip-layers" }, " · ", layersLine(run)),
    run.tuning_id ? h("span", { class: "muted", "data-run-tuning": run.tuning_id }, " · gains of ", link(`/tunings/${run.tuning_id}`, `tuning ${run.tuning_id}`)) : null,
    h("span", { class: "sr-only" }, controllerLabel(run.controller)),
  )));
}

/** ITAE weighs errors by t: runs of different durations do not compare by it. */
function durationWarning(runs, metrics) {
  const durations = [...new Set(runs.map((r) => Number(r.scenario?.duration ?? r.duration)))].sort((a, b) => a - b);
  if (durations.length < 2 || !(metrics || []).includes("itae")) return null;
  const box = notice("warn",
    `ITAE compared across runs of different durations (${durations.map((d) => `${num(d, 4)} s`).join(", ")}): it weighs errors by t and grows with the duration, so compare it between runs of one duration only.`);
  box.dataset.warning = "itae-duration";
  return box;
}
