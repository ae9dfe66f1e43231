"""Runs the input fuzz corpus (fuzz_corpus.py) and counts the outcomes:

  accepted-ok              an `accept' case ran and exited 0
  refused-with-entry       a `refuse' case exited 2 naming the entry, and
                           wrote nothing
  refused-without-entry    exited 2 without naming the entry
  refused-valid            an `accept' case was refused (exit 2)
  wrote-output             a refused case left an output directory
  crash                    a signal, another exit code, or exception text
                           (uncaught exception, deal.II assertion, TimerOutput
                           noise) in the output
  hang                     no exit within the timeout
  silent-acceptance        a `refuse' case exited 0

It passes only when every case is accepted-ok or refused-with-entry.
Usage: fuzz.py TESTS_DIR PROJECT_DIR [--quick]"""
import os
import shutil
import subprocess
import sys

sys.path.insert(0, sys.argv[1])
sys.path.insert(0, os.path.join(sys.argv[1], "program"))
from permeate_test import PERMEATE, MPIEXEC  # noqa: E402
from prm_overrides import apply_overrides  # noqa: E402
import fuzz_corpus  # noqa: E402

TIMEOUT = 60
project = sys.argv[2]
base_text = open(os.path.join(project, "parameters", "pore-flow.prm")).read()
corpus = fuzz_corpus.cases()
if "--quick" in sys.argv:
    corpus = fuzz_corpus.quick(corpus)

CRASH_TEXT = ["terminate called", "what():", "Stacktrace", "An error occurred in line",
              "Segmentation", "TimerOutput objects finalize", "Aborted", "signal"]

counts = {k: 0 for k in ["accepted-ok", "refused-with-entry", "refused-without-entry",
                         "refused-valid", "wrote-output", "crash", "hang",
                         "silent-acceptance"]}
bad = []
for i, case in enumerate(corpus):
    out = f"fz_{i}"
    if os.path.isdir(out):
        shutil.rmtree(out)
    for name, text in case["files"].items():
        with open(name, "w") as f:
            f.write(text)
    over = {**fuzz_corpus.BASE, **case["over"]}
    over.setdefault("Simulation control/Output directory", out)
    over.setdefault("Simulation control/Progress", "off")
    outdir = over["Simulation control/Output directory"]
    text = apply_overrides(base_text, over) + case["raw"]
    prm = f"fz_{i}.prm"
    with open(prm, "w") as f:
        f.write(text)
    cmd = [PERMEATE, prm]
    if case["ranks"] > 1:
        cmd = [MPIEXEC, "-np", str(case["ranks"])] + cmd
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=TIMEOUT)
        rc, msg = p.returncode, p.stdout + p.stderr
    except subprocess.TimeoutExpired as e:
        rc, msg = None, str(e)
    expect = case["expect"]
    if rc is None:
        outcome = "hang"
    elif rc not in (0, 2) or any(t in msg for t in CRASH_TEXT):
        outcome = "crash"
    elif expect == "accept":
        outcome = "accepted-ok" if rc == 0 else "refused-valid"
    elif rc == 0:
        outcome = "silent-acceptance"
    elif os.path.exists(outdir) and outdir != "fuzz_blocker/out":
        outcome = "wrote-output"
    elif case["entry"] in msg:
        outcome = "refused-with-entry"
    else:
        outcome = "refused-without-entry"
    counts[outcome] += 1
    ok = outcome in ("accepted-ok", "refused-with-entry")
    first = " ".join(msg.strip().splitlines()[-1:])[:200] if msg.strip() else ""
    print(f"{'ok  ' if ok else 'FAIL'} [{outcome}] {case['name']}"
          + ("" if ok and expect == "accept" else f"  ({first})"))
    if not ok:
        bad.append(case["name"])
    if ok and os.path.isdir(out):
        shutil.rmtree(out)

print(f"\n{len(corpus)} cases: " + ", ".join(f"{k} {v}" for k, v in counts.items()))
if bad:
    print(f"FAIL: {len(bad)} case(s): " + "; ".join(bad))
    sys.exit(1)
print("all cases accepted-ok or refused-with-entry")
