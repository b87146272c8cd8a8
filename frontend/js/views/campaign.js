// A robustness campaign: /campaigns/{id}[?metric=itae] — its progress live while its job runs, then the
// summary per controller, the metric against the swept quantity (lines with percentile bands), heat maps of
// a 2-D grid, box plots of random draws, and the worst cases, each one click from its full run.

import { ApiError, get, post, query } from "../api.js";
import { append, h, link, notice, replace, section } from "../dom.js";
import { METRICS, duration, timestamp } from "../format.js";
import { cancelJob, isTerminal, pollJob, progressBar, runThenCompare, setProgress, statusBadge } from "../jobs.js";
import { controllerColour } from "../controllers.js";
import { purge } from "../plots.js";
import { drawFigure, redraw, servedFigures } from "./campaign_figures.js";
import { bandTable, summaryTable, worstTable } from "./campaign_tables.js";
import { followCampaign } from "./campaign_progress.js";
import { logAxisToggle, positiveX } from "./campaign_scatter.js";

export async function render(root, { params, query: search, navigate }) {
  const id = Number(params.id);
  document.title = `wmrlab · campaign ${id}`;
  let metric = search.get("metric") || null;
  let campaign;
  try {
    campaign = await get(`/campaigns/${id}${query({ samples: false, metric })}`);
  } catch (err) {
    root.append(h("h1", {}, `Campaign ${id}`));
    if (err instanceof ApiError && err.status === 404) {
      root.append(notice("info", `No campaign ${id} is stored. Campaigns run as jobs: POST /api/campaigns with a spec, or run `,
        h("code", {}, "wmrlab campaign SPEC"), " for a campaign without the service. See the ", link("/runs", "runs"), "."));
      return undefined;
    }
    root.append(notice("error", err.message));
    return undefined;
  }
  const figures = [];
  const stops = [];
  const badge = h("span", {});
  const bar = progressBar(campaign.total ? campaign.done / campaign.total : null);
  const line = h("p", { class: "muted small campaign-progress" });
  const error = h("div", {});
  const cancelButton = h("button", { type: "button", class: "danger", "data-action": "cancel", onclick: () => cancel() }, "Cancel campaign");
  const results = h("div", { "data-results": "pending" });
  const head = (c) => {
    replace(badge, statusBadge(c.status));
    setProgress(bar, c.status === "succeeded" ? 1 : c.total ? c.done / c.total : null);
    cancelButton.hidden = isTerminal(c);
    replace(error, c.status === "failed" ? notice("error", `Failed: ${c.error || "no reason given"}`)
      : c.status === "cancelled" ? notice("warn", `Cancelled after ${c.done} of ${c.total} simulations; nothing is stored but the campaign's spec.`) : null);
  };
  const spec = campaign.spec || {};
  append(root, [
    h("div", { class: "view-head" }, h("h1", {}, `Campaign ${id}`, campaign.name ? `: ${campaign.name}` : "", " ", badge),
      h("div", { class: "actions" }, cancelButton)),
    h("p", { class: "muted small" }, describe(campaign), " · created ", timestamp(campaign.created_at),
      campaign.job_id ? [" · ", link(`/jobs/${campaign.job_id}`, `job ${campaign.job_id}`)] : null,
      campaign.tuning_id ? [" · robust tuning: ", link(`/tunings/${campaign.tuning_id}`, `tuning ${campaign.tuning_id}`)] : null),
    spec.description ? h("p", { class: "lede" }, spec.description) : null,
    bar, line, error, results]);
  head(campaign);

  const cancel = () => cancelJob(campaign.job_id);

  const show = async (fresh) => {
    campaign = fresh;
    head(campaign);
    figures.splice(0).forEach(purge);
    if (campaign.status !== "succeeded" || !campaign.summary) {
      replace(results, isTerminal(campaign) ? null : h("p", { class: "muted" }, "The summary and figures appear when the campaign has finished."));
      return;
    }
    await showResults(results, campaign, figures, {
      metric: campaign.summary.metric,
      onMetric: async (key) => {
        metric = key;
        history.replaceState(null, "", `/campaigns/${id}${query({ metric: key })}`);
        await show(await get(`/campaigns/${id}${query({ samples: false, metric: key })}`));
      },
      onOpen: (sample, slots, button) => openSample(id, sample, slots, button, navigate),
    });
  };

  if (!isTerminal(campaign) && campaign.job_id) {
    line.textContent = campaign.status === "queued" ? "queued: waiting for a worker" : "running…";
    const stopStream = followCampaign(campaign.job_id, (campaign.labels || []).length, line, bar);
    stops.push(stopStream);
    stops.push(pollJob(campaign.job_id, async (job) => {
      if (!isTerminal(job)) return;
      stopStream();
      line.textContent = "";
      await show(await get(`/campaigns/${id}${query({ samples: false, metric })}`));
    }, { interval: 1000 }));
  }
  await show(campaign);
  return () => {
    stops.forEach((stop) => stop());
    figures.forEach(purge);
  };
}

function describe(c) {
  const layout = c.layout || {};
  const names = layout.names || [];
  const grid = layout.grid_names || [];
  const shape = (layout.grid_values || []).map((v) => v.length);
  const draws = (c.spec || {}).samples || 1;
  const parts = [`${c.total} simulations: ${(c.labels || []).length} controllers`];
  if (grid.length) parts.push(`grid ${shape.join(" × ")} over ${grid.join(", ")}`);
  const random = names.filter((n) => !grid.includes(n));
  if (random.length) parts.push(`${draws} random draws of ${random.join(", ")} (seed ${c.seed})`);
  if (c.elapsed !== null && c.elapsed !== undefined) parts.push(`computed in ${duration(c.elapsed)}`);
  return parts.join(" · ");
}

