"""Two identical two-rank runs are identical to the last bit with the
default solver (`Fluid solver/Direct solver processes = first`, MUMPS on
the first rank): tests/program/determinism.prm (a particle moving for 20
steps, every solver entry at its default) run twice on 2 ranks gives
byte-identical time_series.csv and particles.csv and the same state
checksum in run_summary.txt (doc/reliability.md, "Determinism"). With
`all` (MUMPS distributed over both ranks) two runs differ in their last
digits; that is printed, not checked (whether they differ depends on the
timing of MUMPS's messages)."""
import re
import sys
sys.path.insert(0, sys.argv[1])
from permeate_test import *

base = sys.argv[1] + "/program/determinism.prm"


def checksum(name):
    text = open(name + "/run_summary.txt").read()
    return re.search(r"state checksum:\s+([0-9a-f]+)", text).group(1)


def files(name):
    return [open(f"{name}/{f}", "rb").read() for f in ("time_series.csv", "particles.csv")]


for name in ("first_a", "first_b"):
    run(scene(base, {}, name), ranks=2)
check_true("default (first): the same state checksum twice",
           checksum("first_a") == checksum("first_b"),
           f"({checksum('first_a')}, {checksum('first_b')})")
check_true("default (first): byte-identical time_series.csv and particles.csv",
           files("first_a") == files("first_b"))

for name in ("all_a", "all_b"):
    run(scene(base, {"Fluid solver/Direct solver processes": "all"}, name), ranks=2)
print(f"info: all: checksums {checksum('all_a')}, {checksum('all_b')} "
      f"({'equal' if checksum('all_a') == checksum('all_b') else 'different'}; not checked)")
finish()
