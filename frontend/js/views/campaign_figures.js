// The figures of a campaign view, all drawn from the summary the API computes (no sample rows needed):
// a metric against the swept quantity per controller (median line, 25–75 % and 5–95 % bands), heat maps of a
// 2-D grid, and box plots per controller (box 25–75 %, whiskers 5–95 %, mean and worst sample marked).

import { controllerColour } from "../controllers.js";
import { METRIC_BY_KEY, num } from "../format.js";
import { axis, baseLayout, BOTTOM_LEGEND, plot, plotlyText } from "../plots.js";

const DASHES = ["solid", "dash", "dot", "dashdot", "longdash"];

/** Colour and dash per controller entry (slot): its controller's colour, a dash for each repeat of it; the
 * label (the campaign's own text) escaped for Plotly, which shows it as written. */
export function slotStyles(labels, controllers) {
  const seen = {};
  return labels.map((label, slot) => {
    const controller = controllers[slot];
    const index = seen[controller] ?? 0;
    seen[controller] = index + 1;
    return { label: plotlyText(label), controller, colour: controllerColour(controller), dash: DASHES[index % DASHES.length] };
  });
}

export function metricTitle(metric) {
  const m = METRIC_BY_KEY[metric];
  if (!m) return metric;
  return m.unit ? `${m.label} [${m.unit}]` : m.label;
}

export function quantityTitle(name, quantities) {
  const q = (quantities || []).find((x) => x.name === name);
  return q && q.unit ? `${name} [${q.unit}]` : name;
}

function rgba(hex, alpha) {
  const n = parseInt(hex.slice(1), 16);
  return `rgba(${(n >> 16) & 255}, ${(n >> 8) & 255}, ${n & 255}, ${alpha})`;
}

const STAT_NAMES = { mean: "mean", p5: "5th percentile", p25: "25th percentile", p50: "median", p75: "75th percentile", p95: "95th percentile", max: "maximum" };

/**
 * Lines with percentile bands along the one grid axis: the band's statistic (median without a band) with the
 * 25–75 % and 5–95 % ranges of the draws; the band's limit and where each controller leaves it. `relative`
 * divides each controller's values by its own line's value at the first swept point; `log` draws the swept
 * quantity on a log axis (for a sweep over positive values).
 */
export async function drawSweep(div, summary, styles, { relative = false, log = false } = {}) {
  const x = summary.grid.values[0];
  const band = summary.band && summary.band.metric === summary.metric ? summary.band : null;
  const centre = band ? band.statistic : "p50";
  const traces = [];
  summary.points.forEach((points, slot) => {
    const s = styles[slot];
    const group = `slot${slot}`;
    const scale = relative && points[centre][0] ? 1 / points[centre][0] : 1;
    const of = (key) => points[key].map((v) => (v === null ? null : v * scale));
    const edge = { color: "rgba(0,0,0,0)", width: 0 };
    const range = (lo, hi, alpha) => [
      { type: "scatter", mode: "lines", x, y: of(lo), line: edge, legendgroup: group, showlegend: false, hoverinfo: "skip" },
      { type: "scatter", mode: "lines", x, y: of(hi), line: edge, fill: "tonexty", fillcolor: rgba(s.colour, alpha), legendgroup: group, showlegend: false, hoverinfo: "skip" },
    ];
    traces.push(...range("p5", "p95", 0.12), ...range("p25", "p75", 0.25));
    const low = of("p5");
    const high = of("p95");
    traces.push({
      type: "scatter", mode: "lines+markers", name: s.label, x, y: of(centre), legendgroup: group,
      line: { color: s.colour, width: 2, dash: s.dash }, marker: { size: 5 },
      customdata: points.diverged.map((d, i) => [low[i], high[i], d === null ? null : 100 * d]),
      hovertemplate: `${s.label}: ${STAT_NAMES[centre] || centre} %{y:.4g} (5–95 %: %{customdata[0]:.4g} … %{customdata[1]:.4g}; diverged %{customdata[2]:.0f} %)<extra></extra>`,
    });
    if (band) {
      const c = band.controllers[slot];
      const limit = c.limits[1] === null ? null : c.limits[1] * scale;
      traces.push({ type: "scatter", mode: "lines", x: [x[0], x[x.length - 1]], y: [limit, limit], legendgroup: group, showlegend: false,
        line: { color: s.colour, width: 1, dash: "dot" }, hovertemplate: `${s.label}: band limit %{y:.4g}<extra></extra>` });
      if (c.leaves_at !== null) {
        const i = x.indexOf(c.leaves_at);
        traces.push({ type: "scatter", mode: "markers", x: [c.leaves_at], y: [c.values[i] === null ? null : c.values[i] * scale], legendgroup: group, showlegend: false,
          marker: { symbol: "x-thin-open", size: 14, line: { width: 2, color: s.colour } },
          hovertemplate: `${s.label} leaves the band at %{x}<extra></extra>` });
      }
    }
  });
  const what = `${STAT_NAMES[centre] || centre}, 25–75 % and 5–95 % of the draws`;
  const title = `${metricTitle(summary.metric)}${relative ? ", relative to the first swept value," : ""} against ${summary.grid.names[0]}: ${what}`;
  await plot(div, traces, baseLayout({
    title: { text: title, x: 0.02, font: { size: 13 } },
    hovermode: "x unified",
    xaxis: axis(quantityTitle(summary.grid.names[0], summary.quantities), log ? { type: "log" } : {}),
    yaxis: axis(relative ? `${METRIC_BY_KEY[summary.metric]?.label || summary.metric} / value at ${x[0]}` : metricTitle(summary.metric)),
    margin: { l: 70, r: 16, t: 60, b: 48 },
  }));
}

