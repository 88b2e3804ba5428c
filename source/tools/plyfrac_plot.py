#!@PLYFRAC_PYTHON@
"""plyfrac-plot: PNG plots of a plyfrac run, from its output folder.

Usage:
  plyfrac-plot RUN_FOLDER [--out FOLDER] [--x COLUMN --y COLUMN]
                          [--field N] [--mirror]

Writes into the run folder (or --out):
  load_displacement.png  a load or reaction against a probe displacement
                         (the columns that vary most; --x/--y choose any
                         two columns of statistics.csv)
  energies.png           kinetic, internal, external work, dissipated,
                         damping, contact and the balance error (mJ) over
                         time (s)
  areas.png              delaminated, damaged, opened-crack and cracked
                         areas per ply (mm^2) over time
  cscan.png              the interlaminar points past onset of the last
                         field output (or --field N) seen from above,
                         coloured by damage (--mirror: mirrored about x = 0
                         and y = 0, for a quarter-symmetric model)
  fracture_map.png       the ply points past their strength, coloured by
                         the fracture indicator (cracked points ringed)
The last two only when the run wrote those maps.
Needs Python 3 and matplotlib (Debian: python3-matplotlib).
"""

import argparse
import csv
import glob
import os
import re
import sys

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    sys.exit("plyfrac-plot: error: matplotlib is missing "
             "(Debian: apt-get install python3-matplotlib)")

SIZE = (7.0, 5.0)  # inches, at 100 dpi: 700 x 500 pixels
DPI = 100


def fail(message):
    sys.exit("plyfrac-plot: error: " + message)


def read_columns(path):
    """The columns of a CSV file with a header line, as lists of floats."""
    with open(path, newline="") as f:
        reader = csv.reader(f)
        try:
            header = next(reader)
        except StopIteration:
            fail(path + " is empty")
        columns = {name: [] for name in header}
        for line, row in enumerate(reader, start=2):
            if len(row) != len(header):
                fail("%s, line %d: %d fields, the header has %d"
                     % (path, line, len(row), len(header)))
            for name, value in zip(header, row):
                columns[name].append(float(value))
    return header, columns


def spread(values):
    return max(values) - min(values) if values else 0.0


def oriented(name, values):
    """A column with its sign turned so that its largest value is
    positive (a downward load plots upwards), and its label."""
    if values and abs(min(values)) > abs(max(values)):
        return "-" + name, [-v for v in values]
    return name, values


def new_figure(title):
    fig, ax = plt.subplots(figsize=SIZE, dpi=DPI)
    ax.set_title(title)
    ax.grid(True, alpha=0.3)
    return fig, ax


def save(fig, path):
    fig.tight_layout()
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    print("plyfrac-plot: wrote " + path)


def plot_load_displacement(header, columns, x_name, y_name, out):
    loads = [c for c in header
             if re.match(r"(reaction_.*|load_.)_N$", c)]
    moves = [c for c in header if re.match(r"probe\d+_u._mm$", c)]
    if y_name is None:
        if not loads:
            return
        y_name = max(loads, key=lambda c: max(abs(v) for v in columns[c]))
    if x_name is None:
        x_name = (max(moves, key=lambda c: spread(columns[c]))
                  if moves and max(spread(columns[c]) for c in moves) > 0
                  else "time_s")
    for name in (x_name, y_name):
        if name not in columns:
            fail("statistics.csv has no column '%s' (it has: %s)"
                 % (name, ", ".join(header)))
    x_label, x = oriented(x_name, columns[x_name])
    y_label, y = oriented(y_name, columns[y_name])
    fig, ax = new_figure("Load against displacement")
    ax.plot(x, y, "-", color="#1f4e9c", lw=1.6, marker=".", ms=3)
    ax.set_xlabel(x_label)
    ax.set_ylabel(y_label)
    save(fig, os.path.join(out, "load_displacement.png"))


def plot_over_time(columns, names, title, y_label, path):
    present = [n for n in names if n in columns]
    if not present or "time_s" not in columns:
        return
    if all(v == 0. for n in present for v in columns[n]):
        print("plyfrac-plot: %s are zero throughout: no %s"
              % (", ".join(present), os.path.basename(path)))
        return
    fig, ax = new_figure(title)
    for name in present:
        ax.plot(columns["time_s"], columns[name], lw=1.4, label=name)
    ax.set_xlabel("time_s")
    ax.set_ylabel(y_label)
    ax.legend(fontsize=8)
    save(fig, path)


