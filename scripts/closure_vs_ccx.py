#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""ValveClosure beside ccx on the same mesh: the sample valves' CalculiX decks solved by ccx and
closed by ValveClosure with the deck's own law and chordae lengths, one table row per valve and
pressure.

    PYTHONPATH=build/lib/python /usr/bin/python3 scripts/closure_vs_ccx.py --out OUT
        [--cases normal_valve,p2_prolapse,dilated_annulus] [--fractions 0.25,1.0]
        [--chordae cables|beams] [--elements triangle|quad] [--threads 2] [--timeout 600]
        [--max-rms MM] [--max-orifice-difference FRACTION]

Each valve is PointCloudToLeaflet and ChordaeGenerator at their defaults (papillary tips from
the sample's sidecar; with `--elements quad` the leaflet is meshed in quads, which ccx expands
to C3D8I bricks with incompatible modes where triangles become linear C3D6 wedges, stiff in
bending), built as the repair plan builds it (plan_repair.build_valve). Its
CalculiX deck (AbaqusWriter, Dialect CalculiX, the pressure step ramped to the given fraction
of 120 mmHg, its chordae as --chordae says, everything else at its default: Yeoh leaflets, the
weak grounded springs, no contact) is solved by `ccx -i` in OUT/CASE_FRACTION.
ValveClosure closes the same valve with MaterialLaw Yeoh (the deck's constants),
ChordaeRestLength Traced (the deck's chordae lengths) and the same peak pressure. With
`--chordae cables` (the default) the deck's chordae are ValveClosure's own tension-only cables
(AbaqusWriter CalculixChordae Cables); `beams` writes the deck's default B31 beams. The row
compares the two deformed leaflets node by node (both keep the mesh's node order: ccx's node
n is point n - 1): the root mean square distance over both leaflets and over each leaflet's nodes
(those of the ELSET_ANTERIOR and ELSET_POSTERIOR cells), the largest distance, the mean
displacement of each,
and ValveMetrics' closure rows on the ccx result (the valve's points moved by ccx's
displacements) beside ValveClosure's own. The table goes to stdout and to OUT/closure_vs_ccx.md;
the exit status counts the rows where either solver stopped short or, with --max-rms, the RMS
distance exceeds MM, or, with --max-orifice-difference, the two RegurgitantOrificeArea values
differ by more than FRACTION of ccx's.
"""
import argparse
import math
import os
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

import cohort  # noqa: E402  (the filters' messages, the measures)
import plan_repair  # noqa: E402  (the valve, built as the repair plan builds it)
from vtkmodules.vtkCommonCore import vtkPoints  # noqa: E402
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline  # noqa: E402

ROOT = os.path.dirname(HERE)
PEAK = 120.0  # mmHg, the decks' and ValveClosure's default peak systolic pressure
RESOLUTION = (120, 15)  # PointCloudToLeaflet's default mesh


def solve_ccx(filters, valve, folder, fraction, threads, timeout, cables=True):
    """(ccx's node positions, or None, its status text, seconds)."""
    os.makedirs(folder, exist_ok=True)
    messages = cohort.Messages()
    writer = cohort.new_filter(filters, messages, "AbaqusWriter")
    writer.SetInputData(valve)
    writer.SetFileName(os.path.join(folder, "job.inp"))
    writer.SetDialect(1)
    writer.SetCalculixPressureFraction(fraction)
    writer.SetCalculixChordae(1 if cables else 0)
    writer.Write()
    messages.check("AbaqusWriter")
    env = dict(os.environ, OMP_NUM_THREADS=str(threads))
    started = time.perf_counter()
    try:
        run = subprocess.run(["ccx", "-i", "job"], cwd=folder, env=env, stdout=subprocess.PIPE,
                             stderr=subprocess.STDOUT, text=True, timeout=timeout)
        log = run.stdout
    except subprocess.TimeoutExpired:
        return None, "stopped at the %d s limit" % timeout, time.perf_counter() - started
    seconds = time.perf_counter() - started
    errors = [line.strip() for line in log.splitlines() if "*ERROR" in line]
    if "Job finished" not in log:
        return None, errors[-1] if errors else "no 'Job finished'", seconds
    reader = filters.vtkCalculixResultsReader()
    reader.SetFileName(os.path.join(folder, "job.frd"))
    reader.UpdateInformation()
    steps = reader.GetOutputInformation(0).Get(vtkStreamingDemandDrivenPipeline.TIME_STEPS())
    if steps:
        reader.UpdateTimeStep(steps[-1])  # the end of the pressure step
    else:
        reader.Update()
    result = reader.GetOutput()
    ids = result.GetPointData().GetArray("NodeId")
    u = result.GetPointData().GetArray("Displacement")
    positions = [None] * valve.GetNumberOfPoints()
    for k in range(result.GetNumberOfPoints()):
        n = int(ids.GetTuple1(k)) - 1
        if 0 <= n < len(positions):
            x = valve.GetPoint(n)
            d = u.GetTuple3(k)
            positions[n] = (x[0] + d[0], x[1] + d[1], x[2] + d[2])
    return positions, "Job finished", seconds


def close(filters, valve, pressure):
    messages = cohort.Messages()
    closure = cohort.new_filter(filters, messages, "ValveClosure")
    closure.SetInputData(valve)
    closure.SetPeakPressure(pressure)
    closure.SetMaterialLaw(1)  # Yeoh (ValveClosure.xml)
    closure.SetChordaeRestLength(0)  # Traced
    messages.update(closure, "ValveClosure")
    return closure.GetOutputDataObject(0), cohort.measures(closure.GetOutputDataObject(1))


def metrics_at(filters, valve, positions):
    """ValveMetrics' rows of @p valve with its points at @p positions."""
    moved = valve.NewInstance()
    moved.DeepCopy(valve)
    points = vtkPoints()
    points.SetNumberOfPoints(len(positions))
    for n, p in enumerate(positions):
        points.SetPoint(n, p if p is not None else valve.GetPoint(n))
    moved.SetPoints(points)
    messages = cohort.Messages()
    metrics = cohort.new_filter(filters, messages, "ValveMetrics")
    metrics.SetInputData(moved)
    messages.update(metrics, "ValveMetrics")
    return cohort.measures(metrics.GetOutput())


def cell_nodes(valve, keep):
    """The sorted nodes of the cells of @p valve for whose index @p keep is true."""
    nodes = set()
    for c in range(valve.GetNumberOfCells()):
        if keep(c):
            cell = valve.GetCell(c)
            nodes.update(cell.GetPointId(k) for k in range(cell.GetNumberOfPoints()))
    return sorted(nodes)


def leaflet_nodes(valve):
    """The nodes of the leaflet cells (3 or more points)."""
    return cell_nodes(valve, lambda c: valve.GetCell(c).GetNumberOfPoints() >= 3)


def set_nodes(valve, name):
    """The nodes of the cells flagged in the cell array @p name (ELSET_ANTERIOR, ...)."""
    flags = valve.GetCellData().GetArray(name)
    return cell_nodes(valve, lambda c: flags is not None and flags.GetTuple1(c) != 0)


def rms(values):
    return math.sqrt(sum(v * v for v in values) / len(values)) if values else math.nan


def distance(a, b):
    return math.sqrt(sum((x - y) ** 2 for x, y in zip(a, b)))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", required=True)
    parser.add_argument("--cases", default="normal_valve,p2_prolapse,dilated_annulus")
    parser.add_argument("--fractions", default="0.25,1.0")
    parser.add_argument("--chordae", choices=("cables", "beams"), default="cables",
                        help="the deck's chordae: tension-only cables (ValveClosure's model) "
                        "or B31 beams")
    parser.add_argument("--elements", choices=("triangle", "quad"), default="triangle",
                        help="PointCloudToLeaflet's ElementType for the compared mesh")
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--timeout", type=int, default=600)
    parser.add_argument("--max-rms", type=float, default=math.inf,
                        help="count a row whose RMS distance exceeds this (mm) as a failure")
    parser.add_argument("--max-orifice-difference", type=float, default=math.inf,
                        help="count a row whose orifice areas differ by more than this fraction "
                        "of ccx's as a failure")
    args = parser.parse_args()
    from mitralkit import MitralKitFilters as filters
    header = ("| valve | mmHg | ccx | ccx s | RMS distance mm | RMS anterior, posterior mm | "
              "largest mm | mean displacement: "
              "ValveClosure, ccx mm | orifice: ValveClosure, ccx mm2 | coaptation: ValveClosure, ccx mm2 |")
    lines = [header, "|" + "---|" * 10]
    print(header, flush=True)
    failures = 0
    for case in args.cases.split(","):
        valve = plan_repair.build_valve(filters, os.path.join(ROOT, "Data", case + ".csv"),
                                        RESOLUTION, 1 if args.elements == "quad" else 0).valve
        nodes = leaflet_nodes(valve)
        leaflets = [set_nodes(valve, "ELSET_" + side) for side in ("ANTERIOR", "POSTERIOR")]
        for fraction in [float(f) for f in args.fractions.split(",")]:
            pressure = PEAK * fraction
            folder = os.path.join(args.out, "%s_%g" % (case, fraction))
            positions, status, seconds = solve_ccx(filters, valve, folder, fraction, args.threads,
                                                   args.timeout, args.chordae == "cables")
            closed, rows = close(filters, valve, pressure)
            cells = ["%s" % case, "%.0f" % pressure, status, "%.0f" % seconds]
            if positions is None or rows.get("Converged", 0.0) != 1.0:
                failures += 1
                cells += ["–"] * 6
                if rows.get("Converged", 0.0) != 1.0:
                    cells[2] += "; ValveClosure stopped at %.1f mmHg" % rows.get("PressureReached", 0.0)
            else:
                gap = {n: distance(closed.GetPoint(n), positions[n]) for n in nodes}
                gaps = list(gap.values())
                ours = sum(distance(closed.GetPoint(n), valve.GetPoint(n)) for n in nodes) / len(nodes)
                theirs = sum(distance(positions[n], valve.GetPoint(n)) for n in nodes) / len(nodes)
                measured = metrics_at(filters, valve, positions)
                whole = rms(gaps)
                sides = [rms([gap[n] for n in side]) for side in leaflets]
                ours_orifice = rows["RegurgitantOrificeArea"]
                theirs_orifice = measured["RegurgitantOrificeArea"]
                orifice_off = abs(ours_orifice - theirs_orifice) > \
                    args.max_orifice_difference * theirs_orifice
                failures += 0 if whole <= args.max_rms and not orifice_off else 1
                cells += ["%.2f" % whole, "%.2f, %.2f" % tuple(sides), "%.2f" % max(gaps),
                          "%.2f, %.2f" % (ours, theirs),
                          "%.1f, %.1f" % (rows["RegurgitantOrificeArea"], measured["RegurgitantOrificeArea"]),
                          "%.1f, %.1f" % (rows["CoaptationArea"], measured["CoaptationArea"])]
            line = "| " + " | ".join(cells) + " |"
            lines.append(line)
            print(line, flush=True)
    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "closure_vs_ccx.md"), "w") as handle:
        handle.write("\n".join(lines) + "\n")
    return failures


if __name__ == "__main__":
    sys.exit(main())
