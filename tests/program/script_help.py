"""Every command in scripts/ answers -h / --help with its usage and exit 0,
before it runs anything: a new user's first try must not start a study
(clogging_statistics.py --help used to launch 15 runs). The libraries the
scripts import (prm_overrides.py, run_summary.py, script_help.py) are not
commands. The scripts run with PERMEATE_BINARY pointing to a program that does not exist,
so a script that ran a scene instead of answering would fail, and with a
timeout of 60 s. A script that lists its options refuses any other
`--word' with exit 2, naming it (a misspelt option must not run the
defaults)."""
import glob
import os
import subprocess
import sys
sys.path.insert(0, sys.argv[1])
from permeate_test import check_true, finish  # noqa: E402

root = sys.argv[2]
libraries = {"prm_overrides.py", "run_summary.py", "script_help.py"}
env = dict(os.environ, PERMEATE_BINARY="/nonexistent/permeate",
           MPLBACKEND="Agg")
for path in sorted(glob.glob(os.path.join(root, "scripts", "*.py"))):
    name = os.path.basename(path)
    if name in libraries:
        continue
    for flag in ("--help", "-h"):
        r = subprocess.run([sys.executable, path, flag], capture_output=True,
                           text=True, timeout=60, env=env)
        words = r.stdout.split()
        check_true(f"{name} {flag}: exit 0 with its usage",
                   r.returncode == 0 and len(words) >= 10,
                   f"(exit {r.returncode}, {len(words)} words, "
                   f"stderr {r.stderr[-200:]!r})")
    if "answer_help(__doc__, [" in open(path).read():
        r = subprocess.run([sys.executable, path, "--no-such-option"],
                           capture_output=True, text=True, timeout=60, env=env)
        check_true(f"{name} --no-such-option: refused, named",
                   r.returncode == 2 and "--no-such-option" in r.stderr,
                   f"(exit {r.returncode}, stderr {r.stderr[-200:]!r})")
finish()
