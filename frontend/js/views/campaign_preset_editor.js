// Editing a campaign preset before it runs: its samples, seed and the values of each varied quantity (the
// numbers of its form: values, linspace [start, stop, count], percent, uniform [low, high], within_percent).
// The edited spec goes to POST /api/campaigns as any other; the service's messages land by the field they name.

import { ApiError, post } from "../api.js";
import { h, notice, replace } from "../dom.js";
import { clearFieldErrors, showFieldErrors } from "./field_errors.js";
import { field } from "./form_fields.js";

const LIST_FORMS = new Set(["values", "linspace", "percent", "uniform"]);
const FORM_HINTS = {
  values: "values, comma-separated", linspace: "start, stop, count", percent: "percentages of the base value",
  uniform: "low, high (drawn uniformly)", within_percent: "± % of the base value (drawn uniformly)",
};

/** "1, 2.5 3" → [1, 2.5, 3]; text that is not a list of numbers goes to the service as typed, to be refused. */
export function parseList(text) {
  const parts = String(text).split(/[\s,;]+/).filter(Boolean);
  const numbers = parts.map(Number);
  return parts.length && numbers.every(Number.isFinite) ? numbers : String(text);
}

/** A number as typed; anything else goes to the service as typed, to be refused. */
function parseScalar(text) {
  const s = String(text).trim();
  return s !== "" && Number.isFinite(Number(s)) ? Number(s) : s;
}

/** A whole number as typed; blank is null (for the seed: one is drawn), anything else goes as typed. */
function parseNumber(text, blank) {
  const s = String(text).trim();
  if (s === "") return blank;
  return /^[-+]?\d+$/.test(s) ? Number(s) : s;
}

function axes(spec) {
  const out = [];
  for (const [group, table] of Object.entries(spec.vary || {})) {
    for (const [key, axis] of Object.entries(table || {})) {
      if (!axis) continue;
      const form = Object.keys(axis).find((k) => axis[k] !== null && axis[k] !== undefined);
      out.push({ group, key, form, value: axis[form] });
    }
  }
  return out;
}

/** The editor of one preset: `onSubmitted(body)` with POST /api/campaigns's answer. */
export function presetEditor(preset, onSubmitted) {
  const spec = preset.spec;
  const samples = h("input", { type: "text", inputmode: "numeric", name: "samples", size: 8, value: String(spec.samples ?? 1) });
  const seed = h("input", { type: "text", inputmode: "numeric", name: "seed", size: 12, value: spec.seed === null || spec.seed === undefined ? "" : String(spec.seed), placeholder: "drawn" });
  const inputs = axes(spec).map((a) => {
    const editable = LIST_FORMS.has(a.form) || a.form === "within_percent";
    const text = Array.isArray(a.value) ? a.value.join(", ") : editable ? String(a.value) : JSON.stringify(a.value);
    const input = h("input", { type: "text", name: `${a.group}.${a.key}`, size: 24, value: text, disabled: !editable });
    return { ...a, input, editable };
  });
  const status = h("div", { class: "submit-status" });
  const form = h("form", { class: "preset-editor", "data-editor": preset.key, novalidate: true },
    h("div", { class: "field-row" },
      field("spec.samples", "samples", samples, "random draws per grid point"),
      field("spec.seed", "seed", seed, "blank: one is drawn and stored")),
    h("div", { class: "field-row" }, inputs.map((a) => field(`spec.vary.${a.group}.${a.key}.${a.form}`, `${a.group}.${a.key} (${a.form})`, a.input,
      a.editable ? FORM_HINTS[a.form] : "edit this form in the preset file"))),
    h("div", { class: "form-actions" },
      h("button", { type: "submit", class: "primary", "data-action": "run-edited", value: "run" }, "Run as edited"),
      preset.tunable ? h("button", { type: "submit", "data-action": "tune-edited", value: "tune" }, "Tune robustly, then run") : null,
      status));

  const edited = () => {
    const vary = JSON.parse(JSON.stringify(spec.vary || {}));
    for (const a of inputs.filter((x) => x.editable)) {
      vary[a.group][a.key] = { [a.form]: a.form === "within_percent" ? parseScalar(a.input.value) : parseList(a.input.value) };
    }
    return { ...spec, samples: parseNumber(samples.value, 1), seed: parseNumber(seed.value, null), vary };
  };

  form.addEventListener("submit", async (event) => {
    event.preventDefault();
    clearFieldErrors(form);
    const tune = event.submitter && event.submitter.value === "tune";
    for (const b of form.querySelectorAll("button")) b.disabled = true;
    replace(status, h("span", { class: "muted" }, "submitting…"));
    try {
      onSubmitted(await post("/campaigns", { spec: edited(), tune, name: `${preset.name} (edited)` }));
      return;
    } catch (err) {
      if (err instanceof ApiError && err.status === 422 && err.fieldErrors.length) {
        showFieldErrors(form, err.fieldErrors);
        replace(status, notice("error", "The service refused the edited preset; see the messages by the fields."));
      } else {
        replace(status, notice("error", err.message));
      }
    }
    for (const b of form.querySelectorAll("button")) b.disabled = false;
  });
  return form;
}
