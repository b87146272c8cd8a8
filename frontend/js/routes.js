// Every view has its own URL. A route maps a path pattern to the module that renders it; a view module
// exports `render(root, {params, query})` and may return a function that stops its timers and streams.

export const ROUTES = [
  { pattern: /^\/$/, section: "runs", load: () => import("./views/home.js") },
  { pattern: /^\/runs\/?$/, section: "runs", load: () => import("./views/runs.js") },
  { pattern: /^\/new\/?$/, section: "new", load: () => import("./views/new_experiment.js") },
  { pattern: /^\/compare\/?$/, section: "runs", load: () => import("./views/compare.js") },
  { pattern: /^\/jobs\/(?<id>\d+)\/?$/, section: "new", load: () => import("./views/job.js") },
  { pattern: /^\/tunings\/(?<id>\d+)\/?$/, section: "new", load: () => import("./views/tuning.js") },
  { pattern: /^\/thesis\/?$/, section: "thesis", load: () => import("./views/thesis.js") },
  // Robustness campaigns (sweeps, Monte Carlo): the list with the presets, and one campaign.
  { pattern: /^\/campaigns\/?$/, section: "campaigns", load: () => import("./views/campaigns.js") },
  { pattern: /^\/campaigns\/(?<id>\d+)\/?$/, section: "campaigns", load: () => import("./views/campaign.js") },
  // A fair benchmark: controllers × optimizers × seeds, its leaderboard and tests.
  { pattern: /^\/benchmarks\/(?<id>\d+)\/?$/, section: "campaigns", load: () => import("./views/benchmark.js") },
];

export function match(pathname) {
  for (const route of ROUTES) {
    const found = route.pattern.exec(pathname);
    if (found) return { route, params: { ...(found.groups || {}) } };
  }
  return null;
}
