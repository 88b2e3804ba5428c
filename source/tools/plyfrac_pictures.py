"""plyfrac-pictures: PNG pictures of a plyfrac run's fields (ParaView).

Usage:
  plyfrac-pictures RUN_FOLDER [--out FOLDER] [--base NAME] [--step N]
                              [--scale S]

Renders, with ParaView's pvpython offscreen, from the run's field files
(<base>.pvd and <base>_interfaces.pvd; --step N: the N-th field output
in the order written, default the last):
  deformed.png         the deformed shape (displacement x S; by default S
                       makes the largest displacement a tenth of the
                       model's size) coloured by |displacement| (mm)
  plies.png            each ply on its own, side by side in the reference
                       configuration, coloured by the vertical displacement
                       (mm; z in 3-D, y in 2-D): the seed's Fig. 5
  interface_damage.png the interlaminar faces coloured by damage (0..1),
                       the thickness stretched so that each interface lies
                       apart (only with interface output)
  crack_faces.png      the crack faces opened inside plies, coloured by
                       their normal gap (mm), in the outline of the body
                       (only when the run opened some)
Each picture is 800 x 600 pixels.
Needs pvpython (Debian: python3-paraview) and, without a display, xvfb-run
(Debian: xvfb); the plyfrac-pictures launcher picks them.
"""

import argparse
import os
import sys

WIDTH, HEIGHT = 800, 600


def fail(message):
    sys.exit("plyfrac-pictures: error: " + message)


def parse_arguments():
    p = argparse.ArgumentParser(prog="plyfrac-pictures",
                                description="PNG pictures of a plyfrac run.")
    p.add_argument("run", help="the run's output folder")
    p.add_argument("--out", help="folder of the pictures (default: the run)")
    p.add_argument("--base", default="solution",
                   help="Output/Base name of the run (default: solution)")
    p.add_argument("--step", type=int, default=-1,
                   help="field output to draw, 0 = first (default: last)")
    p.add_argument("--scale", type=float, default=0.,
                   help="displacement scale of deformed.png (default: auto)")
    return p.parse_args()


args = parse_arguments()
solution = os.path.join(args.run, args.base + ".pvd")
if not os.path.isfile(solution):
    fail(solution + " does not exist: not a plyfrac run folder (or give "
         "--base)")
out = args.out or args.run
os.makedirs(out, exist_ok=True)

from paraview import simple as pv  # noqa: E402 (after the argument check)


def pvd_records(path):
    """(time, file) of each DataSet of a .pvd, in the order written: the
    times of a path-following run are load factors, which fall after the
    peak, so the last output is the last record, not the largest time."""
    import xml.etree.ElementTree as ElementTree
    records = []
    for data_set in ElementTree.parse(path).getroot().iter("DataSet"):
        records.append((float(data_set.get("timestep", "0")),
                        os.path.join(os.path.dirname(path),
                                     data_set.get("file"))))
    return records


def field_counter(file_name):
    """The output number NNNN of <base>_NNNN.pvtu or
    <base>_interfaces_NNNN.pvtu."""
    return os.path.basename(file_name).rsplit(".", 1)[0].rsplit("_", 1)[-1]


def open_file(time, file_name):
    """The reader of one .pvtu, and @p time."""
    reader = pv.OpenDataFile(file_name)
    reader.UpdatePipeline()
    return reader, time


def open_step(path):
    """The reader of the chosen field output of a .pvd (--step, in the
    order written), its time and its file."""
    records = pvd_records(path)
    if not records:
        fail(path + " lists no output")
    if args.step >= len(records) or args.step < -len(records):
        fail("--step %d: the run has %d field outputs" %
             (args.step, len(records)))
    reader, time = open_file(*records[args.step])
    return reader, time, records[args.step][1]


def open_interfaces_of(path, solution_file):
    """The interface output written with the field output @p solution_file
    (the same number NNNN), or None."""
    for record in pvd_records(path):
        if field_counter(record[1]) == field_counter(solution_file):
            return open_file(*record)
    return None


def new_view(time):
    view = pv.CreateRenderView()
    view.ViewSize = [WIDTH, HEIGHT]
    view.ViewTime = time
    view.OrientationAxesVisibility = 1
    view.Background = [1., 1., 1.]
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    return view


