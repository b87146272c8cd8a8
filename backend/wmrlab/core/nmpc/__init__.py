"""Nonlinear model predictive control on the controller's nominal model, solved with CasADi (an optional
dependency: `pip install 'wmrlab[nmpc]'`). `settings` holds its tunable settings, `model` the prediction model
and its limits as CasADi expressions, `solver` the problem built once per run and solved with warm start at
each control instant; `wmrlab.core.controllers.nmpc` registers it as `controller = "nmpc"`."""
