// The runs table: /runs?q=&controller=&trajectory=&tag=&job=&range=&sort=&order=&limit=&offset= — search,
// filtering, sorting and paging happen in the API; the address keeps the state so a listing can be bookmarked.
// The table scrolls inside the window with its header and leading columns (tick, run, name) kept in view;
// ticked runs stay ticked across pages; the column chooser and the side panel for edits sit beside it.

import { ApiError, get, query } from "../api.js";
import { trajectoryCatalog } from "../catalog.js";
import { confirmDeletion } from "../deletion.js";
import { append, h, link, notice, replace } from "../dom.js";
import { annotateMetricHeadings } from "../metric_info.js";
import { storedRuns } from "../run_presence.js";
import { runTitle } from "../runs_data.js";
import { bulkBar } from "./runs_bulk.js";
import { columnChooser, leadingCells, visibleColumns } from "./runs_columns.js";
import { FILTERS, filterForm, PAGE_SIZES } from "./runs_filters.js";
import { RunSelection } from "./runs_selection.js";
import { closeEditPanel, openEditPanel } from "./run_edit.js";

function stateFrom(search) {
  const limit = Number(search.get("limit")) || 50;
  const state = {
    range: search.get("range") || "",
    sort: search.get("sort") || "",
    order: search.get("order") === "desc" ? "desc" : search.get("order") === "asc" ? "asc" : "",
    limit: PAGE_SIZES.includes(limit) ? limit : 50,
    offset: Math.max(0, Number(search.get("offset")) || 0),
  };
  for (const name of [...FILTERS, "tuning"]) state[name] = search.get(name) || "";  // a tuning's runs: its index links here
  return state;
}

function addressOf(state) {
  const q = { ...state };
  if (q.limit === 50) delete q.limit;
  if (!q.offset) delete q.offset;
  return `/runs${query(q)}`;
}

/** GET /api/runs answers a page: {items, total, …}. */
function pageOf(data) {
  return { items: data.items || [], total: data.total ?? null };
}

export async function render(root, { query: search, navigate }) {
  document.title = "wmrlab · runs";
  const state = stateFrom(search);
  const trajectoryTypes = (await trajectoryCatalog()).map((t) => t.type);
  const selection = new RunSelection();
  const go = (changes) => navigate(addressOf({ ...state, ...changes }));
  const reload = () => navigate(addressOf(state), { replace: true });

  const body = h("div", { class: "runs-body" }, h("p", { class: "muted" }, "Loading…"));
  const chooserSlot = h("div", { class: "runs-tools" });
  append(root, [  // dom's append: a missing part (no tuning) is skipped, not written "null"
    h("div", { class: "view-head" }, h("h1", {}, "Runs"), h("div", { class: "actions" }, link("/new", "New experiment"))),
    filterForm(state, go, trajectoryTypes),
    state.tuning ? notice("info", `Only the runs of tuning ${state.tuning}'s gains. `,
      h("button", { type: "button", class: "link", onclick: () => go({ tuning: "", offset: 0 }) }, "show all runs")) : null,
    h("div", { class: "runs-bar" }, bulkBar(selection, navigate, reload), chooserSlot),
    body]);

  // The API takes one sort key, "-" first for descending.
  const params = { ...state, sort: state.sort ? `${state.order === "desc" ? "-" : ""}${state.sort}` : "", order: "" };
  let page;
  try {
    page = pageOf(await get(`/runs${query(params)}`));
  } catch (err) {
    replace(body, errorNotice(err));
    return closeEditPanel;
  }
  if (!page.items.length) {
    replace(body, notice("info", state.offset ? "No runs on this page." : "No runs match. ", link("/new", "Start an experiment"), "."));
    return closeEditPanel;
  }
  const draw = () => {
    replace(body, table(page.items, state, go, selection, reload), pager(page, state, go));
    annotateMetricHeadings(body).catch(() => {});
  };
  replace(chooserSlot, columnChooser(draw));
  selection.onChange(() => {
    const boxes = [...body.querySelectorAll("tr[data-run] input[type=checkbox]")];
    for (const box of boxes) box.checked = selection.has(Number(box.dataset.id));
    const pageBox = body.querySelector("[data-action=select-page]");
    if (pageBox) pageBox.checked = boxes.every((box) => box.checked);
  });
  draw();
  // Ticks kept from earlier pages may name runs deleted since (elsewhere): they are dropped.
  if (selection.size) storedRuns(selection.sorted()).then(({ missing }) => missing.length && selection.drop(missing)).catch(() => {});
  return closeEditPanel;
}

