// The preset picker: the scenario and tuning files in experiments/ (GET /api/presets), grouped by folder.

import { get } from "../api.js";
import { controllerLabel } from "../controllers.js";
import { h, notice, section } from "../dom.js";

/** One preset as {name, path, kind: "scenario"|"tuning"|…, document}. */
function presetOf(entry) {
  const document = entry.document ?? entry.content ?? entry.data ?? entry.body ?? {};
  const path = entry.path ?? entry.name;
  return { ...entry, path, name: entry.name ?? path, kind: entry.kind ?? entry.type ?? "scenario", document };
}

function folderOf(preset) {
  const parts = String(preset.path).split("/");
  return parts.length > 1 ? parts.slice(0, -1).join("/") : "experiments";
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
    const key = `${folderOf(p)} · ${p.kind}`;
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
  const first = list.find((p) => p.path === initial || p.name === initial);
  if (first) queueMicrotask(() => buttons[list.indexOf(first)].click());
  return node;
}

function presetTitle(p) {
  const doc = p.document || {};
  const title = doc.name || String(p.name).split("/").pop();
  return doc.controller && !String(title).includes(controllerLabel(doc.controller)) ? `${title} (${controllerLabel(doc.controller)})` : title;
}
