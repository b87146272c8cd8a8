// Editing a run's name, tags and notes in place (PATCH /api/runs/{id}); validation messages sit by their field.

import { ApiError, patch } from "../api.js";
import { h } from "../dom.js";
import { runTitle, tagsOf } from "../runs_data.js";
import { clearFieldErrors, showFieldErrors } from "./field_errors.js";

export function editRow(run, columns, onSaved) {
  const name = h("input", { type: "text", name: "name", value: run.name ?? runTitle(run), maxlength: 200, size: 40 });
  const tags = h("input", { type: "text", name: "tags", value: tagsOf(run).join(", "), size: 30, placeholder: "comma-separated" });
  const notes = h("textarea", { name: "notes", rows: 2, cols: 50 });
  notes.value = run.notes ?? "";
  const status = h("span", { class: "muted" });
  const form = h("form", { class: "edit-form", "data-run": run.id },
    h("div", { class: "field", "data-field": "name" }, h("label", {}, "Name ", name)),
    h("div", { class: "field", "data-field": "tags" }, h("label", {}, "Tags ", tags)),
    h("div", { class: "field", "data-field": "notes" }, h("label", {}, "Notes ", notes)),
    h("div", {}, h("button", { type: "submit", class: "primary" }, "Save"), " ",
      h("button", { type: "button", onclick: () => row.remove() }, "Cancel"), " ", status));
  const row = h("tr", { class: "edit-row" }, h("td", { colspan: columns }, form));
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
      onSaved();
    } catch (err) {
      status.textContent = "";
      if (err instanceof ApiError && err.fieldErrors.length) showFieldErrors(form, err.fieldErrors);
      else status.textContent = err.message;
    }
  });
  return row;
}
