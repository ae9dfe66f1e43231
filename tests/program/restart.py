"""Checkpoint and restart (Simulation control/Checkpoint interval, Resume;
doc/reliability.md).

Two short unsteady scenes on the coarse single-particle mesh: one particle
(DEM with contact and DLVO, the coupled solve), and a moving refinement band
with the feed on (the mesh changes with the particles, the feed draws random
positions), and the first with adaptive time steps. Each is run
uninterrupted with checkpoints, and again killed
with SIGKILL at a step drawn from a seeded generator (so the test is the
same every time) and resumed with `Resume = true`.

Checked, at one rank: the resumed run's time_series.csv and particles.csv
are byte for byte those of the uninterrupted run, and the final state
checksum (solution and particles, run_summary.txt) is equal; only the
newest two checkpoints are kept; a run with checkpoints agrees with one
without to 1e-9. Refused with the entry named (exit 2): Resume without a
checkpoint, Resume of a different scene, a damaged checkpoint. An
unfinished checkpoint directory (.partial) is ignored.

At two ranks: with the default direct solver (MUMPS on the first rank,
`Direct solver processes = first`) and with the serial KLU (on a coarser
mesh) killed and resumed at two ranks is bit for bit the uninterrupted
run; with MUMPS distributed over both ranks
(`all`, on a coarser mesh) killed and resumed at two ranks agrees with the
uninterrupted run to solver tolerance (not bit for bit: two uninterrupted
runs with `all` already differ in the last digits, doc/reliability.md); a
two-rank checkpoint resumed at one rank agrees with the one-rank run to
solver tolerance."""
import glob
import os
import random
import shutil
import signal
import subprocess
import sys
import time

sys.path.insert(0, sys.argv[1])
from permeate_test import *

base = sys.argv[2] + "/parameters/single-particle.prm"
dt = 1.88e-8
interval = 5
scenes = {
    "particle": ({"Time stepping/End time": 24 * dt, "Output/Field interval": 8,
                  "Simulation control/Checkpoint interval": interval}, 24),
    "feed_band": ({"Time stepping/End time": 40 * dt, "Output/Field interval": 10,
                   "Simulation control/Checkpoint interval": interval,
                   "Particles/Initial particles": "3.5e-6, 3.2e-6, 1.0, 0",
                   "Mesh/Particle refinements": 1,
                   "Mesh/Particle refinement region": "moving band",
                   "Mesh/Particle refinement margin": 0.3e-6,
                   "Particles/Feed/Enabled": "true",
                   "Particles/Feed/Volume fraction": 0.45}, 40),
    # Adaptive steps (Time stepping/Tolerance): the clock's step history,
    # the controller's state and the BDF2 history interpolated after each
    # change of the step are in the checkpoint. Its number of steps is read
    # from the uninterrupted run.
    "adaptive": ({"Time stepping/End time": 36 * dt, "Output/Field interval": 8,
                  "Time stepping/Tolerance": 1e-3,
                  "Simulation control/Checkpoint interval": interval}, None),
}
rng = random.Random(20261217)


def command(prm, ranks):
    cmd = [PERMEATE, prm]
    return [MPIEXEC, "-np", str(ranks)] + cmd if ranks > 1 else cmd


def run_killed(prm, out, kill_step, ranks):
    """Run PRM and kill it (SIGKILL, the whole process group) once
    time_series.csv holds the row of KILL_STEP."""
    p = subprocess.Popen(command(prm, ranks), stdout=subprocess.DEVNULL,
                         stderr=subprocess.DEVNULL, start_new_session=True)
    series = out + "/time_series.csv"
    while p.poll() is None:
        if os.path.exists(series) and sum(1 for _ in open(series)) >= kill_step + 2:
            os.killpg(p.pid, signal.SIGKILL)
            break
        time.sleep(0.01)
    p.wait()
    check_true(f"{out}: the run was killed before its end", p.returncode != 0,
               f"(exit {p.returncode})")


def resume_scene(over, out):
    """A scene that resumes the run in OUT/ (scene() would remove OUT)."""
    prm = scene(base, {**over, "Simulation control/Resume": "true"}, out + "_resume")
    text = open(prm).read().replace(out + "_resume", out)
    with open(prm, "w") as f:
        f.write(text)
    return prm


def checksum(out):
    return open(out + "/run_summary.txt").read().split("state checksum:")[1].split()[0]


def same_file(a, b):
    return open(a, "rb").read() == open(b, "rb").read()


