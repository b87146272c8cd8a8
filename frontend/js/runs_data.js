// Reading a stored run as the API returns it (GET /api/runs, /api/runs/{id}).

/** Every metric of a run, with the divergence flags kept beside the metric columns. */
export function metricsOf(run) {
  if (!run) return {};
  if (!run.metrics) return run;
  return { ...run.metrics, diverged: run.metrics.diverged ?? run.diverged, diverged_at: run.metrics.diverged_at ?? run.diverged_at };
}

export function scenarioOf(run) {
  return (run && run.scenario) || {};
}

export function gainsOf(run) {
  return (run && (run.gains || scenarioOf(run).gains)) || {};
}

export function tagsOf(run) {
  const tags = run && run.tags;
  if (Array.isArray(tags)) return tags;
  if (typeof tags === "string" && tags) return tags.split(",").map((t) => t.trim()).filter(Boolean);
  return [];
}

export function runTitle(run) {
  if (run.name) return run.name;
  if (scenarioOf(run).name) return scenarioOf(run).name;
  return run.tuning_id ? `tuned gains of tuning ${run.tuning_id}` : `run ${run.id}`;
}

export function trajectoryOf(run) {
  return run.trajectory ?? scenarioOf(run).trajectory;
}

export function initialPoseOf(run) {
  return run.initial_pose ?? scenarioOf(run).initial_pose;
}

export function disturbanceOf(run) {
  return run.disturbance ?? scenarioOf(run).disturbance;
}