def color(display, view, association, array, component, title):
    """Colour @p display by an array, with its scalar bar."""
    pv.ColorBy(display, (association, array, component))
    display.RescaleTransferFunctionToDataRange(True, False)
    display.SetScalarBarVisibility(view, True)
    lut = pv.GetColorTransferFunction(array)
    bar = pv.GetScalarBar(lut, view)
    bar.Title = title
    bar.ComponentTitle = ""
    bar.TitleColor = [0., 0., 0.]
    bar.LabelColor = [0., 0., 0.]


def robust_range(source, array, component):
    """The 1st to 99th percentile of a point array (component -1: the
    magnitude): one punched node must not wash out the colours of the
    rest. The full range where the data cannot be fetched."""
    full = source.PointData[array].GetRange(component)
    try:
        import numpy
        from paraview import servermanager
        from vtk.numpy_interface import dataset_adapter

        data = dataset_adapter.WrapDataObject(servermanager.Fetch(source))
        values = numpy.asarray(data.PointData[array])
        if hasattr(values, "Arrays"):  # composite data: all pieces
            values = numpy.concatenate([numpy.asarray(a)
                                        for a in values.Arrays])
        values = (numpy.linalg.norm(values, axis=1) if component < 0
                  else values[:, component])
        low, high = numpy.percentile(values, [1., 99.])
        if high > low:
            return float(low), float(high)
    except Exception:  # noqa: BLE001 (fall back to the full range)
        pass
    return full


def look(view, bounds, three_d, from_above=False):
    """Camera: isometric in 3-D (or from above), the x-y plane in 2-D."""
    cx = 0.5 * (bounds[0] + bounds[1])
    cy = 0.5 * (bounds[2] + bounds[3])
    cz = 0.5 * (bounds[4] + bounds[5])
    size = max(bounds[1] - bounds[0], bounds[3] - bounds[2],
               bounds[5] - bounds[4], 1e-30)
    view.CameraFocalPoint = [cx, cy, cz]
    if three_d and not from_above:
        view.CameraPosition = [cx + size, cy - 1.3 * size, cz + 0.9 * size]
        view.CameraViewUp = [0., 0., 1.]
    else:
        view.CameraPosition = [cx, cy, cz + 2. * size]
        view.CameraViewUp = [0., 1., 0.]
    view.ResetCamera(bounds[0], bounds[1], bounds[2], bounds[3], bounds[4],
                     bounds[5])


def save(view, name):
    path = os.path.join(out, name)
    pv.Render(view)
    pv.SaveScreenshot(path, view, ImageResolution=[WIDTH, HEIGHT])
    print("plyfrac-pictures: wrote " + path)


def deformed(reader, time, bounds, three_d):
    size = max(bounds[1] - bounds[0], bounds[3] - bounds[2],
               bounds[5] - bounds[4])
    largest = reader.PointData["displacement"].GetRange(-1)[1]
    scale = args.scale if args.scale > 0. else (
        0.1 * size / largest if largest > 0. else 1.)
    warp = pv.WarpByVector(Input=reader)
    warp.Vectors = ["POINTS", "displacement"]
    warp.ScaleFactor = scale
    view = new_view(time)
    display = pv.Show(warp, view)
    color(display, view, "POINTS", "displacement", "Magnitude",
          "|u| (mm), shape x %.3g" % scale)
    low, high = robust_range(reader, "displacement", -1)
    pv.GetColorTransferFunction("displacement").RescaleTransferFunction(
        min(low, 0.), high)
    look(view, bounds, three_d)
    save(view, "deformed.png")


def plies(reader, time, bounds, three_d):
    """Each ply translated along x by its index times the length + a gap."""
    ply_range = reader.CellData["ply"].GetRange()
    n = int(round(ply_range[1])) + 1
    length = bounds[1] - bounds[0]
    gap = 0.1 * length
    vertical = "Z" if three_d else "Y"
    view = new_view(time)
    shown = []
    for k in range(n):
        one = pv.Threshold(Input=reader)
        one.Scalars = ["CELLS", "ply"]
        one.LowerThreshold = k - 0.5
        one.UpperThreshold = k + 0.5
        try:
            one.ThresholdMethod = "Between"
        except AttributeError:
            pass
        moved = pv.Transform(Input=one)
        moved.Transform = "Transform"
        if three_d:
            moved.Transform.Translate = [k * (length + gap), 0., 0.]
        else:
            # 2-D: the plies of a cross-section pulled apart vertically.
            height = bounds[3] - bounds[2]
            moved.Transform.Translate = [0., k * 0.5 * height / n, 0.]
        display = pv.Show(moved, view)
        shown.append(display)
        color(display, view, "POINTS", "displacement", vertical,
              "u_%s (mm), ply by ply" % vertical.lower())
    pv.GetColorTransferFunction("displacement").VectorMode = "Component"
    for d in shown:
        d.RescaleTransferFunctionToDataRange(False, False)
    # The range over all plies.
    component = 2 if three_d else 1
    low, high = robust_range(reader, "displacement", component)
    if high > low:
        pv.GetColorTransferFunction("displacement").RescaleTransferFunction(
            low, high)
    # All plies from above (3-D) or in the x-y plane (2-D).
    spread = list(bounds)
    if three_d:
        spread[1] = bounds[0] + n * (length + gap) - gap
    else:
        spread[3] = bounds[3] + 0.5 * (bounds[3] - bounds[2])
    look(view, spread, three_d, from_above=True)
    save(view, "plies.png")


