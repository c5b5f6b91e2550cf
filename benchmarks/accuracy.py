"""Work-precision study: what accuracy costs in time (``evs bench accuracy``).

Runs every engine integrator (RK4, mujoco-RK4, Euler, implicitfast) over 5 timesteps and the
lattice ODE and chain model with solve_ivp (RK45, DOP853, LSODA) over 5 tolerances on the full
6x40 sample and on the chain soliton, each timed as the median of 5 runs, against a reference
that two independent references confirm to 1e-10. Writes ``benchmarks/results/accuracy_<scene>
.json`` and ``out/work_precision_<scene>.png``.

Run: ``.venv/bin/python benchmarks/accuracy.py [--scene sample_6x40|soliton_chain]``. Expect
about 25 minutes on 2 cores (LSODA on the 1420-dof sample switches to its stiff mode and
builds finite-difference Jacobians: it alone is most of the time).
"""

import sys

from evs.analysis.cli import main

if __name__ == "__main__":
    # the committed results: evs bench itself writes only under its --out
    sys.exit(main(["bench", "accuracy", "--results", "benchmarks/results", *sys.argv[1:]]))
