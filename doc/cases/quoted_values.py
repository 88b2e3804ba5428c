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
emit("plate_impact_penalty16.time_step_ratio",
     summary("plate_impact_penalty16")["explicit"]["time_step_s"] / s["explicit"]["time_step_s"])
emit("plate_impact_penalty16.penalty_over_default",
     float(parameters(os.path.join(out, "plate_impact_penalty16", "parameters.prm"))
           ["Discrete elements/Penalty factor"]) /
     (2 * s["model"]["degree"] * (s["model"]["degree"] + 1)))

# The shipped plate's first rotation warning of small strain ("Warning: a
# cell rotates by 15.97 degrees at t = ...").
emit("plate_impact.first_rotation_warning_deg",
     grep(os.path.join(out, "plate_impact.log"), r"Warning: a cell rotates by ([0-9.]+) degrees"))
emit("plate_impact.top_drop_end_mm", -summary("plate_impact")["probe_displacements_mm"]["probe0"][2])


def plate_keys(name):
    """The figures doc/cases/plate_impact.md quotes of an explicit plate run:
    summary.json and the largest values of statistics.csv."""
    s, r = summary(name), rows(name)
    emit(name + ".cells", s["model"]["cells"])
    emit(name + ".steps", s["explicit"]["steps"])
    emit(name + ".time_step_s", s["explicit"]["time_step_s"])
    emit(name + ".top_displacement_end_mm", s["probe_displacements_mm"]["probe0"][2])
    emit(name + ".bottom_displacement_end_mm", s["probe_displacements_mm"]["probe1"][2])
    emit(name + ".largest_top_deflection_mm", max(-x["probe0_uz_mm"] for x in r))
    emit(name + ".largest_bottom_deflection_mm", max(-x["probe1_uz_mm"] for x in r))
    a = s["areas_mm2"]
    emit(name + ".delaminated_mm2", a["delaminated"])
    emit(name + ".damaged_mm2", a["damaged"])
    emit(name + ".past_onset_mm2", a["delaminated"] + a["damaged"])
    emit(name + ".opened_crack_mm2", a["opened_crack"])
    e = s["energy_mJ"]
    for what in ("dissipated", "internal_work", "external_work", "initial_kinetic"):
        emit("%s.%s_mJ" % (name, what), e[what])
    emit(name + ".given_by_contact_mJ", -e["contact"])
    emit(name + ".largest_energy_error_mJ", max(abs(x["energy_error_mJ"]) for x in r))
    emit(name + ".largest_external_work_mJ", max(x["external_work_mJ"] for x in r))
    return s, r


# prm/plate_impactor.prm and the plate with Opened DE faces = true
# (doc/cases/plate_contact_rows.sh), the plate with Yc = Zc = 268 MPa.
plate_keys("plate_impactor")
s, r = plate_keys("plate_impact_opened")
with open(os.path.join(out, "plate_impact_opened", "statistics.csv"), newline="") as f:
    last = list(csv.DictReader(f))[-1]
for what in ("contact_searches", "contact_pairs", "contact_points"):
    emit("plate_impact_opened." + what, float(last[what]))
emit("plate_impact_opened.ply3_along_fibres_percent",
     grep(os.path.join(out, "plate_impact_opened.log"),
          r"Opened crack faces in ply 3 [^:]*: [0-9.e+-]+ mm\^2, ([0-9.]+) %"))
s, r = plate_keys("plate_impact_268")
emit("plate_impact_268.top_drop_end_mm", -s["probe_displacements_mm"]["probe0"][2])

# prm/bar_hoffman.prm: the largest reaction and the energy dissipated.
s = summary("bar_hoffman")
emit("bar_hoffman.peak_reaction_N", s["peak"]["load_N"])
emit("bar_hoffman.dissipated_mJ", s["energy_mJ"]["dissipated"])

# doc/examples.md (doc/cases/gallery.sh runs each shipped prm as shipped):
# the figures of summary.json that gallery.sh prints of the short cases,
# "examples.CASE.steps" (state/step), ".peak_N", ".peak_step", ".peak_t"
# (peak/load_N, step, time_s), ".dissipated_mJ", ".delaminated_mm2",
# ".damaged_mm2", ".opened_crack_mm2", ".probe0_last_mm" (the last
# component of probe0's displacement) and ".probe0_down_mm" (its negative).
for name in ("default", "bar_hoffman", "bend_120_elastic", "plate_impact_elastic",
             "plate_impact", "plate_impactor"):
    s = summary(name)
    emit("examples.%s.steps" % name, s["state"]["step"])
    emit("examples.%s.peak_N" % name, s["peak"]["load_N"])
    emit("examples.%s.peak_step" % name, s["peak"]["step"])
    emit("examples.%s.peak_t" % name, s["peak"]["time_s"])
    emit("examples.%s.dissipated_mJ" % name, s["energy_mJ"]["dissipated"])
    for what in ("delaminated", "damaged", "opened_crack"):
        emit("examples.%s.%s_mm2" % (name, what), s["areas_mm2"][what])
    if s["probe_displacements_mm"].get("probe0"):
        emit("examples.%s.probe0_last_mm" % name, s["probe_displacements_mm"]["probe0"][-1])
        emit("examples.%s.probe0_down_mm" % name, -s["probe_displacements_mm"]["probe0"][-1])
