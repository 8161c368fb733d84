"""MitralKit demo pipeline, headless (pvbatch under xvfb-run).

sample valve (ordered TEE cloud, CSV) -> PointCloudToLeaflet -> ChordaeGenerator
-> ResectionClip (P2 quadrangular) -> ChordaeGenerator on the repaired leaflet
-> Abaqus deck + CalculiX deck -> ccx (suture step, then systolic pressure)
-> CalculixResultsReader -> ValveMetrics, and ValveClosure before and after the repair (does it
close?) -> meshes (.vtu), decks (.inp), results (.frd), screenshots (segments, repair, von Mises
stress), the valve measures and the closure measures (CSV).

    PV_PLUGIN_PATH=$(echo build/lib/paraview-*/plugins/MitralKit) \\
      xvfb-run -a pvbatch scripts/demo.py --case Data/p2_prolapse.csv --out out/p2_prolapse
"""
import argparse
import csv
import os
import shutil
import subprocess
import sys
import time
import traceback

from paraview.simple import *  # noqa: F401,F403


SEGMENTS = ["A1", "A2", "A3", "P1", "P2", "P3"]
CLOSURE_MEASURES = ["Converged", "PressureReached", "CoaptationArea", "CoaptationHeightMean",
                    "RegurgitantOrificeArea", "ProlapseHeightP2", "MaxMembraneStress", "SolveTime"]
MEASURES = ["AnnulusPerimeter", "FreeEdgePerimeter", "LeafletArea", "MinimumAngle",
            "MaximumAspectRatio", "ChordCount", "ChordLengthMin", "ChordLengthMean",
            "ChordLengthMax", "CutEdge1Length", "CutEdge2Length", "RemovedArea", "SuturePairCount"]


def field_values(data, names):
    field = data.GetFieldData()
    return {name: field.GetArray(name).GetValue(0) for name in names if field.GetArray(name)}


def segment_colouring(source):
    """A cell array 'Segment' (1..6 = A1..P3, 0 = chordae) for display only."""
    expression = " + ".join("%d*ELSET_%s" % (i + 1, s) for i, s in enumerate(SEGMENTS))
    return Calculator(Input=source, AttributeType="Cell Data", ResultArrayName="Segment",
                      Function=expression)


def render(layers, path, camera):
    view = CreateView("RenderView")
    view.ViewSize = [1200, 900]
    view.OrientationAxesVisibility = 1
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    view.Background = [1.0, 1.0, 1.0]
    for source, colour_by, colour in layers:
        display = Show(source, view)
        if colour_by:
            ColorBy(display, ("CELLS", colour_by))
            lut = GetColorTransferFunction(colour_by)
            lut.InterpretValuesAsCategories = 1
            lut.Annotations = ["0", "chordae"] + sum(
                ([str(i + 1), s] for i, s in enumerate(SEGMENTS)), [])
            lut.IndexedColors = [0.35, 0.35, 0.35, 0.89, 0.10, 0.11, 0.22, 0.49, 0.72,
                                 0.30, 0.69, 0.29, 0.60, 0.31, 0.64, 1.00, 0.50, 0.00,
                                 0.65, 0.34, 0.16]
            display.SetScalarBarVisibility(view, False)
        else:
            display.AmbientColor = display.DiffuseColor = colour[:3]
            display.Opacity = colour[3] if len(colour) > 3 else 1.0
    view.CameraPosition, view.CameraFocalPoint, view.CameraViewUp = camera
    view.ResetCamera()
    Render(view)
    SaveScreenshot(path, view, ImageResolution=[1200, 900])
    Delete(view)
    return path


