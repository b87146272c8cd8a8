// The form that uploads a robot's log to identify (POST /api/identifications, the file's bytes as the body):
// the file, its format (from the file's extension), the base robot, the held-out part, the rigid body's
// equations and a name. On success the new stored identification opens.

import { ApiError, get, post, query } from "../api.js";
import { h, notice, replace } from "../dom.js";
import { clearFieldErrors, showFieldErrors } from "./field_errors.js";
import { field } from "./form_fields.js";

const FORMATS = { csv: "CSV", mcap: "MCAP (rosbag2)", db3: "SQLite (rosbag2 .db3)", bag: "ROS 1 bag" };
// The request's own fields; any other field an answer names (log, t, columns, wheels, a row) is the log's.
const FIELDS = ["body", "format", "robot", "holdout", "rigid_body", "name"];

/** The format of a file named `name`, from its extension, or null. */
export function formatOf(name) {
  const extension = String(name).toLowerCase().split(".").pop();
  return extension in FORMATS ? extension : null;
}

export async function uploadForm(navigate) {
  const robots = await get("/robots").catch(() => [{ name: "thesis", label: "thesis" }]);
  const file = h("input", { type: "file", name: "log", accept: Object.keys(FORMATS).map((f) => `.${f}`).join(",") });
  const format = h("select", { name: "format" }, Object.entries(FORMATS).map(([value, text]) => h("option", { value }, text)));
  const robot = h("select", { name: "robot" }, robots.map((r) => h("option", { value: r.name, selected: r.name === "thesis" }, r.label || r.name)));
  const holdout = h("input", { type: "text", name: "holdout", value: "0.3", size: 5, inputmode: "decimal", autocomplete: "off" });
  const rigid = h("input", { type: "checkbox", name: "rigid_body" });
  const name = h("input", { type: "text", name: "name", size: 24, maxlength: 200, placeholder: "optional", autocomplete: "off" });
  const status = h("div", { "aria-live": "polite" });
  const submit = h("button", { type: "submit", class: "primary", "data-action": "identify" }, "Identify and store");
  file.addEventListener("change", () => {
    const inferred = file.files.length ? formatOf(file.files[0].name) : null;
    if (inferred) format.value = inferred;
  });
  const form = h("form", { class: "identification-form", novalidate: true },
    h("div", { class: "field-row" },
      field("body", "log file", file, "CSV, MCAP, rosbag2 .db3 or ROS 1 .bag; at most the service's body limit"),
      field("format", "format", format)),
    h("div", { class: "field-row" },
      field("robot", "base robot", robot, "what the log cannot give is kept at its value"),
      field("holdout", "held-out end", holdout, "the fraction of the log predicted, not fitted"),
      field("name", "name", name)),
    h("div", { class: "field", "data-field": "rigid_body" },
      h("label", { class: "inline" }, rigid, "rigid-body equations (a centre of mass off the axle, as MuJoCo's plant)")),
    h("div", { class: "form-actions" }, submit), status);
  form.addEventListener("submit", async (event) => {
    event.preventDefault();
    clearFieldErrors(form);
    replace(status);
    if (!file.files.length) {
      showFieldErrors(form, [{ field: "body", message: "choose the log file to identify from" }]);
      return;
    }
    const chosen = file.files[0];
    submit.disabled = true;
    replace(status, h("p", { class: "muted" }, `Identifying ${chosen.name}…`));
    try {
      const params = { format: format.value, robot: robot.value, holdout: holdout.value.trim(), name: name.value.trim(),
        rigid_body: rigid.checked ? "true" : null, source: chosen.name };
      const stored = await post(`/identifications${query(params)}`, chosen);
      navigate(`/identifications/${stored.id}`);
    } catch (err) {
      replace(status);
      submit.disabled = false;
      if (err instanceof ApiError && err.status === 422 && err.fieldErrors.length) {
        showFieldErrors(form, err.fieldErrors.map((e) => (FIELDS.includes(e.field) ? e : { ...e, field: "body", message: `${e.field}: ${e.message}` })));
      } else {
        replace(status, notice("error", err.message));
      }
    }
  });
  return form;
}