# The shipped plate's largest cell rotation its log warns of ("Warning: a
# cell rotates by 85.1 degrees at t = ...").
emit("plate_impact.largest_rotation_warning_deg",
     max(grep(os.path.join(out, "plate_impact.log"),
              r"Warning: a cell rotates by ([0-9.]+) degrees", every=True)))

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

# ---- expected outputs of the ctest tests that doc/ quotes ----
def from_output(key, path, pattern, scale=1.0, reduce=max, group=1, index=0):
    """@p key from match @p index (0: the first) of @p pattern in @p path
    (a list: each file, reduced by @p reduce), group @p group, times @p scale."""
    paths = path if isinstance(path, list) else [path]
    found = []
    for f in paths:
        matches = grep(f, pattern, group, every=True)
        if len(matches) <= index:
            fail("%s: fewer than %d lines match '%s'" % (f, index + 1, pattern))
        found.append(matches[index])
    emit(key, reduce(found) * scale)


# doc/cases/plate_impact.md: "# prm/plate_impactor.prm as shipped: ...; force
# after it from 2.93 to 71.5 N, largest change between rows 12.8 N; ..."
out_impactor = "tests/application/plate_impactor.output"
from_output("plate_impactor.force_min_N", out_impactor, r"force after it from ([0-9.]+) to")
from_output("plate_impactor.force_max_N", out_impactor, r"force after it from [0-9.]+ to ([0-9.]+) N")
from_output("plate_impactor.largest_force_change_N", out_impactor, r"largest change between rows ([0-9.]+) N")

# doc/crack_faces.md, doc/theory/crack_insertion.md
out_faces = "tests/application/crack_faces.output"
from_output("crack_faces.ply90_longest_crack_rows", out_faces,
    r"90 degree ply: rows \(of 17\) of the longest straight crack: ([0-9]+)")
from_output("crack_faces.ply45_normal_x", out_faces, r"# 45 degree ply: [0-9]+ faces opened, ([0-9]+) with normal x")
from_output("crack_faces.ply45_normal_y", out_faces, r"# 45 degree ply: [^\n]*?([0-9]+) with normal y")
from_output("crack_faces.ply45_axis_deg", out_faces, r"principal axis of their centres at ([0-9.]+) degrees")
for ply in ("90", "45"):
    from_output("crack_faces.ply%s_stored_mJ" % ply, out_faces,
        ply + r" degree ply: internal work less dissipated energy at the end \(mJ; stored, >= 0\): ([0-9.]+)")
faces = [grep(f, r"opened crack faces: ([0-9]+)") for f in both("crack_faces")]
if faces[0] != faces[1]:
    fail("mpi/crack_faces: 1 and 2 ranks open %g and %g faces" % tuple(faces))
emit("crack_faces_mpi.opened_faces", faces[0])

# doc/cases/bend_120.md
out_bend = "tests/application/bend_120.output"
from_output("bend_120.peak_48_N", out_bend, r"# bend, 48 x 12 Q2 DG cells: peak ([0-9.]+) N")
from_output("bend_120.peak_48_at_mm", out_bend, r"# bend, 48 x 12 Q2 DG cells: peak [0-9.]+ N at ([0-9.]+) mm")
from_output("bend_120.stiffness_N_per_mm", out_bend, r"elastic stiffness of the load point \(N/mm\): ([0-9.]+)")
from_output("bend_120.beam_theory_stiffness_N_per_mm", out_bend,
    r"elastic stiffness of the load point \(N/mm\): [0-9.]+ \(reference ([0-9.]+)")
from_output("bend_120.share_mid_plies_base_48_percent", out_bend,
    r"fraction of it in the 90 deg plies, theta < 40 deg: ([0-9.]+)", 100.0)
for what, key in (("finite elements: ", "fe"), ("discrete elements: ", "de")):
    from_output("curved_beam.%s_deviation_percent" % key, out_curved,
        "(?m)^" + re.escape(what + label) + r": ([0-9.e+-]+)", 100.0)
