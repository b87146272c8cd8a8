// Every tuning: /tunings?offset= — newest first, its controller, optimizer, state, objective, best value, its
// runs, delete.

import { link, h } from "../dom.js";
import { controllerLabel } from "../controllers.js";
import { num, timestamp } from "../format.js";
import { statusBadge } from "../jobs.js";
import { indexTable, links } from "./index_table.js";

export async function render(root, { query: search, navigate }) {
  document.title = "wmrlab · tunings";
  const offset = Math.max(0, Number(search.get("offset")) || 0);
  const box = h("div", { "data-table": "tunings" }, h("p", { class: "muted" }, "Loading…"));
  root.append(h("h1", {}, "Tunings"), h("p", { class: "lede muted" }, "Every gain tuning stored, newest first, with its best objective value."), box);
  await indexTable(box, {
    api: "/tunings", address: "/tunings", offset, empty: "No tuning is stored yet: start one from New experiment.",
    reload: () => navigate(location.pathname + location.search, { replace: true }),
    columns: [
      ["tuning", (t) => link(`/tunings/${t.id}`, String(t.id))],
      ["controller", (t) => controllerLabel(t.controller)],
      ["optimizer", (t) => t.optimizer],
      ["state", (t) => (t.status ? statusBadge(t.status) : h("span", { class: "muted" }, "its job was deleted"))],
      ["objective", (t) => (t.objective || "—").toUpperCase()],
      ["best", (t) => num(t.best_objective)],
      ["generations", (t) => String(t.generations)],
      ["created", (t) => timestamp(t.created_at)],
      ["links", (t) => links(t.job_id ? link(`/jobs/${t.job_id}`, `job ${t.job_id}`) : null,
        t.runs ? link(`/runs?tuning=${t.id}`, `${t.runs} run${t.runs > 1 ? "s" : ""}`) : null)],
    ],
    row: (t) => ({ id: t.id, attribute: "data-tuning", deletePath: `/tunings/${t.id}`, title: `tuning ${t.id}` }),
  });
  return undefined;
}