def faces_of_type(reader, kind):
    """The interface faces of interface_type @p kind (1 interlaminar, 2
    crack faces opened inside plies)."""
    faces = pv.Threshold(Input=reader)
    faces.Scalars = ["CELLS", "interface_type"]
    faces.LowerThreshold = kind - 0.5
    faces.UpperThreshold = kind + 0.5
    return faces


def interfaces(time_of_solution, bounds, three_d):
    path = os.path.join(args.run, args.base + "_interfaces.pvd")
    if not os.path.isfile(path):
        print("plyfrac-pictures: no interface output (" + path +
              "): no interface_damage.png, crack_faces.png")
        return
    opened = open_interfaces_of(path, solution_file)
    if opened is None:
        print("plyfrac-pictures: the field output drawn has no interface "
              "output: no interface_damage.png, crack_faces.png")
        return
    reader, time = opened
    kinds = reader.CellData["interface_type"].GetRange()
    if kinds[0] <= 1. <= kinds[1]:
        faces = faces_of_type(reader, 1)
        view = new_view(time)
        shown = faces
        if three_d:
            # Stretch the thickness so that the interfaces lie apart.
            plane = max(bounds[1] - bounds[0], bounds[3] - bounds[2])
            thick = max(bounds[5] - bounds[4], 1e-30)
            stretched = pv.Transform(Input=faces)
            stretched.Transform = "Transform"
            stretched.Transform.Scale = [1., 1., max(1., 0.3 * plane / thick)]
            shown = stretched
        display = pv.Show(shown, view)
        color(display, view, "CELLS", "damage", "", "interface damage")
        pv.GetColorTransferFunction("damage").RescaleTransferFunction(0., 1.)
        pv.UpdatePipeline(time, shown)
        look(view, shown.GetDataInformation().GetBounds(), three_d)
        save(view, "interface_damage.png")
    if kinds[0] <= 2. <= kinds[1]:
        cracks = faces_of_type(reader, 2)
        view = new_view(time)
        display = pv.Show(cracks, view)
        color(display, view, "CELLS", "normal_gap_mm", "",
              "crack opening (mm)")
        body, _ = open_file(time_of_solution, solution_file)
        outline = pv.Show(pv.Outline(Input=body), view)
        outline.AmbientColor = [0., 0., 0.]
        outline.DiffuseColor = [0., 0., 0.]
        # Frame the cracks: their box, at least a quarter of the model.
        pv.UpdatePipeline(time, cracks)
        box = list(cracks.GetDataInformation().GetBounds())
        least = 0.25 * max(bounds[1] - bounds[0], bounds[3] - bounds[2])
        for d in range(3 if three_d else 2):
            middle = 0.5 * (box[2 * d] + box[2 * d + 1])
            half = max(0.5 * (box[2 * d + 1] - box[2 * d]) * 1.5, 0.5 * least)
            box[2 * d] = max(bounds[2 * d], middle - half)
            box[2 * d + 1] = min(bounds[2 * d + 1], middle + half)
        look(view, box, three_d)
        save(view, "crack_faces.png")
    else:
        print("plyfrac-pictures: the run opened no crack faces: no "
              "crack_faces.png")


solution_reader, solution_time, solution_file = open_step(solution)
model_bounds = solution_reader.GetDataInformation().GetBounds()
is_3d = model_bounds[5] - model_bounds[4] > 1e-12 * max(
    model_bounds[1] - model_bounds[0], 1.)
deformed(solution_reader, solution_time, model_bounds, is_3d)
plies(solution_reader, solution_time, model_bounds, is_3d)
interfaces(solution_time, model_bounds, is_3d)
