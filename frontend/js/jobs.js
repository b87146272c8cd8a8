// Job state wherever a job appears: a badge, a live status line, polling and the SSE progress stream.

import { get, post, query } from "./api.js";
import { h, link } from "./dom.js";
import { duration } from "./format.js";

export const TERMINAL = new Set(["succeeded", "failed", "cancelled"]);

export function isTerminal(job) {
  return job && TERMINAL.has(job.status);
}

export function statusBadge(status) {
  return h("span", { class: `badge status-${status || "unknown"}`, "data-status": status || "unknown" }, status || "unknown");
}

/** Progress as a fraction 0…1, whichever form the job reports it in. */
export function progressFraction(job) {
  const p = job && job.progress;
  if (p === null || p === undefined) return null;
  if (typeof p === "number") return p > 1 ? p / 100 : p;
  if (typeof p === "object") {
    if (typeof p.fraction === "number") return p.fraction;
    if (p.generation !== undefined && p.generations) return p.generation / p.generations;
    if (p.done !== undefined && p.total) return p.done / p.total;
  }
  return null;
}

export function progressBar(fraction) {
  const f = fraction === null || fraction === undefined ? null : Math.max(0, Math.min(1, fraction));
  const bar = h("div", { class: "progress", role: "progressbar", "aria-valuemin": 0, "aria-valuemax": 100 });
  const fill = h("div", { class: "progress-fill" });
  bar.append(fill);
  setProgress(bar, f);
  return bar;
}

export function setProgress(bar, fraction) {
  const fill = bar.firstChild;
  if (fraction === null || fraction === undefined) {
    bar.classList.add("indeterminate");
    bar.removeAttribute("aria-valuenow");
    fill.style.width = "";
  } else {
    bar.classList.remove("indeterminate");
    bar.setAttribute("aria-valuenow", String(Math.round(100 * fraction)));
    fill.style.width = `${(100 * fraction).toFixed(1)}%`;
  }
}

/** "compiling the BSC+NPID loop, first run on this machine · 4.2 s" while a job waits for a loop; else null. */
export function compilingText(job) {
  const c = job && job.status === "running" ? job.compiling : null;
  return c ? `${c.message} · ${duration(c.elapsed_seconds)}` : null;
}

/** One line for a job: link, kind, status badge, progress, what it compiles and the error if it failed. */
export function jobLine(job) {
  const fraction = progressFraction(job);
  return h("div", { class: "jobline", "data-job": job.id },
    link(`/jobs/${job.id}`, `job ${job.id}`), " ",
    h("span", { class: "muted" }, job.kind || ""), " ",
    statusBadge(job.status),
    job.status === "running" && fraction !== null ? h("span", { class: "muted" }, ` ${Math.round(100 * fraction)} %`) : null,
    compilingText(job) ? h("span", { class: "muted", "data-compiling": "" }, ` ${compilingText(job)}`) : null,
    job.status === "failed" && job.error ? h("span", { class: "error-text" }, ` ${job.error}`) : null,
  );
}

/**
 * Poll GET /api/jobs/{id} until the job ends; `onUpdate(job)` after every answer.
 * Returns a function that stops polling.
 */
export function pollJob(id, onUpdate, { interval = 600, onError } = {}) {
  let stopped = false;
  let timer = null;
  const tick = async () => {
    if (stopped) return;
    try {
      const job = await get(`/jobs/${id}`);
      if (stopped) return;
      onUpdate(job);
      if (isTerminal(job)) return;
    } catch (err) {
      if (stopped) return;
      if (onError) onError(err);
    }
    timer = setTimeout(tick, interval);
  };
  tick();
  return () => {
    stopped = true;
    clearTimeout(timer);
  };
}

/** Resolve with the job once it has ended. */
export function waitForJob(id, onUpdate) {
  return new Promise((resolve) => {
    pollJob(id, (job) => {
      if (onUpdate) onUpdate(job);
      if (isTerminal(job)) resolve(job);
    });
  });
}

/**
 * Subscribe to /api/jobs/{id}/events. `onEvent(type, data)` for every event (progress, the final event,
 * whatever the server names them); the browser resumes with Last-Event-ID after a dropped connection.
 * Returns a function that closes the stream.
 */
export function streamJob(id, onEvent) {
  const source = new EventSource(`/api/jobs/${id}/events`);
  const handle = (type) => (event) => {
    let data = null;
    try {
      data = event.data ? JSON.parse(event.data) : null;
    } catch {
      data = { raw: event.data };
    }
    onEvent(type, data, event);
  };
  for (const type of ["generation", "progress", "status", "compiling", "compiled", "end"]) {
    source.addEventListener(type, handle(type));
  }
  source.onmessage = handle("message");
  return { source, close: () => source.close() };
}

export function etaText(elapsed, eta) {
  return `elapsed ${duration(elapsed)} · remaining ${eta === null || eta === undefined ? "—" : duration(eta)}`;
}

/** Ask the service to cancel a job; an error is shown in an alert. */
export async function cancelJob(id) {
  try {
    await post(`/jobs/${id}/cancel`, {});
  } catch (err) {
    window.alert(err.message);
  }
}

/**
 * Simulate something as stored runs, then compare them: `submit()` posts the simulation and answers its job;
 * `button` is disabled meanwhile and a status follows it.
 */
export async function runThenCompare(button, submit, navigate) {
  const status = h("span", { class: "muted small" }, " simulating…");
  button.after(status);
  button.disabled = true;
  try {
    let job = await submit();
    if (!isTerminal(job)) job = await waitForJob(job.id);
    if (job.status !== "succeeded") throw new Error(`job ${job.id} ${job.status}${job.error ? `: ${job.error}` : ""}`);
    navigate(`/compare${query({ runs: job.run_ids })}`);
  } catch (err) {
    status.textContent = ` ${err.message}`;
    button.disabled = false;
  }
}
