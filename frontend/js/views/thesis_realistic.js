// The thesis on the machine: /thesis/realistic — Tables 5.10–5.15 on the thesis robot with Table 3.1's DC
// motors and the controller at a stated rate, first with the thesis's GA gains, then with gains tuned under the
// same layers at the thesis's GA budget: which controllers survive, which ranking holds, peak current and
// electrical energy (GET /api/thesis/realistic, computed once per rate on the server; 202 while computing).

import { query } from "../api.js";
import { pollComputed } from "../computed.js";
import { controllerColour, controllerLabel } from "../controllers.js";
import { h, link, notice, replace, section } from "../dom.js";
import { num, pose } from "../format.js";
import { groupByTable } from "./thesis.js";
import { fillMujoco, mujocoCells, mujocoHeads, MUJOCO_ROBOTS } from "./thesis_realistic_mujoco.js";

const POLL_MS = 2000;
const GAIN_SETS = [["thesis", "thesis's GA gains"], ["tuned", "tuned for the machine"]];
const TABLE_FORMATS = [["csv", "CSV"], ["latex", "LaTeX"], ["markdown", "Markdown"]];
const RMS = [["rms_ex", "e_x [m]"], ["rms_ey", "e_y [m]"], ["rms_eth", "e_θ [rad]"], ["rms_epose", "e_pose [m]"]];
const COSTS = [["peak_current", "peak i [A]"], ["peak_voltage", "peak u [V]"], ["electrical_energy", "energy [J]"]];
const LIMITS = [["torque_limit_time", "τ_max"], ["current_limit_time", "I_max"], ["voltage_limit_time", "V_max"]];

function statusBadge(row) {
  if (row.diverged) return h("span", { class: "badge status-failed" }, `diverged at ${num(row.diverged_at, 3)} s`);
  if (row.lost_tracking) return h("span", { class: "badge status-warn" }, "lost tracking");
  return h("span", { class: "badge status-succeeded" }, "tracks");
}

function share(value) {
  return `${(100 * Number(value)).toFixed(0)} %`;
}

function tableNode(name, rows) {
  const first = rows[0];
  return h("div", { class: "thesis-table", "data-realistic-table": name },
    h("h3", {}, `Table ${name}`, h("span", { class: "muted" }, ` · ${first.trajectory} from ${pose(first.initial_pose)}`)),
    h("div", { class: "table-wrap" }, h("table", { class: "data" },
      h("thead", {},
        h("tr", {}, h("th", { rowspan: 2 }, "controller"), h("th", { rowspan: 2 }, "gains"), h("th", { rowspan: 2 }, "status"),
          h("th", { colspan: RMS.length, class: "group" }, "RMS"), h("th", { colspan: COSTS.length, class: "group" }, "what it costs"),
          h("th", { colspan: LIMITS.length, class: "group" }, "time at the limit"),
          h("th", { colspan: MUJOCO_ROBOTS.length, class: "group" }, "in MuJoCo: RMS e_pose [m]")),
        h("tr", {}, [...RMS, ...COSTS, ...LIMITS].map(([, label]) => h("th", { class: "num" }, label)), mujocoHeads())),
      h("tbody", {}, rows.map((row) => h("tr", { "data-controller": row.controller, "data-gains": row.gains },
        h("th", { scope: "row" }, h("span", { class: "swatch", style: { background: controllerColour(row.controller) } }), " ", row.label || controllerLabel(row.controller)),
        h("td", {}, GAIN_SETS.find(([key]) => key === row.gains)[1]),
        h("td", {}, statusBadge(row)),
        // A diverged run's RMS covers only its samples before the divergence: not shown.
        RMS.map(([key]) => h("td", { class: "num" }, row.diverged ? "—" : num(row[key]))),
        COSTS.map(([key]) => h("td", { class: "num", "data-metric": key }, num(row[key]))),
        LIMITS.map(([key]) => h("td", { class: "num", "data-metric": key }, share(row[key]))),
        mujocoCells()))))));
}

function rankingCell(list) {
  return list && list.length ? list.join(" < ") : "none tracks";
}

function holdsCell(value) {
  if (value === null || value === undefined) return h("td", { class: "muted" }, "—");
  return h("td", {}, h("span", { class: ["badge", value ? "status-succeeded" : "status-warn"] }, value ? "holds" : "changes"));
}

function rankings(data, tables) {
  return section("Which ranking holds",
    h("p", { class: "muted small" }, "Controllers that track (neither diverged nor lost tracking), best RMS e_pose first, against the order of the thesis's printed values."),
    h("div", { class: "table-wrap" }, h("table", { class: "data", "data-table": "rankings" },
      h("thead", {}, h("tr", {}, h("th", {}, "table"), h("th", {}, "thesis (printed)"), h("th", {}, "thesis gains"), h("th", {}, ""),
        h("th", {}, "tuned gains"), h("th", {}, ""))),
      h("tbody", {}, tables.map((t) => h("tr", { "data-ranking": t },
        h("td", {}, t), h("td", {}, rankingCell(data.printed_rankings[t])),
        h("td", {}, rankingCell(data.rankings[t] && data.rankings[t].thesis)), holdsCell(data.holds[t] && data.holds[t].thesis),
        h("td", {}, rankingCell(data.rankings[t] && data.rankings[t].tuned)), holdsCell(data.holds[t] && data.holds[t].tuned)))))));
}

