"""The steady discrete solution against the position of a held particle
(issue 20; scene tests/coupling/position_continuity.prm: the disk on the
centre line of the paper's pore, d/h = 4, steady Stokes). Solved at five
positions 1 nm apart across each of two places where the surface crosses
mesh vertices, x = 4.8155-4.8195 um and 4.9185-4.9225 um (two switches
happen at such crossings: a cell inside the disk leaves the extension
strip and becomes inactive, and a fluid cell becomes a cut cell whose
faces join the ghost penalty at full weight). A smooth response
has second differences |f(x+dx) - 2 f(x) + f(x-dx)| / f of order dx^2 f''
/ f, below 1e-6 here; a jump J shows as +J, -J.

Checked, for tmp_plane and the drag fh_x (largest relative second
difference over the window):
* with `Extension region = body` and `Ghost penalty band = 0.1` (no cell
  switches between active and inactive, face weights continuous): below
  4e-4 in both windows (measured 7.8e-5 / 1.7e-5 and 2.6e-5 / 3.9e-6 with
  scripts/study_position_continuity.py on 2026-12-24; the bound is five
  times the largest, which is a kink, not a jump);
* the default (strip, no band) as an expected failure of the same bound:
  measured 2.6e-3 / 1.4e-3 and 1.9e-3 / 8.3e-4, jumps of up to 0.26% of
  the TMP within 1 nm of travel -- each a pressure kick for a moving
  particle (doc/coupling.md);
* each of the two entries alone leaves a jump (measured, not checked here,
  with scripts/study_position_continuity.py --from 4.8155e-6 --to
  4.8195e-6 --n 4 and the same for the second window: band alone 4.4e-4 /
  1.4e-3 in the first window and 7.4e-4 / 8.5e-4 in the second, body
  alone 5.1e-3 / 1.1e-3 and 1.5e-3 / 1.5e-4);
* the two settings agree on the drag to 2e-2 (the change of the scheme is
  of the size of its d/h = 4 discretisation error; measured 6.4e-3 and
  5.7e-3)."""
import sys
sys.path.insert(0, sys.argv[1])
from permeate_test import *

base = sys.argv[1] + "/coupling/position_continuity.prm"
windows = [4.8155e-6, 4.9185e-6]


def worst_second_difference(tag, x0, over):
    values = []
    for i in range(5):
        x = x0 + i * 1e-9
        name = f"{tag}_{x0 * 1e6:.4f}_{i}"
        run(scene(base, dict(over, **{"Particles/Initial particles": f"{x!r}, 3e-6, 0, 0"}),
                  name))
        t = read_csv(name + "/time_series.csv")[-1]
        p = read_csv(name + "/particles.csv")[-1]
        values.append((t["tmp_plane"], p["fh_x"]))
    return [max(abs(values[i + 1][j] - 2 * values[i][j] + values[i - 1][j]) / abs(values[i][j])
                for i in range(1, 4)) for j in (0, 1)], values[2][1]


smooth = {"Particles/Coupling/Extension region": "body",
          "Particles/Coupling/Ghost penalty band": "0.1"}
for x0 in windows:
    (s_tmp, s_drag), drag_smooth = worst_second_difference("smooth", x0, smooth)
    (d_tmp, d_drag), drag_default = worst_second_difference("default", x0, {})
    check_true(f"x = {x0 * 1e6:.4f}-{(x0 + 4e-9) * 1e6:.4f} um, body + band: continuous",
               s_tmp < 4e-4 and s_drag < 4e-4,
               f"(second differences tmp_plane {s_tmp:.2e}, drag {s_drag:.2e}; bound 4e-4)")
    check_known_defect(f"x = {x0 * 1e6:.4f}-{(x0 + 4e-9) * 1e6:.4f} um, default: continuous",
                       d_tmp < 4e-4 and d_drag < 4e-4,
                       "cells switch between the extension strip and inactive, and faces "
                       "join the ghost penalty at full weight, as the surface crosses vertices",
                       f"(second differences tmp_plane {d_tmp:.2e}, drag {d_drag:.2e})")
    check(f"x = {(x0 + 2e-9) * 1e6:.4f} um: drag, body + band against the default",
          drag_smooth, drag_default, rel=2e-2)
finish()
