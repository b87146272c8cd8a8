// The first screen: / — the runs once anything is stored; on an empty database a one-line description of
// wmrlab and one button that runs the thesis's comparison (its three controllers on the linear and the eight
// reference, GET /api/home) and opens one comparison per reference, each linking to the others.

import { get, post, query } from "../api.js";
import { controllerLabel } from "../controllers.js";
import { append, h, link, notice, replace } from "../dom.js";
import { jobLine, waitForJob } from "../jobs.js";

export async function render(root, { navigate }) {
  const home = await get("/home");
  if (home.runs > 0) {
    navigate(`/runs${location.search}`, { replace: true });
    return undefined;
  }
  document.title = "wmrlab";
  const controllers = [...new Set(home.comparison.flatMap((c) => c.controllers))].map(controllerLabel).join(", ");
  const references = home.comparison.map((c) => c.reference).join(" and the ");
  const status = h("div", { class: "submit-status", "data-status": "idle" });
  const button = h("button", { type: "button", class: "primary", "data-action": "run-thesis-comparison" },
    `Run the thesis's comparison: ${controllers} on the ${references} reference`);
  button.addEventListener("click", async () => {
    button.disabled = true;
    try {
      const jobs = [];
      for (const c of home.comparison) {
        const name = `${c.reference}, [${(c.scenario.initial_pose || [0, 0, 0]).join(", ")}]`;
        jobs.push(await post("/jobs", { kind: "simulate", scenario: { ...c.scenario, name }, controllers: c.controllers }));
      }
      status.dataset.status = "running";
      const lines = jobs.map((j) => h("div", { "data-job-line": j.id }, jobLine(j)));
      replace(status, h("p", { class: "muted" }, "Simulating with the thesis's GA gains (Tables 5.1, 5.2, 5.9)…"), lines);
      const done = await Promise.all(jobs.map((j, i) => waitForJob(j.id, (fresh) => replace(lines[i], jobLine(fresh)))));
      const bad = done.find((j) => j.status !== "succeeded");
      if (bad) throw new Error(`job ${bad.id} ${bad.status}${bad.error ? `: ${bad.error}` : ""}`);
      // one comparison per reference, the first opened, each linking to the others (?also=)
      const groups = done.map((j) => (j.run_ids || []).join(","));
      navigate(`/compare${query({ runs: groups[0], also: groups.slice(1).join(";") })}`);
    } catch (err) {
      status.dataset.status = "failed";
      replace(status, notice("error", err.message));
      button.disabled = false;
    }
  });
  append(root, [
    h("h1", {}, "wmrlab"),
    h("p", { class: "lede", "data-home": "description" }, home.description),
    h("div", { class: "form-actions" }, button), status,
    h("p", { class: "muted small" }, "Nothing is stored yet. Or start from a ", link("/new", "new experiment"), ", a ",
      link("/campaigns", "robustness campaign"), " or the ", link("/thesis", "thesis's tables"), "."),
    home.jobs ? h("p", { class: "muted small" }, `${home.jobs} job${home.jobs > 1 ? "s are" : " is"} stored; see the `, link("/new", "recent jobs"), ".") : null]);
  return undefined;
}
