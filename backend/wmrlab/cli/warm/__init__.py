"""A warm process for the `wmrlab` command: `wmrlab daemon start` keeps one process with numba, the compiled
loops and the command modules loaded, and each numerical command (`simulate`, `reproduce`, `tune`,
`campaign`, `benchmark`) then hands itself to it instead of paying that start-up again.

- `address`: where a daemon listens, and the key of the environment it was started in;
- `protocol`: the messages between the command and the daemon;
- `client`: the command's side, which hands its arguments, working directory, environment and standard
  streams over and ends with the status of the command's run;
- `server`: the daemon, which forks one child per command from its warm state;
- `child`: the forked child, which takes the command's context and runs it as `wmrlab` would.
"""

# the commands whose work loads numba and the compiled loops; the others start in a fraction of that anyway
HANDED_OFF = frozenset({"simulate", "reproduce", "tune", "campaign", "benchmark"})
