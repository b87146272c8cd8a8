// Validation messages (422 {detail: [{field, value, message}]}) shown next to the form field they name.
// A field's container carries data-field="<dotted path>"; a message without a matching field goes to the
// form's summary at the top.

import { h } from "../dom.js";

export function clearFieldErrors(form) {
  for (const node of form.querySelectorAll(".field-error, .form-errors")) node.remove();
  for (const node of form.querySelectorAll(".invalid")) node.classList.remove("invalid");
  for (const node of form.querySelectorAll("[aria-invalid]")) {
    node.removeAttribute("aria-invalid");
    node.removeAttribute("aria-describedby");
  }
}

let errorCount = 0;

function findField(form, field, prefixes) {
  const candidates = [];
  for (const prefix of prefixes) {
    const path = prefix && field.startsWith(prefix) ? field.slice(prefix.length) : field;
    const parts = path.split(".");
    // The most specific container that exists: "trajectory.ax", then "trajectory".
    for (let n = parts.length; n > 0; n--) candidates.push(parts.slice(0, n).join("."));
  }
  for (const name of candidates) {
    const node = [...form.querySelectorAll("[data-field]")].find((el) => el.dataset.field === name);
    if (node) return node;
  }
  return null;
}

/** Show each error by its field; `prefixes` are stripped from the API's field paths ("scenario.", "spec."). */
export function showFieldErrors(form, errors, prefixes = [""]) {
  const unplaced = [];
  for (const error of errors) {
    const target = findField(form, error.field || "", prefixes);
    const text = error.value !== undefined && error.value !== null
      ? `${error.message} (got ${JSON.stringify(error.value)})`
      : error.message;
    if (!target) {
      unplaced.push(`${error.field || "request"}: ${text}`);
      continue;
    }
    target.classList.add("invalid");
    // a message in a closed section (the robot's <details>) opens it
    for (let d = target.closest("details"); d; d = d.parentElement.closest("details")) d.open = true;
    const id = `field-error-${++errorCount}`;
    target.append(h("div", { class: "field-error", role: "alert", id, "data-error-for": error.field }, text));
    // The control itself says it is invalid and which message describes it.
    const control = target.matches("input, select, textarea") ? target : target.querySelector("input, select, textarea");
    if (control) {
      control.setAttribute("aria-invalid", "true");
      control.setAttribute("aria-describedby", id);
    }
  }
  if (unplaced.length) {
    form.prepend(h("div", { class: "form-errors notice notice-error", role: "alert" }, h("ul", {}, unplaced.map((t) => h("li", {}, t)))));
  }
  const first = form.querySelector(".invalid, .form-errors");
  if (first) first.scrollIntoView({ block: "center", behavior: "smooth" });
  // Focus goes to the first invalid field, so a keyboard or screen-reader user lands on what to fix.
  const control = form.querySelector("[aria-invalid=true]");
  if (control) control.focus({ preventScroll: true });
}
