// A run's layers in one line, for run headers: the robot (a preset, as built), the controller's rate, the
// sensors, the actuator, the plant engine and the step dt (the API's RunLayers and the run's dt).

import { h } from "./dom.js";
import { num } from "./format.js";
import { actuatorText, controlText, sensorsText } from "./views/runs_columns.js";

/** [[name, text]] of the run's layers; the thesis's loop reads "continuous · exact · ideal · wmrlab". */
export function layerParts(run) {
  const layers = run.layers || {};
  const robot = layers.robot_preset ? `${layers.robot_preset}${layers.as_built ? " as built" : ""}` : "robot table";
  const parts = [["robot", robot], ["control", controlText(run.layers)], ["sensors", sensorsText(run.layers)],
    ["actuator", actuatorText(run.layers)], ["engine", layers.engine || "wmrlab"]];
  const dt = run.dt ?? run.scenario?.dt;
  if (dt) parts.push(["dt", `dt ${num(dt * 1e3, 4)} ms`]);
  return parts;
}

/** The layers as a line of labelled spans (data-layer="control", …). */
export function layersLine(run) {
  return h("span", { class: "layers-line", "data-layers": run.id }, layerParts(run).map(([name, text], i) =>
    h("span", { "data-layer": name, title: name }, i ? " · " : "", text)));
}
