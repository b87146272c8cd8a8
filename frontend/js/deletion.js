// Deleting with the consequences said first: GET …/deletion answers what a DELETE would remove and keep, shown
// in a dialog; only its "Delete" button sends the DELETE. Where the target has runs, a box lets them go too.

import { del, get, query } from "./api.js";
import { h } from "./dom.js";

function partsList(parts) {
  return h("ul", {}, parts.map((p) => h("li", { "data-part": p.what }, p.text,
    p.ids.length && p.ids.length <= 12 ? h("span", { class: "muted" }, ` (${p.ids.join(", ")})`) : null)));
}

function planBody(plan) {
  return [
    h("p", { "data-role": "summary" }, plan.summary),
    h("div", { class: "deletion-sides" },
      h("div", { "data-side": "removes" }, h("h3", {}, "Removed"), partsList(plan.removes)),
      h("div", { "data-side": "keeps" }, h("h3", {}, "Kept"), plan.keeps.length ? partsList(plan.keeps) : h("p", { class: "muted" }, "nothing else"))),
  ];
}

/**
 * Ask before deleting `path` (e.g. "/jobs/4", "/runs" with params {ids}). `withRuns`: offer "also delete its
 * runs". Resolves with the DELETE's answer, or null when cancelled; errors are shown in the dialog.
 */
export function confirmDeletion(path, { params = {}, withRuns = false, title = "Delete?" } = {}) {
  const planPath = path === "/runs" ? "/runs/deletion" : `${path}/deletion`;
  return new Promise((resolve) => {
    const body = h("div", { class: "deletion-plan" }, h("p", { class: "muted" }, "Counting what this removes…"));
    const error = h("p", { class: "error-text", role: "alert" });
    const alsoRuns = h("input", { type: "checkbox", name: "with_runs" });
    const confirm = h("button", { type: "button", class: "danger", "data-action": "confirm-delete", disabled: true }, "Delete");
    const cancel = h("button", { type: "button", "data-action": "cancel-delete" }, "Cancel");
    const dialog = h("dialog", { class: "deletion-dialog", "aria-label": title },
      h("h2", {}, title), body,
      withRuns ? h("label", { class: "inline", "data-role": "with-runs" }, alsoRuns, "also delete its runs") : null,
      error, h("div", { class: "form-actions" }, confirm, cancel));
    const finish = (value) => {
      dialog.close();
      dialog.remove();
      resolve(value);
    };
    const load = async () => {
      confirm.disabled = true;
      error.textContent = "";
      try {
        const plan = await get(`${planPath}${query({ ...params, with_runs: withRuns && alsoRuns.checked ? "true" : null })}`);
        body.replaceChildren(...planBody(plan));
        confirm.disabled = false;
      } catch (err) {
        body.replaceChildren();
        error.textContent = err.message;
      }
    };
    alsoRuns.addEventListener("change", load);
    cancel.addEventListener("click", () => finish(null));
    dialog.addEventListener("cancel", (event) => {
      event.preventDefault();
      finish(null);
    });
    confirm.addEventListener("click", async () => {
      confirm.disabled = true;
      try {
        finish(await del(`${path}${query({ ...params, with_runs: withRuns && alsoRuns.checked ? "true" : null })}`));
      } catch (err) {
        error.textContent = err.message;
        confirm.disabled = false;
      }
    });
    document.body.append(dialog);
    dialog.showModal();
    load();
  });
}
