// The preset picker: the scenario and tuning files in experiments/ (GET /api/presets). A scenario is listed
// once, whichever controllers' files hold it (the files differ in their controller only), so that picking one
// leaves the controller choice alone; a tuning spec belongs to its controller and is listed per file.

import { get } from "../api.js";
import { controllerLabel } from "../controllers.js";
import { h, notice, section } from "../dom.js";

const SCENARIOS = "Scenarios (for any controller)";
const PER_CONTROLLER = new Set(["controller", "gains", "name"]);

/** One preset as GET /api/presets gives it: {path, kind: "scenario"|"tuning", name, controller, document, normalised}. */
function presetOf(entry) {
  return { ...entry, name: entry.name ?? entry.path, document: entry.document ?? {} };
}

/** A preset's name without its controller's label in front ("BSC, eight, [1, 2, π/2]" → "eight, [1, 2, π/2]"). */
export function scenarioName(name, controller) {
  if (!name) return name;
  const label = controller ? controllerLabel(controller) : null;
  return label && name.startsWith(`${label}, `) ? name.slice(label.length + 2) : name;
}

function folderOf(preset) {
  const parts = String(preset.path).split("/");
  const folder = parts.length > 1 ? parts.slice(0, -1).join("/") : "experiments";
  return `${folder} (GA tuning specs)`;
}

/** What a scenario file sets besides its controller, as a key: files with the same key are one scenario. */
function scenarioKey(preset) {
  const doc = preset.document || {};
  const rest = Object.keys(doc).filter((k) => !PER_CONTROLLER.has(k)).sort().map((k) => [k, doc[k]]);
  return JSON.stringify(rest);
}

/** Entries of the picker: {paths, title, preset}; scenario files merged by scenario (unless they set gains). */
function entries(list) {
  const groups = new Map();
  const add = (group, entry) => {
    if (!groups.has(group)) groups.set(group, []);
    groups.get(group).push(entry);
  };
  const merged = new Map();
  for (const p of list) {
    if (p.kind === "scenario" && !(p.document || {}).gains) {
      const key = scenarioKey(p);
      if (merged.has(key)) {
        merged.get(key).paths.push(p.path);
        continue;
      }
      const entry = { preset: p, paths: [p.path], title: scenarioName(p.name, p.controller) || String(p.path).split("/").pop() };
      merged.set(key, entry);
      add(SCENARIOS, entry);
    } else {
      add(p.kind === "tuning" ? folderOf(p) : SCENARIOS, { preset: p, paths: [p.path], title: presetTitle(p) });
    }
  }
  return groups;
}

export async function presetPicker(onPick, initial) {
  let data;
  try {
    data = await get("/presets");
  } catch (err) {
    return section("Presets", notice("error", err.message));
  }
  const list = (Array.isArray(data) ? data : data.presets ?? data.items ?? []).map(presetOf);
  const groups = entries(list);
  const buttons = [];
  const node = section("Presets",
    list.length ? null : h("p", { class: "muted" }, "No presets in experiments/."),
    [...groups.entries()].map(([group, items]) => h("div", { class: "preset-group" }, h("h3", {}, group),
      h("ul", { class: "presets" }, items.map((entry) => {
        const b = h("button", { type: "button", class: "link preset", "data-preset": entry.paths[0], "data-paths": entry.paths.join(" "),
          title: entry.paths.join("\n") }, entry.title);
        b.addEventListener("click", () => {
          for (const other of buttons) other.button.classList.remove("active");
          b.classList.add("active");
          onPick(entry.preset);
        });
        buttons.push({ button: b, entry });
        return h("li", {}, b);
      })))));
  const first = buttons.find(({ entry }) => entry.paths.includes(initial));
  if (first) queueMicrotask(() => first.button.click());
  return node;
}

function presetTitle(p) {
  const title = p.name || String(p.path).split("/").pop();
  return p.controller && !String(title).includes(controllerLabel(p.controller)) ? `${title} (${controllerLabel(p.controller)})` : title;
}
