// "Export controller": a stored run's or tuning's law for the robot (`/api/export/controller`, the files of
// `wmrlab export controller`) as C99 (.zip of wmr_controller.h and .c), a ROS 2 parameter file or JSON.

import { query } from "../api.js";
import { h } from "../dom.js";

const FORMATS = [["c", "C"], ["ros2-params", "ROS 2 parameters"], ["json", "JSON"]];

/** Links to the controller export of `source`, `{ run: id }` or `{ tuning: id }`, in every format. */
export function controllerDownloads(source) {
  const key = source.run !== undefined ? `run-${source.run}` : `tuning-${source.tuning}`;
  return h("span", { class: "downloads" }, "export controller: ",
    FORMATS.map(([format, text], i) => [i ? " · " : "",
      h("a", { href: `/api/export/controller${query({ ...source, format })}`, download: "", class: "download",
        "data-download": `controller-${format}-${key}` }, text)]));
}

/** The controller exports of each run. */
export function runControllerDownloads(runIds) {
  return runIds.map((id, i) => [i ? "; " : "", `#${id} `, controllerDownloads({ run: id })]);
}