/**
 * One heat map per controller over the first two grid axes (the statistic at each point). Each map has its own
 * colour scale, so that every controller's own variation shows; `shared` puts all on one scale to compare levels.
 */
export async function drawHeatmaps(div, summary, styles, { statistic = "mean", shared = false } = {}) {
  const [rows, cols] = summary.grid.values;
  const n = summary.points.length;
  const range = (values) => {
    const finite = values.filter((v) => v !== null);
    return [Math.min(...finite), Math.max(...finite)];
  };
  const all = range(summary.points.flatMap((p) => p[statistic]));
  const gap = shared ? 0.04 : 0.08;
  const width = (1 - gap * (n - 1) - (shared ? 0.05 : 0.03)) / n;
  const layout = baseLayout({
    title: { text: `${statistic} ${metricTitle(summary.metric)} over ${summary.grid.names[0]} × ${summary.grid.names[1]}`
      + (shared ? " (one colour scale)" : " (a colour scale per controller)"), x: 0.02, font: { size: 13 } },
    hovermode: "closest", margin: { l: 70, r: 16, t: 60, b: 48 }, annotations: [],
  });
  const unit = METRIC_BY_KEY[summary.metric]?.unit || "";
  const traces = summary.points.map((points, slot) => {
    const z = rows.map((_, i) => cols.map((__, j) => points[statistic][i * cols.length + j]));
    const [zmin, zmax] = shared ? all : range(points[statistic]);
    const suffix = slot === 0 ? "" : String(slot + 1);
    const left = slot * (width + gap);
    layout[`xaxis${suffix}`] = axis(quantityTitle(summary.grid.names[1], summary.quantities), { domain: [left, left + width], anchor: `y${suffix}`, type: "category" });
    layout[`yaxis${suffix}`] = axis(slot === 0 ? quantityTitle(summary.grid.names[0], summary.quantities) : "", { anchor: `x${suffix}`, type: "category", showticklabels: slot === 0 });
    layout.annotations.push({ text: styles[slot].label, xref: "paper", yref: "paper", x: left + width / 2, y: 1.0, xanchor: "center", yanchor: "bottom", showarrow: false, font: { color: styles[slot].colour } });
    return {
      type: "heatmap", x: cols.map(String), y: rows.map(String), z, zmin, zmax, xaxis: `x${suffix}`, yaxis: `y${suffix}`,
      colorscale: "Viridis", showscale: !shared || slot === n - 1,
      colorbar: { title: { text: unit }, x: shared ? 1.0 : left + width + 0.005, xanchor: "left", thickness: 10, len: 0.85, tickformat: ".3~g" },
      hovertemplate: `${styles[slot].label}<br>${summary.grid.names[0]} %{y}<br>${summary.grid.names[1]} %{x}<br>${statistic} %{z:.4g}<extra></extra>`,
    };
  });
  await plot(div, traces, layout);
}

/** A box per controller from its percentiles (box 25–75 %, median, whiskers 5–95 %), the mean, and the worst. */
export async function drawBoxes(div, summary, styles) {
  const traces = [];
  summary.controllers.forEach((c, slot) => {
    const stats = c.statistics[summary.metric];
    if (!stats) return;
    const s = styles[slot];
    traces.push({
      type: "box", name: s.label, x: [s.label], q1: [stats.p25], median: [stats.p50], q3: [stats.p75],
      lowerfence: [stats.p5], upperfence: [stats.p95], mean: [stats.mean], sd: [stats.std], boxmean: "sd",
      marker: { color: s.colour }, line: { color: s.colour }, fillcolor: rgba(s.colour, 0.2), showlegend: false,
    });
    const worst = (c.worst || []).find((w) => !w.diverged);
    if (worst) {
      traces.push({ type: "scatter", mode: "markers", x: [s.label], y: [worst.value], showlegend: false,
        marker: { symbol: "diamond-open", size: 10, color: s.colour },
        hovertemplate: `${s.label}: worst converged sample ${worst.sample}, %{y:.4g}<extra></extra>` });
    }
  });
  await plot(div, traces, baseLayout({
    title: { text: `${metricTitle(summary.metric)} per controller over ${summary.samples} samples (whiskers 5–95 %, ◇ worst)`, x: 0.02, font: { size: 13 } },
    hovermode: "closest", legend: BOTTOM_LEGEND,
    yaxis: axis(metricTitle(summary.metric)), xaxis: axis(""), margin: { l: 70, r: 16, t: 60, b: 48 },
  }));
}

export function describeBand(band, quantities) {
  const unit = ((quantities || []).find((q) => q.name === band.quantity) || {}).unit || "";
  return (c) => (c.leaves_at === null ? "inside over the whole sweep" : `${num(c.leaves_at)} ${unit}`.trim());
}
