"""The overrides of a scene go through the program's own reader of
parameter-file text (include/permeate/simulator/prm_text.h, as the tool
build/permeate-prm that scripts/prm_overrides.py calls; issue 17: one
reader of .prm text). Checked on small texts whose result is written out
here in full: an override of an entry the text sets replaces its line in
place with its indentation (and drops its comment); a new entry is appended
in its subsections after `# overrides'; an entry alone removes its line;
an entry given twice takes the later value; an entry continued over
several lines (a trailing backslash) is read whole, and replaced or removed
with all its lines (the earlier Python reader of scripts/prm_overrides.py
read only its first line); a usage error exits 2."""
import os
import subprocess
import sys
sys.path.insert(0, sys.argv[1])
from permeate_test import *  # noqa: E402,F403

TOOL = os.path.join(os.path.dirname(PERMEATE), "permeate-prm")
BASE = ("# a scene\n"
        "subsection Time stepping\n"
        "  set End time  = 1e-6   # s\n"
        "  set Time step = 1e-8\n"
        "end\n"
        "subsection Body-fitted particle\n"
        "  set Positions = 1e-6, 3e-6; \\\n"
        "                  2e-6, 3e-6\n"
        "  set Motion = held\n"
        "end\n")


def tool(args, text):
    p = subprocess.run([TOOL] + args, input=text, capture_output=True, text=True)
    return p.returncode, p.stdout


rc, out = tool(["entries", "-"], BASE)
check_true("entries: exit 0", rc == 0, f"(exit {rc})")
check_true("entries: names collapsed, continuation joined",
           out == ("Time stepping/End time\t1e-6\n"
                   "Time stepping/Time step\t1e-8\n"
                   "Body-fitted particle/Positions\t1e-6, 3e-6; 2e-6, 3e-6\n"
                   "Body-fitted particle/Motion\theld\n"), repr(out))

rc, out = tool(["override", "-", "Time stepping/End time=2e-6",
                "Time stepping/Time step", "Output/Field output interval=5",
                "Body-fitted particle/Motion=free", "Body-fitted particle/Motion=prescribed"],
               BASE)
check_true("override: exit 0", rc == 0, f"(exit {rc})")
check_true("override: replaced in place, removed, appended, the later value taken",
           out == ("# a scene\n"
                   "subsection Time stepping\n"
                   "  set End time = 2e-6\n"
                   "end\n"
                   "subsection Body-fitted particle\n"
                   "  set Positions = 1e-6, 3e-6; \\\n"
                   "                  2e-6, 3e-6\n"
                   "  set Motion = prescribed\n"
                   "end\n"
                   "# overrides\n"
                   "subsection Output\n"
                   "  set Field output interval = 5\n"
                   "end\n"), repr(out))

rc, out = tool(["override", "-", "Body-fitted particle/Positions=5e-6, 3e-6"], BASE)
check_true("override: a continued entry replaced with all its lines",
           out == BASE.replace("  set Positions = 1e-6, 3e-6; \\\n"
                               "                  2e-6, 3e-6\n",
                               "  set Positions = 5e-6, 3e-6\n"), repr(out))
rc, out = tool(["override", "-", "Body-fitted particle/Positions"], BASE)
check_true("override: a continued entry removed with all its lines",
           out == BASE.replace("  set Positions = 1e-6, 3e-6; \\\n"
                               "                  2e-6, 3e-6\n", ""), repr(out))

rc, out = tool(["override", "-", "Top level entry=1"], "set A = 1")
check_true("override: a text without a final line end gets one; a top-level entry",
           out == "set A = 1\n# overrides\n  set Top level entry = 1\n", repr(out))

check_true("the scripts' helper gives the tool's result",
           apply_overrides(BASE, {"Time stepping/Time step": "2e-8"})
           == tool(["override", "-", "Time stepping/Time step=2e-8"], BASE)[1])

for args in ([], ["entries"], ["nonsense", "-"], ["entries", "/nonexistent.prm"]):
    rc, _ = tool(args, "")
    check_true(f"usage error {args}: exit 2", rc == 2, f"(exit {rc})")
finish()