def field_file(folder, kind, field):
    files = sorted(glob.glob(os.path.join(folder, "*_%s_[0-9][0-9][0-9][0-9].csv"
                                          % kind)))
    if field is not None:
        files = [f for f in files if f.endswith("_%04d.csv" % field)]
    return files[-1] if files else None


def mirrored(x, y, values, mirror):
    if not mirror:
        return x, y, values
    X, Y, V = [], [], []
    for sx in (1, -1):
        for sy in (1, -1):
            X += [sx * a for a in x]
            Y += [sy * b for b in y]
            V += values
    return X, Y, V


def plot_map(path, value, title, label, out_path, mirror, ring=None):
    header, c = read_columns(path)
    if not c["x_mm"]:
        return
    x, y, v = mirrored(c["x_mm"], c["y_mm"], c[value], mirror)
    fig, ax = new_figure(title + " (" + os.path.basename(path) + ")")
    points = ax.scatter(x, y, c=v, cmap="YlOrRd", vmin=0., vmax=1., s=18,
                        marker="s", edgecolors="none")
    if ring is not None:
        rx, ry, rv = mirrored(c["x_mm"], c["y_mm"], c[ring], mirror)
        ax.scatter([a for a, r in zip(rx, rv) if r > 0],
                   [b for b, r in zip(ry, rv) if r > 0],
                   s=40, facecolors="none", edgecolors="k", lw=0.6,
                   label="cracked")
        if any(r > 0 for r in rv):
            ax.legend(fontsize=8)
    fig.colorbar(points, ax=ax, label=label)
    ax.set_xlabel("x_mm")
    ax.set_ylabel("y_mm")
    ax.set_aspect("equal", adjustable="datalim")
    save(fig, out_path)


def main():
    parser = argparse.ArgumentParser(
        prog="plyfrac-plot",
        description="PNG plots of a plyfrac run's output folder.")
    parser.add_argument("folder", help="the run's Output/Directory")
    parser.add_argument("--out", help="where to write the PNGs "
                        "(default: the run folder)")
    parser.add_argument("--x", help="x column of load_displacement.png")
    parser.add_argument("--y", help="y column of load_displacement.png")
    parser.add_argument("--field", type=int,
                        help="field output number of the maps "
                        "(default: the last)")
    parser.add_argument("--mirror", action="store_true",
                        help="mirror the maps about x = 0 and y = 0")
    args = parser.parse_args()

    statistics = os.path.join(args.folder, "statistics.csv")
    if not os.path.isfile(statistics):
        fail("no statistics.csv in '%s' (is it a plyfrac output folder?)"
             % args.folder)
    out = args.out or args.folder
    os.makedirs(out, exist_ok=True)
    header, columns = read_columns(statistics)
    if not columns["step"]:
        fail(statistics + " has no rows")

    plot_load_displacement(header, columns, args.x, args.y, out)
    plot_over_time(columns,
                   ["kinetic_energy_mJ", "internal_energy_mJ",
                    "external_work_mJ", "dissipated_energy_mJ",
                    "damping_work_mJ", "contact_energy_mJ",
                    "energy_error_mJ"],
                   "Energies", "mJ", os.path.join(out, "energies.png"))
    plot_over_time(columns,
                   ["delaminated_area_mm2", "damaged_area_mm2",
                    "opened_crack_area_mm2"]
                   + [c for c in header if re.match(r"cracked_area_ply\d+_mm2", c)],
                   "Damaged areas", "mm^2", os.path.join(out, "areas.png"))
    delamination = field_file(args.folder, "delamination", args.field)
    if delamination:
        plot_map(delamination, "damage", "C-scan: interlaminar damage",
                 "damage (0 at onset, 1 delaminated)",
                 os.path.join(out, "cscan.png"), args.mirror)
    fracture = field_file(args.folder, "fracture", args.field)
    if fracture:
        plot_map(fracture, "fracture_indicator", "Fracture map: ply points",
                 "fracture indicator", os.path.join(out, "fracture_map.png"),
                 args.mirror, ring="cracked")


if __name__ == "__main__":
    main()
