// Editing a run's name, tags and notes in a side panel beside the table (PATCH /api/runs/{id}); validation
// messages sit by their field. One panel at a time: opening another run's replaces it; Escape closes it.

import { ApiError, patch } from "../api.js";
import { h } from "../dom.js";
import { runTitle, tagsOf } from "../runs_data.js";
import { clearFieldErrors, showFieldErrors } from "./field_errors.js";

let open = null;
let opener = null;  // what had the focus before the panel opened gets it back

export function closeEditPanel() {
  if (!open) return;
  open.remove();
  open = null;
  if (opener && opener.isConnected) opener.focus();
  opener = null;
}

/** Open the side panel for `run`; `onSaved()` after a successful save (the panel closes). */
export function openEditPanel(run, onSaved) {
  closeEditPanel();
  opener = document.activeElement;
  const name = h("input", { type: "text", name: "name", value: run.name ?? runTitle(run), maxlength: 200 });
  const tags = h("input", { type: "text", name: "tags", value: tagsOf(run).join(", "), placeholder: "comma-separated" });
  const notes = h("textarea", { name: "notes", rows: 6 });
  notes.value = run.notes ?? "";
  const status = h("span", { class: "muted" });
  const form = h("form", { class: "edit-form", "data-run": run.id },
    h("div", { class: "field", "data-field": "name" }, h("label", {}, "Name ", name)),
    h("div", { class: "field", "data-field": "tags" }, h("label", {}, "Tags ", tags)),
    h("div", { class: "field", "data-field": "notes" }, h("label", {}, "Notes ", notes)),
    h("div", { class: "form-actions" }, h("button", { type: "submit", class: "primary" }, "Save"),
      h("button", { type: "button", onclick: closeEditPanel }, "Cancel"), status));
  const panel = h("aside", { class: "side-panel", "aria-label": `Edit run ${run.id}`, "data-panel": "edit" },
    h("div", { class: "view-head" }, h("h2", {}, `Run ${run.id}`),
      h("button", { type: "button", class: "link", "aria-label": "Close", onclick: closeEditPanel }, "✕")),
    form);
  panel.addEventListener("keydown", (event) => {
    if (event.key === "Escape") closeEditPanel();
  });
  form.addEventListener("submit", async (event) => {
    event.preventDefault();
    clearFieldErrors(form);
    const body = {
      name: name.value.trim() || null,
      tags: tags.value.split(",").map((t) => t.trim()).filter(Boolean),
      notes: notes.value,
    };
    status.textContent = "saving…";
    try {
      await patch(`/runs/${run.id}`, body);
      closeEditPanel();
      onSaved();
    } catch (err) {
      status.textContent = "";
      if (err instanceof ApiError && err.fieldErrors.length) showFieldErrors(form, err.fieldErrors);
      else status.textContent = err.message;
    }
  });
  document.body.append(panel);
  open = panel;
  name.focus();
  return panel;
}
