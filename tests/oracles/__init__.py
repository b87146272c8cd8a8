"""Independent references the tests (and scripts/bench_oracles.py) check the shipped core against: scipy
`solve_ivp` twins of the closed loop, and the monolithic RK4 kernel the per-controller loops replaced. Not part
of the wheel."""
