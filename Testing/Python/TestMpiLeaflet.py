"""`mpirun -np 2 pvbatch`: the CSV reader loads on one rank, the other gets an empty piece; the
leaflet must come out whole, with no error from the empty rank."""
import os
import sys
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mitraltest
from mitraltest import check


def main():
    mitraltest.load_plugin(globals())
    from paraview import servermanager
    from paraview.simple import CSVReader
    ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
    check(ranks == 2, "expected 2 MPI ranks, got %d" % ranks)
    leaflet = PointCloudToLeaflet(Input=CSVReader(FileName=[mitraltest.sample("p2_prolapse")]))
    leaflet.UpdatePipeline()
    info = leaflet.GetDataInformation()
    check(info.GetNumberOfPoints() == 1800, "distributed leaflet has %d nodes" % info.GetNumberOfPoints())
    check(info.GetNumberOfCells() == 3360, "distributed leaflet has %d elements" % info.GetNumberOfCells())
    mesh = mitraltest.fetch(leaflet)
    # The same filter run serially, in this process, on the same cloud.
    serial = serial_leaflet(mitraltest.sample("p2_prolapse"))
    check(mesh.GetNumberOfPoints() == serial.GetNumberOfPoints(), "node count differs from serial")
    for name in ("AnnulusPerimeter", "FreeEdgePerimeter", "LeafletArea", "MinimumAngle",
                 "AnteriorArcDegrees", "TraceResidual"):
        a, b = mitraltest.field(mesh, name), mitraltest.field(serial, name)
        check(abs(a - b) <= 1e-9 * max(1.0, abs(b)), "%s: 2 ranks %.12g, serial %.12g" % (name, a, b))
    worst = max(sum((x - y) ** 2 for x, y in zip(mesh.GetPoint(k), serial.GetPoint(k))) ** 0.5
                for k in range(serial.GetNumberOfPoints()))
    check(worst < 1e-9, "nodes differ from the serial run by %g mm" % worst)


def serial_leaflet(csv):
    """vtkPointCloudToLeaflet as plain Python VTK, outside ParaView's pipeline."""
    sys.path.insert(0, os.path.join(os.path.dirname(mitraltest.PLUGIN), "..", "..", "..", "python"))
    from mitralkit import MitralKitFilters
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkPolyData
    points = vtkPoints()
    points.SetDataTypeToDouble()
    with open(csv) as handle:
        next(handle)
        for line in handle:
            if line.strip():
                points.InsertNextPoint(*[float(v) for v in line.split(",")])
    cloud = vtkPolyData()
    cloud.SetPoints(points)
    leaflet = MitralKitFilters.vtkPointCloudToLeaflet()
    leaflet.SetInputData(cloud)
    leaflet.Update()
    return leaflet.GetOutput()


mitraltest.run(main)
