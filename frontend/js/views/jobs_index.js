// Every job: /jobs?status=&kind=&offset= — newest first, with its state, kind, what it produced, and delete.

import { h, link } from "../dom.js";
import { controllerLabel } from "../controllers.js";
import { timestamp } from "../format.js";
import { compilingText, statusBadge } from "../jobs.js";
import { indexTable, links } from "./index_table.js";

const STATUSES = ["queued", "running", "succeeded", "failed", "cancelled"];
const KINDS = ["simulate", "tune", "campaign", "benchmark"];

function choice(name, values, current, label) {
  return h("label", {}, `${label} `, h("select", { name }, h("option", { value: "" }, "all"),
    values.map((v) => h("option", { value: v, selected: current === v }, v))));
}

function produced(job) {
  const runs = job.run_ids.length;
  return links(
    runs ? link(`/runs?job=${job.id}`, `${runs} run${runs > 1 ? "s" : ""}`) : null,
    job.tuning_id ? link(`/tunings/${job.tuning_id}`, `tuning ${job.tuning_id}`) : null,
    job.campaign_id ? link(`/campaigns/${job.campaign_id}`, `campaign ${job.campaign_id}`) : null,
    job.benchmark_id ? link(`/benchmarks/${job.benchmark_id}`, `benchmark ${job.benchmark_id}`) : null);
}

export async function render(root, { query: search, navigate }) {
  document.title = "wmrlab · jobs";
  const params = { status: search.get("status") || "", kind: search.get("kind") || "" };
  const offset = Math.max(0, Number(search.get("offset")) || 0);
  const form = h("form", { class: "filters" }, choice("status", STATUSES, params.status, "State"), choice("kind", KINDS, params.kind, "Kind"),
    h("button", { type: "submit" }, "Filter"));
  form.addEventListener("submit", (event) => {
    event.preventDefault();
    const next = new URLSearchParams();
    for (const name of ["status", "kind"]) if (form.elements[name].value) next.set(name, form.elements[name].value);
    navigate(`/jobs${next.size ? `?${next}` : ""}`);
  });
  const box = h("div", { "data-table": "jobs" }, h("p", { class: "muted" }, "Loading…"));
  root.append(h("h1", {}, "Jobs"), h("p", { class: "lede muted" }, "Every simulation, tuning, campaign and benchmark submitted, newest first."), form, box);
  await indexTable(box, {
    api: "/jobs", params, address: "/jobs", offset, empty: "No job matches.",
    reload: () => navigate(location.pathname + location.search, { replace: true }),
    columns: [
      ["job", (j) => link(`/jobs/${j.id}`, String(j.id))],
      ["kind", (j) => j.kind],
      ["state", (j) => (compilingText(j) ? h("span", {}, statusBadge(j.status), h("span", { class: "muted small", "data-compiling": "" }, ` ${compilingText(j)}`)) : statusBadge(j.status))],
      ["name", (j) => j.name || "—"],
      ["controllers", (j) => j.controllers.map(controllerLabel).join(", ") || "—"],
      ["created", (j) => timestamp(j.created_at)],
      ["finished", (j) => timestamp(j.finished_at)],
      ["produced", produced],
    ],
    row: (j) => ({ id: j.id, attribute: "data-job", deletePath: `/jobs/${j.id}`, title: `job ${j.id}` }),
  });
  return undefined;
}
