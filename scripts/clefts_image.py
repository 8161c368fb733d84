"""Renders docs/images/scallop_clefts.png: the normal sample with its posterior scallops
separated by clefts (ScallopClefts, half the leaflet height), closed by ValveClosure at
120 mmHg: as traced, with the P2 chordae cut (ChordaeEdit: a flail P2), and with 4 neochordae
on P2 at their automatic length; the coaptation map (ContactGap, mm) seen from the atrium.

    xvfb-run -a -s "-screen 0 1800x600x24" pvbatch scripts/clefts_image.py \\
        --plugin build/lib/paraview-5.11/plugins/MitralKit/MitralKit.so \\
        --out docs/images/scallop_clefts.png
"""
import argparse
import os
import sys

from paraview.simple import CSVReader, CreateLayout, LoadPlugin, SaveScreenshot

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from closure_image import panel  # noqa: E402


def main():
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--plugin", required=True)
    parser.add_argument("--case", default=os.path.join(root, "Data", "normal_valve.csv"))
    parser.add_argument("--out", default=os.path.join(root, "docs", "images", "scallop_clefts.png"))
    args = parser.parse_args()
    LoadPlugin(os.path.abspath(args.plugin), remote=False, ns=globals())
    leaflet = PointCloudToLeaflet(Input=CSVReader(FileName=[args.case]))  # noqa: F821
    clefts = ScallopClefts(Input=ChordaeGenerator(Input=leaflet), CleftDepth=0.5)  # noqa: F821
    flail = ChordaeEdit(Input=clefts, Segment="P2", CutChordae=1)  # noqa: F821
    repaired = ChordaeEdit(Input=clefts, Segment="P2", CutChordae=1,  # noqa: F821
                           AddNeochordae=1, NeochordCount=4)
    layout = CreateLayout("clefts")
    layout.SplitHorizontal(0, 0.333)
    layout.SplitHorizontal(2, 0.5)
    results = []
    for slot, source, title in ((1, clefts, "scallop clefts, chordae intact"),
                                (5, flail, "P2 chordae cut: a flail P2"),
                                (6, repaired, "4 neochordae on P2")):
        results.append((title, panel(layout, slot, ValveClosure(Input=source), title)))  # noqa: F821
    layout.SetSize(1800, 600)
    SaveScreenshot(args.out, layout, ImageResolution=[1800, 600])
    for title, rows in results:
        print("%s: %s: coaptation %.1f mm2, orifice %.2f mm2, P2 prolapse %.2f mm, free edge "
              "%.2f mm" % (args.out, title, rows["CoaptationArea"],
                           rows["RegurgitantOrificeArea"], rows["ProlapseHeightP2"],
                           rows["FreeEdgeHeight"]))


if __name__ == "__main__":
    main()