function survivors(data) {
  const counts = GAIN_SETS.map(([key, label]) => {
    const rows = data.rows.filter((r) => r.gains === key);
    return rows.length ? `${label}: ${rows.filter((r) => r.tracks).length} of ${rows.length} runs track` : null;
  }).filter(Boolean);
  return h("p", { class: "lede", "data-summary": "survivors" }, counts.join("; "), ".");
}

function gainsTable(data) {
  const controllers = Object.keys(data.tuned_gains || {});
  if (!controllers.length) return null;
  return section("Gains tuned for the machine",
    h("p", { class: "muted small" }, `The GA at the thesis's budget (population 30, 30 generations) on the linear reference from rest, objective RMS e_pose over 10 s, with the motors and the controller at ${num(data.rate)} Hz (experiments/tuning/machine/).`),
    h("div", { class: "table-wrap" }, h("table", { class: "data", "data-table": "tuned-gains" },
      h("thead", {}, h("tr", {}, h("th", {}, "controller"), h("th", {}, "gains"))),
      h("tbody", {}, controllers.map((c) => h("tr", {},
        h("th", { scope: "row" }, controllerLabel(c)),
        h("td", { class: "small" }, Object.entries(data.tuned_gains[c]).map(([k, v]) => `${k} = ${num(v)}`).join(", "))))))));
}

function rateChoice(data) {
  return h("p", { class: "small", "data-choice": "rate" }, "Controller rate: ", data.rates.map((rate, i) => [i ? " · " : "",
    rate === data.rate ? h("strong", { "aria-current": "true" }, `${num(rate)} Hz`) : link(`/thesis/realistic${query({ rate })}`, `${num(rate)} Hz`)]));
}

function downloads(rate) {
  return h("p", { class: "downloads" }, "tables: ", TABLE_FORMATS.map(([format, text], i) => [i ? " · " : "",
    h("a", { href: `/api/thesis/realistic/tables${query({ rate, format })}`, download: "", class: "download", "data-download": `table-${format}` }, text)]));
}

function page(data) {
  const tables = groupByTable(data.rows);
  return [
    rateChoice(data),
    survivors(data),
    downloads(data.rate),
    rankings(data, [...tables.keys()]),
    section("Tables 5.10–5.15 on the machine",
      h("p", { class: "muted small" }, "Status: diverged (the run stopped early), lost tracking (e_pose above 0.5 m in the last 10 % of the run) or tracks. Costs: the largest armature current and voltage, ∫ (u_R i_R + u_L i_L) dt, and the share of the samples at each limit. In MuJoCo: the same run with MuJoCo as the plant, on the thesis robot with its motors and on the TurtleBot3 Burger as built (its motors and encoders), at the same rate."),
      h("div", { class: "form-actions" }, h("button", { type: "button", "data-action": "run-mujoco" }, "Fill the MuJoCo column (minutes on the server)")),
      [...tables.entries()].map(([name, list]) => tableNode(name, list))),
    gainsTable(data),
  ];
}

export async function render(root, { query: params }) {
  document.title = "wmrlab · thesis on the machine";
  const rate = params && params.get && params.get("rate") ? Number(params.get("rate")) : undefined;
  root.append(h("h1", {}, "The thesis on the machine"),
    h("p", { class: "lede" }, "Tables 5.10–5.15 again on the thesis's robot with Table 3.1's DC motors (4 A, 24 V) and a sampled controller: with the thesis's GA gains, then with gains tuned under the same layers at the thesis's GA budget. ",
      link("/thesis", "The thesis's own model"), " is the continuous one with unlimited torque."));
  const body = h("div", {}, h("p", { class: "muted", "data-state": "computing" }, "Simulating and tuning on the server…"));
  root.append(body);
  let stopped = false;
  const computing = (at) => h("p", { class: "muted", "data-state": "computing" }, `Simulating Tables 5.10–5.15 and tuning three controllers${at === undefined ? "" : ` at ${num(at)} Hz`} on the server… (this page updates itself)`);
  const load = () => pollComputed(`/thesis/realistic${query({ rate })}`, {
    interval: POLL_MS,
    stopped: () => stopped,
    onWaiting: (data, err) => replace(body, data ? computing(data.rate) : [computing(rate),
      notice("warn", `The server did not answer (${err.message}); asking again.`)]),
    onFailed: (err) => replace(body, notice("error", err.message, " ",
      h("button", { type: "button", "data-action": "compute-again", onclick: () => { replace(body, computing(rate)); load(); } },
        "Compute again"))),
    onReady: (data) => {
      replace(body, page(data));
      root.dataset.ready = "true";
      body.querySelector("[data-action=run-mujoco]").addEventListener("click", (event) => {
        event.target.disabled = true;
        event.target.textContent = "Simulating every run in MuJoCo on the server…";
        fillMujoco(body, data.rate, () => stopped);
      });
    },
  });
  await load();
  return () => {
    stopped = true;
  };
}
