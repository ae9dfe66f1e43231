#!/usr/bin/env bash
# Coupling benchmark: wall time per fluid step of the single-particle scene
# (parameters/single-particle.prm) against the same mesh and steps without
# the particle, from the difference of a 400-step and a 100-step run (so
# that set-up and the initial steady solve cancel). Prints the figures; not a
# test. NP ranks (default 1).
set -euo pipefail
cd "$(dirname "$0")/.."
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
NP=${NP:-1}
out=$(mktemp -d)
wall() { grep '^wall time:' "$1/run_summary.txt" | awk '{print $3}'; }
for case in with without; do
  for steps in 100 400; do
    end=$(python3 -c "print($steps * 1.88e-8)")
    prm=$out/$case-$steps.prm
    cp parameters/single-particle.prm "$prm"
    cat >> "$prm" <<EOP
subsection Simulation control
  set Output directory = $out/$case-$steps
  set Progress = off
end
subsection Time stepping
  set End time = $end
end
subsection Output
  set Field format = none
  set Time series interval = 1000
end
EOP
    if [ $case = without ]; then
      printf 'subsection Particles\n  set Initial particles =\nend\n' >> "$prm"
    fi
    mpirun -np "$NP" build/permeate "$prm" > /dev/null
  done
done
python3 - "$out" <<'EOP'
import sys, re
out = sys.argv[1]
def wall(d):
    return float(re.search(r"^wall time:\s+([0-9.eE+-]+)", open(f"{out}/{d}/run_summary.txt").read(), re.M).group(1))
per = {c: (wall(f"{c}-400") - wall(f"{c}-100")) / 300 for c in ["with", "without"]}
print(f"time per fluid step without particles: {per['without']*1e3:.1f} ms")
print(f"time per fluid step with one particle: {per['with']*1e3:.1f} ms "
      f"(+{100*(per['with']/per['without']-1):.0f}%)")
print(f"single-particle passage (425 steps) estimate: {425*per['with']:.1f} s of stepping")
EOP
grep -A20 "Section" "$out/with-400/run_summary.txt" | grep -E "forcing|particle|DEM|assembly|linear"
