// Which of a list of run ids are still stored (GET /api/runs?ids=…): a job's page, a bookmarked compare link and
// the ticks kept from earlier pages name runs that may have been deleted since; those are left out and said gone.

import { get, query } from "./api.js";
import { notice } from "./dom.js";

const CHUNK = 500;  // the most runs one page of GET /api/runs answers

/** {runs: the stored runs' summaries in the order of `ids`, missing: the ids not stored}. */
export async function storedRuns(ids) {
  const chunks = [];
  for (let i = 0; i < ids.length; i += CHUNK) chunks.push(ids.slice(i, i + CHUNK));
  const pages = await Promise.all(chunks.map((chunk) => get(`/runs${query({ ids: chunk, limit: CHUNK })}`)));
  const byId = new Map(pages.flatMap((page) => page.items).map((run) => [run.id, run]));
  return { runs: ids.filter((id) => byId.has(id)).map((id) => byId.get(id)), missing: ids.filter((id) => !byId.has(id)) };
}

export function deletedNotice(missing) {
  if (!missing.length) return null;
  const many = missing.length > 1;
  const box = notice("warn", `Run${many ? "s" : ""} ${missing.join(", ")} ${many ? "are" : "is"} no longer stored (deleted); left out here.`);
  box.dataset.role = "deleted-runs";
  return box;
}
