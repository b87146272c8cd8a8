// The GA's convergence: best and mean objective per generation, drawn once or growing live.

import { axis, baseLayout, plot } from "../plots.js";

const BEST = "#009E73";
const MEAN = "#0072B2";

/** One generation report as {generation, best, mean} (from an SSE event or a stored history row). */
export function generationOf(data) {
  if (!data) return null;
  const g = data.generation ?? data.gen;
  if (g === undefined || data.best === undefined) return null;
  return { generation: Number(g), best: Number(data.best), mean: data.mean === undefined ? null : Number(data.mean) };
}

export class ConvergencePlot {
  constructor(div, objective = "objective", generations = null) {
    this.div = div;
    this.total = generations;
    this.generations = new Set();
    this.objective = objective;
    this.log = true;
    this.drawn = false;
    this.queue = [];
  }

  layout() {
    return baseLayout({
      title: { text: `GA convergence: ${this.objective} per generation`, x: 0.02 },
      hovermode: "x unified",
      // The whole run's generations from the start, so the plot fills up as the GA proceeds.
      xaxis: axis("generation", {
        ...(this.total ? { range: [-0.5, this.total + 0.5] } : { rangemode: "tozero" }),
        ...(this.total && this.total <= 20 ? { tick0: 0, dtick: 1 } : { tickformat: "d" }),
      }),
      yaxis: axis(`${this.objective}${this.log ? " (log scale)" : ""}`, { type: this.log ? "log" : "linear", dtick: this.log ? "D2" : undefined, tickformat: this.log ? ".2~g" : undefined }),
      margin: { l: 70, r: 16, t: 64, b: 44 },
    });
  }

  async draw(rows = []) {
    const fresh = rows.filter((r) => !this.generations.has(r.generation));
    for (const r of fresh) this.generations.add(r.generation);
    const traces = [
      { type: "scatter", mode: "lines+markers", name: "best", x: fresh.map((r) => r.generation), y: fresh.map((r) => r.best), line: { color: BEST, width: 2 }, marker: { size: 5 } },
      { type: "scatter", mode: "lines+markers", name: "mean", x: fresh.map((r) => r.generation), y: fresh.map((r) => r.mean), line: { color: MEAN, width: 1.5, dash: "dot" }, marker: { size: 4 } },
    ];
    await plot(this.div, traces, this.layout());
    this.drawn = true;
    const queued = this.queue;
    this.queue = [];
    if (queued.length) await this.add(queued);
  }

  /** Append generations not drawn yet (events may repeat after a reconnect). */
  async add(rows) {
    if (!this.drawn) {
      this.queue.push(...rows);
      return;
    }
    const fresh = rows.filter((r) => r && !this.generations.has(r.generation));
    if (!fresh.length) return;
    for (const r of fresh) this.generations.add(r.generation);
    await window.Plotly.extendTraces(this.div, {
      x: [fresh.map((r) => r.generation), fresh.map((r) => r.generation)],
      y: [fresh.map((r) => r.best), fresh.map((r) => r.mean)],
    }, [0, 1]);
  }

  toggleScale() {
    if (!this.drawn) return undefined;
    this.log = !this.log;
    return window.Plotly.relayout(this.div, this.layout());
  }

  get points() {
    return this.generations.size;
  }
}
