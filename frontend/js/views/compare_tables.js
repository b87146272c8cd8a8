// The compare view's tables: metrics per run with the best value per column marked (from GET /api/compare),
// the improvement of the best run over each other run, and the gains of each run.

import { h } from "../dom.js";
import { metricHeader, num, percent } from "../format.js";
import { gainsOf, metricsOf } from "../runs_data.js";

function swatchCell(item) {
  return h("th", { scope: "row" }, h("span", { class: "swatch", style: { background: item.style.colour } }), " ",
    item.style.label, h("span", { class: "muted" }, ` #${item.run.id}`));
}

/** The metric columns of the compare answer, in its order. */
function metricKeys(compare, items) {
  if (compare && Array.isArray(compare.metrics)) return compare.metrics.map((m) => (typeof m === "string" ? m : m.key ?? m.name));
  const first = metricsOf(items[0].run);
  return Object.keys(first).filter((k) => typeof first[k] === "number");
}

function rowFor(compare, runId) {
  const rows = (compare && compare.rows) || [];
  return rows.find((r) => (r.run_id ?? r.id ?? r.run) === runId) || null;
}

function valueOf(row, item, key) {
  if (row) {
    const values = row.values || row.metrics || row;
    if (values[key] !== undefined) return values[key];
  }
  return metricsOf(item.run)[key];
}

function isBest(compare, row, runId, key) {
  if (row && row.best && typeof row.best === "object" && !Array.isArray(row.best)) return Boolean(row.best[key]);
  if (row && Array.isArray(row.best)) return row.best.includes(key);
  const best = compare && compare.best;
  if (best && best[key] !== undefined) {
    const v = best[key];
    return Array.isArray(v) ? v.includes(runId) : (v && typeof v === "object" ? (v.run_id ?? v.run) === runId : v === runId);
  }
  return false;
}

export function metricTable(compare, items) {
  const keys = metricKeys(compare, items);
  return h("div", { class: "table-wrap" }, h("table", { class: "data", "data-table": "metrics" },
    h("thead", {}, h("tr", {}, h("th", {}, "run"), keys.map((k) => h("th", { class: "num" }, metricHeader(k))))),
    h("tbody", {}, items.map((item) => {
      const row = rowFor(compare, item.run.id);
      return h("tr", { "data-run": item.run.id }, swatchCell(item), keys.map((key) => {
        const best = isBest(compare, row, item.run.id, key);
        return h("td", { class: ["num", best && "best"], title: best ? "best in this column" : null }, num(valueOf(row, item, key)));
      }));
    })),
  ), h("p", { class: "muted small" }, "Highlighted: the best (lowest) value of each column."));
}

/** Improvement entries as [{best, other, values: {metric: %}}]. */
function improvements(compare) {
  const raw = compare && (compare.improvements || compare.improvement);
  if (!raw) return [];
  if (Array.isArray(raw)) {
    const grouped = new Map();
    for (const e of raw) {
      const best = e.best_run ?? e.best ?? e.run_id ?? e.from;
      const other = e.other_run ?? e.other ?? e.over ?? e.to;
      const key = `${best}/${other}`;
      if (!grouped.has(key)) grouped.set(key, { best, other, values: {} });
      if (e.values) Object.assign(grouped.get(key).values, e.values);
      else if (e.metric !== undefined) grouped.get(key).values[e.metric] = e.percent ?? e.value;
    }
    return [...grouped.values()];
  }
  return [];
}

export function improvementTable(compare, items) {
  const entries = improvements(compare);
  if (!entries.length) return null;
  const keys = metricKeys(compare, items);
  const byId = Object.fromEntries(items.map((i) => [i.run.id, i]));
  const name = (id) => (byId[id] ? `${byId[id].style.label} #${id}` : `#${id}`);
  return h("div", { class: "table-wrap" }, h("table", { class: "data", "data-table": "improvement" },
    h("thead", {}, h("tr", {}, h("th", {}, "improvement"), keys.map((k) => h("th", { class: "num" }, metricHeader(k))))),
    h("tbody", {}, entries.map((e) => h("tr", {},
      h("th", { scope: "row" }, `${name(e.best)} over ${name(e.other)}`),
      keys.map((k) => {
        const v = e.values[k];
        return h("td", { class: ["num", Number(v) > 0 && "gain", Number(v) < 0 && "loss"] }, percent(v));
      }),
    ))),
  ), h("p", { class: "muted small" }, "Reduction of the other run's value: 100·(other − best)/other."));
}

export function gainsTable(items) {
  const names = [];
  for (const item of items) for (const g of Object.keys(gainsOf(item.run))) if (!names.includes(g)) names.push(g);
  return h("div", { class: "table-wrap" }, h("table", { class: "data", "data-table": "gains" },
    h("thead", {}, h("tr", {}, h("th", {}, "run"), names.map((g) => h("th", { class: "num" }, g)))),
    h("tbody", {}, items.map((item) => {
      const gains = gainsOf(item.run);
      return h("tr", { "data-run": item.run.id }, swatchCell(item), names.map((g) => h("td", { class: "num" }, num(gains[g], 6))));
    })),
  ));
}
