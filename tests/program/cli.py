"""permeate --help and --print-parameters: exit 0; the printed parameter
file documents every entry and can be read back as a scene."""
import subprocess
import sys
sys.path.insert(0, sys.argv[1])
from permeate_test import *

h = subprocess.run([PERMEATE, "--help"], capture_output=True, text=True)
check_true("--help exits 0", h.returncode == 0)
check_true("--help shows usage", "Usage: permeate FILE.prm" in h.stdout)
p = subprocess.run([PERMEATE, "--print-parameters"], capture_output=True, text=True)
check_true("--print-parameters exits 0", p.returncode == 0)
for entry in ["set Dimension", "set Pore width", "set Kinematic viscosity",
              "set Corner probe distance", "set Convection"]:
    check_true(f"prints `{entry}'", entry in p.stdout)
sets = [l for l in p.stdout.splitlines() if l.strip().startswith("set ")]
check_true("every entry is preceded by documentation",
           p.stdout.count("# ") >= len(sets), f"({len(sets)} entries)")
# Read back: the printed defaults form a valid scene that runs.
open("printed.prm", "w").write(p.stdout.replace("set Output directory = output",
                                                "set Output directory = printed_out"))
n = subprocess.run([PERMEATE, "printed.prm"], capture_output=True, text=True,
                   timeout=300)
check_true("printed defaults run", n.returncode == 0, n.stderr[-300:])
finish()