function errorNotice(err) {
  if (err instanceof ApiError && err.fieldErrors.length) {
    return notice("error", h("ul", {}, err.fieldErrors.map((e) => h("li", {}, `${e.field}: ${e.message}`))));
  }
  return notice("error", err.message);
}

function sortHeader(key, label, state, go, { numeric = true, title } = {}) {
  const active = state.sort === key;
  const order = active ? state.order || "asc" : null;
  const next = active && order === "asc" ? "desc" : "asc";
  const arrow = order === "asc" ? " ▲" : order === "desc" ? " ▼" : "";
  return h("th", { class: numeric ? "num sortable" : "sortable", "data-metric": key, "data-column": key, title, "aria-sort": order ? (order === "asc" ? "ascending" : "descending") : "none" },
    h("button", { type: "button", class: "sort", "data-sort": key, onclick: () => go({ sort: key, order: next, offset: 0 }) }, label + arrow));
}

function header(column, state, go) {
  if (column.sort) return sortHeader(column.sort, column.label, state, go, { numeric: column.numeric, title: column.title });
  return h("th", { "data-column": column.key, title: column.title }, column.label);
}

function table(runs, state, go, selection, reload) {
  const columns = visibleColumns();
  const pageBox = h("input", { type: "checkbox", "data-action": "select-page", "aria-label": "select every run on this page",
    checked: runs.every((run) => selection.has(run.id)) });
  pageBox.addEventListener("change", () => selection.setMany(runs.map((run) => run.id), pageBox.checked));
  const head = h("tr", {},
    h("th", { class: "sticky sticky-tick" }, pageBox),
    (() => {
      const th = sortHeader("id", "run", state, go);
      th.classList.add("sticky", "sticky-id");
      return th;
    })(),
    h("th", { class: "sticky sticky-name", "data-column": "name" }, "name"),
    columns.map((c) => header(c, state, go)),
    h("th", {}, ""));
  const tbody = h("tbody", {});
  for (const run of runs) {
    const box = h("input", { type: "checkbox", checked: selection.has(run.id), "aria-label": `select run ${run.id}`, dataset: { id: run.id } });
    box.addEventListener("change", () => selection.set(run.id, box.checked));
    tbody.append(h("tr", { "data-run": run.id },
      leadingCells(run, box),
      columns.map((c) => c.cell(run)),
      h("td", { class: "nowrap" },
        h("button", { type: "button", class: "link", "data-action": "edit", onclick: () => openEditPanel(run, reload) }, "edit"),
        h("button", { type: "button", class: "link danger", "data-action": "delete", onclick: () => remove(run, selection, reload) }, "delete"))));
  }
  return h("div", { class: "table-wrap runs-wrap" }, h("table", { class: "data runs", "data-table": "runs" }, h("thead", {}, head), tbody));
}

async function remove(run, selection, reload) {
  const answer = await confirmDeletion("/runs", { params: { ids: [run.id] }, title: `Delete run ${run.id} (${runTitle(run)})?` });
  if (!answer) return;
  selection.drop([run.id]);
  reload();
}

function pager(page, state, go) {
  const from = page.items.length ? state.offset + 1 : 0;
  const to = state.offset + page.items.length;
  const total = page.total;
  const hasNext = total === null ? page.items.length === state.limit : to < total;
  return h("div", { class: "pager" },
    h("button", { type: "button", "data-action": "previous-page", disabled: state.offset === 0, onclick: () => go({ offset: Math.max(0, state.offset - state.limit) }) }, "← previous"),
    h("span", { class: "muted" }, ` runs ${from}–${to}${total === null ? "" : ` of ${total}`} `),
    h("button", { type: "button", "data-action": "next-page", disabled: !hasNext, onclick: () => go({ offset: state.offset + state.limit }) }, "next →"));
}
