// The compare view's tables from GET /api/compare ({metrics, runs: [{id, values}], best: {metric: run id},
// improvement: {metric: {run id: %}}}): the metrics per run with the best of each column marked, the
// reduction that column's best run achieves over each other run (Tables 5.10–5.15), and the gains.

import { controllerLabel } from "../controllers.js";
import { h } from "../dom.js";
import { metricHeader, num, percent } from "../format.js";
import { gainsOf } from "../runs_data.js";
import { stateBadge } from "../verdicts.js";

function runCell(item) {
  return h("th", { scope: "row", class: "nowrap" }, h("span", { class: "swatch", style: { background: item.style.colour } }), " ",
    controllerLabel(item.run.controller), h("span", { class: "muted" }, ` #${item.run.id}`),
    item.run.diverged || item.run.verdict?.lost_tracking ? [" ", stateBadge(item.run)] : null);
}

function valuesOf(compare, runId) {
  const row = (compare.runs || []).find((r) => r.id === runId);
  return (row && row.values) || {};
}

export function metricTable(compare, items) {
  const keys = compare.metrics || [];
  const best = compare.best || {};
  return h("div", {}, h("div", { class: "table-wrap" }, h("table", { class: "data", "data-table": "metrics" },
    h("thead", {}, h("tr", {}, h("th", {}, "run"), keys.map((k) => h("th", { class: "num", "data-metric": k }, metricHeader(k))))),
    h("tbody", {}, items.map((item) => {
      const values = valuesOf(compare, item.run.id);
      return h("tr", { "data-run": item.run.id }, runCell(item), keys.map((key) => {
        const isBest = best[key] === item.run.id;
        return h("td", { class: ["num", isBest && "best"], "data-metric": key, title: isBest ? "best in this column" : null }, num(values[key]));
      }));
    })))),
  h("p", { class: "muted small" }, "Highlighted: the best (lowest) value of each ranked column among the runs that neither diverged nor lost tracking; the time of the peak and the settling time describe a run and are not ranked. Hover a heading for its definition."));
}

/** Per run and metric: how much the column's best run reduces this run's value, 100·(this − best)/this. */
export function improvementTable(compare, items) {
  const keys = (compare.metrics || []).filter((k) => compare.improvement && compare.improvement[k]);
  if (!keys.length || items.length < 2) return null;
  const byId = Object.fromEntries(items.map((i) => [i.run.id, i]));
  const label = (id) => (byId[id] ? `${controllerLabel(byId[id].run.controller)} #${id}` : `#${id}`);
  return h("div", {}, h("div", { class: "table-wrap" }, h("table", { class: "data", "data-table": "improvement" },
    h("thead", {},
      h("tr", {}, h("th", {}, "best run of the column"), keys.map((k) => h("th", { class: "num" }, metricHeader(k)))),
      h("tr", { class: "subhead" }, h("th", {}, ""), keys.map((k) => h("th", { class: "num muted" }, compare.best[k] ? label(compare.best[k]) : "—")))),
    h("tbody", {}, items.map((item) => h("tr", { "data-run": item.run.id },
      h("th", { scope: "row" }, "over ", [...runCell(item).childNodes]),
      keys.map((k) => {
        if (compare.best[k] === item.run.id) return h("td", { class: "num muted" }, "best");
        const v = compare.improvement[k][String(item.run.id)];
        return h("td", { class: ["num", Number(v) > 0 && "gain", Number(v) < 0 && "loss"] }, percent(v));
      })))))),
  h("p", { class: "muted small" }, "Each cell: the reduction of this run's value by the column's best run, 100·(this − best)/this, as in Tables 5.10–5.15."));
}

export function gainsTable(items) {
  const names = [];
  for (const item of items) for (const g of Object.keys(gainsOf(item.run))) if (!names.includes(g)) names.push(g);
  return h("div", { class: "table-wrap" }, h("table", { class: "data", "data-table": "gains" },
    h("thead", {}, h("tr", {}, h("th", {}, "run"), names.map((g) => h("th", { class: "num" }, g)))),
    h("tbody", {}, items.map((item) => {
      const gains = gainsOf(item.run);
      return h("tr", { "data-run": item.run.id }, runCell(item), names.map((g) => h("td", { class: "num" }, num(gains[g], 6))));
    })),
  ));
}
