"""Run inside the ParaView GUI (`paraview --script=...` under xvfb-run via gui_session.sh, with
PV_PLUGIN_PATH set and no PYTHONPATH): Plan Repair is in the plugin the GUI loaded at start-up;
applied to the active source (the cloud reader of the dilated-annulus sample, 60 x 10 mesh, 10 load steps) it
ranks 15 candidates with a ring above no repair, shown in a spreadsheet view beside the valve.
Writes MITRALKIT_GUI_MARKER only when every check passed."""
import os
import sys
sys.path.insert(0, os.environ["MITRALKIT_TESTS"])  # no __file__ in a GUI start-up script
import mitraltest
from mitraltest import check


def main():
    import paraview.simple as simple
    marker = os.environ["MITRALKIT_GUI_MARKER"]
    check(hasattr(simple, "PlanRepair"), "the GUI did not load Plan Repair from PV_PLUGIN_PATH")
    folder = os.path.join(os.path.dirname(marker), "gui_plan")
    cloud = simple.CSVReader(FileName=[mitraltest.sample("dilated_annulus")])
    view = simple.GetActiveViewOrCreate("RenderView")
    shown = simple.PointCloudToLeaflet(Input=cloud, CircumferentialResolution=60, RadialResolution=10)
    simple.Show(shown, view)
    view.ResetCamera()
    simple.SetActiveSource(cloud)  # as a user selecting the reader in the Pipeline Browser
    planner = simple.PlanRepair(OutputFolder=folder, CircumferentialResolution=60, RadialResolution=10,
                                LoadSteps=10)
    check(planner.Input == cloud, "Plan Repair did not take the active source")
    layout = simple.GetLayout(view)
    sheet = simple.CreateView("SpreadSheetView")
    simple.AssignViewToLayout(view=sheet, layout=layout, hint=0)
    simple.Show(planner, sheet)
    simple.Render(view)
    table = mitraltest.fetch(planner)
    rows = table.GetNumberOfRows()
    check(rows == 15, "Plan Repair ranked %d candidates in the GUI, expected 15" % rows)
    procedures = [table.GetColumnByName("procedure").GetValue(r) for r in range(rows)]
    ranks = [table.GetColumnByName("rank").GetValue(r) for r in range(rows)]
    check(ranks == list(range(1, rows + 1)), "ranks %s" % ranks)
    none = procedures.index("none")
    # The first ring in rank order (next(): the GUI's script namespace shadows min and max).
    ring = next(k for k, p in enumerate(procedures) if p.startswith("ring-") or "+ring" in p)
    check(ring < none, "the best ring ranks %d, no repair %d" % (ring + 1, none + 1))
    check(os.path.getsize(os.path.join(folder, "plan.csv")) > 500, "no plan.csv in %s" % folder)
    seconds = table.GetFieldData().GetArray("PlanSeconds").GetValue(0)
    print("GUI plan: %s first, a ring (rank %d) above no repair (rank %d), %.1f s" % (
        procedures[0], ring + 1, none + 1, seconds))
    picture = marker + ".png"
    simple.SaveScreenshot(picture, view, ImageResolution=[800, 600])
    check(mitraltest.image_is_not_blank(picture), "the GUI screenshot is blank")
    with open(marker, "w") as handle:
        handle.write("ok %d candidates, %s first\n" % (rows, procedures[0]))


try:
    main()
except Exception:
    import traceback
    traceback.print_exc()
