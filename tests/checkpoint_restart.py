#!/usr/bin/env python3
"""Checkpoint and restart of an explicit run (issue 22, item 1).

The model: the crack-face plate of the plate-impact case made small (a
quarter of a 24 x 24 mm [0/90]s plate, 12 x 12 x 4 Q1 cells, the DE region
the central 5 x 5 mm, Hoffman plies with the seed's softening, opened crack
faces, the bilinear interlaminar law, contact of the opened faces with
Coulomb friction 0.3, a 400 N triangular patch pulse). In its 160 steps
cracks open (1 mm^2 of crack faces), the interface delaminates (1.25 mm^2
failed) and the crack faces touch and slip, so a restart must bring back the
material and face histories, the opened faces, the crack masks, the friction
anchors, the contact search and the solver's energies.

Checks, each against the uninterrupted run:
 1. same ranks (1 -> 1): checkpoint at step 80 (Output/Checkpoint interval,
    the run cut by --steps 81), resume: every column of statistics.csv the
    same as printed (10 digits), and the solver state of the step-120
    checkpoint (energies, time, step, hexadecimal floats) bit for bit;
 2. other rank counts (1 -> 2 and 2 -> 1): every column within 1e-9 of its
    largest magnitude in the run, and the step-120 energies within 1e-12
    relative (round-off of the sums on other partitions);
 3. the .pvd of the resumed run lists the same files at the same times;
    and a run refined ahead of cracks (Solver/Refinement), checkpointed
    after a refinement: within 1e-9 of each column's scale;
 3c. Checkpoint minutes = 1e-6 (shorter than a step): the last checkpoint
    is of the step before the last (none is written after the last);
 4. SIGTERM during the run: exit 0, "Received SIGTERM", a complete
    checkpoint; resuming it gives the uninterrupted rows (1e-9 as in 2:
    the stop step is not known in advance, which changes nothing);
 5. SIGKILL while checkpoints are written every step: the resume uses the
    last complete one (checkpoint or checkpoint.old) and gives the
    uninterrupted rows; a half-written checkpoint.new is ignored;
 6. static: a DCB through propagation under crack-opening path following,
    checkpointed at load step 10 and resumed: 1 -> 1 every row the same
    (each increment and Newton iteration count); 1 -> 2 against the
    uninterrupted run on 2 ranks, within the difference of the
    uninterrupted runs on 1 and 2 ranks (3e-5 of a column's scale: the
    snap-back path amplifies the round-off of other partitions);
 7. --resume of a folder without a checkpoint, or of a checkpoint whose
    input was replaced by another model: a non-zero exit and one line.
Arguments: PLYFRAC MPIEXEC WORK.
"""
import csv
import os
import shutil
import signal
import subprocess
import sys
import time

PLYFRAC, MPIEXEC, WORK = sys.argv[1:4]

PLATE = """set Dimension = 3
subsection Geometry
  set Stacking sequence = [0/90]s
  set Ply thicknesses   = 0.5
  set Cells per ply     = 1
  set Width             = 12
  set Cells along width = 12
  subsection Laminate
    set Length             = 12
    set Cells along length = 12
  end
end
subsection Materials
  subsection T300-1034C
    set Model = Hoffman
    set Softening model = seed
  end
end
subsection Finite elements
  set Degree = 1
end
subsection Discrete elements
  set Region  = box
  set Box min = 0, 0, 0
  set Box max = 5, 5, 2
  set Open faces of cracked cells = true
  subsection Interlaminar
    set Law = bilinear
  end
end
subsection Contact
  set Opened DE faces = true
  set Friction coefficient = 0.3
end
subsection Boundary conditions
  set Clamped  = 1, 3
  set Symmetry = 0:x, 2:y
end
subsection Loads
  subsection Patch load
    set Boundary id  = 5
    set Patch center = 0, 0, 2
    set Patch size   = 2, 2, 1
    set Total force  = 0, 0, -400
    set History      = triangle(2.5e-6, 5e-6)
  end
end
subsection Solver
  set Type     = explicit
  set End time = 6e-6
end
subsection Output
  set Directory         = DIRECTORY
  set Field interval    = 40
  set Progress interval = 0
  set Print timing      = false
  set Probe points      = 0, 0, 2; 0, 0, 0
  CHECKPOINT
end
"""

