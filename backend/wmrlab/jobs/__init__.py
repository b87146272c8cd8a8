"""Jobs: registered tasks, the dispatcher that claims them, executors that run them, leases that fence them.

Importing this package is cheap; the submodules pull in what they need.
"""
