// Plotly (a global from /static/vendor/plotly.min.js) with one look for every figure, and linked zoom:
// figures registered in one TimeAxisGroup share the range of their time axes.

const FONT = { family: "system-ui, -apple-system, 'Segoe UI', Roboto, sans-serif", size: 12, color: "#222" };

export const CONFIG = { responsive: true, displaylogo: false, modeBarButtonsToRemove: ["lasso2d", "select2d"] };

export function baseLayout(overrides = {}) {
  return {
    font: FONT,
    margin: { l: 60, r: 16, t: 36, b: 44 },
    paper_bgcolor: "#ffffff",
    plot_bgcolor: "#ffffff",
    hovermode: "x unified",
    legend: { orientation: "h", x: 0, y: 1.02, yanchor: "bottom" },
    ...overrides,
  };
}

export function axis(title, extra = {}) {
  return { title: { text: title, standoff: 6 }, gridcolor: "#e6e6e6", zerolinecolor: "#bbbbbb", automargin: true, ...extra };
}

export function plot(div, traces, layout, config = CONFIG) {
  return window.Plotly.react(div, traces, layout, config);
}

export function purge(div) {
  if (window.Plotly && div) window.Plotly.purge(div);
}

export class TimeAxisGroup {
  constructor() {
    this.figures = [];
    this.syncing = false;
  }

  add(div) {
    this.figures.push(div);
    div.on("plotly_relayout", (event) => this.relayout(div, event));
  }

  relayout(source, event) {
    if (this.syncing) return;
    let update = null;
    for (const [key, value] of Object.entries(event)) {
      const m = /^xaxis\d*\.(range\[0\]|range\[1\]|autorange|range)$/.exec(key);
      if (!m) continue;
      update = update || {};
      update[m[1]] = value;
    }
    if (!update) return;
    this.syncing = true;
    // Within a figure the subplots' x axes match "x", so setting `xaxis` moves all of them.
    const changes = Object.fromEntries(Object.entries(update).map(([part, value]) => [`xaxis.${part}`, value]));
    const work = this.figures.filter((div) => div !== source).map((div) => window.Plotly.relayout(div, changes));
    Promise.allSettled(work).finally(() => {
      this.syncing = false;
    });
  }

  purge() {
    for (const div of this.figures) purge(div);
    this.figures = [];
  }
}
