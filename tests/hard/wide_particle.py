"""Hard case: a particle as wide as the pore within 1% (fig08 scene: D = 2
um, Re = 1, the uniform 0.25 um mesh, the paper's time step, all DEM
forces), on the centre line.

1. d = 0.99 D = 1.98 um (d/h = 8) starts at x = 4.4 um at 2 m/s, 0.11 um
   before the membrane face, and is followed into the middle of the pore.
   The gaps to the pore walls are 10 nm = h/25: the cut-cell mesh does not
   resolve them. Checked:
   * exit 0, every value finite; overlaps below the contact model's bound
     (hard_checks.overlap_bound; no contact happens: measured 0);
   * it stays centred within a quarter of the gap, 2.5 nm (measured
     2.5e-11 m), so it never touches a wall;
   * the volume flux through the pore inlet plane (fluid + particle)
     stays within 1% of the inflow Q while it crosses the plane (measured
     0.59%);
   * in the middle of the pore (10 < x < 11 um) its velocity is within 5%
     of the force-free velocity of the body-fitted disk (run mode
     `body-fitted particle', Stokes, the 10 nm gaps resolved by cells of a
     quarter of the gap; 3.020 m/s, about the piston velocity Q/D = 3
     m/s). Measured up to +4.1%: the unresolved gaps; the bound holds
     today's number so that a regression is seen, it is not an accuracy
     claim. The rise of dp_total it causes (against the particle-free
     steady flow on the same mesh) is printed, not checked: about -30%
     against the body-fitted rise, for the same reason (doc/reliability.md,
     "Hard cases").
   * the kinetic energy never grows faster than the inflow supplies it.
2. d = 1.01 D = 2.02 um from x = 3.5 um: it cannot pass. The run must stop
   (exit 1) when it rests on both pore corners, with the message that the
   particle seals the pore naming `Geometry/Membrane/Pore width'; every row
   written before is finite, the particle never passes the corners' plane
   (x < 5.5 um) and never overlaps a wall beyond the contact bound."""
import math
import os
import subprocess
import sys
sys.path.insert(0, sys.argv[1])
from permeate_test import *  # noqa: E402,F403
sys.path.insert(0, os.path.join(sys.argv[1], "hard"))
from hard_checks import Pore, check_energy, check_finite, check_overlaps  # noqa: E402

project = sys.argv[2]
fig08 = os.path.join(project, "parameters", "paper", "fig08-single-particle.prm")
pore = Pore()
Q = 1.0 * 6e-6

# 1. d = 0.99 D.
d = 1.98e-6
out = "narrow_gap"
run(scene(fig08, {"Particles/Diameter": d, "Particles/Initial particles": "4.4e-6, 3e-6, 2, 0",
                  "Time stepping/End time": 120 * 1.88e-8, "Output/Field format": "none",
                  "Output/Energy diagnostics": "true"}, out))
check_finite(out)
check_overlaps(out, pore, d / 2, 1050)
ts = read_csv(out + "/time_series.csv")
ps = read_csv(out + "/particles.csv")
dy = max(abs(p["y"] - 3e-6) for p in ps)
check_true("centred within a quarter of the 10 nm gap", dy < 2.5e-9, f"(max |y - 3 um| = {dy:.3g} m)")
crossing = [r["flux"] for r, p in zip(ts, ps) if abs(p["x"] - 5.5e-6) < d / 2]
dev = max(abs(f / Q - 1) for f in crossing) if crossing else math.nan
check_true("volume flux through the pore inlet plane within 1% of Q while crossing it",
           len(crossing) > 0 and dev < 0.01, f"(max deviation {dev:.3g} over {len(crossing)} steps)")
ref = "body_fitted"
run(scene(fig08, {"Simulation control/Run mode": "body-fitted particle",
                  "Particles/Diameter": d, "Particles/Initial particles": None,
                  "Fluid solver/Convection": "off",
                  "Body-fitted particle/Positions": "10.5e-6, 3e-6",
                  "Body-fitted particle/Motion": "free",
                  "Body-fitted particle/Minimum gap": 5e-9,
                  "Output/Field format": "none"}, ref))
bf = read_csv(ref + "/body_fitted.csv")
middle = [(r, p) for r, p in zip(ts, ps) if 10e-6 < p["x"] < 11e-6]
check_true("steps in the middle of the pore", len(middle) >= 2, f"({len(middle)})")
worst = max((p["vx"] for r, p in middle), key=lambda v: abs(v - bf[-1]["vx"]), default=math.nan)
check("velocity in the middle of the pore (the step farthest from the body-fitted "
      "free disk's; unresolved gaps, see above)", worst, bf[-1]["vx"], rel=0.05)
free = "particle_free"
run(scene(fig08, {"Simulation control/Run mode": "steady", "Particles/Initial particles": None,
                  "Fluid solver/Convection": "implicit", "Output/Field format": "none"}, free))
dp0 = read_csv(free + "/time_series.csv")[-1]["dp_total"]
rise = sum(r["dp_total"] for r, p in middle) / max(1, len(middle)) - dp0
print(f"     rise of dp_total in the middle of the pore: {rise:.5g} Pa; body-fitted "
      f"{bf[-1]['dp_total_rise']:.5g} Pa ({rise / bf[-1]['dp_total_rise'] - 1:+.3f}; not checked)")
check_energy(out, 1.0, 6e-6)

# 2. d = 1.01 D: a stop naming the cause.
d = 2.02e-6
out = "sealing"
prm = scene(fig08, {"Particles/Diameter": d, "Particles/Initial particles": "3.5e-6, 3e-6, 1, 0",
                    "Time stepping/End time": 200 * 1.88e-8, "Output/Field format": "none",
                    "Output/Energy diagnostics": "true"}, out)
p = subprocess.run([PERMEATE, prm], capture_output=True, text=True, timeout=900)
msg = p.stdout + p.stderr
print(msg[-500:])
check_true("d = 1.01 D: the run stops (exit 1)", p.returncode == 1, f"(exit {p.returncode})")
check_true("d = 1.01 D: the message says the particle seals the pore and names the entry",
           "seals the pore" in msg and "`Geometry/Membrane/Pore width'" in msg)
check_finite(out)
ps = read_csv(out + "/particles.csv")
check_true("d = 1.01 D: never past the pore corners", max(p["x"] for p in ps) < 5.5e-6,
           f"(max x = {max(p['x'] for p in ps):.6g} m)")
check_overlaps(out, pore, d / 2, 1050, stopped=True)
check_energy(out, 1.0, 6e-6)
finish()
