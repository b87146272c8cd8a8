// Monte Carlo views: the chosen metric against each drawn parameter, one small panel per parameter, one point
// per sample and controller (its colour), drawn from the stored sample rows (GET /api/campaigns/{id}/samples);
// diverged samples are left out, as in the statistics.

import { get, query } from "../api.js";
import { axis, baseLayout, plot } from "../plots.js";
import { metricTitle, quantityTitle } from "./campaign_figures.js";

export const SCATTER_LIMIT = 5000; // samples read for the panels (a campaign's first ones when it has more; SVG points stay quick)
const PER_ROW = 3;

/** The sample rows of a campaign, up to SCATTER_LIMIT: {items, total}. */
export function sampleRows(campaignId) {
  return get(`/campaigns/${campaignId}/samples${query({ limit: SCATTER_LIMIT })}`);
}

/** The drawn (random, not grid) quantities of a summary. */
export function drawnQuantities(summary) {
  return (summary.quantities || []).filter((q) => !q.grid).map((q) => q.name);
}

export async function drawScatter(div, summary, rows, styles) {
  const names = drawnQuantities(summary);
  const n = names.length;
  const cols = Math.min(PER_ROW, n);
  const nrows = Math.ceil(n / cols);
  const gapX = 0.07;
  const gapY = 0.16;
  const width = (1 - gapX * (cols - 1)) / cols;
  const height = (1 - gapY * (nrows - 1)) / nrows;
  const layout = baseLayout({
    title: { text: `${metricTitle(summary.metric)} against each drawn parameter (${rows.length} samples, diverged left out)`, x: 0.02, font: { size: 13 } },
    hovermode: "closest", margin: { l: 70, r: 16, t: 70, b: 48 }, height: 120 + 260 * nrows,
  });
  const traces = [];
  names.forEach((name, p) => {
    const suffix = p === 0 ? "" : String(p + 1);
    const col = p % cols;
    const row = Math.floor(p / cols);
    const left = col * (width + gapX);
    const top = 1 - row * (height + gapY);
    layout[`xaxis${suffix}`] = axis(quantityTitle(name, summary.quantities), { domain: [left, left + width], anchor: `y${suffix}` });
    layout[`yaxis${suffix}`] = axis(col === 0 ? metricTitle(summary.metric) : "", { domain: [top - height, top], anchor: `x${suffix}` });
    styles.forEach((s, slot) => {
      const kept = rows.filter((r) => r.metrics[slot] && !r.metrics[slot].diverged && Number.isFinite(r.metrics[slot][summary.metric]));
      traces.push({
        type: "scatter", mode: "markers", name: s.label, legendgroup: `slot${slot}`, showlegend: p === 0,
        x: kept.map((r) => r.parameters[name]), y: kept.map((r) => r.metrics[slot][summary.metric]),
        customdata: kept.map((r) => r.sample), xaxis: `x${suffix}`, yaxis: `y${suffix}`,
        marker: { color: s.colour, size: 5, opacity: 0.7 }, meta: { parameter: name, slot },
        hovertemplate: `${s.label}: sample %{customdata}<br>${name} %{x:.4g}<br>${summary.metric} %{y:.4g}<extra></extra>`,
      });
    });
  });
  await plot(div, traces, layout);
}

/** A button toggling the x axes of `div` between linear and log (offered when every value is positive). */
export function logAxisToggle(div, positive) {
  if (!positive) return null;
  let log = false;
  const button = document.createElement("button");
  button.type = "button";
  button.className = "link";
  button.dataset.action = "log-x";
  button.setAttribute("aria-pressed", "false");
  button.textContent = "log x axis";
  button.addEventListener("click", async () => {
    log = !log;
    const axes = Object.keys(div.layout || {}).filter((k) => /^xaxis\d*$/.test(k));
    await window.Plotly.relayout(div, Object.fromEntries(axes.map((k) => [`${k}.type`, log ? "log" : "linear"])));
    button.setAttribute("aria-pressed", String(log));
    button.textContent = log ? "linear x axis" : "log x axis";
  });
  return button;
}
