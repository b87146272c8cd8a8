// The preset picker: the scenario and tuning files in experiments/ (GET /api/presets), grouped by folder.

import { get } from "../api.js";
import { controllerLabel } from "../controllers.js";
import { h, notice, section } from "../dom.js";

/** One preset as GET /api/presets gives it: {path, kind: "scenario"|"tuning", name, controller, document, normalised}. */
function presetOf(entry) {
  return { ...entry, name: entry.name ?? entry.path, document: entry.document ?? {} };
}

function folderOf(preset) {
  const parts = String(preset.path).split("/");
  const folder = parts.length > 1 ? parts.slice(0, -1).join("/") : "experiments";
  return preset.kind === "tuning" ? `${folder} (GA tuning specs)` : `${folder} (scenarios)`;
}

export async function presetPicker(onPick, initial) {
  let data;
  try {
    data = await get("/presets");
  } catch (err) {
    return section("Presets", notice("error", err.message));
  }
  const list = (Array.isArray(data) ? data : data.presets ?? data.items ?? []).map(presetOf);
  const groups = new Map();
  for (const p of list) {
    const key = folderOf(p);
    if (!groups.has(key)) groups.set(key, []);
    groups.get(key).push(p);
  }
  const buttons = [];
  const node = section("Presets",
    list.length ? null : h("p", { class: "muted" }, "No presets in experiments/."),
    [...groups.entries()].map(([group, presets]) => h("div", { class: "preset-group" }, h("h3", {}, group),
      h("ul", { class: "presets" }, presets.map((p) => {
        const b = h("button", { type: "button", class: "link preset", "data-preset": p.path, title: p.path }, presetTitle(p));
        b.addEventListener("click", () => {
          for (const other of buttons) other.classList.remove("active");
          b.classList.add("active");
          onPick(p);
        });
        buttons.push(b);
        return h("li", {}, b);
      })))));
  const first = list.find((p) => p.path === initial);
  if (first) queueMicrotask(() => buttons[list.indexOf(first)].click());
  return node;
}

function presetTitle(p) {
  const title = p.name || String(p.path).split("/").pop();
  return p.controller && !String(title).includes(controllerLabel(p.controller)) ? `${title} (${controllerLabel(p.controller)})` : title;
}
