"""Import from 3D Slicer in pvpython: OpenDataFile finds the markups reader for .mrk.json, both
proxies are documented (help text and a domain on every property), and STL + markups ->
SurfaceToPointCloud -> PointCloudToLeaflet rebuilds the leaflet within 0.1 mm; two leaflet
surfaces given as two inputs give the same cloud as one, and re-setting the inputs keeps the
annulus."""
import json
import math
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mitraltest
from mitraltest import check

SCHEMA = ("https://raw.githubusercontent.com/slicer/slicer/master/Modules/Loadable/Markups/"
          "Resources/Schema/markups-schema-v1.0.3.json#")


def check_documented(group, name):
    from paraview import servermanager
    proxy = servermanager.ProxyManager().NewProxy(group, name)
    check(proxy is not None, "no proxy %s in group %s" % (name, group))
    check(proxy.GetDocumentation().GetShortHelp(), "%s has no short help" % name)
    iterator = proxy.NewPropertyIterator()
    iterator.Begin()
    count = 0
    while not iterator.IsAtEnd():
        prop = iterator.GetProperty()
        key = iterator.GetKey()
        if not prop.GetIsInternal() and not prop.GetInformationOnly() and \
                prop.GetPanelVisibility() != "never":
            documentation = prop.GetDocumentation()
            check(documentation is not None and documentation.GetDescription().strip(),
                  "%s.%s has no help text" % (name, key))
            domains = prop.NewDomainIterator()
            domains.Begin()
            check(not domains.IsAtEnd(), "%s.%s has no domain" % (name, key))
            count += 1
        iterator.Next()
    print("%s: %d documented properties" % (name, count))
    return count


def worst_distance(points_of, surface):
    from vtkmodules.vtkCommonDataModel import vtkStaticCellLocator
    from vtkmodules.vtkCommonCore import reference
    locator = vtkStaticCellLocator()
    locator.SetDataSet(surface)
    locator.BuildLocator()
    worst = 0.0
    closest = [0.0, 0.0, 0.0]
    cell, sub, distance2 = reference(0), reference(0), reference(0.0)
    for k in range(points_of.GetNumberOfPoints()):
        locator.FindClosestPoint(points_of.GetPoint(k), closest, cell, sub, distance2)
        worst = max(worst, math.sqrt(distance2.get()))
    return worst


def cloud_points(proxy):
    data = mitraltest.fetch(proxy)
    return [data.GetPoint(k) for k in range(data.GetNumberOfPoints())]


def main():
    mitraltest.load_plugin(globals())
    from paraview.simple import (CSVReader, ExtractSurface, OpenDataFile, SaveData, Threshold)
    check(check_documented("sources", "SlicerMarkupsReader") == 3, "reader properties")
    check(check_documented("filters", "SurfaceToPointCloud") == 5, "filter properties")

    folder = tempfile.mkdtemp(prefix="mitralkit_slicer_")
    leaflet = PointCloudToLeaflet(Input=CSVReader(FileName=[mitraltest.sample("normal_valve")]))
    stl = os.path.join(folder, "leaflets.stl")
    SaveData(stl, proxy=ExtractSurface(Input=leaflet))
    mesh = mitraltest.fetch(leaflet)
    annulus_set = mesh.GetPointData().GetArray("NSET_ANNULUS")
    ring = [mesh.GetPoint(k) for k in range(mesh.GetNumberOfPoints()) if annulus_set.GetValue(k)][::5]
    check(len(ring) == 24, "24 annulus points, got %d" % len(ring))
    markup = {"type": "ClosedCurve", "coordinateSystem": "RAS", "coordinateUnits": "mm",
              "name": "Annulus",
              "controlPoints": [{"id": str(k + 1), "label": "A-%d" % (k + 1),
                                 "position": [-x, -y, z], "positionStatus": "defined"}
                                for k, (x, y, z) in enumerate(ring)]}
    markups = os.path.join(folder, "annulus.mrk.json")
    with open(markups, "w") as handle:
        json.dump({"@schema": SCHEMA, "markups": [markup]}, handle, indent=2)

    annulus = OpenDataFile(markups)
    check(annulus is not None and annulus.GetXMLName() == "SlicerMarkupsReader",
          "OpenDataFile('.mrk.json') did not pick the Slicer Markups Reader: %s"
          % (annulus.GetXMLName() if annulus else None))
    check(annulus.OutputCoordinateSystem == "LPS", "the reader's default output system is LPS")
    curve = mitraltest.fetch(annulus)
    check(curve.GetNumberOfPoints() == 24 and curve.GetNumberOfLines() == 1, "annulus curve read")
    check(max(abs(a - b) for p, q in zip(ring, [curve.GetPoint(k) for k in range(24)])
              for a, b in zip(p, q)) < 1e-9, "RAS -> LPS conversion")
    labels = curve.GetPointData().GetAbstractArray("Label")
    check(labels.GetValue(0) == "A-1", "labels")

    surface = OpenDataFile(stl)
    cloud = SurfaceToPointCloud(Input=surface, Annulus=annulus)
    points = cloud_points(cloud)
    check(len(points) == 360, "360 cloud points, got %d" % len(points))
    rebuilt = mitraltest.fetch(PointCloudToLeaflet(Input=cloud))
    original = mitraltest.fetch(ExtractSurface(Input=leaflet))
    distance = worst_distance(rebuilt, original)
    print("round trip through STL and .mrk.json: rebuilt nodes %.4f mm from the original" % distance)
    check(rebuilt.GetNumberOfCells() == 3360 and distance < 0.1, "round trip %.4f mm" % distance)

    # The leaflets as two surfaces (unstructured grids from Threshold), then one again.
    anterior = Threshold(Input=leaflet, Scalars=["CELLS", "ELSET_ANTERIOR"],
                         LowerThreshold=0.5, UpperThreshold=1.5)
    posterior = Threshold(Input=leaflet, Scalars=["CELLS", "ELSET_POSTERIOR"],
                          LowerThreshold=0.5, UpperThreshold=1.5)
    split = SurfaceToPointCloud(Input=[anterior, posterior], Annulus=annulus)
    two = cloud_points(split)
    single = cloud_points(SurfaceToPointCloud(Input=leaflet, Annulus=annulus))
    gap = max(math.dist(p, q) for p, q in zip(two, single))
    print("two leaflet surfaces vs one: %.3g mm" % gap)
    check(len(two) == 360 and gap < 1e-6, "two surfaces give the cloud of one (%.3g mm)" % gap)
    split.Input = [leaflet]
    again = cloud_points(split)
    check(len(again) == 360 and max(math.dist(p, q) for p, q in zip(again, single)) < 1e-9,
          "re-setting the surfaces keeps the annulus")


mitraltest.run(main)
