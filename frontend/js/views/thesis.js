// The thesis: /thesis — wmrlab's reproduction of Tables 5.3–5.15 beside the printed values, with deviations,
// and the headline improvements of BSC+NPID (GET /api/thesis).

import { get, post, query } from "../api.js";
import { controllerColour, controllerLabel } from "../controllers.js";
import { h, link, notice, replace, section } from "../dom.js";
import { num, pose } from "../format.js";
import { waitForJob } from "../jobs.js";

const COLUMNS = [["rms_ex", "e_x [m]"], ["rms_ey", "e_y [m]"], ["rms_eth", "e_θ [rad]"], ["rms_epose", "e_pose [m]"]];

function deviationCell(value) {
  if (value === null || value === undefined || !Number.isFinite(Number(value))) return h("td", { class: "num muted" }, "—");
  const pct = 100 * Number(value);
  const size = Math.abs(pct);
  return h("td", { class: ["num", "deviation", size <= 5 ? "dev-small" : size <= 25 ? "dev-medium" : "dev-large"] }, `${pct >= 0 ? "+" : ""}${pct.toFixed(1)} %`);
}

/** Rows of the thesis's tables grouped by their table number, in order of first appearance. */
export function groupByTable(rows) {
  const tables = new Map();
  for (const row of rows) {
    if (!tables.has(row.table)) tables.set(row.table, []);
    tables.get(row.table).push(row);
  }
  return tables;
}

function tableNode(name, rows, runButton) {
  const first = rows[0];
  return h("div", { class: "thesis-table", "data-thesis-table": name },
    h("h3", {}, `Table ${name}`, h("span", { class: "muted" }, ` · ${first.trajectory} from ${pose(first.initial_pose)}`), " ", runButton),
    h("div", { class: "table-wrap" }, h("table", { class: "data" },
      h("thead", {},
        h("tr", {}, h("th", { rowspan: 2 }, "controller"), COLUMNS.map(([, label]) => h("th", { colspan: 3, class: "group" }, `RMS ${label}`))),
        h("tr", {}, COLUMNS.map(() => [h("th", { class: "num" }, "wmrlab"), h("th", { class: "num" }, "thesis"), h("th", { class: "num" }, "deviation")]))),
      h("tbody", {}, rows.map((row) => h("tr", {},
        h("th", { scope: "row" }, h("span", { class: "swatch", style: { background: controllerColour(row.controller) } }), " ", row.label || controllerLabel(row.controller)),
        COLUMNS.map(([key], i) => [
          h("td", { class: "num" }, num(row[key])),
          h("td", { class: "num muted" }, row.thesis ? Number(row.thesis[i]).toFixed(4) : "—"),  // printed with 4 decimals
          deviationCell(row.deviation && row.deviation[i]),
        ])))))));
}

function headlines(list) {
  if (!list || !list.length) return null;
  return section("Headline improvements of e_pose RMS",
    h("div", { class: "table-wrap" }, h("table", { class: "data", "data-table": "headlines" },
      h("thead", {}, h("tr", {}, h("th", {}, "table"), h("th", {}, "comparison"), h("th", { class: "num" }, "thesis"), h("th", { class: "num" }, "wmrlab"), h("th", { class: "num" }, "difference"))),
      h("tbody", {}, list.map((x) => h("tr", {},
        h("td", {}, x.table), h("td", {}, x.title), h("td", { class: "num" }, `${Number(x.thesis).toFixed(2)} %`),
        h("td", { class: "num" }, `${Number(x.ours).toFixed(2)} %`),
        h("td", { class: "num muted" }, `${(Number(x.ours) - Number(x.thesis)).toFixed(2)} points`)))))),
    h("p", { class: "muted small" }, "Improvement = 100·(other − BSC+NPID)/other, as printed under Tables 5.10–5.14."));
}

/** Simulate a table's scenario files (from the presets) and open them in the compare view. */
function runButton(rows, presets, navigate) {
  const files = [...new Set(rows.map((r) => r.scenario))];
  const docs = files.map((f) => presets.find((p) => String(p.path ?? p.name).endsWith(f)));
  if (files.length < 2 || docs.some((d) => !d)) return null;
  const status = h("span", { class: "muted small" });
  const button = h("button", { type: "button", class: "link", "data-action": "run-table" }, "simulate and compare");
  button.addEventListener("click", async () => {
    button.disabled = true;
    try {
      const jobs = await Promise.all(docs.map((p) => {
        const doc = p.document ?? p.content ?? p.data;
        return post("/jobs", { kind: "simulate", scenario: doc, controllers: [doc.controller] });
      }));
      status.textContent = ` jobs ${jobs.map((j) => j.id).join(", ")}…`;
      const done = await Promise.all(jobs.map((j) => waitForJob(j.id)));
      const bad = done.find((j) => j.status !== "succeeded");
      if (bad) throw new Error(`job ${bad.id} ${bad.status}${bad.error ? `: ${bad.error}` : ""}`);
      navigate(`/compare${query({ runs: done.flatMap((j) => j.run_ids || (j.result && j.result.run_ids) || []) })}`);
    } catch (err) {
      status.textContent = ` ${err.message}`;
      button.disabled = false;
    }
  });
  return h("span", {}, button, status);
}

export async function render(root, { navigate }) {
  document.title = "wmrlab · thesis";
  root.append(h("h1", {}, "The thesis, reproduced"),
    h("p", { class: "lede" }, "RMS errors of the thesis's scenarios simulated by wmrlab with the thesis's GA gains (Tables 5.1, 5.2, 5.9), beside the values printed in chapter 5."),
    h("p", { "data-link": "realistic" }, "The same comparisons on the robot as it is built — DC motors, a sampled controller: ", link("/thesis/realistic", "the thesis on the machine"), "."));
  const body = h("div", {}, h("p", { class: "muted" }, "Simulating the thesis's scenarios…"));
  root.append(body);
  let data;
  let presets = [];
  try {
    [data, presets] = await Promise.all([get("/thesis"), get("/presets").catch(() => [])]);
  } catch (err) {
    replace(body, notice("error", err.message));
    return undefined;
  }
  presets = Array.isArray(presets) ? presets : presets.presets ?? presets.items ?? [];
  const rows = data.rows || [];
  const tables = groupByTable(rows);
  replace(body,
    h("p", { class: "small" }, "Download the tables: ", [["csv", "CSV"], ["latex", "LaTeX"], ["markdown", "Markdown"]].map(([format, text], i) => [i ? " · " : "",
      h("a", { href: `/api/thesis/export${query({ format })}`, download: "", class: "download", "data-download": `thesis-${format}` }, text)])),
    headlines(data.headlines),
    section("Reproduction tables",
      h("p", { class: "muted small" }, "Deviation = (wmrlab − thesis)/thesis. The thesis prints 4 decimals, so values near 0.0001 m deviate coarsely."),
      [...tables.entries()].map(([name, list]) => tableNode(name, list, runButton(list, presets, navigate)))));
  root.dataset.ready = "true";
  return undefined;
}
