"""Checks shared by the hard-case tests (tests/hard/, `ctest -L hard`):
finite output, the gaps between particles and walls against the overlap
bound of the DEM contact model, and the kinetic energy against the power
the inflow can supply. Every bound is derived in its function's text and
printed with the measured value."""
import math
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from permeate_test import check_true, read_csv  # noqa: E402

# The paper's particle material (Table 1; the DEM's
# defaults): E = 3.83 GPa, nu = 0.34. The linear contact's normal stiffness
# per unit depth (doc/dem.md, eq 17): K_n = 2 E / (3 (1 - nu^2)).
YOUNG = 3.83e9
POISSON = 0.34
K_N = 2 * YOUNG / (3 * (1 - POISSON**2))  # 2.887e9 N/m^2
FLUID_DENSITY = 1000.0


class Pore:
    """The membrane-pore scene's solid (doc/dem.md, "Walls"): lateral walls
    y = 0 and y = H (slip sides are walls for the particles), and the
    blocks of the membrane around its pores, [x0, x1] x [0, y0] and
    [x0, x1] x [y1, H] for one pore (width, centre) or, with PORES, a list
    of (y0, y1) lowest first, the blocks below, between and above them."""

    def __init__(self, length=21e-6, height=6e-6, position=10.5e-6, thickness=10e-6,
                 width=2e-6, centre=3e-6, pores=None):
        self.length, self.height = length, height
        self.x0, self.x1 = position - thickness / 2, position + thickness / 2
        self.pores = pores or [(centre - width / 2, centre + width / 2)]
        self.y0, self.y1 = self.pores[0]
        edges = [0.0] + [y for pore in self.pores for y in pore] + [height]
        self.blocks = [(edges[2 * k], edges[2 * k + 1]) for k in range(len(self.pores) + 1)]

    @staticmethod
    def _box_distance(x, y, xa, xb, ya, yb):
        """Signed distance of (x, y) to the box [xa, xb] x [ya, yb]:
        negative inside (minus the depth below the nearest face)."""
        dx = max(xa - x, 0.0, x - xb)
        dy = max(ya - y, 0.0, y - yb)
        if dx > 0 or dy > 0:
            return math.hypot(dx, dy)
        return -min(x - xa, xb - x, y - ya, yb - y)

    def wall_gap(self, x, y, r):
        """Smallest surface gap of a disk (centre x, y, radius r) to any
        wall or membrane block; negative: overlap."""
        return min([y - r, self.height - y - r]
                   + [self._box_distance(x, y, self.x0, self.x1, a, b) - r
                      for a, b in self.blocks])


def radius_of(row, radius):
    """A particle's radius: from its diameter `d' in particles.csv, else
    RADIUS (the scene's)."""
    return row["d"] / 2 if "d" in row else radius


def all_finite(path):
    """Whether every number of the CSV file at PATH is finite (no NaN or
    Inf); also False for a missing or empty file."""
    if not os.path.exists(path):
        return False, "missing"
    rows = read_csv(path)
    bad = [(i, k) for i, r in enumerate(rows) for k, v in r.items() if not math.isfinite(v)]
    return (len(rows) > 0 and not bad), f"({len(rows)} rows, {len(bad)} non-finite values)"


def check_finite(out):
    """No NaN/Inf in OUT/time_series.csv and (if written) OUT/particles.csv."""
    for f in ("time_series.csv", "particles.csv"):
        path = os.path.join(out, f)
        if f == "particles.csv" and not os.path.exists(path):
            continue
        ok, detail = all_finite(path)
        check_true(f"{out}/{f}: every value finite", ok, detail)


def by_time(rows):
    """particles.csv rows grouped by time: [(t, [rows])] in time order."""
    groups = {}
    for r in rows:
        groups.setdefault(r["time"], []).append(r)
    return sorted(groups.items())


def min_gaps(particle_rows, pore, radius):
    """The smallest particle-particle and particle-wall surface gaps over
    all rows of particles.csv (the ends of the fluid steps), with the time
    of each."""
    pair, wall = (math.inf, None), (math.inf, None)
    for t, ps in by_time(particle_rows):
        for i, a in enumerate(ps):
            ra = radius_of(a, radius)
            g = pore.wall_gap(a["x"], a["y"], ra)
            if g < wall[0]:
                wall = (g, t)
            for b in ps[i + 1:]:
                g = math.hypot(a["x"] - b["x"], a["y"] - b["y"]) - ra - radius_of(b, radius)
                if g < pair[0]:
                    pair = (g, t)
    return pair, wall


def summary_max_overlap(out):
    """The DEM's largest overlap over every sub-step of the run, as a
    fraction of the radius (run_summary.txt, `DEM max overlap')."""
    text = open(os.path.join(out, "run_summary.txt")).read()
    m = re.search(r"DEM max overlap: (\S+) of the radius", text)
    return float(m.group(1)) if m else math.nan