from_output("curved_beam.fe_largest_sigma_r_MPa", out_curved,
    r"(?m)^finite elements: largest cell-mean \|sigma_r\| \(MPa\): [0-9.]+ \(reference ([0-9.]+)")
from_output("bend.coarse_peak_N", both("bend"), r"# coarse bend: peak ([0-9.]+) N")
from_output("bend.coarse_peak_at_mm", both("bend"), r"# coarse bend: peak [0-9.]+ N at ([0-9.]+) mm")
from_output("bend.coarse_load_at_09_N", both("bend"), r"at about 0.9 mm the load is ([0-9.]+) N")
from_output("bend.coarse_dissipated_at_09_mJ", both("bend"), r"at about 0.9 mm the load is [0-9.]+ N, dissipated ([0-9.]+) mJ")
m = re.search(r"# implicit peak ([0-9.]+) N; explicit peak ([0-9.]+) N",
              open(os.path.join(root, "tests/application/explicit_quasi_static.output")).read())
if not m:
    fail("explicit_quasi_static.output: no '# implicit peak ... N; explicit peak ... N'")
emit("explicit_quasi_static.peak_deviation_percent",
     abs(float(m.group(2)) / float(m.group(1)) - 1.0) * 100.0)

# doc/theory/contact.md
emit("contact_impactor.energy_error_percent",
     max(grep(f, r"energy balance error / initial kinetic energy: ([0-9.e+-]+)")
         for f in both("contact_impactor")) * 100.0)

# doc/theory/de_faces.md, foundation.md
out_de = "tests/application/de_region.output"
bounds = grep(out_de, r"patch test, DE region [a-z]+ \([^)]*\): stress error below ([0-9.e+-]+) of sigma_xx: ok",
              every=True)
emit("de_region.patch_test_tolerance", max(bounds))
tips = grep(out_de, r"cantilever tip, DE region [a-z]+, against [^:]*: ([0-9.]+)", every=True)
if max(tips) != min(tips):
    fail("de_region.output: the DE tips differ")
emit("de_region.tip_mm", tips[0])
from_output("de_region.beam_theory_mm", out_de, r"against beam \+ shear theory \(mm\): [0-9.]+ \(reference ([0-9.]+)")
from_output("de_region.wave_speed_mm_per_s", out_de, r"wave speed along the fibres, all DE \(mm/s\): ([0-9.e+-]+)")
from_output("de_region.wave_speed_reference_mm_per_s", out_de,
    r"wave speed along the fibres, all DE \(mm/s\): [0-9.e+-]+ \(reference ([0-9.e+-]+)")
from_output("de_region.stable_step_ratio", out_de, r"stable time step DE / FE on the same mesh: ([0-9.]+)")
out_dyn = "tests/application/explicit_dynamics.output"
from_output("explicit_dynamics.estimate_over_critical", out_dyn, r"time-step estimate / critical step: ([0-9.]+)")
emit("explicit_dynamics.wave_speed_deviation_percent",
     deviation_percent(value_reference(out_dyn, "2-D plane stress wave speed") +
                       value_reference(out_dyn, "2-D plane strain wave speed") +
                       value_reference(out_dyn, "3-D laterally constrained wave speed")))
from_output("explicit_dynamics.energy_error", out_dyn, r"energy balance: relative error: ([0-9.e+-]+)")
emit("cantilever.plane_stress_deviation_percent",
     deviation_percent(value_reference(out_cantilever, "2-D plane stress tip deflection")))

# doc/theory/interface_laws.md
out_law = "tests/unit/interface_law.output"
from_output("interface_law.bk_at_half_N_per_mm", out_law, r"B-K critical energy at B = 0.5 \(N/mm\): ([0-9.]+)")
from_output("interface_law.mode_I_opening_mm", out_law, r"penalty bond, mode I: opening at zero traction \(mm\): ([0-9.]+)")
from_output("interface_law.mode_II_opening_mm", out_law, r"penalty bond, mode II: opening at zero traction \(mm\): ([0-9.]+)")
e0 = [grep(out_law, r"bilinear, mode %s: onset energy 1/2 sigma\^2/K \(N/mm\): ([0-9.]+)" % m) for m in ("I", "II")]
gc = [grep(out_law, r"penalty bond, mode %s: dissipated energy \(N/mm\): ([0-9.]+)" % m) for m in ("I", "II")]
emit("interface_law.onset_energy_I_N_per_mm", e0[0])
emit("interface_law.onset_energy_II_N_per_mm", e0[1])
emit("interface_law.onset_energy_share_percent", max(e / g for e, g in zip(e0, gc)) * 100.0)
from_output("interface_law.bilinear_mode_I_opening_from_onset_mm", out_law,
    r"bilinear, mode I: opening at zero traction from onset \(mm\): ([0-9.]+)")
