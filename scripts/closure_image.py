"""Renders docs/images/closure.png: the coaptation map (ContactGap, mm) of the P2-prolapse
sample closed by ValveClosure at 120 mmHg, left as traced and right after a P2 quadrangular
resection (ResectionClip, Segment 'P2'), each after PointCloudToLeaflet -> ChordaeGenerator,
seen from the atrium, where the leaflets meet. Grey: no opposing leaflet within reach.

    xvfb-run -a -s "-screen 0 1600x800x24" pvbatch scripts/closure_image.py \\
        --plugin build/lib/paraview-5.11/plugins/MitralKit/MitralKit.so --out docs/images/closure.png
"""
import argparse
import os

from paraview.simple import (AssignViewToLayout, CSVReader, ColorBy, CreateLayout, CreateView,
                             GetColorTransferFunction, GetScalarBar, LoadPlugin, OutputPort, Render,
                             SaveScreenshot, Show, Text)
from paraview import servermanager


def measures(closure):
    """The closure rows of output port 1 as a dict."""
    table = servermanager.Fetch(closure, idx=1)
    names, values = table.GetColumnByName("Measure"), table.GetColumnByName("Value")
    return {names.GetValue(r): values.GetValue(r) for r in range(table.GetNumberOfRows())}


def frame(valve):
    """The valve frame's axes (x toward A2, y, z atrial) and origin, from ValveFrame."""
    m = [valve.GetFieldData().GetArray("ValveFrame").GetValue(k) for k in range(16)]
    axes = [m[0:3], m[4:7], m[8:11]]
    translation = [m[3], m[7], m[11]]
    origin = [-sum(axes[r][c] * translation[r] for r in range(3)) for c in range(3)]
    return axes, origin


def panel(layout, slot, closure, title):
    """One view of @p closure's coaptation map in @p slot of @p layout."""
    closure.UpdatePipeline(120.0)
    valve = servermanager.Fetch(closure)
    rows = measures(closure)
    view = CreateView("RenderView")
    AssignViewToLayout(view=view, layout=layout, hint=slot)
    view.OrientationAxesVisibility = 0
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    view.Background = [1.0, 1.0, 1.0]
    display = Show(OutputPort(closure, 0), view)
    view.ViewTime = 120.0
    ColorBy(display, ("POINTS", "ContactGap"))
    lut = GetColorTransferFunction("ContactGap")
    lut.ApplyPreset("Viridis (matplotlib)", True)
    lut.RescaleTransferFunction(0.0, 0.6)
    lut.NanColor = [0.78, 0.78, 0.78]
    display.SetScalarBarVisibility(view, True)
    bar = GetScalarBar(lut, view)
    bar.Title = "ContactGap (mm)"
    bar.ComponentTitle = ""
    bar.TitleColor = bar.LabelColor = [0.1, 0.1, 0.1]
    label = Text(Text="%s\ncoaptation %.1f mm2, orifice %.1f mm2, P2 prolapse %.1f mm" % (
        title, rows["CoaptationArea"], rows["RegurgitantOrificeArea"], rows["ProlapseHeightP2"]))
    text = Show(label, view)
    text.Color = [0.1, 0.1, 0.1]
    text.FontSize = 14
    text.WindowLocation = "Upper Center"
    # From the atrium (+z of the valve frame), A2 (+x) at the top, a little oblique: the
    # closure line and the coaptation band along it.
    axes, origin = frame(valve)
    direction = [0.94 * axes[2][c] - 0.34 * axes[0][c] for c in range(3)]
    view.CameraFocalPoint = origin
    view.CameraPosition = [origin[c] + 85.0 * direction[c] for c in range(3)]
    view.CameraViewUp = axes[0]
    view.CameraViewAngle = 30.0
    Render(view)
    return rows


def main():
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--plugin", required=True)
    parser.add_argument("--case", default=os.path.join(root, "Data", "p2_prolapse.csv"))
    parser.add_argument("--out", default=os.path.join(root, "docs", "images", "closure.png"))
    args = parser.parse_args()
    LoadPlugin(os.path.abspath(args.plugin), remote=False, ns=globals())
    leaflet = PointCloudToLeaflet(Input=CSVReader(FileName=[args.case]))  # noqa: F821
    before = ValveClosure(Input=ChordaeGenerator(Input=leaflet))  # noqa: F821
    resected = ResectionClip(Input=leaflet, Technique="Quadrangular", Segment="P2")  # noqa: F821
    after = ValveClosure(Input=ChordaeGenerator(Input=resected))  # noqa: F821
    layout = CreateLayout("closure")
    layout.SplitHorizontal(0, 0.5)
    first = panel(layout, 1, before, "P2 prolapse, closed at 120 mmHg")
    second = panel(layout, 2, after, "after a P2 quadrangular resection")
    layout.SetSize(1600, 800)
    SaveScreenshot(args.out, layout, ImageResolution=[1600, 800])
    for name, rows in (("before", first), ("after", second)):
        print("%s: %s: coaptation %.1f mm2, orifice %.2f mm2, P2 prolapse %.2f mm" % (
            args.out, name, rows["CoaptationArea"], rows["RegurgitantOrificeArea"],
            rows["ProlapseHeightP2"]))


if __name__ == "__main__":
    main()