def overlap_bound(particle_rows, radius, density):
    """The overlap the linear spring-dashpot contact (doc/dem.md) allows,
    from the run's own speeds and forces:

        delta_max <= sqrt(2) v_max sqrt(m / K_n) + 2 F_max / K_n.

    Why: a contact that starts at relative normal speed v_n is an
    oscillator of stiffness K_n and reduced mass m*: its undamped peak
    overlap is v_n sqrt(m*/K_n), and the dashpot (zeta = 1) only lowers it.
    Against a wall or a held particle m* = m and v_n <= v_max; between two
    free particles m* = m/2 and v_n <= 2 v_max, i.e. sqrt(2) v_max
    sqrt(m/K_n): the first term bounds both. A load F pressing the contact
    (hydrodynamic, van der Waals, double layer) adds its static overlap
    F/K_n, at most twice that when it is applied suddenly (the overshoot of
    an undamped oscillator). m = rho_p pi r^2 per unit depth; v_max, F_max
    the largest particle speed and non-contact force in particles.csv
    (with particles of several sizes, m of the largest: the bound holds for
    each). Returns (bound [m], v_max, F_max)."""
    m = density * math.pi * max(radius_of(r, radius) for r in particle_rows)**2
    v_max = max(math.hypot(r["vx"], r["vy"]) for r in particle_rows)
    f_max = 0.0
    for r in particle_rows:
        f = math.hypot(r["fh_x"], r["fh_y"])
        for model in ("van_der_Waals", "double_layer"):
            if f"f_{model}_x" in r:
                f += math.hypot(r[f"f_{model}_x"], r[f"f_{model}_y"])
        f_max = max(f_max, f)
    return math.sqrt(2) * v_max * math.sqrt(m / K_N) + 2 * f_max / K_N, v_max, f_max


def check_overlaps(out, pore, radius, density, stopped=False):
    """Checks the DEM's largest overlap of the run (every sub-step; not
    for a run that STOPPED, whose summary has only the reason) and the
    gaps at the ends of the fluid steps against overlap_bound(), and the
    bound itself against 1% of the radius (the linear contact law is a
    small-overlap model). Returns the measured values."""
    rows = read_csv(os.path.join(out, "particles.csv"))
    bound, v_max, f_max = overlap_bound(rows, radius, density)
    # The DEM reports its overlap as a fraction of the smaller radius of
    # each contact: with particles of several sizes, that fraction of the
    # largest radius bounds the overlap in metres, and the small-overlap
    # check is made against the smallest radius.
    r_max = max(radius_of(r, radius) for r in rows)
    radius = min(radius_of(r, radius) for r in rows)
    dem = summary_max_overlap(out) * r_max
    (pair, tp), (wall, tw) = min_gaps(rows, pore, radius)
    print(f"     {out}: v_max {v_max:.4g} m/s, F_max {f_max:.4g} N/m -> overlap bound "
          f"{bound:.4g} m ({bound / radius:.3g} r)")
    if stopped:
        print(f"     {out}: the run stopped: run_summary.txt has no DEM max overlap; "
              "the gaps at the step ends are checked")
    else:
        check_true(f"{out}: DEM max overlap (all sub-steps) below the bound", dem <= bound,
                   f"({dem:.4g} m = {dem / radius:.3g} r <= {bound:.4g} m)")
    check_true(f"{out}: particle-particle gap at step ends above -bound",
               pair == math.inf or pair >= -bound, f"(min {pair:.4g} m at t = {tp})")
    check_true(f"{out}: particle-wall gap at step ends above -bound", wall >= -bound,
               f"(min {wall:.4g} m at t = {tw})")
    check_true(f"{out}: the bound is a small overlap (< 1% of r)", bound < 0.01 * radius,
               f"({bound / radius:.3g} r)")
    return {"dem_max_overlap": dem, "min_pair_gap": pair, "min_wall_gap": wall,
            "overlap_bound": bound}


def check_energy(out, velocity, height, skip=0, pressure_driven=False):
    """Kinetic energy (fluid + particles, time_series.csv with
    `Output/Energy diagnostics') against the power the inflow supplies.

    Why: walls do no work, the outlet (do-nothing with backflow
    stabilisation, source/fluid/assembly.cc) only lets energy out,
    viscosity and the DEM dashpots only dissipate (the DLVO potential at
    contact is ~1e-14 J/m per particle, negligible); the inflow supplies
    the pressure work Q dp_total and the kinetic energy flux rho U^2 Q / 2
    (Q = U H, uniform inflow). So over each time step

        K(t_{n+1}) - K(t_n) <= 2 dt max(P_n, P_{n+1}),
        P = Q |dp_total| + rho U^2 Q / 2,

    with a factor 2 for the time discretisation and for taking the
    inlet's pressure work as Q times the mean inlet-minus-outlet pressure.
    A blow-up grows K by orders of magnitude per step. The first SKIP
    steps are left out (an impulsive start from rest injects the energy of
    the boundary data's jump in one step). PRESSURE_DRIVEN (Inflow/Driving
    = pressure): Q is the flux of each row (time_series.csv `flux', the
    flux through the pore inlet planes, equal to the inflow's at steady
    state) and U = Q / H, instead of VELOCITY. Returns the largest ratio of
    the increase to its bound."""
    ts = read_csv(os.path.join(out, "time_series.csv"))

    def power(r):
        q = abs(r["flux"]) if pressure_driven else velocity * height
        u = q / height
        return q * abs(r["dp_total"]) + 0.5 * FLUID_DENSITY * u**2 * q

    worst, at = -math.inf, None
    for a, b in list(zip(ts, ts[1:]))[skip:]:
        k0 = a["kinetic_energy"] + a.get("particle_kinetic_energy", 0.0)
        k1 = b["kinetic_energy"] + b.get("particle_kinetic_energy", 0.0)
        p = max(power(r) for r in (a, b))
        ratio = (k1 - k0) / (2 * (b["time"] - a["time"]) * p)
        if ratio > worst:
            worst, at = ratio, b["time"]
    check_true(f"{out}: kinetic energy grows no faster than the inflow's power",
               worst <= 1.0, f"(largest increase / bound {worst:.3g} at t = {at})")
    k = [r["kinetic_energy"] + r.get("particle_kinetic_energy", 0.0) for r in ts]
    print(f"     {out}: kinetic energy {k[0]:.4g} .. {max(k):.4g} J/m (final {k[-1]:.4g})")
    return worst
