// Every benchmark: /benchmarks?offset= — newest first, its state, shape (controllers × scenarios × optimizers ×
// seeds at a budget) and tunings done, a link to its leaderboard, and the start form one click away.

import { h, link } from "../dom.js";
import { controllerLabel } from "../controllers.js";
import { timestamp } from "../format.js";
import { statusBadge } from "../jobs.js";
import { optimizerLabel } from "./benchmark_tables.js";
import { indexTable, links } from "./index_table.js";

const scenarioWords = (names) => (names.length <= 3 ? names.join(", ") : `${names.slice(0, 2).join(", ")} and ${names.length - 2} more`);

export async function render(root, { query: search, navigate }) {
  document.title = "wmrlab · benchmarks";
  const offset = Math.max(0, Number(search.get("offset")) || 0);
  const box = h("div", { "data-table": "benchmarks" }, h("p", { class: "muted" }, "Loading…"));
  root.append(
    h("div", { class: "view-head" }, h("h1", {}, "Benchmarks"),
      h("div", { class: "actions" }, h("a", { href: "/benchmarks/new", "data-nav": true, class: "button primary", "data-action": "new-benchmark" }, "Start a benchmark"))),
    h("p", { class: "lede muted" }, "Every controller tuned by every optimizer at the same budget over seeds, on the shipped suites, robot presets or your own scenarios; newest first."),
    box);
  await indexTable(box, {
    api: "/benchmarks", address: "/benchmarks", offset,
    empty: ["No benchmark is stored yet: ", link("/benchmarks/new", "start one"), ", or run ", h("code", {}, "wmrlab benchmark SPEC"), " without the service."],
    reload: () => navigate(location.pathname + location.search, { replace: true }),
    columns: [
      ["benchmark", (b) => link(`/benchmarks/${b.id}`, b.name ? `${b.id}: ${b.name}` : String(b.id))],
      ["state", (b) => statusBadge(b.status)],
      ["tunings", (b) => `${b.done} of ${b.total}`],
      ["controllers", (b) => b.controllers.map(controllerLabel).join(", ")],
      ["scenarios", (b) => h("span", { title: b.scenarios.join("\n") }, scenarioWords(b.scenarios))],
      ["optimizers", (b) => b.optimizers.map(optimizerLabel).join(", ")],
      ["seeds × budget", (b) => `${b.seeds} × ${b.budget}`],
      ["created", (b) => timestamp(b.created_at)],
      ["links", (b) => links(b.job_id ? link(`/jobs/${b.job_id}`, `job ${b.job_id}`) : null)],
    ],
    row: (b) => ({ id: b.id, attribute: "data-benchmark", deletePath: `/jobs/${b.job_id}`, title: `benchmark ${b.id} and its job` }),
  });
  return undefined;
}
