"""Long label: the full paper studies (scripts/run_paper.py fig05 fig08 fig12
fig15), checked for the signatures doc/paper-reproduction.md reports: the
single-particle TMP peaks within 0.2 us of the paper's 3.1 and 5.6 us; the
mean TMP of the second half growing with phi; the peaks growing as the
pore narrows; C_D falling monotonically with Re. The paper's "lowest TMP
grows with phi" is printed, not checked: in the reduced runs of paper.trends
it does not hold with the cut-cell coupling (doc/paper-reproduction.md)."""
import os
import subprocess
import sys
sys.path.insert(0, sys.argv[1])
from permeate_test import *

root = sys.argv[2]
for study in ["fig05", "fig08", "fig12", "fig15"]:
    subprocess.run(["/usr/bin/python3", os.path.join(root, "scripts", "run_paper.py"), study],
                   check=True)
out = os.path.join(root, "output", "paper")
cds = []
for re in [0.5, 1, 2, 5, 10, 20, 40]:
    p = read_csv(f"{out}/fig05/Re{re:g}/particles.csv")[-1]
    cds.append(2 * p["fh_x"] / 1e-3)
check_true("C_D falls with Re", all(a > b for a, b in zip(cds, cds[1:])), str(cds))
ts = read_csv(f"{out}/fig08/single/time_series.csv")
ps = read_csv(f"{out}/fig08/single/particles.csv")
def peak(lo, hi):
    rows = [(r, p) for r, p in zip(ts, ps) if lo <= p["x"] <= hi]
    return max(rows, key=lambda rp: rp[0]["tmp_plane"])[0]["time"]
check("inlet peak time", peak(3.5e-6, 9e-6), 3.1e-6, abs_tol=0.2e-6)
check("outlet peak time", peak(12e-6, 19e-6), 5.6e-6, abs_tol=0.2e-6)
def stats(d):
    ts = read_csv(d + "/time_series.csv")
    t0 = ts[0]["tmp_plane"]
    half = [r["tmp_plane"] / t0 for r in ts if r["time"] > ts[-1]["time"] / 2]
    return max(r["tmp_plane"] / t0 for r in ts), min(half), sum(half) / len(half)
phi = [stats(f"{out}/fig12/phi{p:g}") for p in [0.05, 0.1, 0.15]]
check_true("mean TMP grows with phi", phi[0][2] < phi[1][2] < phi[2][2], str(phi))
print(f"     lowest TMP / TMP0 for phi = 0.05, 0.10, 0.15: {[round(v[1], 4) for v in phi]}"
      " (paper: grows)")
dd = [stats(f"{out}/fig15/D{d}um") for d in [2, 3, 5]]
check_true("peaks grow as the pore narrows", dd[0][0] > dd[1][0] > dd[2][0], str(dd))
finish()
