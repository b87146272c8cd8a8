// What the ticked runs can have done to them at once: compare, tag (add or remove, POST /api/runs/tags) and
// delete (DELETE /api/runs, after the dialog that says what goes). The bar shows "n selected" and clears it.

import { post } from "../api.js";
import { confirmDeletion } from "../deletion.js";
import { h } from "../dom.js";

/** The bar above the table; `after(kind)` runs once a bulk change is stored ("tagged" or "deleted"). */
export function bulkBar(selection, navigate, after) {
  const count = h("strong", { "data-role": "selected-count" });
  const clear = h("button", { type: "button", class: "link", "data-action": "clear-selection", onclick: () => selection.clear() }, "clear");
  const compare = h("button", { type: "button", class: "primary", "data-action": "compare",
    onclick: () => navigate(`/compare?runs=${selection.sorted().join(",")}`) }, "Compare selected");
  const tagInput = h("input", { type: "text", name: "bulk_tag", placeholder: "tag", size: 12, "aria-label": "Tag for the selected runs", maxlength: 64 });
  const status = h("span", { class: "muted small", "data-role": "bulk-status" });
  const retag = (field) => async () => {
    const tag = tagInput.value.trim();
    if (!tag) {
      status.textContent = " type a tag first";
      tagInput.focus();
      return;
    }
    try {
      const answer = await post("/runs/tags", { ids: selection.sorted(), [field]: [tag] });
      status.textContent = ` ${field === "add" ? "tagged" : "untagged"} ${answer.changed} of ${answer.runs}`;
      after("tagged");
    } catch (err) {
      status.textContent = ` ${err.message}`;
    }
  };
  const addTag = h("button", { type: "button", "data-action": "bulk-tag", onclick: retag("add") }, "Add tag");
  const removeTag = h("button", { type: "button", "data-action": "bulk-untag", onclick: retag("remove") }, "Remove tag");
  const remove = h("button", { type: "button", class: "danger", "data-action": "bulk-delete", onclick: async () => {
    const ids = selection.sorted();
    const answer = await confirmDeletion("/runs", { params: { ids }, title: `Delete ${ids.length} run${ids.length > 1 ? "s" : ""}?` });
    if (!answer) return;
    selection.drop(ids);
    after("deleted");
  } }, "Delete selected…");
  const actions = [compare, tagInput, addTag, removeTag, remove];
  const update = () => {
    const n = selection.size;
    count.textContent = `${n} selected`;
    clear.hidden = n === 0;
    for (const node of actions) node.disabled = n === 0;
    compare.textContent = `Compare selected (${n})`;
  };
  selection.onChange(update);
  update();
  return h("div", { class: "bulk-bar actions", "data-role": "bulk" }, count, clear, compare,
    h("span", { class: "bulk-group" }, tagInput, addTag, removeTag), remove, status);
}
