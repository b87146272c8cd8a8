// The REST API under /api: JSON in, JSON out, errors as ApiError.

export class ApiError extends Error {
  constructor(status, body, path) {
    super(describe(status, body, path));
    this.status = status;
    this.body = body;
    this.path = path;
  }

  /** Validation errors (422) as [{field, value, message}], empty otherwise. */
  get fieldErrors() {
    const detail = this.body && this.body.detail;
    if (!Array.isArray(detail)) return [];
    return detail.map((e) => ({
      field: e.field ?? (Array.isArray(e.loc) ? e.loc.filter((p) => p !== "body").join(".") : ""),
      value: e.value,
      message: e.message ?? e.msg ?? String(e),
    }));
  }
}

function describe(status, body, path) {
  const detail = body && body.detail;
  if (typeof detail === "string") return `${status}: ${detail}`;
  if (Array.isArray(detail)) {
    return detail.map((e) => `${e.field ?? (e.loc || []).join(".")}: ${e.message ?? e.msg}`).join("; ");
  }
  return `${status} from ${path}`;
}

export async function api(path, { method = "GET", body, signal, headers } = {}) {
  const init = { method, signal, headers: { Accept: "application/json", ...(headers || {}) } };
  if (body instanceof Blob) {  // a file's bytes, as they are (an uploaded log)
    init.body = body;
    init.headers["Content-Type"] = "application/octet-stream";
  } else if (body !== undefined) {
    init.body = JSON.stringify(body);
    init.headers["Content-Type"] = "application/json";
  }
  const response = await fetch(`/api${path}`, init);
  if (response.status === 401) {  // this service asks for a token: log in, then come back here
    location.assign(`/login?next=${encodeURIComponent(location.pathname + location.search)}`);
    return new Promise(() => {});  // the page is leaving for the login page: no view shows this request's end
  }
  const text = await response.text();
  let data = null;
  if (text) {
    try {
      data = JSON.parse(text);
    } catch {
      data = { detail: text };
    }
  }
  if (!response.ok) throw new ApiError(response.status, data, path);
  return data;
}

export const get = (path, options) => api(path, options);
export const post = (path, body, options) => api(path, { ...options, method: "POST", body });
export const patch = (path, body, options) => api(path, { ...options, method: "PATCH", body });
export const del = (path, options) => api(path, { ...options, method: "DELETE" });

/** "?a=1&b=x" from an object, leaving out empty values; lists become "1,2,3" (commas kept readable). */
export function query(params) {
  const parts = [];
  for (const [key, value] of Object.entries(params)) {
    if (value === undefined || value === null || value === "") continue;
    const text = Array.isArray(value) ? value.join(",") : String(value);
    parts.push(`${encodeURIComponent(key)}=${encodeURIComponent(text).replace(/%2C/gi, ",")}`);
  }
  return parts.length ? `?${parts.join("&")}` : "";
}
