// The other comparisons of a set (?also=4,5,6;7,8,9): the home page's thesis comparison opens one comparison
// per reference, each linking to the others, named by their reference trajectory.

import { get, query } from "../api.js";
import { h, link } from "../dom.js";
import { trajectoryLabel } from "../format.js";
import { trajectoryOf } from "../runs_data.js";

/** The groups of run ids in `?also=` (";" between groups, "," between ids); malformed ones are skipped. */
export function siblingGroups(search) {
  return (search.get("also") || "").split(";").map((g) => g.split(",").map((s) => s.trim()).filter(Boolean))
    .filter((g) => g.length && g.every((s) => /^\d+$/.test(s))).map((g) => g.map(Number)).slice(0, 10);
}

/** A line of links to the other comparisons, or null when there are none. */
export async function siblingLinks(ids, groups) {
  if (!groups.length) return null;
  const all = [ids, ...groups];
  const named = await Promise.all(groups.map(async (group, i) => {
    const runs = (await get(`/runs${query({ ids: group, limit: group.length })}`)).items || [];
    const types = [...new Set(runs.map((r) => trajectoryLabel(trajectoryOf(r))))];
    const others = all.filter((_, j) => j !== i + 1).map((g) => g.join(",")).join(";");
    return link(`/compare${query({ runs: group, also: others })}`, `the ${types.join(", ") || "other"} reference (${group.length} runs)`);
  }));
  return h("p", { class: "small", "data-part": "sibling-comparisons" }, "Also compared: ",
    named.map((a, i) => [i ? ", " : "", a]), ".");
}
