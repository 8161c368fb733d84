"""PointCloudToLeaflet as a pvpython user drives it: a CSV straight into the filter, the same via
Table To Points, quads, another grid size, and an empty output on a bad property."""
import os
import sys
import tempfile
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mitraltest
from mitraltest import check, fetch, field, members


def main():
    mitraltest.load_plugin(globals())
    from paraview.simple import CSVReader, TableToPoints

    for case in mitraltest.SAMPLE_CASES:
        cloud = CSVReader(FileName=[mitraltest.sample(case)])
        leaflet = PointCloudToLeaflet(Input=cloud)
        mesh = fetch(leaflet)
        check(mesh.GetNumberOfPoints() == 1800, "%s: %d nodes" % (case, mesh.GetNumberOfPoints()))
        check(mesh.GetNumberOfCells() == 3360, "%s: %d elements" % (case, mesh.GetNumberOfCells()))
        check(members(mesh.GetPointData(), "NSET_ANNULUS") == 120, "annulus set")
        check(members(mesh.GetPointData(), "NSET_FREE_EDGE") == 120, "free-edge set")
        check(members(mesh.GetCellData(), "ELSET_ANTERIOR") +
              members(mesh.GetCellData(), "ELSET_POSTERIOR") == 3360, "leaflet sets partition")
        perimeter = field(mesh, "AnnulusPerimeter")
        check(90.0 < perimeter < 140.0, "%s: annulus perimeter %.3f mm" % (case, perimeter))
        print("%s: annulus %.3f mm, free edge %.3f mm, area %.1f mm2" % (
            case, perimeter, field(mesh, "FreeEdgePerimeter"), field(mesh, "LeafletArea")))

        points = TableToPoints(Input=cloud, XColumn="x", YColumn="y", ZColumn="z")
        via_points = fetch(PointCloudToLeaflet(Input=points))
        check(via_points.GetPoint(1234) == mesh.GetPoint(1234), "table and point input differ")

    # The valve frame and the commissures, found from the data (the samples' notches at +-90 deg).
    cloud = CSVReader(FileName=[mitraltest.sample("normal_valve")])
    mesh = fetch(PointCloudToLeaflet(Input=cloud))
    frame = mesh.GetFieldData().GetArray("ValveFrame")
    check(frame is not None and frame.GetNumberOfValues() == 16, "ValveFrame field data")
    angles = mesh.GetFieldData().GetArray("CommissureAngles")
    check(abs(angles.GetValue(0) - 90.0) < 1.0 and abs(angles.GetValue(1) - 270.0) < 1.0,
          "commissures at %.2f / %.2f deg" % (angles.GetValue(0), angles.GetValue(1)))
    fixed = fetch(PointCloudToLeaflet(Input=cloud, CommissureDetection=0, AnteriorArc=140.0))
    check(abs(field(fixed, "AnteriorArcDegrees") - 140.0) < 1e-9, "AnteriorArc with detection off")
    smoothed = fetch(PointCloudToLeaflet(Input=cloud, Smoothing=1.0))
    check(0.0 < field(smoothed, "TraceResidual") < 1.0,
          "smoothed trace residual %.3f mm" % field(smoothed, "TraceResidual"))
    check(field(mesh, "TraceResidual") < 0.1, "interpolated trace residual")
    print("commissures %.2f / %.2f deg, residual %.4f mm (Smoothing 0), %.4f mm (Smoothing 1)" % (
        angles.GetValue(0), angles.GetValue(1), field(mesh, "TraceResidual"),
        field(smoothed, "TraceResidual")))

    quads = fetch(PointCloudToLeaflet(Input=cloud, ElementType="Quad", CircumferentialResolution=72,
                                      RadialResolution=10))
    check(quads.GetNumberOfCells() == 72 * 9 and quads.GetCellType(0) == 9, "quad mesh")

    # A 48 x 12 cloud made by the sample generator, meshed at a whole refinement.
    sys.path.insert(0, mitraltest.DATA)
    import make_sample_valves
    points = make_sample_valves.make_cloud("normal_valve", 48, 12)
    with tempfile.TemporaryDirectory() as folder:
        path = os.path.join(folder, "cloud48x12.csv")
        with open(path, "w") as handle:
            handle.write("x,y,z\n")
            for p in points:
                handle.write("%.9f,%.9f,%.9f\n" % tuple(p))
        big = CSVReader(FileName=[path])
        mesh = fetch(PointCloudToLeaflet(Input=big, CircumferentialPoints=48,
                                         CircumferentialResolution=96, RadialResolution=23,
                                         NodePlacement="TracedPoints"))
        check(mesh.GetNumberOfPoints() == 96 * 23, "48x12 node count")
        worst = max(
            sum((a - b) ** 2 for a, b in zip(mesh.GetPoint(2 * c * 23 + 2 * r), points[c * 12 + r])) ** 0.5
            for c in range(48) for r in range(12))
        check(worst < 1e-6, "48x12 whole refinement misses an input point by %g mm" % worst)

        # Wrong column count: an error and an empty output, no crash.
        bad = fetch(PointCloudToLeaflet(Input=big, CircumferentialPoints=50))
        check(bad.GetNumberOfPoints() == 0 and bad.GetNumberOfCells() == 0, "bad input not empty")


mitraltest.run(main)