failures = []


def check(condition, text):
    print(("ok:   " if condition else "FAIL: ") + text)
    if not condition:
        failures.append(text)


def write_case(name, directory, checkpoint=""):
    text = PLATE.replace("DIRECTORY", directory).replace("CHECKPOINT",
                                                         checkpoint)
    with open(os.path.join(WORK, name), "w") as f:
        f.write(text)
    return name


def run(ranks, *arguments, expect=0):
    command = ([MPIEXEC, "-np", str(ranks)] if ranks > 1 else []) + [
        PLYFRAC
    ] + list(arguments)
    p = subprocess.run(command, cwd=WORK, capture_output=True, text=True)
    if expect is not None and p.returncode != expect:
        print(p.stdout)
        print(p.stderr)
        sys.exit("'%s' exited with %d, expected %d" %
                 (" ".join(arguments), p.returncode, expect))
    return p


def rows(directory):
    with open(os.path.join(WORK, directory, "statistics.csv")) as f:
        table = list(csv.reader(f))
    return table[0], table[1:]


def state(folder):
    entries = {}
    with open(os.path.join(WORK, folder, "state.txt")) as f:
        for line in f:
            if " = " in line:
                key, value = line.rstrip("\n").split(" = ", 1)
                entries[key] = value
    return entries


def hex_values(entry):
    words = entry.split()
    return [float.fromhex(w) for w in words[1:]] if len(words) > 1 else [
        float.fromhex(words[0])
    ]


def largest_difference(reference, other):
    """Largest |a - b| / (largest |a| of the column), and where."""
    header, a = reference
    header_b, b = other
    if header != header_b or len(a) != len(b):
        return float("inf"), "header or row count (%d, %d) differ" % (len(a),
                                                                       len(b))
    scale = [
        max(abs(float(r[k])) for r in a) or 1. for k in range(len(header))
    ]
    # The energy error is a small difference of large works: measured
    # against the work put in.
    if "energy_error_mJ" in header and "external_work_mJ" in header:
        scale[header.index("energy_error_mJ")] = max(
            scale[header.index("energy_error_mJ")],
            scale[header.index("external_work_mJ")])
    worst, where = 0., ""
    for i, (ra, rb) in enumerate(zip(a, b)):
        for k in range(len(header)):
            d = abs(float(ra[k]) - float(rb[k])) / scale[k]
            if d > worst:
                worst, where = d, "row %d, %s: %s against %s" % (
                    i, header[k], ra[k], rb[k])
    return worst, where


def pvd(directory):
    with open(os.path.join(WORK, directory, "solution.pvd")) as f:
        return [l.strip() for l in f if "DataSet" in l]


shutil.rmtree(WORK, ignore_errors=True)
os.makedirs(WORK)

# The uninterrupted runs; the one on 1 rank keeps a checkpoint at step 120.
run(1, write_case("full1.prm", "full1", "set Checkpoint interval = 120"))
run(2, write_case("full2.prm", "full2", "set Checkpoint interval = 120"))
full1, full2 = rows("full1"), rows("full2")
steps = len(full1[1]) - 1
print("uninterrupted: %d steps" % steps)
check(steps > 150, "the uninterrupted run has more than 150 steps (%d)" % steps)
header = full1[0]
last = dict(zip(header, full1[1][-1]))
check(
    float(last["opened_crack_area_mm2"]) > 0.
    and float(last["delaminated_area_mm2"]) > 0.
    and float(last["contact_points"]) + float(last["contact_searches"]) > 1,
    "the run opens cracks (%s mm^2), delaminates (%s mm^2) and searches "
    "contact (%s searches)" %
    (last["opened_crack_area_mm2"], last["delaminated_area_mm2"],
     last["contact_searches"]))
reference_state = state("full1/checkpoint")


