"""The main job's demo pipeline under pvbatch produces its files: run by ctest as
`xvfb-run pvbatch scripts/demo.py ...` first, then this script checks the folder it wrote."""
import csv
import os
import sys
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mitraltest
from mitraltest import check


def read_grid(path):
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def main():
    out = sys.argv[1]
    valve = read_grid(os.path.join(out, "valve.vtu"))
    check(valve.GetNumberOfPoints() == 1800 + 602 and valve.GetNumberOfCells() == 3360 + 720,
          "valve.vtu counts %d / %d" % (valve.GetNumberOfPoints(), valve.GetNumberOfCells()))
    repaired = read_grid(os.path.join(out, "repaired_valve.vtu"))
    for name in ("NSET_CUT_EDGE_1", "NSET_CUT_EDGE_2", "SutureDisplacement", "NSET_PAPILLARY_1"):
        check(repaired.GetPointData().GetArray(name) is not None, "%s missing in the repaired valve" % name)
    check(read_grid(os.path.join(out, "removed_tissue.vtu")).GetNumberOfCells() > 0, "no removed tissue")
    with open(os.path.join(out, "valve_measures.csv")) as handle:
        rows = {row["measure"]: row for row in csv.DictReader(handle)}
    check(abs(float(rows["AnnulusPerimeter"]["before_repair"]) - 101.15) < 0.1, "annulus perimeter")
    check(float(rows["AnnulusPerimeter"]["after_repair"]) < 100.0, "the plication did not shorten the annulus")
    check(float(rows["SuturePairCount"]["after_repair"]) > 3, "no suture pairs")
    for deck in ("valve.inp", "repaired_valve.inp", "repaired_valve_ccx.inp"):
        with open(os.path.join(out, deck)) as handle:
            check(handle.readline().upper().startswith("*HEADING"), "%s is not a deck" % deck)
    with open(os.path.join(out, "ccx.log")) as handle:
        check("Job finished" in handle.read(), "ccx did not finish the repaired valve")
    check(os.path.getsize(os.path.join(out, "repaired_valve_ccx.frd")) > 100000, "no ccx results")
    with open(os.path.join(out, "metrics_repaired.csv")) as handle:
        metrics = {row["Measure"]: float(row["Value"]) for row in csv.DictReader(handle)}
    check(abs(metrics["CommissuralDiameter"] - 34.0) < 0.5, "commissural diameter %s" % metrics)
    check(metrics["CutEdge1Length"] > 10.0 and metrics["ChordCount"] > 90, "repair metrics %s" % metrics)
    # ValveClosure before and after the repair: the intact valve reaches 120 mmHg; the repaired
    # one reports how far it got (its suture step does not yet reach equilibrium).
    with open(os.path.join(out, "closure.csv")) as handle:
        closure = {row["measure"]: row for row in csv.DictReader(handle)}
    check(float(closure["PressureReached"]["before_repair"]) == 120.0, "closure before: %s" % closure["PressureReached"])
    for side in ("before_repair", "after_repair"):
        check(0.0 <= float(closure["PressureReached"][side]) <= 120.0, "closure %s: %s" % (side, closure["PressureReached"]))
        check(float(closure["RegurgitantOrificeArea"][side]) >= 0.0, "closure %s orifice" % side)
    check(read_grid(os.path.join(out, "closed_repaired_valve.vtu")).GetPointData().GetArray("ContactGap") is not None,
          "the closed valve has no ContactGap")
    for picture in ("valve_segments.png", "repaired_valve.png", "von_mises.png"):
        check(mitraltest.image_is_not_blank(os.path.join(out, picture)), "%s is blank" % picture)


mitraltest.run(main)
