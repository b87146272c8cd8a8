// A running campaign's progress as its job reports it (`progress` events: simulations done of total, seconds
// elapsed): samples done of all samples and the time left, estimated from the rate so far and said to be one.

import { h, replace } from "../dom.js";
import { duration } from "../format.js";
import { setProgress, streamJob } from "../jobs.js";

/** { samples, totalSamples, left } from an event; `slots` controllers run on every sample (for an event
 * without its own sample counts). */
export function campaignProgress(event, slots) {
  const per = Math.max(1, slots || 1);
  const done = Number(event.done) || 0;
  const total = Number(event.total) || 0;
  const elapsed = Number(event.elapsed);
  // Time left = elapsed · (remaining / done): the rate so far held for the rest.
  const left = done > 0 && Number.isFinite(elapsed) ? elapsed * (total - done) / done : null;
  // The task counts samples itself (its controllers as they run, a robustly tuned one included).
  const samples = Number.isFinite(event.samples) ? event.samples : Math.floor(done / per);
  const totalSamples = Number.isFinite(event.total_samples) ? event.total_samples : Math.round(total / per);
  return { samples, totalSamples, done, total, elapsed, left };
}

export function campaignProgressText(event, slots) {
  const p = campaignProgress(event, slots);
  const left = p.left === null ? "time left: estimated once the first samples are done"
    : p.done >= p.total ? "finishing" : `about ${duration(p.left)} left (an estimate from the rate so far)`;
  return `${p.samples} of ${p.totalSamples} samples (${p.done} of ${p.total} simulations) · elapsed ${duration(p.elapsed)} · ${left}`;
}

/**
 * Follow a campaign's job: the progress line (and `bar`, if given) from its `progress` events, a robust
 * tuning's generations before them. Returns a function that closes the stream.
 */
export function followCampaign(jobId, slots, line, bar = null) {
  const stream = streamJob(jobId, (type, data) => {
    if (type === "progress" && data && data.total) {
      if (bar) setProgress(bar, data.done / data.total);
      line.dataset.samplesDone = String(campaignProgress(data, slots).samples);
      replace(line, h("span", { "data-progress": "samples" }, campaignProgressText(data, slots)));
    } else if (type === "generation" && data) {
      replace(line, `robust tuning: generation ${data.generation} · best ${Number(data.best).toPrecision(4)}`);
    } else if (type === "end") {
      stream.close();
    }
  });
  return () => stream.close();
}