from_output("interface_law.bilinear_mode_I_opening_from_origin_mm", out_law,
    r"bilinear, mode I: opening at zero traction from the origin \(mm\): ([0-9.]+)")
from_output("interface_law.bilinear_mixed_B", out_law, r"bilinear: G_I = [0-9.]+ N/mm, G_II = [0-9.]+ N/mm, B = ([0-9.]+)")
from_output("interface_law.bilinear_mixed_dissipated_N_per_mm", out_law,
    r"bilinear: dissipated - onset energy vs B-K G_c\(B\) \(N/mm\): ([0-9.]+)")
from_output("interface_law.non_proportional_balance", out_law,
    r"non-proportional path: max \|work - stored - dissipated - friction\| / G_Ic: ([0-9.e+-]+)")

# doc/theory/kinematics.md: the bounds the bonded spinning plate passes.
spin = r"two DE plies bonded by the penalty-bond law spinning [^:]*: %s ([0-9.e+-]+)[^:]*: ok"
emit("finite_kinematics.bonded_spin_tolerance",
     max(max(grep(f, spin % "energy balance error below"), grep(f, spin % "angular momentum conserved within"))
         for f in both("finite_kinematics")))

# doc/theory/material.md
out_hoff = "tests/unit/material_hoffman.output"
from_output("hoffman.equibiaxial_tension_MPa", out_hoff, r"equibiaxial: ([-0-9.]+) +[-0-9.]+ MPa")
from_output("hoffman.equibiaxial_compression_MPa", out_hoff, r"equibiaxial: [-0-9.]+ +([-0-9.]+) MPa")
from_output("hoffman.s12_at_s22_MPa", out_hoff, r"s12 at failure with s22 = 33.25: ([0-9.]+) MPa")
from_output("hoffman.flow_ratio_Xt", out_hoff, r"-de22/de11 = ([0-9.]+)")
from_output("hoffman.flow_ratio_Yt", out_hoff, r"-de33/de22 = ([0-9.]+)")
from_output("hoffman.hydrostatic_yield_MPa", out_hoff, r"yield pressure ([0-9.]+) MPa")
from_output("hoffman268.tension_yield_MPa", out_hoff, r"Yc = 268: [^\n]*tension yields at ([0-9.]+) MPa")
from_output("hoffman268.equibiaxial_tension_MPa", out_hoff, r"Yc = 268: [^\n]*equibiaxial ([0-9.]+) / ([-0-9.]+) MPa")
from_output("hoffman268.equibiaxial_compression_MPa", out_hoff, r"Yc = 268: [^\n]*equibiaxial ([0-9.]+) / ([-0-9.]+) MPa", group=2)
from_output("hoffman.fuzz_mean_iterations", out_hoff, r"increments up to 1000 x eps_y: [^\n]*mean iterations ([0-9.]+)")
from_output("hoffman.tangent_hardening_error", out_hoff, r"hardening branch: 25 states, worst relative error ([0-9.e+-]+)")
from_output("hoffman.tangent_softening_error", out_hoff, r"softening branch: 25 states, worst relative error ([0-9.e+-]+)")
for n in (2, 3, 4, 5):
    from_output("hoffman.newton_residual_%d" % n, out_hoff, r"(?m)^  iteration %d residual ([0-9.e+-]+)$" % n)
for n in (4, 5, 6):
    from_output("hoffman.mixed_residual_%d_MPa" % n, out_hoff, r"(?m)^  iteration %d residual ([0-9.e+-]+) MPa$" % n)
out_frac = "tests/unit/material_fracture.output"
from_output("fracture.work_fibre_tension_MPa", out_frac, r"work per unit kappa \(MPa\): fibre tension ([0-9.]+)")
from_output("fracture.work_transverse_tension_MPa", out_frac, r"work per unit kappa \(MPa\): [^\n]*transverse tension ([0-9.]+)")
for n, mode in enumerate(("fibre_tension", "matrix_tension", "matrix_compression", "shear")):
    from_output("fracture.hmax_%s_mm" % mode, out_frac,
        r"largest regularisable cell: fibre tension ([0-9.]+) mm, matrix tension ([0-9.]+) mm, "
        r"matrix compression ([0-9.]+) mm, shear ([0-9.]+) mm", group=n + 1)