def render_stress(results, path):
    """The solved valve at full systolic pressure, coloured by von Mises stress (MPa)."""
    view = CreateView("RenderView")
    view.ViewSize = [1200, 900]
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    view.Background = [1.0, 1.0, 1.0]
    times = results.TimestepValues
    view.ViewTime = times[-1] if times else 0.0
    warped = WarpByVector(Input=results, Vectors=["POINTS", "Displacement"], ScaleFactor=1.0)
    display = Show(warped, view)
    ColorBy(display, ("POINTS", "VonMises"))
    lut = GetColorTransferFunction("VonMises")
    lut.ApplyPreset("Turbo", True)
    # A few nodes where many chordae beams meet carry spikes: scale to the 95th percentile.
    from vtkmodules.util.numpy_support import vtk_to_numpy
    import numpy
    data = servermanager.Fetch(results)
    stress = vtk_to_numpy(data.GetPointData().GetArray("VonMises"))
    lut.RescaleTransferFunction(0.0, float(numpy.percentile(stress, 95.0)))
    display.SetScalarBarVisibility(view, True)
    view.CameraPosition, view.CameraFocalPoint, view.CameraViewUp = (
        [-70.0, -20.0, 55.0], [0.0, 0.0, -8.0], [0.0, 0.0, 1.0])
    view.ResetCamera()
    Render(view)
    SaveScreenshot(path, view, ImageResolution=[1200, 900])
    Delete(view)
    return path


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--case", required=True, help="ordered point cloud, CSV x,y,z in mm")
    parser.add_argument("--out", required=True, help="output folder")
    parser.add_argument("--no-solve", action="store_true", help="write the decks but do not run ccx")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    outputs = []

    def save(label, proxy, name):
        path = os.path.join(args.out, name)
        SaveData(path, proxy=proxy)
        outputs.append((label, path))

    cloud = CSVReader(FileName=[os.path.abspath(args.case)])
    leaflet = PointCloudToLeaflet(Input=cloud)
    valve = ChordaeGenerator(Input=leaflet)
    save("leaflet + chordae", valve, "valve.vtu")

    # A quadrangular resection of P2, placed on that scallop in the valve frame.
    clip = ResectionClip(Input=leaflet, Technique="Quadrangular", Segment="P2")
    repaired = ChordaeGenerator(Input=clip)
    save("repaired valve", repaired, "repaired_valve.vtu")
    save("removed tissue", OutputPort(clip, 1), "removed_tissue.vtu")

    # Decks: Abaqus for the intact and the repaired valve, CalculiX for the repaired one.
    save("Abaqus deck (intact)", valve, "valve.inp")
    save("Abaqus deck (repair)", repaired, "repaired_valve.inp")
    ccx_deck = os.path.join(args.out, "repaired_valve_ccx.inp")
    SaveData(ccx_deck, proxy=repaired, Dialect="CalculiX")
    outputs.append(("CalculiX deck", ccx_deck))

    # Solve with CalculiX: the suture step closes the cut, the pressure step loads the valve.
    results = None
    ccx = shutil.which("ccx")
    if ccx and not args.no_solve:
        started = time.time()
        run = subprocess.run([ccx, "-i", "repaired_valve_ccx"], cwd=args.out, capture_output=True,
                             text=True, timeout=1200)
        with open(os.path.join(args.out, "ccx.log"), "w") as handle:
            handle.write(run.stdout + run.stderr)
        if run.returncode != 0 or "Job finished" not in run.stdout:
            raise RuntimeError("ccx did not finish; see %s" % os.path.join(args.out, "ccx.log"))
        print("ccx solved the repaired valve in %.0f s" % (time.time() - started))
        results = OpenDataFile(os.path.join(args.out, "repaired_valve_ccx.frd"))
        times = results.TimestepValues
        results.UpdatePipeline(times[-1] if times else 0.0)
        outputs.append(("CalculiX results", os.path.join(args.out, "repaired_valve_ccx.frd")))

    # The modeler's measures, as a table, before and after the repair.
    for label, source, name in (("metrics (intact)", valve, "metrics_intact.csv"),
                                ("metrics (repair)", repaired, "metrics_repaired.csv")):
        save(label, ValveMetrics(Input=source), name)

    before = field_values(servermanager.Fetch(valve), MEASURES)
    after = field_values(servermanager.Fetch(repaired), MEASURES)
    measures_path = os.path.join(args.out, "valve_measures.csv")
    with open(measures_path, "w", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(["measure", "before_repair", "after_repair"])
        for name in MEASURES:
            writer.writerow([name, "%.6g" % before[name] if name in before else "",
                             "%.6g" % after[name] if name in after else ""])
    outputs.append(("valve measures", measures_path))

    # Does it close? ValveClosure before and after the repair, at 120 mmHg.
    closure = {}
    for label, source in (("before", valve), ("after", repaired)):
        closed = ValveClosure(Input=source)
        closed.UpdatePipeline(120.0)
        table = servermanager.Fetch(closed, idx=1)
        names, values = table.GetColumnByName("Measure"), table.GetColumnByName("Value")
        closure[label] = {names.GetValue(r): values.GetValue(r) for r in range(table.GetNumberOfRows())}
        closure[label + "_proxy"] = closed
    closure_path = os.path.join(args.out, "closure.csv")
    with open(closure_path, "w", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(["measure", "before_repair", "after_repair"])
        for name in closure["before"]:
            writer.writerow([name, "%.6g" % closure["before"][name],
                             "%.6g" % closure["after"].get(name, float("nan"))])
    outputs.append(("closure measures", closure_path))
    save("closed valve (repair)", closure["after_proxy"], "closed_repaired_valve.vtu")

    camera = ([-75.0, -60.0, 35.0], [0.0, 0.0, -10.0], [0.0, 0.0, 1.0])
    outputs.append(("screenshot", render(
        [(segment_colouring(valve), "Segment", None),
         (TableToPoints(Input=cloud, XColumn="x", YColumn="y", ZColumn="z"), None, [0, 0, 0])],
        os.path.join(args.out, "valve_segments.png"), camera)))
    outputs.append(("screenshot", render(
        [(segment_colouring(repaired), "Segment", None),
         (OutputPort(clip, 1), None, [0.85, 0.1, 0.1, 0.35])],
        os.path.join(args.out, "repaired_valve.png"),
        ([-70.0, -20.0, 55.0], [0.0, 0.0, -8.0], [0.0, 0.0, 1.0]))))

    if results is not None:
        outputs.append(("screenshot", render_stress(results, os.path.join(args.out, "von_mises.png"))))

    print("MitralKit demo on %s" % args.case)
    print("  %-20s %14s %14s" % ("measure", "before repair", "after repair"))
    for name in MEASURES:
        print("  %-20s %14s %14s" % (name, "%.4f" % before[name] if name in before else "-",
                                     "%.4f" % after[name] if name in after else "-"))
    print("Closure at 120 mmHg (ValveClosure)")
    print("  %-24s %14s %14s" % ("measure", "before repair", "after repair"))
    for name in CLOSURE_MEASURES:
        print("  %-24s %14s %14s" % (name, "%.4f" % closure["before"].get(name, float("nan")),
                                     "%.4f" % closure["after"].get(name, float("nan"))))
    print("Outputs in %s:" % os.path.abspath(args.out))
    for label, path in outputs:
        print("  %-18s %s" % (label, os.path.abspath(path)))


if __name__ == "__main__":
    try:
        main()
    except SystemExit:
        raise
    except Exception:  # never leave an MPI rank spinning on an uncaught exception
        traceback.print_exc()
        sys.stdout.flush()
        os._exit(1)