def restart_case(label, ranks_before, ranks_after, reference):
    """Checkpoint at step 80 on ranks_before, resume on ranks_after."""
    directory = "restart_%s" % label
    run(ranks_before, "--steps", "81",
        write_case("%s.prm" % directory, directory,
                   "set Checkpoint interval = 40"))
    p = run(ranks_after, "--resume", directory)
    check("Resumed from the checkpoint of step 80" in p.stdout,
          "%s: resumed from step 80" % label)
    return directory, rows(directory)


# 1. Same ranks.
directory, resumed = restart_case("1to1", 1, 1, full1)
check(resumed == full1,
      "1 -> 1: every statistics.csv row as in the uninterrupted run "
      "(%d rows)" % len(resumed[1]))
# The step-120 checkpoint of the resumed run (interval 40) against the
# uninterrupted one's.
again = state(directory + "/checkpoint")
check(again["step"] == reference_state["step"] and
      all(again[k] == reference_state[k]
          for k in ("t", "dt", "energies", "max_work", "contact_counts")),
      "1 -> 1: the solver state at step %d is the same bit for bit "
      "(energies %s)" % (int(float.fromhex(again["step"])), again["energies"]))
check(pvd(directory) == pvd("full1"),
      "1 -> 1: the .pvd lists the same %d files at the same times" %
      len(pvd("full1")))

# 2. Other rank counts.
for label, before, after, reference in (("1to2", 1, 2, full2),
                                        ("2to1", 2, 1, full1)):
    directory, resumed = restart_case(label, before, after, reference)
    worst, where = largest_difference(reference, resumed)
    check(worst < 1e-9,
          "%s: every column within 1e-9 of its scale (largest %.1e, %s)" %
          (label, worst, where))
    e_a = hex_values(state(directory + "/checkpoint")["energies"])
    e_b = hex_values(reference_state["energies"])
    rel = max(abs(x - y) / max(abs(y), 1e-300) for x, y in zip(e_a, e_b)
              if y != 0.)
    check(rel < 1e-12,
          "%s: the energies at step 120 within 1e-12 relative (%.1e)" %
          (label, rel))

# 3b. The mesh refined ahead of cracks during the run (Solver/Refinement
# every 10 steps, 4e-6 s): checkpoint at step 60, right after a refinement
# that opened faces. The loaded mesh numbers its vertices and DoFs
# otherwise than the mesh refined in place, so the sums round otherwise:
# within 1e-9 of each column's scale.
refined_case = PLATE.replace(
    "  set End time = 6e-6\n", "  set End time = 4e-6\n"
    "  subsection Refinement\n    set Failure index threshold = 0.5\n"
    "    set Interval = 10\n    set Levels = 1\n  end\n")
for name, directory, checkpoint in (("refined_full.prm", "refined_full", ""),
                                    ("refined_ck.prm", "refined_ck",
                                     "set Checkpoint interval = 60")):
    with open(os.path.join(WORK, name), "w") as f:
        f.write(
            refined_case.replace("DIRECTORY",
                                 directory).replace("CHECKPOINT", checkpoint))
run(1, "refined_full.prm")
run(1, "--steps", "61", "refined_ck.prm")
p = run(1, "--resume", "refined_ck")
refined = rows("refined_full")
check(
    float(refined[1][-1][refined[0].index("opened_crack_area_mm2")]) > 0.,
    "refined: cracks open in the refined run (%s mm^2)" %
    refined[1][-1][refined[0].index("opened_crack_area_mm2")])
worst, where = largest_difference(refined, rows("refined_ck"))
check(worst < 1e-9, "refined, 1 -> 1: every column within 1e-9 of its scale "
      "(largest %.1e %s)" % (worst, where))

def start_and_wait(name, n_rows, stdout, poll):
    """Start plyfrac on NAME.prm (1 rank) and return once its
    statistics.csv has more than n_rows lines (or after 120 s)."""
    process = subprocess.Popen([PLYFRAC, name + ".prm"],
                               cwd=WORK,
                               stdout=stdout,
                               stderr=subprocess.STDOUT,
                               text=True)
    statistics = os.path.join(WORK, name, "statistics.csv")
    deadline = time.time() + 120
    while time.time() < deadline and process.poll() is None:
        if os.path.exists(statistics):
            with open(statistics) as f:
                if sum(1 for _ in f) > n_rows:
                    break
        time.sleep(poll)
    return process


