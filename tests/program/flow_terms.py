"""The flow solver builds only the terms a scene calls for, and the run
summary names them (issue 17: a particle-free scene constructs no immersed
term). Each scene below runs for a step or two and the `flow terms:' line
of run_summary.txt must be exactly the list expected from its entries:

* tests/fluid/constant_pressure.prm (a channel driven by an inlet pressure,
  Stokes, gradient form, direct solver): the cell terms and the inlet
  pressure; no outlet term, no backflow stabilisation (no convection), and
  none of the terms of immersed bodies;
* the same with `Inflow/Driving = flux' and implicit convection: the
  backflow term (`Fluid solver/Outlet backflow stabilization = auto': on
  unless the inflow is a shear profile) instead of the inlet pressure; with
  the stabilisation off, not that either;
* tests/postprocess/particles_in_pore.prm (a free particle in the pore
  scene, stress form): the outlet traction (the stress form's outlet
  term), the backflow stabilisation (explicit convection) and the three
  immersed terms (Nitsche surface, ghost penalty, rigid-body rows);
* the same scene without particles: the immersed terms are gone, and with
  the gradient form so is the outlet traction."""
import re
import sys
sys.path.insert(0, sys.argv[1])
from permeate_test import *  # noqa: E402,F403

tests = sys.argv[1]


def flow_terms(name):
    text = open(f"{name}/run_summary.txt").read()
    m = re.search(r"^  flow terms:\s+(.+)$", text, re.M)
    return m.group(1).strip() if m else "(no `flow terms' line)"


cells, nitsche = "Navier-Stokes cells", "Nitsche surface, ghost penalty, rigid-body rows"
cases = [
    ("pressure", tests + "/fluid/constant_pressure.prm", {},
     f"{cells}, inlet pressure"),
    ("flux", tests + "/fluid/constant_pressure.prm",
     {"Inflow/Driving": "flux", "Fluid solver/Convection": "implicit"},
     f"{cells}, outlet backflow stabilisation"),
    ("flux_no_backflow", tests + "/fluid/constant_pressure.prm",
     {"Inflow/Driving": "flux", "Fluid solver/Convection": "implicit",
      "Fluid solver/Outlet backflow stabilization": "off"},
     cells),
    ("particle", tests + "/postprocess/particles_in_pore.prm",
     {"Time stepping/End time": 2 * 3.76e-8},
     f"{cells}, outlet traction, outlet backflow stabilisation, {nitsche}"),
    ("no_particle", tests + "/postprocess/particles_in_pore.prm",
     {"Time stepping/End time": 2 * 3.76e-8, "Particles/Initial particles": "",
      "Output/Postprocessors": ""},
     f"{cells}, outlet backflow stabilisation"),
]
for name, base, overrides, expected in cases:
    run(scene(base, overrides, name))
    got = flow_terms(name)
    check_true(f"{name}: flow terms are `{expected}'", got == expected, f"(got `{got}')")
finish()