def close_series(name, a, b, rel):
    """The largest relative difference of two CSV files' columns, each
    against the column's largest magnitude."""
    ra, rb = read_csv(a), read_csv(b)
    check_true(f"{name}: same number of rows", len(ra) == len(rb), f"({len(ra)} vs {len(rb)})")
    worst, where = 0.0, ""
    for col in ra[0]:
        scale = max(abs(r[col]) for r in ra) or 1.0
        for x, y in zip(ra, rb):
            d = abs(x[col] - y[col]) / scale
            if d > worst:
                worst, where = d, col
    check_true(f"{name}: agree to {rel:g} of each column's scale", worst <= rel,
               f"(largest difference {worst:.3g}, in {where})")


def n_steps_of(out):
    line = open(out + "/run_summary.txt").read().split("time steps:")[1]
    return int(line.split()[0])


for name, (over, n_steps) in scenes.items():
    a = scene(base, over, name + "_whole")
    run(a)
    if n_steps is None:
        n_steps = n_steps_of(name + "_whole")
        summary = open(name + "_whole/run_summary.txt").read()
        print(f"{name}:", summary.split("time steps:")[1].split("\n")[0].strip())
        check_true(f"{name}: the steps vary", "adaptive" in summary
                   and summary.split("step ")[1].split(" ..")[0]
                   != summary.split(".. ")[1].split(" s")[0])
    kill_step = rng.randint(interval + 2, n_steps - 2)
    b_out = name + "_killed"
    b = scene(base, over, b_out)
    run_killed(b, b_out, kill_step, 1)
    kept = sorted(os.path.basename(d) for d in glob.glob(b_out + "/checkpoint-*"))
    print(f"{name}: killed after step {kill_step}; checkpoints left: {kept}")
    check_true(f"{name}: a checkpoint to resume from", any(k.endswith(tuple("0123456789")) for k in kept))
    # A checkpoint being written when the run died is not used.
    os.makedirs(b_out + "/checkpoint-99999999.partial", exist_ok=True)
    p = run(resume_scene(over, b_out))
    check_true(f"{name}: resumed from the newest complete checkpoint",
               "resumed from" in p.stdout and ".partial" not in p.stdout.split("resumed from")[1].split("\n")[0])
    for f in ["time_series.csv", "particles.csv"]:
        check_true(f"{name}: {f} of the resumed run is byte for byte the uninterrupted one",
                   same_file(f"{name}_whole/{f}", f"{b_out}/{f}"))
    check_true(f"{name}: final state checksum equal", checksum(name + "_whole") == checksum(b_out),
               f"({checksum(name + '_whole')} vs {checksum(b_out)})")
    final = sorted(os.path.basename(d) for d in glob.glob(b_out + "/checkpoint-*[0-9]"))
    check_true(f"{name}: the newest two checkpoints are kept", len(final) == 2
               and final[-1] == f"checkpoint-{(n_steps // interval) * interval:08d}", f"({final})")

# The particles for ParaView (particles.pvd + particles_NNNN.vtu, written
# with the fields: steps 0, 8, 16, 24), continued by the resumed run.
pvd = lambda out: [l for l in open(out + "/particles.pvd") if "DataSet" in l]
check_true("particles.pvd has the 4 field times", len(pvd("particle_whole")) == 4,
           f"({len(pvd('particle_whole'))})")
check_true("particles.pvd of the resumed run lists the same files",
           pvd("particle_whole") == pvd("particle_killed"))
last = read_csv("particle_whole/particles.csv")[-1]
particles = read_vtu("particle_whole/particles_0003.vtu")
check("particle VTU at the end: x [m] (float32)", particles.points[0][0], last["x"], rel=1e-6)
check("particle VTU at the end: y [m] (float32)", particles.points[0][1], last["y"], rel=1e-6)
check("particle VTU: diameter [m]", particles.point_data["diameter"][0], 1e-6, rel=1e-6)
check("particle VTU: velocity x [m/s]", particles.point_data["velocity"][0][0], last["vx"],
      rel=1e-6)

# Checkpoints do not change the result beyond the solver tolerance.
over, n_steps = scenes["particle"]
plain = scene(base, {k: v for k, v in over.items() if "Checkpoint" not in k}, "particle_plain")
run(plain)
close_series("with against without checkpoints", "particle_plain/time_series.csv",
             "particle_whole/time_series.csv", 1e-9)