# 3c. Checkpoint minutes: a wall-clock interval shorter than any step
# (1e-6 min) saves after every step but the last.
run(1, write_case("minutes.prm", "minutes", "set Checkpoint minutes = 1e-6"))
saved_step = int(float.fromhex(state("minutes/checkpoint")["step"]))
check(saved_step == steps - 1,
      "Checkpoint minutes = 1e-6: the last checkpoint is of step %d, the "
      "step before the last (%d)" % (saved_step, steps))

# 4. SIGTERM.
write_case("term.prm", "term")
process = start_and_wait("term", 40, subprocess.PIPE, 0.01)
process.send_signal(signal.SIGTERM)
output = process.communicate()[0]
check(process.returncode == 0, "SIGTERM: exit 0 (%s)" % process.returncode)
check("Received SIGTERM" in output and "resume with" in output,
      "SIGTERM: the run says it stops and how to resume")
stopped = state("term/checkpoint")
check("complete" in stopped, "SIGTERM: a complete checkpoint, step %d" %
      int(float.fromhex(stopped["step"])))
run(1, "--resume", "term")
worst, where = largest_difference(full1, rows("term"))
check(worst < 1e-9, "SIGTERM then resume: the uninterrupted rows "
      "(largest difference %.1e %s)" % (worst, where))

# 5. SIGKILL with a checkpoint every step (a kill likely in mid-write).
write_case("kill.prm", "kill", "set Checkpoint interval = 1")
process = start_and_wait("kill", 60, subprocess.DEVNULL, 0.003)
process.kill()
process.wait()
left = sorted(d for d in os.listdir(os.path.join(WORK, "kill"))
              if d.startswith("checkpoint"))
print("after SIGKILL: %s" % ", ".join(left))
# A half-written checkpoint.new besides (a kill inside the writing).
os.makedirs(os.path.join(WORK, "kill", "checkpoint.new"), exist_ok=True)
with open(os.path.join(WORK, "kill", "checkpoint.new", "state.txt"), "w") as f:
    f.write("step = 0x1p+")
p = run(1, "--resume", "kill")
check("Resuming" in p.stdout, "SIGKILL: the run resumes from %s" %
      p.stdout.splitlines()[0].split(" from ")[-1])
worst, where = largest_difference(full1, rows("kill"))
check(worst < 1e-9, "SIGKILL then resume: the uninterrupted rows "
      "(largest difference %.1e %s)" % (worst, where))

# 6. Static: a DCB through propagation under crack-opening path following
# (2-D plane strain, IM7/8552 arms of 3.8 mm, 40 mm long, a0 = 15.5 mm, the
# bilinear law, 40 load steps to 1.2 mm each side), checkpointed at load
# step 10 while the crack grows.
DCB = """set Dimension        = 2
set Plane assumption = plane strain
subsection Geometry
  set Type              = laminate
  set Stacking sequence = 0/0/0/0
  set Ply thicknesses   = 3.3, 0.5, 0.5, 3.3
  set Ply materials     = IM7-8552
  set Cells per ply     = 1, 1, 1, 1
  set Width             = 1
  set End faces by ply  = true
  subsection Laminate
    set Length             = 40
    set Cells along length = 80
  end
end
subsection Materials
  set Names = IM7-8552
  subsection IM7-8552
    set E11     = 171420
    set E22     = 9080
    set E33     = 9080
    set G12     = 5290
    set G13     = 5290
    set G23     = 2977
    set nu12    = 0.32
    set nu13    = 0.32
    set nu23    = 0.525
    set Density = 1.57e-9
  end
end
subsection Discrete elements
  set Region = plies
  set Plies  = 1, 2
  subsection Interlaminar
    set Law               = bilinear
    set Initial crack min = 0, 3.7
    set Initial crack max = 15.5, 3.9
  end
end
subsection Boundary conditions
  set Symmetry                = 11:x, 13:x, 15:x, 17:x
  set Prescribed displacement = 10:y:-1.2:t; 12:y:-1.2:t; 14:y:1.2:t; 16:y:1.2:t
end
subsection Solver
  set Type = static
  subsection Static
    set Load steps            = 40
    set Max Newton iterations = 30
    set Linear solver         = direct
    set Path following        = crack opening
  end
end
subsection Output
  set Directory         = DIRECTORY
  set Field interval    = 20
  set Progress interval = 0
  set Print timing      = false
  CHECKPOINT
end
"""


