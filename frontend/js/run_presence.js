// Which of a list of run ids are still stored (one GET /api/runs?ids=…): a job's page and a bookmarked compare
// link name runs that may have been deleted since; those are left out and said to be gone.

import { get, query } from "./api.js";
import { notice } from "./dom.js";

/** {runs: the stored runs' summaries in the order of `ids`, missing: the ids not stored}. */
export async function storedRuns(ids) {
  if (!ids.length) return { runs: [], missing: [] };
  const page = await get(`/runs${query({ ids, limit: 500 })}`);
  const byId = new Map(page.items.map((run) => [run.id, run]));
  return { runs: ids.filter((id) => byId.has(id)).map((id) => byId.get(id)), missing: ids.filter((id) => !byId.has(id)) };
}

export function deletedNotice(missing) {
  if (!missing.length) return null;
  const many = missing.length > 1;
  const box = notice("warn", `Run${many ? "s" : ""} ${missing.join(", ")} ${many ? "are" : "is"} no longer stored (deleted); left out here.`);
  box.dataset.role = "deleted-runs";
  return box;
}
