"""Mistakes mypy must catch (make test expects exactly the errors marked E:)."""

import numpy as np

import trampedach

x: float = trampedach.alpha(np.ones(3), 4.4)  # E: arrays in give an array out
trampedach.hopf_q(5772.0, 4.438, 0.5, derivatives=3)  # E: derivatives is 0, 1 or 2
trampedach.Grid(triangulation=1)  # E: a name is a str
trampedach.atmosphere(5772.0, 4.438, 1.0, kappa=0.3)  # E: kappa is a callable
trampedach.atmosphere(5772.0, 4.438, 1.0, lambda lnp, lnt: 0.3)  # E: kappa alone needs partials=False
