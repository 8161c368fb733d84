"""MitralKit cohort run: many valves x many procedures, one deck per case, cases spread over
MPI ranks.

    mpirun -np 4 pvbatch --symmetric scripts/cohort.py --clouds Data \\
        --procedures none,quadrangular-P2,triangular-A2 --out out/cohort [--resolution 120x15]

Every rank runs this script (`--symmetric`) and takes the cases k with k % ranks == rank; each
case is a plain VTK pipeline of MitralKit's filters (no ParaView proxies, so ranks never wait
on each other): cloud CSV -> PointCloudToLeaflet -> [ResectionClip] -> ChordaeGenerator ->
AbaqusWriter (deck), ValveMetrics and ValveClosure (its table as closed.<Measure> columns;
--no-closure leaves it out). Rank 0 gathers the metrics into one CSV. The same script
runs serially under pvpython, and under any MPI launcher that starts pvbatch --symmetric.
Needs PYTHONPATH to hold build/lib/python (the `mitralkit` package).
"""
import argparse
import csv
import glob
import os
import sys
import time
import traceback

PROCEDURES = ("none", "quadrangular-P2", "triangular-A2")


def controller():
    from vtkmodules.vtkParallelCore import vtkMultiProcessController
    c = vtkMultiProcessController.GetGlobalController()
    return (c.GetLocalProcessId(), c.GetNumberOfProcesses(), c) if c else (0, 1, None)


def read_cloud(path):
    from vtkmodules.vtkIOInfovis import vtkDelimitedTextReader
    reader = vtkDelimitedTextReader()
    reader.SetFileName(path)
    reader.SetHaveHeaders(True)
    reader.SetDetectNumericColumns(True)
    reader.Update()
    return reader.GetOutput()


SEGMENTS = ("A1", "A2", "A3", "P1", "P2", "P3")


def resection(filters, procedure):
    """ResectionClip for 'quadrangular-<segment>' or 'triangular-<segment>' (the Segment preset
    places it on that scallop in the valve frame); None for 'none'."""
    if procedure == "none":
        return None
    technique, _, segment = procedure.partition("-")
    if technique not in ("quadrangular", "triangular") or segment not in SEGMENTS:
        raise ValueError("unknown procedure %r (known: none, quadrangular-<segment>, "
                         "triangular-<segment>, segment one of %s)" % (procedure, ", ".join(SEGMENTS)))
    clip = filters.vtkResectionClip()
    if technique == "quadrangular":
        clip.SetTechniqueToQuadrangular()
    else:
        clip.SetTechniqueToTriangular()
    clip.SetSegment(1 + SEGMENTS.index(segment))
    return clip