from_output("fracture.hoffman_W_over_Gf", out_frac, r"W/Gf = ([0-9.]+)")
from_output("fracture.final_over_f", out_frac, r"final/f = ([0-9.e+-]+)")
from_output("fracture.rankine_W_over_Gf", out_frac, r"Rankine, transverse tension:[^\n]*\n[^\n]*W/Gf = ([0-9.]+)")
acoustic = re.findall(r"closed form ([0-9.]+) deg, sweep ([0-9.]+) deg", open(os.path.join(root, out_frac)).read())
if len(acoustic) != 3:
    fail("material_fracture.output: not three 'closed form ... deg, sweep ... deg'")
emit("fracture.acoustic_sweep_deviation_deg", max(abs(float(a) - float(b)) for a, b in acoustic))
for (a, b), what in zip(acoustic, ("uniaxial", "transverse", "shear")):
    emit("fracture.acoustic_%s_deg" % what, float(a))
from_output("fracture.acoustic_3d_angle_deg", out_frac, r"angle to fine sweep ([0-9.]+) deg")
from_output("smeared.hmax_matrix_mm", "tests/unit/material_smeared_crack.output",
    r"max band width, matrix tension \(mm\) +([0-9.]+)")
from_output("material_state.n_doubles", out_frac, r"MaterialState::n_doubles = ([0-9]+)")
out_pn = "tests/application/plastic_newton.output"
from_output("plastic_newton.plane_stress_plateau_MPa", out_pn, r"stress plateau = Yt \(MPa\): ([0-9.]+)")
from_output("plastic_newton.plane_stress_dissipated_mJ", out_pn, r"dissipated energy Yt \(eps - Yt/E2\) V \(mJ\): ([0-9.]+)")
residuals = grep(out_pn, r"(?m)^    iteration \d  ([0-9.e+-]+)$", every=True)
steps = re.findall(r"load step (\d+): (\d+) plastic points", open(os.path.join(root, out_pn)).read())
if len(residuals) != 11 or len(steps) != 2:
    fail("plastic_newton.output: not the residuals of two load steps (6 and 5)")
for what, (step, points), first in (("single", steps[0], 0), ("plate", steps[1], 6)):
    emit("plastic_newton.%s_load_step" % what, float(step))
    emit("plastic_newton.%s_plastic_points" % what, float(points))
    for n in range(1, 6 if what == "single" else 5):
        emit("plastic_newton.%s_residual_%d" % (what, n), residuals[first + n])
from_output("plastic_newton.order", out_pn, r"asymptotic convergence order \(quadratic = 2\): ([0-9.]+)")
out_mh = "tests/mpi/material_history.mpirun=2.output"
for dim, n in (("2d", 0), ("3d", 1)):
    from_output("material_history.cells_%s" % dim, out_mh, r"-D bar: (\d+) cells, (\d+) after refinement", index=n)
    from_output("material_history.cells_%s_refined" % dim, out_mh, r"-D bar: (\d+) cells, (\d+) after refinement",
        group=2, index=n)
from_output("material_history.reaction_N", out_mh, r"reaction on x = 0 \(N\): ([0-9.]+)")
from_output("material_history.weak_ply_MPa", out_mh, r"weak ply ([0-9.]+) MPa")
from_output("material_history.strong_ply_MPa", out_mh, r"strong ([0-9.]+) MPa")
from_output("material_history.plastic_points", out_mh, r"3-D cantilever: (\d+) of (\d+) points plastic")
from_output("material_history.points", out_mh, r"3-D cantilever: (\d+) of (\d+) points plastic", group=2)
from_output("material_history.points_refined", out_mh, r"(\d+) points after refinement")
from_output("material_history.state_tolerance", out_mh, r"the state of the nearest old point \(([0-9.e+-]+)\)")
out_ep = "tests/application/explicit_plasticity.output"
from_output("explicit_plasticity.end_reaction_N", out_ep, r"end reaction = Yt \* area \(N\): ([0-9.]+)")
from_output("explicit_plasticity.reaction_reference_N", out_ep, r"end reaction = Yt \* area \(N\): [0-9.]+ \(reference ([0-9.]+)")
from_output("explicit_plasticity.dissipated_mJ", out_ep, r"dissipated energy = Yt e_y V \(mJ\): ([0-9.]+)")
from_output("explicit_plasticity.dissipated_reference_mJ", out_ep,
    r"dissipated energy = Yt e_y V \(mJ\): [0-9.]+ \(reference ([0-9.]+)")
