#!/usr/bin/env bash
# Flow-solver benchmark: runs the work-precision studies (DFG 2D-1 with
# Q2/Q1 and Q3/Q2, the pore problem) on NP ranks (default 2), writes their
# convergence.csv under benchmarks/results/, and prints the figures: DOFs,
# error, wall time per level, and the cheapest level that reaches each
# accuracy target. Then draws doc/figures/*.png. Not a test: its wall times
# depend on the machine.
set -euo pipefail
cd "$(dirname "$0")/.."
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
NP=${NP:-2}
for scene in dfg-2d-1-study dfg-2d-1-q3-study pore-study; do
  echo "== $scene on $NP rank(s)"
  mpirun -np "$NP" build/permeate "benchmarks/fluid/$scene.prm" | sed -n '/^Convergence study/,$p' | grep -v '^$'
done
/usr/bin/python3 scripts/plot_validation.py
