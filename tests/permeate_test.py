"""Helpers for permeate's scene tests: run the program on a .prm file (with
overrides), read its CSV output, and check values with stated tolerances.

A check prints what it compared; a failed check makes the test exit 1."""
import csv
import math
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts"))
from prm_overrides import apply_overrides  # noqa: E402

PERMEATE = os.environ.get("PERMEATE")
MPIEXEC = os.environ.get("PERMEATE_MPIEXEC", "mpirun")
failures = []


def scene(base, overrides, name):
    """Write NAME.prm: the lines of BASE (a path, or None) with OVERRIDES
    set (in place where BASE sets the entry, else appended: permeate
    refuses an entry set twice). OVERRIDES maps
    'Subsection/Entry' (or 'Entry' at top level) to a value. Returns the
    path; the run's output directory is NAME/."""
    text = open(base).read() if base else ""
    over = dict(overrides)
    over.setdefault("Simulation control/Output directory", name)
    over.setdefault("Simulation control/Progress", "off")
    path = name + ".prm"
    with open(path, "w") as f:
        f.write(apply_overrides(text, over))
    if os.path.isdir(name):
        shutil.rmtree(name)
    return path


def run(prm, ranks=1, expect_success=True):
    cmd = [PERMEATE, prm]
    if ranks > 1:
        cmd = [MPIEXEC, "-np", str(ranks)] + cmd
    p = subprocess.run(cmd, capture_output=True, text=True)
    sys.stdout.write(p.stdout)
    sys.stdout.write(p.stderr)
    if expect_success and p.returncode != 0:
        print(f"FAIL: {' '.join(cmd)} exited with {p.returncode}")
        sys.exit(1)
    return p


def read_csv(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return [{k: float(v) for k, v in r.items()} for r in rows]


def check(name, value, reference, rel=None, abs_tol=None):
    err = abs(value - reference)
    relerr = err / abs(reference) if reference != 0 else float("inf")
    ok = math.isfinite(value) and (
        (rel is not None and relerr <= rel) or (abs_tol is not None and err <= abs_tol))
    tol = f"rel {rel:g}" if rel is not None else f"abs {abs_tol:g}"
    print(f"{'ok  ' if ok else 'FAIL'} {name}: {value:.10g} vs {reference:.10g} "
          f"(rel. error {relerr:.3g}, tolerance {tol})")
    if not ok:
        failures.append(name)


def check_true(name, condition, detail=""):
    print(f"{'ok  ' if condition else 'FAIL'} {name} {detail}")
    if not condition:
        failures.append(name)


def check_known_defect(name, condition, reason, detail=""):
    """A check that does not hold yet (a known defect, stated in REASON):
    printed as `xfail' with the reason while it fails. When it holds the test
    fails (`XPASS'), so that the defect is not silently gone: the test and
    its note are then updated to make it an ordinary check."""
    if condition:
        print(f"XPASS {name} {detail}: the known defect ({reason}) is gone; "
              "make this an ordinary check")
        failures.append(name + " (unexpected pass)")
    else:
        print(f"xfail {name} {detail}: known defect: {reason}")


def check_reference(path, values, rel):
    """Compare VALUES (name -> number) with the stored reference output at
    PATH (lines `name value`), each to the relative tolerance REL (a number
    or a dict name -> number). With PERMEATE_WRITE_REFERENCE=1 in the
    environment the file is (re)written instead, and the test fails so that
    a rewritten reference is never mistaken for a passed comparison."""
    if os.environ.get("PERMEATE_WRITE_REFERENCE") == "1":
        with open(path, "w") as f:
            f.write("# stored reference output of a permeate test; regenerate with\n"
                    "# PERMEATE_WRITE_REFERENCE=1 ctest -R <test>, then review the diff\n")
            for k, v in values.items():
                f.write(f"{k} {v:.10g}\n")
        print(f"FAIL reference written to {path}: rerun without PERMEATE_WRITE_REFERENCE")
        failures.append("reference rewritten")
        return
    stored = {}
    with open(path) as f:
        for line in f:
            if line.strip() and not line.startswith("#"):
                k, v = line.split()
                stored[k] = float(v)
    check_true(f"reference {os.path.basename(path)} has the same quantities",
               set(stored) == set(values), f"({sorted(set(stored) ^ set(values))})")
    for k, v in values.items():
        if k in stored:
            tol = rel[k] if isinstance(rel, dict) else rel
            check(f"{k} against the stored reference", v, stored[k], rel=tol,
                  abs_tol=1e-12 if stored[k] == 0 else None)


def read_vtu(path):
    """A VTU file (deal.II's fields or particles) read with meshio (the
    Debian package python3-meshio): .points and .point_data[name]."""
    import meshio
    return meshio.read(path)


def read_pvtu(path):
    """All pieces of a PVTU record, concatenated: (points, {name: values})
    as numpy arrays (meshio reads the pieces; it has no PVTU reader)."""
    import re
    import numpy as np
    base = os.path.dirname(path)
    pieces = [read_vtu(os.path.join(base, n))
              for n in re.findall(r'Source="([^"]+)"', open(path).read())]
    points = np.concatenate([m.points for m in pieces])
    data = {k: np.concatenate([m.point_data[k] for m in pieces])
            for k in pieces[0].point_data}
    return points, data


def prm_entries(text):
    """The entries a deal.II parameter file TEXT sets (read by the
    program's own reader through scripts/prm_overrides.py: comments after
    `#' dropped, continuation lines joined, names with their whitespace
    collapsed), as 'Subsection/.../Entry' -> value text."""
    from prm_overrides import read_entries
    return read_entries(text)


def read_csv_text(path):
    """A CSV file as (header, rows), the fields as text (read_csv converts
    them to numbers and fails on the first that is not one)."""
    with open(path) as f:
        rows = list(csv.reader(f))
    return (rows[0] if rows else []), rows[1:]


def finish():
    if failures:
        print(f"{len(failures)} check(s) failed: {', '.join(failures)}")
        sys.exit(1)
    print("all checks passed")