async function showResults(root, campaign, figures, { metric, onMetric, onOpen }) {
  const summary = campaign.summary;
  const styles = summary.controllers.map((c) => ({ colour: controllerColour(c.controller) }));  // the tables' swatches
  const served = await servedFigures(campaign.id, { metric: summary.metric });
  const select = h("select", { "data-control": "metric", onchange: (e) => onMetric(e.target.value) },
    METRICS.map((m) => h("option", { value: m.key, selected: m.key === metric }, m.label)));
  const downloads = h("p", { class: "small" }, "Download: ",
    ["summary", summary.band ? "band" : null, summary.grid ? "points" : null, "samples"].filter(Boolean).flatMap((table) =>
      [["csv", "CSV"], ["latex", "LaTeX"], ["markdown", "Markdown"]].map(([fmt, text]) => h("a", { href: `/api/campaigns/${campaign.id}/export${query({ table, format: fmt, metric })}`, download: "", class: "download", "data-download": `${table}-${fmt}` }, `${table} (${text})`)))
      .flatMap((a, i) => (i ? [" · ", a] : [a])));
  const body = [h("div", { class: "figure-tools" }, h("label", { class: "inline" }, "Metric ", select)), downloads,
    section("Per controller", summaryTable(summary, styles))];
  const grid = summary.grid;
  if (summary.band) body.push(section("Band", bandTable(summary, styles)));
  const drawn = [];
  const figure = (kind, extra = "fig-medium") => {
    const div = h("div", { class: `figure ${extra}`.trim(), "data-figure": `campaign-${kind}` });
    drawn.push(() => drawFigure(div, served.figures[kind]));
    figures.push(div);
    return div;
  };
  const again = (div, kind, look) => redraw(div, campaign.id, kind, { ...look, metric: summary.metric });
  if (served.figures.sweep) {
    const div = figure("sweep");
    const look = { relative: false, log: false };
    const toggle = h("button", { type: "button", class: "link", "data-action": "relative", onclick: () => {
      look.relative = !look.relative;
      toggle.textContent = look.relative ? "absolute values" : "relative to the first swept value";
      again(div, "sweep", look);
    } }, "relative to the first swept value");
    // A sweep over positive values (a torque limit, a rate, a mass) may span decades: a log axis on request.
    const positive = grid.values[0].every((v) => v > 0);
    const logToggle = positive ? h("button", { type: "button", class: "link", "data-action": "log-x", "aria-pressed": "false", onclick: () => {
      look.log = !look.log;
      logToggle.setAttribute("aria-pressed", String(look.log));
      logToggle.textContent = look.log ? "linear axis" : `log axis for ${grid.names[0]}`;
      again(div, "sweep", look);
    } }, `log axis for ${grid.names[0]}`) : null;
    body.push(section(`Against ${grid.names[0]}`, div, h("p", { class: "small" }, "Show: ", toggle, logToggle ? [" · ", logToggle] : null)));
  }
  if (served.figures.heatmap) {
    const div = figure("heatmap");
    const look = { shared: false };
    const toggle = h("button", { type: "button", class: "link", "data-action": "shared-scale", onclick: () => {
      look.shared = !look.shared;
      toggle.textContent = look.shared ? "a colour scale per controller" : "one colour scale for all";
      again(div, "heatmap", look);
    } }, "one colour scale for all");
    body.push(section(`${grid.names[0]} × ${grid.names[1]}`, div, h("p", { class: "small" }, toggle)));
  }
  if (served.figures.box) body.push(section("Distribution per controller", figure("box")));
  if (served.figures.scatter) {  // Monte Carlo: the metric against each drawn parameter, from the sample rows
    const div = figure("scatter", "");
    const logToggle = logAxisToggle(div, positiveX(served.figures.scatter));
    body.push(section("Against each drawn parameter", div, logToggle ? h("p", { class: "small" }, "Show: ", logToggle) : null,
      served.rows < summary.samples ? h("p", { class: "muted small" }, `The first ${served.rows} of ${summary.samples} samples.`) : null));
  }
  body.push(section("Worst cases", worstTable(summary, styles, onOpen)));
  replace(root, body);
  await Promise.all(drawn.map((draw) => draw()));  // in the page first: figures take its width
  root.dataset.results = "ready";
}

/** Simulate a sample with the given controller slots (null: all) as stored runs, then compare them. */
function openSample(id, sample, slots, button, navigate) {
  return runThenCompare(button, () => post(`/campaigns/${id}/samples/${sample}/runs`, slots ? { slots } : {}), navigate);
}

/** The body of a campaign job's view (/jobs/{id}): where its campaign is, and while it runs how far it got. */
export function campaignJobBody(job) {
  const box = h("p", { class: "muted" }, "Looking up the campaign…");
  const line = h("p", { class: "muted small campaign-progress" });
  const node = section("Robustness campaign", h("p", {}, `Controllers: ${(job.controllers || []).join(", ") || "—"}`), box, line);
  let stop = null;
  get(`/campaigns${query({ job: job.id })}`).then((page) => {
    const campaign = (page.items || [])[0];
    replace(box, campaign ? [link(`/campaigns/${campaign.id}`, h("span", { class: "button primary", "data-action": "open-campaign" }, `Open campaign ${campaign.id}`)),
      ` ${campaign.done} of ${campaign.total} simulations`] : "No campaign is stored for this job.");
    if (campaign && !isTerminal(job)) stop = followCampaign(job.id, (campaign.labels || []).length, line);
  }).catch((err) => replace(box, notice("error", err.message)));
  return { node, update: () => {}, stop: () => stop && stop() };
}
