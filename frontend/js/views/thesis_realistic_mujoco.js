// The "in MuJoCo" column of /thesis/realistic: each run again with MuJoCo as the plant, on the thesis robot
// with its motors and on the TurtleBot3 Burger as built (GET /api/thesis/realistic/mujoco, 202 while computing).

import { ApiError, query } from "../api.js";
import { pollComputed } from "../computed.js";
import { h } from "../dom.js";
import { num } from "../format.js";

const POLL_MS = 3000;
export const MUJOCO_ROBOTS = [["thesis", "thesis robot"], ["turtlebot3_burger", "TurtleBot3"]];

export function mujocoHeads() {
  return MUJOCO_ROBOTS.map(([, label]) => h("th", { class: "num" }, label));
}

export function mujocoCells() {
  return MUJOCO_ROBOTS.map(([robot]) => h("td", { class: "num muted", "data-mujoco": robot }, "—"));
}

function cellText(cell) {
  if (cell.diverged_at !== null && cell.diverged_at !== undefined) return `diverged at ${num(cell.diverged_at, 3)} s`;
  return cell.tracks ? num(cell.rms_epose) : `${num(cell.rms_epose)} (lost tracking)`;
}

/** Poll the column for `rate` and fill the cells under `root`; `stopped()` ends the polling. */
export function fillMujoco(root, rate, stopped) {
  const button = () => root.querySelector("[data-action=run-mujoco]");
  return pollComputed(`/thesis/realistic/mujoco${query({ rate })}`, {
    interval: POLL_MS,
    stopped,
    onWaiting: (data, err) => {
      if (button()) button().title = err ? `The server did not answer (${err.message}); asking again.` : "";
    },
    onFailed: (err) => {
      const text = err instanceof ApiError && err.status === 422 ? "needs wmrlab[mujoco]" : "failed";
      root.querySelectorAll("td[data-mujoco]").forEach((td) => (td.textContent = "—", td.title = `${text}: ${err.message}`));
    },
    onReady: (data) => {
      for (const cell of data.cells) {
        const selector = `[data-realistic-table="${cell.table}"] tr[data-controller="${cell.controller}"][data-gains="${cell.gains}"] td[data-mujoco="${cell.robot}"]`;
        const td = root.querySelector(selector);
        if (td) {
          td.textContent = cellText(cell);
          td.classList.remove("muted");
        }
      }
      root.dataset.mujocoReady = "true";
      if (button()) button().textContent = "MuJoCo column filled";
    },
  });
}