from_output("explicit_plasticity.balance_error", out_ep, r"energy balance error / external work: ([0-9.e+-]+)")
from_output("explicit_plasticity.impact_balance_error", out_ep, r"energy balance error / external work: ([0-9.e+-]+)", index=1)

# doc/user_guide.md
out_bv = "tests/application/bulk_viscosity.output"
from_output("bulk_viscosity.stable_step_ratio", out_bv, r"stable step with c_1 / without: ([0-9.]+)")
peak = grep(out_bv, r"peak velocity behind the front without bulk viscosity / v0: ([0-9.]+)")
emit("bulk_viscosity.overshoot_without_percent", (peak - 1.0) * 100.0)
emit("bulk_viscosity.overshoot_with_percent",
     (peak - 1.0) * 100.0 * grep(out_bv, r"overshoot with bulk viscosity / overshoot without: ([0-9.]+)"))
emit("bulk_viscosity.plateau_deviation_percent",
     deviation_percent(value_reference(out_bv, "mean particle velocity behind the front with bulk viscosity")))
from_output("bulk_viscosity.front_speed_mm_per_s", out_bv, r"front speed with bulk viscosity \(mm/s\): ([0-9.e+-]+)")
from_output("bulk_viscosity.front_speed_reference_mm_per_s", out_bv,
    r"front speed with bulk viscosity \(mm/s\): [0-9.e+-]+ \(reference ([0-9.e+-]+)")
from_output("bulk_viscosity.balance_error_percent", out_bv,
    r"energy balance error with bulk viscosity / W_ext: ([0-9.e+-]+)", 100.0)
from_output("explicit_quasi_static.implicit_peak_N", "tests/application/explicit_quasi_static.output",
    r"# implicit peak ([0-9.]+) N")
from_output("explicit_quasi_static.explicit_peak_N", "tests/application/explicit_quasi_static.output",
    r"explicit peak ([0-9.]+) N")
from_output("explicit_quasi_static.kinetic_at_peak_percent", "tests/application/explicit_quasi_static.output",
    r"explicit kinetic / internal energy at the peak: ([0-9.e+-]+)", 100.0)
from_output("explicit_quasi_static.balance_error", "tests/application/explicit_quasi_static.output",
    r"largest energy balance error / largest internal energy: ([0-9.e+-]+)")
emit("contact_friction.coulomb_ratio",
     max(grep(f, r"\|F_t - mu F_n\| / \(mu F_n\) while sliding \(T > 1.1 mu N\): ([0-9.e+-]+)")
         for f in both("contact_friction")))
from_output("contact_impactor.rebound_ratio", both("contact_impactor"),
    r"sphere rebound velocity / rigid-body value [^:]*: ([0-9.]+)")
emit("dcb_tied.stiffness_deviation_percent",
     deviation_percent([x for f in both("dcb_tied")
                        for x in value_reference(f, "tied elastic stiffness (N/mm; reference: the single mesh)")]))
works = re.search(r"internal work ([0-9.]+), ([0-9.]+), ([0-9.]+), ([0-9.]+) mJ at t = 1, 1.6, 1.625, 2.625",
                  open(os.path.join(root, out_reopen)).read())
if not works:
    fail("dcb_reopen.output: no 'internal work ..., ..., ..., ... mJ at t = 1, 1.6, 1.625, 2.625'")
emit("dcb_reopen.work_before_closing_mJ", float(works.group(2)))
emit("dcb_reopen.work_closed_mJ", float(works.group(3)))
from_output("path_following.separation_mm", "tests/application/path_following.output",
    r"displacement at separation = 2 G_c / t0 \(mm\): ([0-9.]+)")
emit("enf.peak_crack_opening_N", enf[1])
emit("enf.beam_theory_deviation_percent",
     deviation_percent(value_reference(out_enf, "peak (N) against beam theory") +
                       [(float(a), float(b)) for a, b in re.findall(
                           r"mean load \(N\) near \d+ mm\^2 against beam theory: ([0-9.]+) \(reference ([0-9.]+)",
                           open(os.path.join(root, out_enf)).read())]))
from_output("enf.stiffness_reference_N_per_mm", out_enf,
    r"elastic stiffness of the load point \(N/mm\): [0-9.]+ \(reference ([0-9.]+)")
emit("mmb.peak_control_deviation_percent", deviation_percent([mmb]))
emit("mmb.elastic_deviation_percent",
     deviation_percent(value_reference(out_mmb, "elastic opening of the arm end per unit F_m") +
                       value_reference(out_mmb, "elastic mid-span deflection per unit F_m")))

