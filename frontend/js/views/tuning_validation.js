// A tuning's validation in MuJoCo: its best distinct gain sets' objective in wmrlab's model and in MuJoCo,
// their ratio and the rank correlation (result.validation), and the button that starts a validate job.

import { get, post } from "../api.js";
import { waitForJob } from "../jobs.js";
import { h, replace, section } from "../dom.js";
import { num } from "../format.js";

function table(validation) {
  const engine = validation.engine || "mujoco";
  const metric = (validation.objective || "itae").toUpperCase();
  const rho = validation.spearman === null || validation.spearman === undefined ? "—" : num(validation.spearman, 3);
  const rows = (validation.sets || []).map((set, i) => h("tr", {},
    h("td", {}, String(i + 1)),
    h("td", { class: "num" }, num(set.wmrlab)),
    h("td", { class: "num" }, num(set[engine])),
    h("td", { class: "num" }, set.ratio === null || set.ratio === undefined ? "—" : num(set.ratio, 3)),
    h("td", { class: "small muted" }, Object.entries(set.gains || {}).map(([k, v]) => `${k} ${num(v, 3)}`).join(", "))));
  return [
    h("p", { class: "small", "data-validation": "spearman" },
      `${rows.length} gain sets · Spearman rank correlation of ${metric} between the two: ${rho}`
      + (validation.p_value !== null && validation.p_value !== undefined ? ` (p = ${num(validation.p_value, 2)})` : "")
      + ` · ${num(validation.elapsed, 2)} s`),
    h("table", { class: "data", "data-table": "validation" },
      h("thead", {}, h("tr", {}, h("th", {}, "#"), h("th", {}, `${metric} wmrlab`), h("th", {}, `${metric} MuJoCo`),
        h("th", {}, "ratio"), h("th", {}, "gains"))),
      h("tbody", {}, rows)),
  ];
}

/** The "Validate in MuJoCo" section of tuning `id`: its stored validation, and a button to run one again. */
export function validationSection(tuning, id) {
  const body = h("div", {}, tuning.result && tuning.result.validation ? table(tuning.result.validation)
    : h("p", { class: "muted small" }, "Not validated yet: re-simulate the best distinct gain sets in MuJoCo."));
  const status = h("span", { class: "muted" });
  const button = h("button", { type: "button", "data-action": "validate-mujoco", disabled: !(tuning.history || []).length },
    "Validate in MuJoCo");
  button.addEventListener("click", async () => {
    button.disabled = true;
    status.textContent = " queued…";
    try {
      const job = await post(`/tunings/${id}/validate`, {});
      const done = await waitForJob(job.id, (j) => (status.textContent = ` ${j.status}…`));
      if (done.status !== "succeeded") throw new Error(`the validate job ${done.status}: ${done.error || ""}`);
      const fresh = await get(`/tunings/${id}`);
      replace(body, table(fresh.result.validation));
      status.textContent = "";
    } catch (err) {
      status.textContent = ` ${err.message}`;
    }
    button.disabled = false;
  });
  return section("Validate in MuJoCo", body, h("div", { class: "form-actions" }, button, status));
}
