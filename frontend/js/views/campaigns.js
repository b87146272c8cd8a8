// Robustness campaigns: /campaigns — the stored campaigns, newest first, and the presets of experiments/campaigns/
// one click from running (a preset with a `tuning` table may be tuned robustly first), or edited first.

import { get, post } from "../api.js";
import { h, replace, section } from "../dom.js";
import { num } from "../format.js";
import { presetEditor } from "./campaign_preset_editor.js";
import { storedCampaigns } from "./campaigns_index.js";

export async function render(root, { query: search, navigate }) {
  document.title = "wmrlab · campaigns";
  const offset = Math.max(0, Number(search.get("offset")) || 0);
  const list = h("div", {}, h("p", { class: "muted" }, "Loading…"));
  const presets = h("div", {}, h("p", { class: "muted" }, "Loading…"));
  root.append(h("h1", {}, "Robustness campaigns"),
    h("p", { class: "lede muted" }, "Every controller on every sample of a grid or of random draws — disturbance, initial pose, plant "
      + "parameters, torque limit — summarised as distributions and worst cases. Run a preset here, or submit a spec to POST /api/campaigns."),
    section("Presets", presets), section("Stored campaigns", list));
  const [, shipped] = await Promise.all([storedCampaigns(list, offset, navigate), get("/campaigns/presets")]);
  replace(presets, presetTable(shipped, navigate));
  return undefined;
}

function presetTable(presets, navigate) {
  const rows = presets.map((p) => {
    const status = h("span", { class: "muted small" });
    const start = (tune) => async (event) => {
      event.currentTarget.disabled = true;
      try {
        const body = await post("/campaigns", { spec: p.spec, tune });
        navigate(`/campaigns/${body.campaign_id}`);
      } catch (err) {
        status.textContent = ` ${err.message}`;
        event.target.disabled = false;
      }
    };
    // Samples, seed and the varied values editable before the run, in a row under the preset's.
    const editorRow = h("tr", { class: "editor-row", hidden: true }, h("td", { colspan: 4 }));
    const edit = h("button", { type: "button", class: "link", "data-action": "edit-preset", "aria-expanded": "false", onclick: () => {
      if (!editorRow.firstChild.firstChild) editorRow.firstChild.append(presetEditor(p, (body) => navigate(`/campaigns/${body.campaign_id}`)));
      editorRow.hidden = !editorRow.hidden;
      edit.setAttribute("aria-expanded", String(!editorRow.hidden));
    } }, "Edit before running");
    return [h("tr", { "data-preset": p.key },
      h("td", {}, h("strong", {}, p.name), p.description ? h("div", { class: "muted small" }, p.description) : null),
      h("td", { class: "num" }, num(p.samples)), h("td", { class: "num" }, num(p.simulations)),
      h("td", { class: "nowrap" }, h("button", { type: "button", class: "primary", "data-action": "run-preset", onclick: start(false) }, "Run"),
        p.tunable ? [" ", h("button", { type: "button", "data-action": "tune-preset", onclick: start(true) }, "Tune robustly, then run")] : null,
        " ", edit, status)), editorRow];
  });
  return h("div", { class: "table-wrap" }, h("table", { class: "data compact", "data-table": "campaign-presets" },
    h("thead", {}, h("tr", {}, h("th", {}, "preset (experiments/campaigns/)"), h("th", { class: "num" }, "samples"), h("th", { class: "num" }, "simulations"), h("th", {}, ""))),
    h("tbody", {}, rows)));
}
