"""Overrides of a deal.II parameter file, applied by the program's own
reader of parameter-file text (include/permeate/simulator/prm_text.h, as the
small tool build/permeate-prm; no second reader here): permeate refuses an
entry set twice, so an override of an entry the base file already sets
replaces that line in place; the other overrides are appended in their
subsections.

The tool is found as $PERMEATE_PRM, else next to $PERMEATE (the tests) or
$PERMEATE_BINARY (the scripts), else in build/ of this checkout."""
import os
import subprocess


def _tool():
    if os.environ.get("PERMEATE_PRM"):
        return os.environ["PERMEATE_PRM"]
    for var in ("PERMEATE", "PERMEATE_BINARY"):
        if os.environ.get(var):
            candidate = os.path.join(os.path.dirname(os.environ[var]),
                                     "permeate-prm")
            if os.path.exists(candidate):
                return candidate
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    candidate = os.path.join(root, "build", "permeate-prm")
    if not os.path.exists(candidate):
        raise RuntimeError("permeate-prm not found (build it: cmake --build "
                           "build --target permeate-prm, or set PERMEATE_PRM)")
    return candidate


def _run(args, text):
    p = subprocess.run([_tool()] + args, input=text, capture_output=True,
                       text=True)
    if p.returncode != 0:
        raise RuntimeError("permeate-prm %s failed: %s"
                           % (args[0], p.stderr.strip()))
    return p.stdout


def read_entries(text):
    """The entries TEXT sets, as 'Subsection/.../Entry' -> value text."""
    entries = {}
    for line in _run(["entries", "-"], text).splitlines():
        key, value = line.split("\t", 1)
        entries[key] = value
    return entries


def apply_overrides(text, overrides):
    """TEXT with each 'Subsection/.../Entry' (or 'Entry') of OVERRIDES set
    (a value None removes the line: the default holds)."""
    args = [key if value is None else "%s=%s" % (key, value)
            for key, value in overrides.items()]
    return _run(["override", "-"] + args, text)
