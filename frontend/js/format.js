// Numbers, units and names of metrics as the dashboard shows them.

import { metricInfo } from "./metric_info.js";

// The metrics' names, units and definitions are the core's (wmrlab/core/metric_definitions.py), served by
// GET /api/metrics and fetched once; without them a heading shows the metric's key.
const served = await metricInfo().catch(() => ({ metrics: {} }));

/** [{key, label, unit, definition, ranked}] in the core's order. */
export const METRICS = Object.values(served.metrics);

export const METRIC_BY_KEY = served.metrics;

export function metricHeader(key) {
  const m = METRIC_BY_KEY[key];
  if (!m) return key;
  return m.unit ? `${m.label} [${m.unit}]` : m.label;
}

/** Four significant digits, exponent form outside 1e-5…1e6; "—" for missing. */
export function num(value, digits = 4) {
  if (value === null || value === undefined || value === "") return "—";
  if (typeof value === "boolean") return value ? "yes" : "no";
  const x = Number(value);
  if (!Number.isFinite(x)) return String(value);
  if (x === 0) return "0";
  const a = Math.abs(x);
  if (a < 1e-5 || a >= 1e6) return x.toExponential(digits - 1);
  return x.toPrecision(digits).replace(/(\.\d*?)0+$/, "$1").replace(/\.$/, "");
}

export function percent(value) {
  if (value === null || value === undefined || !Number.isFinite(Number(value))) return "—";
  return `${Number(value).toFixed(2)} %`;
}

/** An angle as a simple multiple of π when it is one (π/2, −2π/3), else in radians. */
export function angle(value) {
  const x = Number(value);
  if (!Number.isFinite(x) || x === 0) return num(x, 3);
  for (const d of [1, 2, 3, 4, 6]) {
    const k = Math.round((x * d) / Math.PI);
    if (k !== 0 && Math.abs(x - (k * Math.PI) / d) < 1e-9) {
      const top = `${k < 0 ? "−" : ""}${Math.abs(k) === 1 ? "" : Math.abs(k)}π`;
      return d === 1 ? top : `${top}/${d}`;
    }
  }
  return num(x, 3);
}

/** [x, y, θ] with θ as a multiple of π where it is one. */
export function pose(values) {
  if (!Array.isArray(values)) return "—";
  return `[${values.map((v, i) => (i === 2 ? angle(v) : num(v, 3))).join(", ")}]`;
}

/** "1 min 05 s" style duration from seconds. */
export function duration(seconds) {
  if (seconds === null || seconds === undefined || !Number.isFinite(Number(seconds))) return "—";
  const s = Math.max(0, Number(seconds));
  if (s < 60) return `${s.toFixed(s < 10 ? 1 : 0)} s`;
  const m = Math.floor(s / 60);
  const rest = Math.round(s - 60 * m);
  return `${m} min ${String(rest).padStart(2, "0")} s`;
}

export function timestamp(value) {
  if (!value) return "—";
  const d = new Date(value);
  if (Number.isNaN(d.getTime())) return String(value);
  return d.toLocaleString(undefined, { dateStyle: "short", timeStyle: "medium" });
}

export function trajectoryLabel(trajectory) {
  if (!trajectory) return "—";
  return typeof trajectory === "string" ? trajectory : trajectory.type ?? "—";
}

export function disturbanceLabel(disturbance) {
  if (!disturbance || !Number(disturbance.amplitude)) return "none";
  return `${num(disturbance.amplitude, 3)}·sin(${num(disturbance.frequency, 3)} t)`;
}
