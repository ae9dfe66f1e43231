#!/usr/bin/env python3
"""Figure of the body-fitted centre-line sweep (doc/validation.md): the rise
of dp_total, tmp_plane and tmp_corner over the particle-free values, and the
free particle's velocity, against its position.

  scripts/plot_body_fitted.py [doc/data/body_fitted_centre_line.csv] [out.png]"""
import csv
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
from script_help import answer_help  # noqa: E402

answer_help(__doc__)

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
src = sys.argv[1] if len(sys.argv) > 1 else os.path.join(root, "doc", "data",
                                                        "body_fitted_centre_line.csv")
dst = sys.argv[2] if len(sys.argv) > 2 else os.path.join(root, "doc", "figures",
                                                        "body_fitted_centre_line.png")
rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(open(src))]
ref, rows = rows[0], rows[1:]
x = [r["x"] * 1e6 for r in rows]
fig, (a, b) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
for q, label in (("tmp_plane_rise", "tmp_plane"), ("tmp_corner_rise", "tmp_corner"),
                 ("dp_total_rise", "dp_total")):
    a.plot(x, [r[q] / 1e3 for r in rows], "o-", ms=3, label=label)
a.set_ylabel("rise over particle-free [kPa]")
a.set_title(f"free disk d = 1 um on the centre line (particle-free tmp_plane "
            f"{ref['tmp_plane'] / 1e3:.1f} kPa)", fontsize=9)
a.legend(fontsize=8)
b.plot(x, [r["vx"] for r in rows], "o-", ms=3)
b.set_ylabel("particle velocity V_x [m/s]")
b.set_xlabel("particle centre x [um]")
for ax in (a, b):
    for xm in (5.5, 15.5):
        ax.axvline(xm, color="grey", lw=0.5)
    ax.grid(alpha=0.3)
fig.tight_layout()
fig.savefig(dst, dpi=110)
print("wrote", dst)
