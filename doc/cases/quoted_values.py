"""The "key = value" lines of doc/cases/regenerate.sh: the figures that
README.md and doc/ quote (doc/quoted_figures.txt), read from the runs
regenerate.sh made (summary.json, statistics.csv, the terminal output and
parameters.prm of each run folder), from plyfrac --print-parameters, and
from the expected outputs of the ctest tests (tests/*/*.output).
Each key names its source next to it below.
Usage: python3 quoted_values.py ROOT RUN_FOLDER [timing] [bend]"""
import csv
import json
import os
import re
import sys

root, out = sys.argv[1], sys.argv[2]
long_parts = sys.argv[3:]


def emit(key, value):
    print("%s = %.10g" % (key, value))


def fail(why):
    sys.exit("quoted_values.py: " + why)


def summary(name):
    with open(os.path.join(out, name, "summary.json")) as f:
        return json.load(f)


def rows(name):
    with open(os.path.join(out, name, "statistics.csv"), newline="") as f:
        return [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]


def parameters(path):
    """A parameter file as {"Section/Sub/Entry": "value"}."""
    values, stack = {}, []
    with open(path) as f:
        for line in f:
            line = line.split("#", 1)[0].strip()
            if line.startswith("subsection "):
                stack.append(line[len("subsection "):].strip())
            elif line == "end":
                stack.pop()
            elif line.startswith("set "):
                name, value = line[4:].split("=", 1)
                values["/".join(stack + [name.strip()])] = value.strip()
    return values


def numbers(text):
    return [float(x) for x in text.split(",")]


def grep(path, pattern, group=1, every=False):
    """The number of group @p group of the first (every: each) match of the
    regular expression @p pattern in the file @p path (relative to ROOT)."""
    with open(os.path.join(root, path)) as f:
        text = f.read()
    found = [float(m.group(group)) for m in re.finditer(pattern, text)]
    if not found:
        fail("%s: no line matches '%s'" % (path, pattern))
    return found if every else found[0]


def deviation_percent(pairs):
    """Largest |a / b - 1| in %, over the (a, b) in @p pairs."""
    return max(abs(a / b - 1.0) * 100.0 for a, b in pairs)


def value_reference(path, label):
    """(value, reference) of the lines of @p path that begin with @p label
    and read '... : VALUE (reference REFERENCE, ...'."""
    pattern = re.escape(label) + r"[^\n]*?: ([-0-9.e+]+) \(reference ([-0-9.e+]+)"
    with open(os.path.join(root, path)) as f:
        pairs = [(float(a), float(b)) for a, b in re.findall(pattern, f.read())]
    if not pairs:
        fail("%s: no line '%s ...: VALUE (reference ...'" % (path, label))
    return pairs


def both(stem):
    """The expected outputs of an mpi test on 1 and 2 ranks."""
    return ["tests/mpi/%s.mpirun=%d.output" % (stem, n) for n in (1, 2)]


# ---- runs of regenerate.sh ----
# prm/default.prm: the tip probe's downward displacement.
s = summary("default")
emit("default.tip_deflection_mm", -s["probe_displacements_mm"]["probe0"][1])

# prm/plate_impact.prm as shipped.
s = summary("plate_impact")
emit("plate_impact.cells", s["model"]["cells"])
emit("plate_impact.steps", s["explicit"]["steps"])
emit("plate_impact.time_step_s", s["explicit"]["time_step_s"])
emit("plate_impact.top_displacement_end_mm", s["probe_displacements_mm"]["probe0"][2])
emit("plate_impact.delaminated_mm2", s["areas_mm2"]["delaminated"])
emit("plate_impact.damaged_mm2", s["areas_mm2"]["damaged"])
emit("plate_impact.past_onset_mm2",
     s["areas_mm2"]["delaminated"] + s["areas_mm2"]["damaged"])
emit("plate_impact.opened_crack_mm2", s["areas_mm2"]["opened_crack"])
emit("plate_impact.dissipated_mJ", s["energy_mJ"]["dissipated"])
emit("plate_impact.internal_work_mJ", s["energy_mJ"]["internal_work"])
emit("plate_impact.external_work_mJ", s["energy_mJ"]["external_work"])
r = rows("plate_impact")
emit("plate_impact.largest_top_deflection_mm", max(-x["probe0_uz_mm"] for x in r))
emit("plate_impact.largest_bottom_deflection_mm", max(-x["probe1_uz_mm"] for x in r))
emit("plate_impact.largest_energy_error_mJ", max(abs(x["energy_error_mJ"]) for x in r))
emit("plate_impact.largest_external_work_mJ", max(x["external_work_mJ"] for x in r))
# Terminal: "Opened crack faces in ply 3 (0 deg): 1 mm^2, 100 % with normals
# within 15 deg of the ply's transverse direction".
emit("plate_impact.ply3_along_fibres_percent",
     grep(os.path.join(out, "plate_impact.log"),
          r"Opened crack faces in ply 3 [^:]*: [0-9.e+-]+ mm\^2, ([0-9.]+) %"))