# Refused before any work, naming the entry.
def refused(name, prm, why):
    p = run(prm, expect_success=False)
    check_true(name, p.returncode == 2 and "Simulation control/Resume" in p.stderr
               and why in p.stderr, f"(exit {p.returncode})")

refused("Resume without a checkpoint",
        scene(base, {**over, "Simulation control/Resume": "true"}, "no_checkpoint"),
        "no complete checkpoint")
refused("Resume of a different scene",
        resume_scene({**over, "Particles/Density": 1100}, "particle_whole"), "different scene")
damaged = "particle_damaged"
shutil.rmtree(damaged, ignore_errors=True)
shutil.copytree("particle_whole", damaged)
newest = sorted(glob.glob(damaged + "/checkpoint-*[0-9]"))[-1]
with open(newest + "/state.bin", "r+b") as f:
    f.truncate(os.path.getsize(newest + "/state.bin") // 2)
refused("Resume of a damaged checkpoint", resume_scene(over, damaged), "checkpoint")

def two_rank_kill_and_resume(over, whole, killed, kill_step):
    """The scene with OVER at two ranks: uninterrupted in WHOLE/, killed at
    KILL_STEP and resumed in KILLED/."""
    run(scene(base, over, whole), ranks=2)
    run_killed(scene(base, over, killed), killed, kill_step, 2)
    run(resume_scene(over, killed), ranks=2)


def check_bit_for_bit(label, whole, killed):
    for f in ["time_series.csv", "particles.csv"]:
        check_true(f"{label}: {f} of the resumed run is byte for byte the uninterrupted one",
                   same_file(f"{whole}/{f}", f"{killed}/{f}"))
    check_true(f"{label}: final state checksum equal", checksum(whole) == checksum(killed))


# Two ranks, the default solver: bit for bit.
k2 = "particle_killed_2"
two_rank_kill_and_resume(over, "particle_whole_2", k2, rng.randint(interval + 2, n_steps - 2))
check_bit_for_bit("2 ranks", "particle_whole_2", k2)

# The two-rank checks below run on a coarser mesh, to keep the test's time.
coarse = {"Time stepping/End time": 16 * dt, "Output/Field interval": 0,
          "Simulation control/Checkpoint interval": 4, "Mesh/Coarse cell size": 0.5e-6}

# Two ranks, bit for bit with KLU.
two_rank_kill_and_resume(dict(coarse, **{"Fluid solver/Direct solver package": "Amesos_Klu"}),
                         "klu_whole_2", "klu_killed_2", rng.randint(6, 14))
check_bit_for_bit("2 ranks, KLU", "klu_whole_2", "klu_killed_2")

# Two ranks, MUMPS distributed (all): to solver tolerance. The bound is the
# 1e-8 this test has always used for two-rank MUMPS runs (when `all` was the
# default, on the particle scene above); it is not widened. Since `first`
# became the default (2026-12-24) that scene is checked bit for bit above,
# and `all` runs here on the coarser mesh of the KLU block, to keep the
# test's time (largest difference measured there on 2026-12-24: 0).
two_rank_kill_and_resume(dict(coarse, **{"Fluid solver/Direct solver processes": "all"}),
                         "all_whole_2", "all_killed_2", rng.randint(6, 14))
close_series("2 ranks, all: killed and resumed against uninterrupted",
             "all_whole_2/time_series.csv", "all_killed_2/time_series.csv", 1e-8)
close_series("2 ranks, all: particles", "all_whole_2/particles.csv",
             "all_killed_2/particles.csv", 1e-8)
# A two-rank checkpoint resumed at one rank.
k21 = "particle_2_to_1"
shutil.rmtree(k21, ignore_errors=True)
shutil.copytree(k2, k21)
for d in sorted(glob.glob(k21 + "/checkpoint-*[0-9]"))[1:]:
    shutil.rmtree(d)  # resume from the older of the two
# (Before the checkpoint store renamed a checkpoint before removing it, a
# kill during that removal could leave an emptied checkpoint-<step>
# directory, which this glob then took for the older checkpoint; seen once
# in CI, 2026-12-23.)
p = run(resume_scene(over, k21))
check_true("a 2-rank checkpoint resumes at 1 rank", "resumed from" in p.stdout)
close_series("2-rank checkpoint resumed at 1 rank against the 1-rank run",
             "particle_whole/time_series.csv", k21 + "/time_series.csv", 1e-8)
close_series("2 -> 1 ranks, particles", "particle_whole/particles.csv", k21 + "/particles.csv", 1e-8)
finish()
