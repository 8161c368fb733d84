"""Plan Repair, the filter the GUI offers (Filters > Mitral Valve > Plan Repair), in pvpython with
only the plugin loaded (no PYTHONPATH: the filter finds its mitralkit package from the plugin):
- on the active source, a leaflet of the P2-prolapse sample at 120 x 15: 15 ranked candidates,
  ranks 1..15, a P2 repair above no repair, the table equal to the plan.csv it wrote, the state
  and plot written;
- on the cloud reader itself and on a valve with chordae (60 x 10, 10 load steps): the kind of input is
  recognised, and the candidates that do not rebuild the chordae close identically on both; the
  valve's plan goes to a folder named with a single quote and a space, which receives plan.csv;
- on a sphere: an error naming what it got, and an empty table; its folder, named with a quote,
  a space and a backslash, is still the one the planner was given.

    pvpython TestPlanRepairFilter.py OUT
"""
import builtins
import csv
import math
import os
import shutil
import sys
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mitraltest
from mitraltest import check


def rows_of(table):
    """The ranking table as a list of {column: value}."""
    names = [table.GetColumnName(c) for c in range(table.GetNumberOfColumns())]
    return [{n: table.GetColumnByName(n).GetValue(r) for n in names} for r in range(table.GetNumberOfRows())]


def field_text(table, name):
    array = table.GetFieldData().GetAbstractArray(name)
    check(array is not None, "the ranking table has no field %s" % name)
    return array.GetValue(0)


def planned(simple, source, folder, **properties):
    """PlanRepair on the active source @p source; its table rows."""
    simple.SetActiveSource(source)
    planner = simple.PlanRepair(OutputFolder=folder, **properties)
    check(planner.Input == source, "Plan Repair did not take the active source as its input")
    planner.UpdatePipeline()
    table = mitraltest.fetch(planner)
    return planner, table, rows_of(table)


def check_ranking(rows, count):
    check(len(rows) == count, "%d candidates, expected %d" % (len(rows), count))
    check([r["rank"] for r in rows] == list(range(1, count + 1)), "ranks %s" % [r["rank"] for r in rows])
    for row in rows:
        check(row["status"] == "done", "%s: %s" % (row["procedure"], row["error"]))
    converged = [r["Converged"] == 1.0 for r in rows]
    check(converged == sorted(converged, reverse=True), "a candidate that did not converge ranks above one that did")
    return {r["procedure"]: r["rank"] for r in rows}