emit("plate_impact.wall_s", s["wall_time_s"])
# Its parameters as read (parameters.prm of the run): the quarter carries
# a quarter of the load on a quarter of the patch.
p = parameters(os.path.join(out, "plate_impact", "parameters.prm"))
force = numbers(p["Loads/Patch load/Total force"])
size = numbers(p["Loads/Patch load/Patch size"])
emit("plate_impact.pulse_peak_kN", 4.0 * abs(force[2]) / 1000.0)
emit("plate_impact.patch_pressure_MPa", abs(force[2]) / (size[0] / 2.0 * size[1] / 2.0))
history = re.fullmatch(r"triangle\(([^,]+),([^)]+)\)", p["Loads/Patch load/History"])
if not history:
    fail("plate_impact: Patch load/History is not triangle(peak, end)")
emit("plate_impact.pulse_duration_us", float(history.group(2)) * 1e6)
box = numbers(p["Discrete elements/Box max"])
emit("plate_impact.de_box_x_mm", box[0])
emit("plate_impact.de_box_y_mm", box[1])
emit("plate_impact.Yc_MPa", float(p["Materials/T300-1034C/Strengths/Yc"]))

# The same plate without DE faces, and with 4 times the default penalty.
w_de = s["energy_mJ"]["external_work"]
for name in ("plate_impact_fe", "plate_impact_penalty16"):
    e = summary(name)["energy_mJ"]
    for what in ("dissipated", "internal_work", "external_work"):
        emit("%s.%s_mJ" % (name, what), e[what])
w_fe = summary("plate_impact_fe")["energy_mJ"]["external_work"]
w_16 = summary("plate_impact_penalty16")["energy_mJ"]["external_work"]
emit("plate_impact.de_over_fe_external_work_percent", (w_de / w_fe - 1.0) * 100.0)
emit("plate_impact_penalty16.deviation_from_fe_percent", abs(w_16 / w_fe - 1.0) * 100.0)
emit("plate_impact_penalty16.penalty_over_default",
     float(parameters(os.path.join(out, "plate_impact_penalty16", "parameters.prm"))
           ["Discrete elements/Penalty factor"]) /
     (2 * s["model"]["degree"] * (s["model"]["degree"] + 1)))

# prm/plate_impact_elastic.prm.
s = summary("plate_impact_elastic")
emit("plate_impact_elastic.dimension", s["model"]["dimension"])
emit("plate_impact_elastic.cells", s["model"]["cells"])
emit("plate_impact_elastic.degree", s["model"]["degree"])
emit("plate_impact_elastic.steps", s["explicit"]["steps"])
emit("plate_impact_elastic.wall_s", s["wall_time_s"])

# plyfrac --print-parameters: the Contact defaults.
p = parameters(os.path.join(out, "print_parameters.prm"))
emit("contact_default.penalty_factor", float(p["Contact/Penalty factor"]))
emit("contact_default.normal_damping_ratio", float(p["Contact/Normal damping ratio"]))

# The shipped inputs that README names: the impactor's speed (mm/s in the
# prm) and the strong variant of the seed cases' scripts.
p = parameters(os.path.join(root, "prm", "plate_impactor.prm"))
emit("plate_impactor.speed_m_per_s",
     abs(numbers(p["Contact/Impactor/Velocity"])[2]) / 1000.0)
emit("seed_cases.strong_Yc_MPa",
     grep("doc/cases/rerun_seed_cases.sh", r"set Yc = ([0-9.]+)"))

# ---- expected outputs of the ctest tests ----
out_cantilever = "tests/application/cantilever.output"
emit("cantilever.beam_theory_mm",
     value_reference(out_cantilever, "2-D plane stress tip deflection")[0][1])
emit("cantilever.tied_deviation_percent",
     deviation_percent(value_reference(out_cantilever, "2-D plane stress, FE mesh tied") +
                       value_reference(out_cantilever, "3-D strip, FE mesh tied")))

out_enf, out_mmb = "tests/application/enf.output", "tests/application/mmb.output"
enf = [grep(out_enf, r"# ENF: peak ([0-9.]+) N under load-point control"),
       grep(out_enf, r"N under load-point control, ([0-9.]+) N under crack-opening")]
mmb = [grep(out_mmb, r"# MMB: peak F_m ([0-9.]+) N under load-point control"),
       grep(out_mmb, r"N under load-point control, ([0-9.]+) N under crack-opening")]
emit("enf.peak_N", enf[0])
emit("enf.beam_theory_N", value_reference(out_enf, "peak (N) against beam theory")[0][1])
emit("mmb.peak_N", mmb[0])
emit("mmb.beam_theory_N", value_reference(out_mmb, "peak F_m (N) against beam theory")[0][1])
emit("enf_mmb.peak_control_deviation_percent", deviation_percent([enf, mmb]))
# The mean loads after the peak, from the 3 digits the outputs print.
mean = []
for path in (out_enf, out_mmb):
    mean += [(float(a), float(b)) for a, b in re.findall(
        r"near \d+ mm\^2, load point against crack-opening control: "
        r"([0-9.]+) \(reference ([0-9.]+)", open(os.path.join(root, path)).read())]
