// Every view has its own URL. A route maps a path pattern to the module that renders it; a view module
// exports `render(root, {params, query})` and may return a function that stops its timers and streams.

export const ROUTES = [
  { pattern: /^\/$/, section: "runs", load: () => import("./views/home.js") },
  { pattern: /^\/runs\/?$/, section: "runs", load: () => import("./views/runs.js") },
  { pattern: /^\/new\/?$/, section: "new", load: () => import("./views/new_experiment.js") },
  { pattern: /^\/compare\/?$/, section: "runs", load: () => import("./views/compare.js") },
  // The indexes of every job and tuning, and one of each (a campaign's job marks the campaigns instead).
  { pattern: /^\/jobs\/?$/, section: "jobs", load: () => import("./views/jobs_index.js") },
  { pattern: /^\/jobs\/(?<id>\d+)\/?$/, section: "jobs", load: () => import("./views/job.js") },
  { pattern: /^\/tunings\/?$/, section: "tunings", load: () => import("./views/tunings_index.js") },
  { pattern: /^\/tunings\/(?<id>\d+)\/?$/, section: "tunings", load: () => import("./views/tuning.js") },
  { pattern: /^\/thesis\/?$/, section: "thesis", load: () => import("./views/thesis.js") },
  // Tables 5.10–5.15 on the machine (DC motors, a sampled controller), thesis and machine-tuned gains.
  { pattern: /^\/thesis\/realistic\/?$/, section: "realistic", load: () => import("./views/thesis_realistic.js") },
  // Robustness campaigns (sweeps, Monte Carlo): the list with the presets, and one campaign.
  { pattern: /^\/campaigns\/?$/, section: "campaigns", load: () => import("./views/campaigns.js") },
  { pattern: /^\/campaigns\/(?<id>\d+)\/?$/, section: "campaigns", load: () => import("./views/campaign.js") },
  // Fair benchmarks (controllers × optimizers × seeds): the list, the start form, one's leaderboard and tests.
  { pattern: /^\/benchmarks\/?$/, section: "benchmarks", load: () => import("./views/benchmarks_index.js") },
  { pattern: /^\/benchmarks\/new\/?$/, section: "benchmarks", load: () => import("./views/benchmark_form.js") },
  { pattern: /^\/benchmarks\/(?<id>\d+)\/?$/, section: "benchmarks", load: () => import("./views/benchmark.js") },
  // Robots identified from their logs: the list with the upload form, and one identification.
  { pattern: /^\/identifications\/?$/, section: "identifications", load: () => import("./views/identifications_index.js") },
  { pattern: /^\/identifications\/(?<id>\d+)\/?$/, section: "identifications", load: () => import("./views/identification.js") },
];

export function match(pathname) {
  for (const route of ROUTES) {
    const found = route.pattern.exec(pathname);
    if (found) return { route, params: { ...(found.groups || {}) } };
  }
  return null;
}
