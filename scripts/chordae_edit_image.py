"""Renders docs/images/chordae_edit.png: the normal sample with its P2 chordae cut and four
ePTFE neochordae added (Chordae Edit), closed by Valve Closure at 120 mmHg, seen from the
posterior side; P2 in orange, native chordae grey, neochordae red.

    xvfb-run -a -s "-screen 0 1280x1024x24" pvbatch scripts/chordae_edit_image.py \
        build/lib/paraview-*/plugins/MitralKit/MitralKit.so docs/images/chordae_edit.png
"""
import os
import sys

from paraview.simple import (CSVReader, Calculator, CreateView, ColorBy, ExtractSurface,
                             GetColorTransferFunction, LoadPlugin, Render, SaveScreenshot, Show,
                             Text, Threshold, Tube)


def main(plugin, path):
    LoadPlugin(os.path.abspath(plugin), remote=False, ns=globals())
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    cloud = CSVReader(FileName=[os.path.join(root, "Data", "normal_valve.csv")])
    valve = ChordaeGenerator(Input=PointCloudToLeaflet(Input=cloud))  # noqa: F821
    edited = ChordaeEdit(Input=valve, Segment="P2", AddNeochordae=1, NeochordCount=4)  # noqa: F821
    closed = ValveClosure(Input=edited)  # noqa: F821
    closed.UpdatePipeline(120.0)
    parts = Calculator(Input=closed, AttributeType="Cell Data", ResultArrayName="Part",
                       Function="ELSET_P2 + 2*ELSET_NEOCHORDAE + 3*(ELSET_CHORDAE_MAIN + ELSET_CHORDAE_SUB)")
    neochordae = Threshold(Input=closed, Scalars=["CELLS", "ELSET_NEOCHORDAE"],
                           LowerThreshold=0.5, UpperThreshold=1.5)
    tubes = Tube(Input=ExtractSurface(Input=neochordae), Radius=0.3, NumberofSides=12)

    view = CreateView("RenderView")
    view.ViewSize = [1200, 900]
    view.ViewTime = 120.0
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    view.Background = [1.0, 1.0, 1.0]
    display = Show(parts, view)
    ColorBy(display, ("CELLS", "Part"))
    display.LineWidth = 2.0
    display.Ambient = 0.35
    display.Diffuse = 0.75
    lut = GetColorTransferFunction("Part")
    lut.InterpretValuesAsCategories = 1
    lut.Annotations = ["0", "leaflet", "1", "P2 (chordae cut)", "2", "neochordae", "3", "chordae"]
    lut.IndexedColors = [0.80, 0.80, 0.78, 1.00, 0.55, 0.10, 0.85, 0.05, 0.05, 0.40, 0.40, 0.40]
    display.SetScalarBarVisibility(view, False)
    title = Show(Text(Text="Normal valve at 120 mmHg: P2 chordae cut (orange), native chordae (grey),\n"
                           "4 ePTFE neochordae from the papillary tips (red)"), view)
    title.FontSize = 14
    title.Color = [0.1, 0.1, 0.1]
    title.WindowLocation = "Upper Center"
    tube_display = Show(tubes, view)
    tube_display.AmbientColor = tube_display.DiffuseColor = [0.85, 0.05, 0.05]
    view.CameraPosition, view.CameraFocalPoint, view.CameraViewUp = (
        [-75.0, -35.0, 10.0], [0.0, 0.0, -10.0], [0.0, 0.0, 1.0])
    view.ResetCamera()
    Render(view)
    SaveScreenshot(path, view, ImageResolution=[1200, 900])


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
