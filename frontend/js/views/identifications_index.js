// Every identification: /identifications?offset= — newest first, its base robot, log, identified effective
// mass and yaw inertia and the held-out RMS of v against the base's, delete; above them, the upload form.

import { h, link } from "../dom.js";
import { num, timestamp } from "../format.js";
import { uploadForm } from "./identification_upload.js";
import { indexTable } from "./index_table.js";

/** An estimate's value, or why the log does not give it. */
function estimateCell(item, name) {
  const e = item.estimates.find((x) => x.name === name);
  if (!e) return "—";
  return e.identified ? num(e.value) : h("span", { class: "muted", title: e.note }, "not identified");
}

/** The held-out RMS of `key` of the identified robot against the base's. */
function heldoutCell(item, key) {
  const { identified, base } = item.heldout;
  return `${num(identified && identified[key])} vs ${num(base && base[key])}`;
}

export async function render(root, { query: search, navigate }) {
  document.title = "wmrlab · identifications";
  const offset = Math.max(0, Number(search.get("offset")) || 0);
  const box = h("div", { "data-table": "identifications" }, h("p", { class: "muted" }, "Loading…"));
  root.append(h("h1", {}, "Identifications"),
    h("p", { class: "lede muted" }, "A robot's effective mass, yaw inertia and wheel friction identified from its own log, against a base robot, and stored (the log's bytes are not)."),
    h("section", { class: "panel" }, h("h2", {}, "Identify from a log"), await uploadForm(navigate)),
    h("h2", {}, "Stored identifications"), box);
  await indexTable(box, {
    api: "/identifications", address: "/identifications", offset, empty: "No identification is stored yet: upload a log above.",
    reload: () => navigate(location.pathname + location.search, { replace: true }),
    columns: [
      ["identification", (i) => link(`/identifications/${i.id}`, String(i.id))],
      ["name", (i) => i.name || "—"],
      ["log", (i) => i.source],
      ["base", (i) => i.base],
      ["effective mass [kg]", (i) => estimateCell(i, "effective_mass")],
      ["yaw inertia [kg·m²]", (i) => estimateCell(i, "yaw_inertia")],
      ["held-out RMS v [m/s], identified vs base", (i) => heldoutCell(i, "rms_v")],
      ["created", (i) => timestamp(i.created_at)],
    ],
    row: (i) => ({ id: i.id, attribute: "data-identification", deletePath: `/identifications/${i.id}`, title: `identification ${i.id}`, withRuns: false }),
  });
  return undefined;
}