def write_dcb(name, directory, checkpoint=""):
    with open(os.path.join(WORK, name), "w") as f:
        f.write(DCB.replace("DIRECTORY", directory).replace("CHECKPOINT",
                                                            checkpoint))
    return name


run(1, write_dcb("dcb_full.prm", "dcb_full"))
run(2, write_dcb("dcb_full2.prm", "dcb_full2"))
dcb1, dcb2 = rows("dcb_full"), rows("dcb_full2")
end = dict(zip(dcb1[0], dcb1[1][-1]))
middle = [r for r in dcb1[1] if r[0] == "10" and r[1] == "0"][0]
check(
    float(end["delaminated_area_mm2"]) > 20. + float(
        dict(zip(dcb1[0], middle))["delaminated_area_mm2"]) - 15.5,
    "DCB: the crack grows from %s mm^2 at load step 10 to %s mm^2, in %d "
    "rows (path-following increments)" % (dict(zip(
        dcb1[0], middle))["delaminated_area_mm2"], end["delaminated_area_mm2"],
                                        len(dcb1[1])))
run(1, "--steps", "11",
    write_dcb("dcb_ck.prm", "dcb_ck", "set Checkpoint interval = 10"))
shutil.copytree(os.path.join(WORK, "dcb_ck"), os.path.join(WORK, "dcb_ck2"))
p = run(1, "--resume", "dcb_ck")
check("Resumed from the checkpoint of load step 10" in p.stdout,
      "DCB: resumed from load step 10")
check(rows("dcb_ck") == dcb1,
      "DCB 1 -> 1: every row as in the uninterrupted run (every increment, "
      "Newton iterations and residual-level columns alike; %d rows)" %
      len(dcb1[1]))
run(2, "--resume", "dcb_ck2")
worst, where = largest_difference(dcb2, rows("dcb_ck2"))
# On other ranks the sums round otherwise, and the snap-back path
# amplifies that: the two uninterrupted runs differ by this much.
ranks, ranks_where = largest_difference(dcb1, dcb2)
check(worst <= ranks and worst < 1e-4,
      "DCB 1 -> 2: every column within %.1e of its scale, the difference of "
      "the uninterrupted runs on 1 and 2 ranks (largest %.1e %s)" %
      (ranks, worst, where))

# 7. Refusals.
os.makedirs(os.path.join(WORK, "empty"), exist_ok=True)
p = run(1, "--resume", "empty", expect=1)
lines = [l for l in p.stderr.splitlines() if l.strip()]
check(len(lines) == 1 and "no complete checkpoint" in lines[0],
      "--resume of a folder without a checkpoint: exit 1, one line: " +
      (lines[0] if lines else ""))
shutil.copytree(os.path.join(WORK, "dcb_full"), os.path.join(WORK, "mixed"))
shutil.copytree(os.path.join(WORK, "restart_1to1", "checkpoint"),
                os.path.join(WORK, "mixed", "checkpoint"))
with open(os.path.join(WORK, "mixed", "checkpoint", "input.prm"), "w") as f:
    f.write(DCB.replace("DIRECTORY", "mixed").replace("CHECKPOINT", ""))
p = run(1, "--resume", "mixed", expect=None)
lines = [l for l in p.stderr.splitlines() if l.strip()]
check(p.returncode != 0 and len(lines) == 1,
      "--resume of a checkpoint whose input is another model: exit %d, one "
      "line: %s" % (p.returncode, lines[0] if lines else ""))

print("%d failure(s)" % len(failures))
sys.exit(1 if failures else 0)
