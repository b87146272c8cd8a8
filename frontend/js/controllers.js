// One colour and one label per controller, used by every table and figure (Okabe–Ito palette, which
// stays distinguishable for colour-blind readers).

export const CONTROLLER_ORDER = ["bsc", "bsc_pid", "bsc_npid"];

export const CONTROLLER_LABELS = { bsc: "BSC", bsc_pid: "BSC+PID", bsc_npid: "BSC+NPID" };

export const CONTROLLER_COLOURS = { bsc: "#0072B2", bsc_pid: "#D55E00", bsc_npid: "#009E73" };

export const REFERENCE_COLOUR = "#555555";

// Several runs of one controller (tuned vs thesis gains, different poses) keep its colour and differ by dash.
const DASHES = ["solid", "dash", "dot", "dashdot", "longdash", "longdashdot"];

export function controllerLabel(controller) {
  return CONTROLLER_LABELS[controller] ?? String(controller ?? "?");
}

export function controllerColour(controller) {
  return CONTROLLER_COLOURS[controller] ?? "#7f7f7f";
}

/** For each run (in order) its colour, dash style and legend label. */
export function runStyles(runs) {
  const seen = {};
  return runs.map((run) => {
    const index = seen[run.controller] ?? 0;
    seen[run.controller] = index + 1;
    const repeated = runs.filter((r) => r.controller === run.controller).length > 1;
    // Only numbers and fixed words go into a figure's labels, never user text.
    let label = repeated ? `${controllerLabel(run.controller)} #${run.id}` : controllerLabel(run.controller);
    if (repeated && run.tuning_id) label += ` (tuning ${run.tuning_id})`;
    return { colour: controllerColour(run.controller), dash: DASHES[index % DASHES.length], label };
  });
}
