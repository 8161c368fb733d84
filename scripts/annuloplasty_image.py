"""Renders docs/images/annuloplasty.png: the dilated-annulus sample after PointCloudToLeaflet ->
ChordaeGenerator -> Annuloplasty (automatic size, complete saddle ring), coloured by the
magnitude of AnnulusDisplacement, with the ring tube, seen from the atrium.

    xvfb-run -a -s "-screen 0 1280x1024x24" pvbatch scripts/annuloplasty_image.py \\
        --plugin build/lib/paraview-*/plugins/MitralKit/MitralKit.so --out docs/images/annuloplasty.png
"""
import argparse
import os

from paraview.simple import (CSVReader, ColorBy, CreateView, GetColorTransferFunction, GetScalarBar, LoadPlugin,
                             OutputPort, Render, SaveScreenshot, Show)
from paraview import servermanager


def main():
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--plugin", required=True)
    parser.add_argument("--case", default=os.path.join(root, "Data", "dilated_annulus.csv"))
    parser.add_argument("--out", default=os.path.join(root, "docs", "images", "annuloplasty.png"))
    args = parser.parse_args()
    LoadPlugin(os.path.abspath(args.plugin), remote=False, ns=globals())
    leaflet = PointCloudToLeaflet(Input=CSVReader(FileName=[args.case]))  # noqa: F821
    ring = Annuloplasty(Input=ChordaeGenerator(Input=leaflet))  # noqa: F821
    ring.UpdatePipeline()
    valve = servermanager.Fetch(ring)
    size = valve.GetFieldData().GetArray("RingSize").GetValue(0)

    view = CreateView("RenderView")
    view.ViewSize = [1200, 900]
    view.OrientationAxesVisibility = 1
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    view.Background = [1.0, 1.0, 1.0]
    display = Show(OutputPort(ring, 0), view)
    ColorBy(display, ("POINTS", "AnnulusDisplacement", "Magnitude"))
    lut = GetColorTransferFunction("AnnulusDisplacement")
    lut.ApplyPreset("Viridis (matplotlib)", True)
    display.RescaleTransferFunctionToDataRange(True, False)
    display.SetScalarBarVisibility(view, True)
    bar = GetScalarBar(lut, view)
    bar.Title = "AnnulusDisplacement (mm)"
    bar.ComponentTitle = "magnitude"
    bar.TitleColor = bar.LabelColor = [0.1, 0.1, 0.1]
    tube = Show(OutputPort(ring, 1), view)
    tube.AmbientColor = tube.DiffuseColor = [0.85, 0.2, 0.15]
    # From the atrium (+z of the valve frame), A2 (+x) at the top, a little oblique.
    m = [valve.GetFieldData().GetArray("ValveFrame").GetValue(k) for k in range(16)]
    axes = [m[0:3], m[4:7], m[8:11]]
    translation = [m[3], m[7], m[11]]
    origin = [-sum(axes[r][c] * translation[r] for r in range(3)) for c in range(3)]
    view.CameraFocalPoint = origin
    view.CameraPosition = [origin[c] + 120.0 * axes[2][c] - 40.0 * axes[0][c] for c in range(3)]
    view.CameraViewUp = axes[0]
    view.ResetCamera()
    Render(view)
    SaveScreenshot(args.out, view, ImageResolution=[1200, 900])
    print("%s: ring %g mm" % (args.out, size))


main()
