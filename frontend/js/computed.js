// A result the server computes once in the background (HTTP 202 with status "computing" until it is ready),
// polled until it is: a lost connection or a busy server (502, 503, 504) is said and polled through; any other
// error ends the polling with it (a failed computation is computed afresh on the next request).

import { ApiError, get } from "./api.js";

const PASSING = new Set([502, 503, 504]);

/** Whether `err` says the server was not reached or could not answer this time, rather than that it failed. */
export function passing(err) {
  return !(err instanceof ApiError) || PASSING.has(err.status);
}

/**
 * Poll `path` every `interval` ms until its answer's status is "ready", then call `onReady(data)`.
 * `onWaiting(data, err)` is called on each "computing" answer (err null) and each passing error (data null);
 * `onFailed(err)` on any other error; `stopped()` ends the polling (a view that was left).
 */
export function pollComputed(path, { interval, stopped, onReady, onWaiting, onFailed }) {
  const poll = async () => {
    let data;
    try {
      data = await get(path);
    } catch (err) {
      if (stopped()) return;
      if (!passing(err)) {
        onFailed(err);
        return;
      }
      onWaiting(null, err);
      setTimeout(poll, interval);
      return;
    }
    if (stopped()) return;
    if (data.status !== "ready") {
      onWaiting(data, null);
      setTimeout(poll, interval);
      return;
    }
    onReady(data);
  };
  return poll();
}