if len(mean) < 2:
    fail("enf, mmb: no mean loads after the peak")
emit("enf_mmb.mean_load_control_deviation_percent", deviation_percent(mean))

out_reopen = "tests/application/dcb_reopen.output"
back = value_reference(out_reopen, "internal work back at delta(1)")[0]
emit("dcb_reopen.internal_work_back_mJ", back[0])
emit("dcb_reopen.internal_work_first_mJ", back[1])

out_curved = "tests/application/curved_beam.output"
label = "largest |sigma_r - closed form| / largest |sigma_r|"
single = [grep(out_curved, "(?m)^" + re.escape(what + label) + r": ([0-9.e+-]+)")
          for what in ("finite elements: ", "discrete elements: ",
                       "Gmsh mesh, polar frame, finite elements: ")]
emit("curved_beam.deviation_percent", max(single) * 100.0)
emit("curved_beam.tied_deviation_percent",
     grep(out_curved, "(?m)^" + re.escape("tied meshes, finite elements: " + label) +
          r": ([0-9.e+-]+)") * 100.0)

# contact_bars: the first block (stiff undamped penalty).
emit("contact_bars.two_L_over_c_us",
     max(grep(f, r"2 L / c = ([0-9.e+-]+) s") for f in both("contact_bars")) * 1e6)
emit("contact_bars.duration_error_steps",
     max(abs(grep(f, r"contact duration - 2 L / c \(time steps\): ([0-9.e+-]+)"))
         for f in both("contact_bars")))
# The mean force on the bars' 1 mm^2 end faces (N), the contact pressure in MPa.
emit("contact_bars.mean_pressure_MPa",
     grep(both("contact_bars")[0], r"mean contact force over the middle half \(N\): ([0-9.]+)"))
emit("contact_friction.onset_over_mu_N",
     max(grep(f, r"T / \(mu N\) at the onset of gross sliding: ([0-9.]+)")
         for f in both("contact_friction")))


def agreeing_digits(a, b):
    """Leading significant digits two printed numbers share."""
    da, db = a.replace(".", "").lstrip("0-"), b.replace(".", "").lstrip("0-")
    n = 0
    while n < min(len(da), len(db)) and da[n] == db[n]:
        n += 1
    return n


incline = []
for f in both("contact_incline"):
    incline += re.findall(r"acceleration along the incline[^:]*\)\): ([0-9.]+) "
                          r"\(reference ([0-9.]+)", open(os.path.join(root, f)).read())
if not incline:
    fail("contact_incline: no acceleration lines")
emit("contact_incline.agreeing_digits", min(agreeing_digits(a, b) for a, b in incline))

emit("finite_dcb.arm_rotation_deg",
     max(grep(f, r"the arms' ends turned by ([0-9.]+) degrees") for f in both("finite_dcb")))
emit("finite_dcb.largest_deviation_percent",
     max(grep(f, r"largest deviation from large-displacement beam theory ([0-9.]+) %")
         for f in both("finite_dcb")))
emit("dcb_tied.peak_deviation_percent",
     deviation_percent([x for f in both("dcb_tied")
                        for x in value_reference(f, "tied peak load (N; reference: the single mesh)")]))

# ---- LONG ----
if "timing" in long_parts:
    # benchmarks/cases.sh: "== plate_impact.prm, 1 rank(s)" ... "Wall time 8.4 s".
    text = open(os.path.join(out, "cases.log")).read()
    for name, n, key in (("plate_impact.prm", 1, "timing.plate_impact_1_rank_s"),
                         ("plate_impact.prm", 2, "timing.plate_impact_2_ranks_s"),
                         ("plate_impact_elastic.prm", 1, "timing.plate_impact_elastic_s")):
        m = re.search(r"== %s, %d rank\(s\)\n(?:(?!==).*\n)*?Wall time ([0-9.e+-]+) s"
                      % (re.escape(name), n), text)
        if not m:
            fail("cases.log: no wall time of %s on %d rank(s)" % (name, n))
        emit(key, float(m.group(1)))
if "bend" in long_parts:
    # doc/cases/rerun_seed_cases.sh (SOFTENING=seed): after "== bend_120_96",
    # "  peak P N at d mm ..." and "  N softening points; share in plies 4-7
    # within 40 deg of the base S; ...".
    text = open(os.path.join(out, "seed_cases.log")).read()
    m = re.search(r"== bend_120_96\n(?:(?!==).*\n)*?  peak ([0-9.]+) N", text)
    m2 = re.search(r"== bend_120_96\n(?:(?!==).*\n)*?.*within 40 deg of the base ([0-9.]+);", text)
    if not m or not m2:
        fail("seed_cases.log: no peak or share of bend_120_96")
    emit("bend_120.peak_N", float(m.group(1)))
    emit("bend_120.share_mid_plies_base_percent", float(m2.group(1)) * 100.0)
    for name, key in (("bend_120_96", "timing.bend_120_min"),
                      ("bend_120_explicit", "timing.bend_120_explicit_min")):
        emit(key, grep(os.path.join(out, "seed_cases", name + ".log"),
                       r"Wall time ([0-9.e+-]+) s") / 60.0)
