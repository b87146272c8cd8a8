// A robustness campaign: /campaigns/{id}. Campaign jobs (sweeps and Monte Carlo) report through the same
// job API; their summary figures — metric against swept parameter per controller, heat maps, box plots —
// are drawn here once the service stores campaigns.

import { ApiError, get } from "../api.js";
import { h, link, notice } from "../dom.js";
import { jobLine } from "../jobs.js";

export async function render(root, { params }) {
  const id = Number(params.id);
  document.title = `wmrlab · campaign ${id}`;
  root.append(h("h1", {}, `Campaign ${id}`));
  try {
    const campaign = await get(`/campaigns/${id}`);
    root.append(campaign.job_id ? jobLine(await get(`/jobs/${campaign.job_id}`)) : null,
      h("pre", { class: "json" }, JSON.stringify(campaign, null, 2)));
  } catch (err) {
    if (err instanceof ApiError && err.status === 404) {
      root.append(notice("info", `No campaign ${id} is stored. Campaigns are started as jobs; see the `, link("/runs", "runs"), "."));
    } else {
      root.append(notice("error", err.message));
    }
  }
  return undefined;
}
