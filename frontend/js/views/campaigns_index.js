// The stored campaigns on /campaigns?offset=: newest first, kind, state, simulations done, controllers, delete.

import { h, link } from "../dom.js";
import { timestamp } from "../format.js";
import { statusBadge } from "../jobs.js";
import { indexTable, links } from "./index_table.js";

export function storedCampaigns(box, offset, navigate) {
  box.dataset.table = "campaigns";
  return indexTable(box, {
    api: "/campaigns", address: "/campaigns", offset, empty: "No campaign is stored yet: run a preset above.",
    reload: () => navigate(location.pathname + location.search, { replace: true }),
    columns: [
      ["id", (c) => link(`/campaigns/${c.id}`, String(c.id))],
      ["name", (c) => link(`/campaigns/${c.id}`, c.name || `campaign ${c.id}`)],
      ["kind", (c) => c.kind],
      ["state", (c) => statusBadge(c.status)],
      ["simulations", (c) => h("span", { class: "num" }, `${c.done} / ${c.total}`)],
      ["controllers", (c) => (c.labels || []).join(", ")],
      ["created", (c) => timestamp(c.created_at)],
      ["finished", (c) => timestamp(c.finished_at)],
      ["links", (c) => links(c.job_id ? link(`/jobs/${c.job_id}`, `job ${c.job_id}`) : null,
        link(`/runs?tag=campaign-${c.id}`, "its runs"))],
    ],
    row: (c) => ({ id: c.id, attribute: "data-campaign", deletePath: `/campaigns/${c.id}`, title: `campaign ${c.id}` }),
  });
}
