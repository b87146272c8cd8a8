// An index page's table of stored things (jobs, tunings, campaigns), newest first, a page at a time with the
// offset in the address, each row with its links and a delete that says first what it keeps and removes.

import { get, query } from "../api.js";
import { confirmDeletion } from "../deletion.js";
import { h, link, notice, replace } from "../dom.js";

export const PAGE = 25;

/**
 * Fill `box` with the page at `offset` of `api` (answering {items, total}); `columns` = [[heading, item =>
 * content]], `row(item)` = {id, attribute, deletePath, title, withRuns (default true: offer deleting its runs)};
 * `reload()` after a deletion.
 */
export async function indexTable(box, { api, params = {}, address, offset, columns, row, empty, reload }) {
  let page;
  try {
    page = await get(`${api}${query({ ...params, limit: PAGE, offset: offset || null })}`);
  } catch (err) {
    replace(box, notice("error", err.message));
    return;
  }
  if (!page.items.length) {
    replace(box, notice("info", offset ? "Nothing on this page." : empty));
    return;
  }
  const rows = page.items.map((item) => {
    const meta = row(item);
    const remove = h("button", { type: "button", class: "link danger", "data-action": "delete", onclick: async () => {
      const answer = await confirmDeletion(meta.deletePath, { withRuns: meta.withRuns ?? true, title: `Delete ${meta.title}?` });
      if (answer) reload();
    } }, "delete");
    return h("tr", { [meta.attribute]: meta.id }, columns.map(([, cell]) => h("td", {}, cell(item))), h("td", {}, remove));
  });
  replace(box, h("div", { class: "table-wrap" }, h("table", { class: "data compact index" },
    h("thead", {}, h("tr", {}, columns.map(([heading]) => h("th", {}, heading)), h("th", {}, ""))),
    h("tbody", {}, rows))), pager(page, offset, params, address));
}

function pager(page, offset, params, address) {
  if (page.total <= PAGE) return null;
  const at = (value) => `${address}${query({ ...params, offset: value || null })}`;
  return h("div", { class: "pager", "data-role": "pager" },
    offset > 0 ? link(at(Math.max(0, offset - PAGE)), "← newer") : null,
    h("span", { class: "muted" }, `${offset + 1}–${Math.min(offset + PAGE, page.total)} of ${page.total}`),
    offset + PAGE < page.total ? link(at(offset + PAGE), "older →") : null);
}

/** Links, separated by " · ", leaving out the missing. */
export function links(...items) {
  const present = items.filter(Boolean);
  return present.length ? present.flatMap((item, i) => (i ? [" · ", item] : [item])) : "—";
}
