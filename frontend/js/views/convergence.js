// The GA's convergence: best and mean objective per generation, drawn once or growing live. The figure is the
// exports' own (wmrlab/reports/figures/convergence.py): GET /api/figures/convergence serves it empty, with the
// traces' looks and the layout, and the generations are filled in here as they arrive.

import { get, query } from "../api.js";
import { plot } from "../plots.js";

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

  /** The served empty figure, on the log or the linear scale: the whole run's generations from the start. */
  template() {
    const objective = String(this.objective).toLowerCase();
    return get(`/figures/convergence${query({ objective, generations: this.total || undefined, log: this.log })}`);
  }

  async draw(rows = []) {
    const fresh = rows.filter((r) => !this.generations.has(r.generation));
    for (const r of fresh) this.generations.add(r.generation);
    const { data, layout } = await this.template();
    const [best, mean] = data;
    const traces = [
      { ...best, x: fresh.map((r) => r.generation), y: fresh.map((r) => r.best) },
      { ...mean, x: fresh.map((r) => r.generation), y: fresh.map((r) => r.mean) },
    ];
    await plot(this.div, traces, layout);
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

  async toggleScale() {
    if (!this.drawn) return undefined;
    this.log = !this.log;
    const { layout } = await this.template();
    return window.Plotly.relayout(this.div, layout);
  }

  get points() {
    return this.generations.size;
  }
}