# doc/cases/bend_120.md: the 96-cell bend's first load step (regenerate.sh's
# run bend_120_elastic_step: 0.02 mm of the load point, elastic), its
# stiffness of the load point as doc/cases/bend_variants.sh takes it: load /
# load point displacement of the first row with a displacement.
first = [x for x in rows("bend_120_elastic_step") if x["load_point_displacement_mm"] > 0][0]
emit("bend_120.stiffness_96_N_per_mm", -first["load_y_N"] / first["load_point_displacement_mm"])
# doc/cases/bend_variants.sh stops the 3-D run after "timeout 1020" s.
emit("bend_variants.timeout_3d_min", grep("doc/cases/bend_variants.sh", r"timeout ([0-9]+) ") / 60.0)
# The 3-D bend with the twelve plies one cell each: prm/bend_120_3d.prm's
# Cells along arc x Cells along width x the plies of prm/bend_120.prm's
# [0_4/90_4/0_4] (one cell per ply); DoFs: (Degree + 1)^3 nodes x 3
# components per Q2 DG cell.
p3 = parameters(os.path.join(root, "prm", "bend_120_3d.prm"))
p2 = parameters(os.path.join(root, "prm", "bend_120.prm"))
plies = sum(int(m or 1) for m in re.findall(r"[0-9]+(?:_([0-9]+))?", p2["Geometry/Stacking sequence"]))
cells = (int(p3["Geometry/Bend/Cells along arc"]) * int(p3["Geometry/Cells along width"]) * plies
         * int(p2["Geometry/Cells per ply"]))
emit("bend_120_3d.ply_cells", cells)
emit("bend_120_3d.ply_cells_dofs", cells * (int(p3["Finite elements/Degree"]) + 1) ** 3 * 3)
# The 48-cell bend's localisation as a fraction (percent / 100).
emit("bend_120.share_mid_plies_base_48",
     grep(out_bend, r"fraction of it in the 90 deg plies, theta < 40 deg: ([0-9.]+)"))

# doc/cases/plate_impact.md: the sphere's mass (prm/plate_impactor.prm
# gives the quarter's), and the patch pressure over the through-thickness
# compressive strength Zc of the run.
emit("plate_impactor.sphere_mass_t",
     4.0 * float(parameters(os.path.join(root, "prm", "plate_impactor.prm"))["Contact/Impactor/Mass"]))
p = parameters(os.path.join(out, "plate_impact", "parameters.prm"))
force, size = numbers(p["Loads/Patch load/Total force"]), numbers(p["Loads/Patch load/Patch size"])
emit("plate_impact.pressure_over_Zc",
     abs(force[2]) / (size[0] / 2.0 * size[1] / 2.0) / float(p["Materials/T300-1034C/Strengths/Zc"]))

# doc/theory/material.md: Hoffman's s22-s12 section (s11 = s33 = 0) is
# s22^2 / (Yt Yc) + s22 (1 / Yt - 1 / Yc) + (s12 / S12)^2 = 1; its largest
# shear, at s22 = -(Yc - Yt) / 2, is S12 (Yt + Yc) / (2 sqrt(Yt Yc)): with
# the strengths the plate run read (Yc = 26.8) and with Yc = 268.
p = parameters(os.path.join(out, "plate_impact", "parameters.prm"))
st = lambda name: float(p["Materials/T300-1034C/Strengths/" + name])
for key, yc in (("hoffman.section_peak_shear_MPa", st("Yc")), ("hoffman268.section_peak_shear_MPa", 268.0)):
    emit(key, st("S12") * (st("Yt") + yc) / (2.0 * (st("Yt") * yc) ** 0.5))
# tests/unit/material_hoffman.output, section 4: "increment 3x the yield
# strain, mixed stress state, 5 iterations"; section 5: "100000 increments
# up to 1000 x eps_y".
from_output("hoffman.example_strain_over_eps_y", out_hoff,
            r"increment ([0-9.]+)x the yield strain, mixed stress state, ([0-9]+) iterations")
from_output("hoffman.example_iterations", out_hoff,
            r"increment ([0-9.]+)x the yield strain, mixed stress state, ([0-9]+) iterations", group=2)
from_output("hoffman.fuzz_increments", out_hoff, r"([0-9]+) increments up to ([0-9.]+) x eps_y")
from_output("hoffman.fuzz_max_over_eps_y", out_hoff, r"([0-9]+) increments up to ([0-9.]+) x eps_y", group=2)
# tests/mpi/material_history: the bound on the unloading stress of every cell.
emit("material_history.sigma_tolerance",
     max(grep(out_mh, r"largest relative error of sigma_xx over the cells [^\n]*? below ([0-9.e+-]+): ok", every=True)))