def main():
    from paraview import simple
    out = os.path.abspath(sys.argv[1])
    shutil.rmtree(out, ignore_errors=True)
    mitraltest.load_plugin(simple.__dict__)
    check(hasattr(simple, "PlanRepair"), "the plugin has no Plan Repair filter")
    sample = mitraltest.sample("p2_prolapse")

    # A leaflet as the active source, at the command line's default mesh.
    cloud = simple.CSVReader(FileName=[sample])
    leaflet = simple.PointCloudToLeaflet(Input=cloud)
    planner, table, rows = planned(simple, leaflet, os.path.join(out, "leaflet"))
    rank = check_ranking(rows, 15)
    check(field_text(table, "PlanFolder") == os.path.join(out, "leaflet"), "PlanFolder")
    check(field_text(table, "ProlapsingSegment") == "P2", "the prolapsing segment is %s, not P2"
          % field_text(table, "ProlapsingSegment"))
    # builtins.min: a Programmable Filter's script runs in __main__ and leaves numpy_interface's
    # min, max, sum... there in place of the built-in ones.
    best = builtins.min(v for k, v in rank.items() if "P2" in k and ("quadrangular" in k or "neochordae" in k))
    check(best < rank["none"], "the best P2 repair ranks %d, no repair %d" % (best, rank["none"]))
    print("leaflet: a P2 repair (rank %d) above no repair (rank %d); %.1f s" % (
        best, rank["none"], table.GetFieldData().GetArray("PlanSeconds").GetValue(0)))
    with open(os.path.join(out, "leaflet", "plan.csv")) as handle:
        written = list(csv.DictReader(handle))
    check([r["procedure"] for r in written] == [r["procedure"] for r in rows], "plan.csv order differs")
    for mine, theirs in zip(rows, written):
        value = float(theirs["closed.RegurgitantOrificeArea"])
        check(math.isclose(mine["RegurgitantOrificeArea"], value, rel_tol=1e-5, abs_tol=1e-9),
              "%s: table orifice %g, plan.csv %g" % (mine["procedure"], mine["RegurgitantOrificeArea"], value))
    for produced in ("plan.pvsm", "plan.png", "none.vtu"):
        path = os.path.join(out, "leaflet", produced)
        check(os.path.exists(path) and os.path.getsize(path) > 1000, "%s missing or empty" % path)
    sizes = sorted(r["RingSize"] for r in rows if r["procedure"].startswith("ring-"))
    automatic = field_number(table, "AutomaticRingSize")
    check(len(set(sizes)) == 5 and automatic in sizes and sizes[-1] - sizes[0] == 8,
          "ring sizes %s about the automatic %g mm" % (sizes, automatic))

    # The cloud reader itself, and a valve with chordae built from the same mesh.
    coarse = {"CircumferentialResolution": 60, "RadialResolution": 10}
    _, _, from_cloud = planned(simple, cloud, os.path.join(out, "cloud"), LoadSteps=10, **coarse)
    check_ranking(from_cloud, 15)
    valve = simple.ChordaeGenerator(Input=simple.PointCloudToLeaflet(Input=cloud, **coarse))
    quoted = os.path.join(out, "valve's plan")  # OutputFolder reaches the script verbatim
    _, valve_table, from_valve = planned(simple, valve, quoted, LoadSteps=10)
    check_ranking(from_valve, 15)
    check(field_text(valve_table, "PlanFolder") == quoted,
          "PlanFolder %r, not %r" % (field_text(valve_table, "PlanFolder"), quoted))
    with open(os.path.join(quoted, "plan.csv")) as handle:
        check(len(list(csv.DictReader(handle))) == 15, "plan.csv in %r lacks rows" % quoted)
    print("folder %r: 15 candidates and their plan.csv" % os.path.basename(quoted))
    cloud_rows = {r["procedure"]: r for r in from_cloud}
    same = 0
    for row in from_valve:  # no resection: the same valve closes the same way
        if "quadrangular" in row["procedure"] or "triangular" in row["procedure"]:
            continue
        other = cloud_rows[row["procedure"]]
        for name in ("RegurgitantOrificeArea", "CoaptationHeightMean", "FreeEdgeHeight"):
            a, b = row[name], other[name]
            check((math.isnan(a) and math.isnan(b)) or math.isclose(a, b, rel_tol=1e-6, abs_tol=1e-9),
                  "%s %s: %g from the valve, %g from the cloud" % (row["procedure"], name, a, b))
        same += 1
    check(same >= 10, "only %d candidates compared" % same)
    print("cloud and valve inputs: %d candidates without a resection close identically" % same)

    # Not a valve: an error naming it, and an empty table.
    from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkStringOutputWindow
    caught = vtkStringOutputWindow()
    previous = vtkOutputWindow.GetInstance()
    vtkOutputWindow.SetInstance(caught)
    try:
        odd = os.path.join(out, "it's a sphere \\ plan")
        _, table, rows = planned(simple, simple.Sphere(), odd)
    finally:
        vtkOutputWindow.SetInstance(previous)
    message = caught.GetOutput()
    check(table.GetNumberOfRows() == 0, "a sphere gave %d rows" % table.GetNumberOfRows())
    check("Plan Repair:" in message and "PointCloudToLeaflet" in message, "message %r" % message)
    check("SyntaxError" not in message and os.path.isdir(os.path.join(odd, ".plan")),
          "the planner did not work in %r: %r" % (odd, message))
    print("sphere: %s" % " ".join(message.split())[:160])


def field_number(table, name):
    array = table.GetFieldData().GetArray(name)
    check(array is not None, "the ranking table has no field %s" % name)
    return array.GetValue(0)


mitraltest.run(main)
