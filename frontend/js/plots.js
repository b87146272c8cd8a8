// Plotly (a global from /static/vendor/plotly.min.js) with one look for every figure, and linked zoom:
// figures registered in one TimeAxisGroup share the range of their time axes. The look is the exports' own
// (wmrlab/reports/figures/style.py, GET /api/figures/style, fetched once): the figures served whole come with
// it, and the summary figures drawn here (campaigns, benchmark, Pareto front) take it from baseLayout and axis.

import { get } from "./api.js";

const STYLE = await get("/figures/style").catch(() => ({ layout: {}, axis: {}, bottom_legend: {} }));

// No Plotly logo and no "Share chart…"/"Edit in Chart Studio" (Plotly Cloud): nothing leaves the machine.
export const CONFIG = {
  responsive: true, displaylogo: false, showSendToCloud: false, showEditInChartStudio: false, showLink: false,
  modeBarButtonsToRemove: ["lasso2d", "select2d", "sendDataToCloud", "editInChartStudio"],
};

/** A user's string as Plotly shows it literally (Plotly reads names and titles as a subset of HTML). */
export function plotlyText(text) {
  return String(text ?? "").replace(/&/g, "&amp;").replace(/</g, "&lt;").replace(/>/g, "&gt;");
}

/** The served base layout under `overrides`. */
export function baseLayout(overrides = {}) {
  return { ...structuredClone(STYLE.layout), ...overrides };
}

/** The legend under the plot, for figures with a long one. */
export const BOTTOM_LEGEND = STYLE.bottom_legend;

/** An axis titled `title` in the served look, with `extra` over it. */
export function axis(title, extra = {}) {
  return { ...STYLE.axis, title: { ...STYLE.axis.title, text: title }, ...extra };
}

const PLOTLY_SRC = "/static/vendor/plotly.min.js";
let loading = null;

/** window.Plotly, loading the script on first use (views without figures never pay for it). */
export function plotly() {
  if (window.Plotly) return Promise.resolve(window.Plotly);
  if (!loading) {
    loading = new Promise((resolve, reject) => {
      const script = document.createElement("script");
      script.src = PLOTLY_SRC;
      script.onload = () => resolve(window.Plotly);
      script.onerror = () => {
        loading = null;
        reject(new Error(`could not load ${PLOTLY_SRC}`));
      };
      document.head.append(script);
    });
  }
  return loading;
}

export async function plot(div, traces, layout, config = CONFIG) {
  const Plotly = await plotly();
  const drawn = await Plotly.react(div, traces, layout, config);
  // The mode bar's buttons stay out of the tab order: Tab moves between the page's own controls.
  for (const button of div.querySelectorAll(".modebar-btn")) button.setAttribute("tabindex", "-1");
  return drawn;
}

export function purge(div) {
  if (window.Plotly && div) window.Plotly.purge(div);
}

/** y ranges [lo, hi] (5 % padding) per y axis of the traces' samples with lo <= x <= hi. */
export function visibleYRanges(div, x0, x1) {
  const found = {};
  for (const trace of div.data || []) {
    if (trace.visible === false || trace.visible === "legendonly") continue;
    const name = trace.yaxis && trace.yaxis !== "y" ? `yaxis${trace.yaxis.slice(1)}` : "yaxis";
    const range = found[name] || [Infinity, -Infinity];
    const xs = trace.x || [];
    const ys = trace.y || [];
    for (let k = 0; k < xs.length; k++) {
      const y = ys[k];
      if (xs[k] < x0 || xs[k] > x1 || y === null || !Number.isFinite(y)) continue;
      if (y < range[0]) range[0] = y;
      if (y > range[1]) range[1] = y;
    }
    found[name] = range;
  }
  const out = {};
  for (const [name, [lo, hi]] of Object.entries(found)) {
    if (!Number.isFinite(lo)) continue;
    const pad = hi > lo ? 0.05 * (hi - lo) : Math.abs(lo) * 0.05 || 1e-6;
    out[name] = [lo - pad, hi + pad];
  }
  return out;
}

/**
 * Figures whose x axis is time: zooming one zooms all of them, and every panel's y axis then fits the samples
 * in view (Plotly's own autorange would keep fitting the whole run, start transient included).
 */
export class TimeAxisGroup {
  constructor() {
    this.figures = [];
    this.syncing = false;
    this.range = null; // the time window in view, [t0, t1] or null for the whole run
    this.listeners = [];
  }

  /** Call `listener(range)` whenever the time window changes. */
  onRange(listener) {
    this.listeners.push(listener);
  }

  add(div) {
    this.figures.push(div);
    div.on("plotly_relayout", (event) => this.relayout(div, event));
  }

  relayout(source, event) {
    if (this.syncing) return;
    let range = null;
    let auto = false;
    for (const [key, value] of Object.entries(event)) {
      const m = /^xaxis\d*\.(range\[0\]|range\[1\]|autorange|range)$/.exec(key);
      if (!m) continue;
      if (m[1] === "autorange") auto = true;
      else if (m[1] === "range") range = [...value];
      else {
        range = range || [null, null];
        range[m[1] === "range[0]" ? 0 : 1] = value;
      }
    }
    if (!auto && !range) return;
    const userY = Object.keys(event).some((k) => k.startsWith("yaxis"));
    this.apply(auto ? null : range, source, userY);
  }

  /** Show [t0, t1] on every figure (null: the whole run). */
  apply(range, source = null, keepSourceY = false) {
    this.syncing = true;
    this.range = range ? [...range] : null;
    for (const listener of this.listeners) listener(this.range);
    const work = this.figures.map((div) => {
      const changes = {};
      if (div !== source) {
        if (range) changes["xaxis.range"] = range;
        else changes["xaxis.autorange"] = true;
      }
      if (!(div === source && keepSourceY)) {
        const axes = Object.keys(div.layout).filter((k) => /^yaxis\d*$/.test(k));
        const fitted = range ? visibleYRanges(div, range[0], range[1]) : {};
        for (const name of axes) {
          if (fitted[name]) changes[`${name}.range`] = fitted[name];
          else changes[`${name}.autorange`] = true;
        }
      }
      return Object.keys(changes).length ? window.Plotly.relayout(div, changes) : Promise.resolve();
    });
    return Promise.allSettled(work).finally(() => {
      this.syncing = false;
    });
  }

  purge() {
    for (const div of this.figures) purge(div);
    this.figures = [];
  }
}