# doc/theory/foundation.md: the bound to which 2 ranks and 1 rank agree
# (tests/mpi/partition, "2 ranks and 1 rank agree to 1e-8: ok").
emit("partition.rank_agreement",
     max(grep("tests/mpi/partition.mpirun=2.output", r"2 ranks and 1 rank agree to ([0-9.e+-]+)[ :]", every=True)))
# doc/theory/contact.md, user_guide.md: the bars' contact at the Contact
# defaults (the second block of mpi/contact_bars) lasts this much longer
# than 2 L / c: (duration / (2 L / c) - 1) x 100, from the printed digits.
durations = [grep(f, r"contact duration \(s\): ([0-9.e+-]+)") for f in both("contact_bars")]
two_l_c = [grep(f, r"2 L / c = ([0-9.e+-]+) s", every=True)[1] for f in both("contact_bars")]
emit("contact_bars.defaults_duration_s", max(durations))
emit("contact_bars.two_L_over_c_s", max(two_l_c))
emit("contact_bars.defaults_duration_excess_percent",
     max((a / b - 1.0) * 100.0 for a, b in zip(durations, two_l_c)))

# doc/user_guide.md: contact_incline's accelerations (mm/s^2, the 4 digits
# it prints; mu = 0 first, then mu = 0.3) and its bound "stays in contact
# after the first 10 % of the run".
acc = grep(both("contact_incline")[0], r"acceleration along the incline[^:]*\)\): ([0-9.]+)", every=True)
emit("contact_incline.frictionless_mm_per_s2", acc[0])
emit("contact_incline.mu03_mm_per_s2", acc[1])
emit("contact_incline.mu03_reference_mm_per_s2",
     grep(both("contact_incline")[0], r"acceleration along the incline[^:]*\)\): [0-9.]+ \(reference ([0-9.]+)", every=True)[1])
emit("contact_incline.contact_after_percent",
     max(grep(f, r"stays in contact after the first ([0-9.]+) % of the run") for f in both("contact_incline")))
# The seed's largest regularisable cell in fibre compression, 2 E11 G_fc / Xc^2
# (the test prints the other modes), from the strengths and fracture
# energies the plate run read.
emit("fracture.hmax_fibre_compression_mm",
     2.0 * float(p["Materials/T300-1034C/E11"]) * float(p["Materials/T300-1034C/Fracture energies/Fibre compression"])
     / st("Xc") ** 2)

# doc/cases/bend_120.md: the explicit quasi-static collapse criterion (the
# default; prm/bend_120_explicit.prm keeps it), kinetic / internal energy in %.
emit("explicit_quasi_static.kinetic_limit_percent",
     float(parameters(os.path.join(out, "print_parameters.prm"))["Solver/Explicit/Quasi-static/Kinetic energy limit"]) * 100.0)
# doc/theory/interface_laws.md: the interlaminar law's opening at onset in
# mode I, N / Kn, with the defaults (plyfrac --print-parameters).
p = parameters(os.path.join(out, "print_parameters.prm"))
emit("interlaminar.onset_opening_mm",
     float(p["Discrete elements/Interlaminar/Normal strength"]) /
     float(p["Discrete elements/Interlaminar/Normal stiffness"]))

# doc/user_guide.md: prm/bar_hoffman.prm's Yt x cross-section (ply
# thickness x width), and the stress a fully softened point keeps in
# transverse tension, Residual softening factor x Yt (its parameters.prm).
p = parameters(os.path.join(out, "bar_hoffman", "parameters.prm"))
emit("bar_hoffman.Yt_times_area_N",
     float(p["Materials/T300-1034C/Strengths/Yt"]) * float(p["Geometry/Ply thicknesses"]) * float(p["Geometry/Width"]))
emit("smeared.residual_transverse_tension_MPa",
     float(p["Materials/T300-1034C/Residual softening factor"]) * float(p["Materials/T300-1034C/Strengths/Yt"]))

# Derived figures of long runs (doc/quoted_figures.txt, kind long): their
# inputs are keys of runs that regenerate.sh does not make, so the manifest
# records each derived value, computed from the recorded values of its
# inputs, with their date; the formula is in its "source" field (ratios,
# differences, atan(y / x), means of the keys it names).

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
    emit("bend_120.share_mid_plies_base", float(m2.group(1)))
    for name, key in (("bend_120_96", "timing.bend_120_min"),
                      ("bend_120_explicit", "timing.bend_120_explicit_min")):
        emit(key, grep(os.path.join(out, "seed_cases", name + ".log"),
                       r"Wall time ([0-9.e+-]+) s") / 60.0)
