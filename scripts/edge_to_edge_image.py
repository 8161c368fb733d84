"""Renders docs/images/edge_to_edge.png: the normal sample after an A2-P2 edge-to-edge stitch,
seen from the atrium, anterior (A2) up: left the stitched valve as meshed, right the state
ValveClosure reaches; anterior leaflet blue, posterior red, chordae as lines, the stitch nodes
as red dots.

    xvfb-run -a -s "-screen 0 1920x1080x24" pvbatch scripts/edge_to_edge_image.py \
        build/lib/paraview-*/plugins/MitralKit/MitralKit.so docs/images/edge_to_edge.png
"""
import sys
from paraview.simple import (CSVReader, ColorBy, CreateView, GetColorTransferFunction,
                             LoadPlugin, MaskPoints, SaveScreenshot, Show, Threshold, AssignViewToLayout,
                             CreateLayout)

plugin, out = sys.argv[1], sys.argv[2]
LoadPlugin(plugin, remote=False, ns=globals())
cloud = CSVReader(FileName=["Data/normal_valve.csv"])
valve = ChordaeGenerator(Input=PointCloudToLeaflet(Input=cloud))  # noqa: F821
stitch = EdgeToEdgeRepair(Input=valve)  # noqa: F821
closure = ValveClosure(Input=stitch)  # noqa: F821
closure.UpdatePipeline(120.0)

layout = CreateLayout("edge to edge")
views = []
for source, title in ((stitch, "stitched"), (closure, "closed")):
    view = CreateView("RenderView")
    AssignViewToLayout(view=view, layout=layout)
    view.OrientationAxesVisibility = 0
    view.Background = [1.0, 1.0, 1.0]
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    display = Show(source, view)
    ColorBy(display, ("CELLS", "ELSET_POSTERIOR"))
    GetColorTransferFunction("ELSET_POSTERIOR").ApplyPreset("Cool to Warm", True)
    for name in ("NSET_STITCH_ANTERIOR", "NSET_STITCH_POSTERIOR"):
        vertices = MaskPoints(Input=source, OnRatio=1, MaximumNumberofPoints=10 ** 7,
                              GenerateVertices=1, SingleVertexPerCell=1)
        nodes = Threshold(Input=vertices, Scalars=["POINTS", name], LowerThreshold=0.5, UpperThreshold=1.5)
        dots = Show(nodes, view)
        dots.SetRepresentationType("Points")
        dots.PointSize = 9.0
        dots.RenderPointsAsSpheres = 1
        dots.ColorArrayName = ['POINTS', '']
        dots.AmbientColor = dots.DiffuseColor = [0.85, 0.1, 0.1]
    view.CameraPosition = [0.0, 0.0, 120.0]   # from the atrium (+z of the valve frame)
    view.CameraFocalPoint = [0.0, 0.0, -5.0]
    view.CameraViewUp = [1.0, 0.0, 0.0]       # anterior (A2) up
    view.ResetCamera()
    views.append(view)
layout.SetSize(1600, 800)
SaveScreenshot(out, layout, ImageResolution=[1600, 800])
print("wrote", out)
