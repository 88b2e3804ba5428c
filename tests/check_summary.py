"""Check a run's summary.json against its statistics.csv (tests/summary.cmake):
the file parses as JSON; its status is the expected one; the energies, the
areas and the time equal the last row of statistics.csv, and the peak load
equals the largest load or reaction magnitude over all rows (relative 1e-8:
statistics.csv keeps 10 significant digits); the energy balance error
equals |kinetic + internal + damping + contact - external - initial|.
Usage: python3 check_summary.py FOLDER STATUS"""
import csv
import json
import math
import sys

folder, status = sys.argv[1], sys.argv[2]
failed = 0


def check(what, ok):
    global failed
    print("%-60s %s" % (what, "ok" if ok else "FAIL"))
    failed += 0 if ok else 1


def close(a, b, tol=1e-8):
    return abs(a - b) <= tol * max(1.0, abs(a), abs(b))


with open(folder + "/summary.json") as f:
    s = json.load(f)
with open(folder + "/statistics.csv", newline="") as f:
    rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]
last = rows[-1]
check("status is '%s' (%s)" % (status, s["status"]), s["status"] == status)
if status == "failed":
    check("a failed run says why: " + s.get("failure", "")[:60],
          len(s.get("failure", "")) > 10)
e = s["energy_mJ"]
for key, column in [("kinetic", "kinetic_energy_mJ"),
                    ("internal_work", "internal_energy_mJ"),
                    ("external_work", "external_work_mJ"),
                    ("dissipated", "dissipated_energy_mJ")]:
    check("energy %s = last row's %s" % (key, column),
          close(e[key], last[column]))
check("balance error = kinetic + internal + damping + contact - external "
      "- initial",
      close(e["balance_error"],
            abs(e["kinetic"] + e["internal_work"] + e["damping"] +
                e["contact"] - e["external_work"] - e["initial_kinetic"]),
            1e-9))
check("final time = last row's time", close(s["state"]["time_s"],
                                            last["time_s"]))
a = s["areas_mm2"]
check("delaminated and damaged areas = last row's",
      close(a["delaminated"], last["delaminated_area_mm2"]) and
      close(a["damaged"], last["damaged_area_mm2"]))
peak = 0.0
for r in rows:
    groups = {}
    for k, v in r.items():
        if k.startswith("load_") or k.startswith("reaction_"):
            groups.setdefault(k.rsplit("_", 2)[0], []).append(v)
    for g in groups.values():
        peak = max(peak, math.sqrt(sum(v * v for v in g)))
check("peak load %.6g N = largest load or reaction over the rows %.6g N"
      % (s["peak"]["load_N"], peak), close(s["peak"]["load_N"], peak, 1e-7))
check("wall times per phase listed", len(s["wall_time_per_phase_s"]) > 0)
sys.exit(1 if failed else 0)
