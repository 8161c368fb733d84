"""Run inside the ParaView GUI (`paraview --script=...` under xvfb-run via gui_session.sh, with
PV_PLUGIN_PATH set): the plugin is loaded at start-up, the chain applies with the widgets of its
panels alive (handles hidden while the tips are placed automatically, the resection box shown),
and the render view shows the valve. Writes MITRALKIT_GUI_MARKER only when every check passed."""
import os
import sys
sys.path.insert(0, os.environ["MITRALKIT_TESTS"])  # no __file__ in a GUI start-up script
import mitraltest
from mitraltest import check, field, members


def main():
    import paraview.simple as simple
    marker = os.environ["MITRALKIT_GUI_MARKER"]
    for name in ("PointCloudToLeaflet", "ChordaeGenerator", "ResectionClip"):
        check(hasattr(simple, name), "the GUI did not load %s from PV_PLUGIN_PATH" % name)
    cloud = simple.CSVReader(FileName=[mitraltest.sample("p2_prolapse")])
    leaflet = simple.PointCloudToLeaflet(Input=cloud)
    clip = simple.ResectionClip(Input=leaflet)
    chordae = simple.ChordaeGenerator(Input=clip)
    view = simple.GetActiveViewOrCreate("RenderView")
    removed = simple.Show(simple.OutputPort(clip, 1), view)
    removed.AmbientColor = removed.DiffuseColor = [0.9, 0.2, 0.2]
    display = simple.Show(chordae, view)
    simple.ColorBy(display, ("CELLS", "ELSET_POSTERIOR"))
    simple.Hide(leaflet, view)
    simple.Hide(clip, view)
    simple.SetActiveSource(clip)  # its panel holds the interactive box
    view.CameraPosition = [-70.0, -55.0, 40.0]
    view.CameraFocalPoint = [0.0, 0.0, -10.0]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.ResetCamera()
    simple.Render(view)

    repaired = mitraltest.fetch(chordae)
    check(field(repaired, "SuturePairCount") > 3, "the GUI resection made no suture pairs")
    # Every free-edge node of the repaired leaflet gets exactly one chord, each of
    # ElementsPerChord truss elements: counted from the sets, not from the filter's own figure.
    chords = field(repaired, "ChordCount")
    free_edge = members(repaired.GetPointData(), "NSET_FREE_EDGE")
    trusses = (members(repaired.GetCellData(), "ELSET_CHORDAE_MAIN") +
               members(repaired.GetCellData(), "ELSET_CHORDAE_SUB"))
    check(free_edge > 100 and chords == free_edge,
          "%s chords on %d free-edge nodes after the resection" % (chords, free_edge))
    check(trusses == chords * chordae.ElementsPerChord,
          "%d truss elements for %s chords of %d elements" % (trusses, chords, chordae.ElementsPerChord))
    tip = repaired.GetFieldData().GetArray("PapillaryTip1").GetTuple3(0)
    check(tip[2] < -15.0, "automatic papillary placement was switched off by the GUI: %s" % (tip,))
    picture = marker + ".png"
    simple.SaveScreenshot(picture, view, ImageResolution=[800, 600])
    check(mitraltest.image_is_not_blank(picture), "the GUI screenshot is blank")
    with open(marker, "w") as handle:
        handle.write("ok\n")


try:
    main()
except Exception:
    import traceback
    traceback.print_exc()