def run_case(filters, cloud_path, procedure, out, dialect, resolution, closure=True):
    started = time.perf_counter()
    leaflet = filters.vtkPointCloudToLeaflet()
    leaflet.SetInputData(read_cloud(cloud_path))
    leaflet.SetCircumferentialResolution(resolution[0])
    leaflet.SetRadialResolution(resolution[1])
    leaflet.Update()
    mesh = leaflet.GetOutput()
    if mesh.GetNumberOfCells() == 0:
        raise RuntimeError("%s: no leaflet could be built" % cloud_path)
    source = leaflet
    clip = resection(filters, procedure)
    if clip is not None:
        clip.SetInputConnection(leaflet.GetOutputPort())
        source = clip
    chordae = filters.vtkChordaeGenerator()
    chordae.SetInputConnection(source.GetOutputPort(0))
    valve = os.path.splitext(os.path.basename(cloud_path))[0]
    deck = os.path.join(out, "%s_%s.inp" % (valve, procedure))
    writer = filters.vtkAbaqusWriter()
    writer.SetInputConnection(chordae.GetOutputPort())
    writer.SetFileName(deck)
    writer.SetDialect(1 if dialect == "CalculiX" else 0)
    writer.Write()
    if writer.GetErrorCode():
        raise RuntimeError("%s: the deck could not be written" % deck)
    metrics = filters.vtkValveMetrics()
    metrics.SetInputConnection(chordae.GetOutputPort())
    metrics.Update()
    table = metrics.GetOutput()
    row = {"valve": valve, "procedure": procedure, "deck": deck}
    for r in range(table.GetNumberOfRows()):
        row[table.GetValueByName(r, "Measure").ToString()] = "%.6g" % table.GetValueByName(r, "Value").ToDouble()
    if closure:
        # Does it close? ValveClosure at full pressure; its rows as closed.<Measure>.
        closed = filters.vtkValveClosure()
        closed.SetInputConnection(chordae.GetOutputPort())
        closed.Update()
        table = closed.GetOutputDataObject(1)
        for r in range(table.GetNumberOfRows()):
            name = table.GetValueByName(r, "Measure").ToString()
            if name != "SolveTime":
                row["closed." + name] = "%.6g" % table.GetValueByName(r, "Value").ToDouble()
    row["seconds"] = "%.4f" % (time.perf_counter() - started)
    return row


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--clouds", required=True, help="folder of ordered point clouds (*.csv)")
    parser.add_argument("--procedures", default=",".join(PROCEDURES),
                        help="comma-separated list of: " + ", ".join(PROCEDURES))
    parser.add_argument("--out", required=True, help="output folder for decks and metrics.csv")
    parser.add_argument("--dialect", default="Abaqus", choices=["Abaqus", "CalculiX"])
    parser.add_argument("--no-closure", action="store_true",
                        help="leave out ValveClosure (the closed.* columns)")
    parser.add_argument("--resolution", default="120x15",
                        help="leaflet nodes around x from annulus to free edge (default 120x15)")
    args = parser.parse_args()
    resolution = [int(v) for v in args.resolution.lower().split("x")]
    from mitralkit import MitralKitFilters as filters

    rank, ranks, comm = controller()
    clouds = sorted(glob.glob(os.path.join(args.clouds, "*.csv")))
    procedures = [p.strip() for p in args.procedures.split(",") if p.strip()]
    cases = [(c, p) for c in clouds for p in procedures]
    os.makedirs(args.out, exist_ok=True)
    started = time.perf_counter()
    rows = [run_case(filters, c, p, args.out, args.dialect, resolution, not args.no_closure)
            for k, (c, p) in enumerate(cases) if k % ranks == rank]
    part = os.path.join(args.out, ".metrics.rank%d.csv" % rank)
    with open(part, "w", newline="") as handle:
        names = sorted({k for row in rows for k in row})
        writer = csv.DictWriter(handle, fieldnames=names)
        writer.writeheader()
        writer.writerows(rows)
    if comm:
        comm.Barrier()
    if rank == 0:
        merged = []
        for r in range(ranks):
            path = os.path.join(args.out, ".metrics.rank%d.csv" % r)
            with open(path, newline="") as handle:
                merged.extend(csv.DictReader(handle))
            os.remove(path)
        first = ["valve", "procedure", "deck", "seconds"]
        names = first + sorted({k for row in merged for k in row} - set(first))
        merged.sort(key=lambda row: (row["valve"], row["procedure"]))
        with open(os.path.join(args.out, "metrics.csv"), "w", newline="") as handle:
            writer = csv.DictWriter(handle, fieldnames=names)
            writer.writeheader()
            writer.writerows(merged)
        print("cohort: %d cases (%d valves x %d procedures) on %d rank(s) in %.2f s; metrics in %s" % (
            len(cases), len(clouds), len(procedures), ranks, time.perf_counter() - started,
            os.path.join(args.out, "metrics.csv")))
    if comm:
        comm.Barrier()


if __name__ == "__main__":
    try:
        main()
    except SystemExit:
        raise
    except Exception:  # an uncaught exception would leave the other ranks waiting forever
        traceback.print_exc()
        sys.stdout.flush()
        os._exit(1)
