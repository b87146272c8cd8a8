"""Every controller's compiled loops put into the kernel cache once per test run, before pytest-xdist starts its
workers: the controllers are shared out among as many fresh processes as there will be workers, each compiling
(or loading) the loops of its share. The workers' session fixture then only loads them from the cache, instead
of every worker compiling the same loops at the same time.

The cache is the one `wmrlab.core.specialise.kernel_directory` names (`.ci/run` sets `WMRLAB_KERNEL_DIR` and
`NUMBA_CACHE_DIR` to a directory of the run's own); tests that need a cold cache set their own empty ones.
"""

from __future__ import annotations

import subprocess
import sys
import time

_WARM = "import sys; from wmrlab.core.specialise import warm_kernels; warm_kernels(tuple(sys.argv[1:]))"


def warm_in_processes(processes: int) -> tuple[float, list[str]]:
    """Warm every registered controller's loops in up to `processes` parallel processes.

    Parameters
    ----------
    processes : int
        How many processes share the controllers out (at least one).

    Returns
    -------
    tuple of (float, list of str)
        The wall time in seconds, and one line for each process that failed (its controllers and exit status);
        the tests that simulate those controllers then show why.
    """
    from wmrlab.core import controllers

    # compiled loops dealt out evenly first (they are the cost), laws that run in Python last
    names = sorted(controllers.names(), key=lambda name: not controllers.get(name).compiled)
    shares = [names[i::processes] for i in range(max(1, min(processes, len(names))))]
    start = time.monotonic()
    children = [subprocess.Popen([sys.executable, "-c", _WARM, *share]) for share in shares]
    failures = [f"warming the loops of {', '.join(share)} exited with {child.wait()}"
                for share, child in zip(shares, children) if child.wait() != 0]
    return time.monotonic() - start, failures
