"""Annuloplasty in pvpython on the dilated-annulus sample: PointCloudToLeaflet ->
ChordaeGenerator -> Annuloplasty. Checks the properties, the AnnulusDisplacement array, the
field data (the AP diameter after the ring is the ring's), the ring tube on output 1, a fixed
size, a posterior band and a bad size; then closes the ringed and the unringed valve with
ValveClosure and prints the coaptation and regurgitant orifice areas of both. Last, a ring
after a P2 resection of the P2-prolapse sample: the suture line follows the ring, and the closed
valve's tissue next to it is not overstretched."""
import os
import sys
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mitraltest
from mitraltest import check, fetch, field, measures, update_catching_errors


def closure_rows(source):
    """ValveClosure at 120 mmHg on `source`: its table as a dict."""
    closure = ValveClosure(Input=source)  # noqa: F821
    closure.UpdatePipeline(120.0)
    return measures(closure)


def metric_rows(source):
    """ValveMetrics' table on `source` as a dict."""
    return measures(ValveMetrics(Input=source), port=0)  # noqa: F821


def annulus_motion(valve):
    """(largest, count of moved) annulus displacements; checks that only annulus nodes move."""
    motion = valve.GetPointData().GetArray("AnnulusDisplacement")
    annulus = valve.GetPointData().GetArray("NSET_ANNULUS")
    check(motion is not None and motion.GetNumberOfComponents() == 3, "no AnnulusDisplacement vector")
    largest, moved = 0.0, 0
    for p in range(valve.GetNumberOfPoints()):
        norm = sum(c * c for c in motion.GetTuple3(p)) ** 0.5
        if annulus.GetValue(p) != 1:
            check(norm == 0.0, "node %d off the annulus moves by %g mm" % (p, norm))
        largest = max(largest, norm)
        moved += norm > 0.0
    return largest, moved


def check_proxy():
    """The proxy is in the Mitral Valve menu, and every property has help text and a domain."""
    from paraview import servermanager
    proxy = servermanager.ProxyManager().NewProxy("filters", "Annuloplasty")
    check(proxy is not None, "no proxy Annuloplasty in group filters")
    menu = proxy.GetHints().FindNestedElementByName("ShowInMenu")
    check(menu is not None and menu.GetAttribute("category") == "Mitral Valve",
          "Annuloplasty is not in the Mitral Valve menu")
    check(proxy.GetDocumentation().GetShortHelp(), "Annuloplasty has no short help")
    iterator = proxy.NewPropertyIterator()
    iterator.Begin()
    names = []
    while not iterator.IsAtEnd():
        prop, key = iterator.GetProperty(), iterator.GetKey()
        documentation = prop.GetDocumentation()
        check(documentation is not None and documentation.GetDescription().strip(),
              "Annuloplasty.%s has no help text" % key)
        domains = prop.NewDomainIterator()
        domains.Begin()
        check(not domains.IsAtEnd(), "Annuloplasty.%s has no domain" % key)
        names.append(key)
        iterator.Next()
    for key in ("Input", "RingType", "RingShape", "RingSize", "AutoSize", "TubeRadius"):
        check(key in names, "Annuloplasty has no property %s" % key)


def main():
    mitraltest.load_plugin(globals())
    from paraview import servermanager
    check_proxy()
    from paraview.simple import CSVReader
    leaflet = PointCloudToLeaflet(Input=CSVReader(FileName=[mitraltest.sample("dilated_annulus")]))  # noqa: F821
    chordae = ChordaeGenerator(Input=leaflet)  # noqa: F821
    ring = Annuloplasty(Input=chordae)  # noqa: F821

    # Properties and their defaults.
    check(ring.RingType == "Complete", "RingType default %r" % ring.RingType)
    check(ring.RingShape == "Saddle", "RingShape default %r" % ring.RingShape)
    check(ring.AutoSize == 1 and ring.RingSize == 30.0, "AutoSize / RingSize defaults %r / %r" % (
        ring.AutoSize, ring.RingSize))
    check(set(ring.GetProperty("RingType").Available) == {"Complete", "PosteriorBand"},
          "RingType entries %r" % ring.GetProperty("RingType").Available)
    check(set(ring.GetProperty("RingShape").Available) == {"Saddle", "Flat"},
          "RingShape entries %r" % ring.GetProperty("RingShape").Available)

    ring.UpdatePipeline()
    before = fetch(chordae)
    valve = fetch(ring)
    check(valve.GetNumberOfPoints() == before.GetNumberOfPoints() and
          valve.GetNumberOfCells() == before.GetNumberOfCells(), "the ring changed the mesh")
    for data, source in ((valve.GetPointData(), before.GetPointData()),
                         (valve.GetCellData(), before.GetCellData())):
        for k in range(source.GetNumberOfArrays()):
            check(data.GetArray(source.GetArrayName(k)) is not None,
                  "array %s was not passed through" % source.GetArrayName(k))
    size = field(valve, "RingSize")
    check(24 <= size <= 40 and size % 2 == 0, "chosen RingSize %g is not a label" % size)
    ap_after = field(valve, "AnteroposteriorDiameterAfterRing")
    check(abs(ap_after - 0.75 * size) <= 0.5, "AP after the ring %.3f mm, ring AP %.3f mm" % (
        ap_after, 0.75 * size))
    largest, moved = annulus_motion(valve)
    annulus_nodes = mitraltest.members(valve.GetPointData(), "NSET_ANNULUS")
    check(moved == annulus_nodes, "%d of %d annulus nodes moved by the complete ring" % (moved, annulus_nodes))
    metrics = metric_rows(chordae)
    print("dilated_annulus: AutoSize chose %g mm (intertrigonal %.2f mm -> %.2f, anterior leaflet %.2f mm -> %.2f); "
          "AP %.2f -> %.2f mm, commissural %.2f -> %.2f mm, perimeter %.2f -> %.2f mm; "
          "largest annulus motion %.2f mm" % (
              size, field(valve, "IntertrigonalDistance"), field(valve, "RingSizeByTrigones"),
              field(valve, "AnteriorLeafletHeight"), field(valve, "RingSizeByLeaflet"),
              metrics["AnteroposteriorDiameter"], ap_after,
              metrics["CommissuralDiameter"], field(valve, "CommissuralDiameterAfterRing"),
              metrics["AnnulusPerimeter"], field(valve, "AnnulusPerimeterAfterRing"), largest))
    # The ring shortens the dilated annulus.
    check(field(valve, "AnnulusPerimeterAfterRing") < metrics["AnnulusPerimeter"],
          "the ring does not shorten the annulus")
    tube = servermanager.Fetch(ring, idx=1)
    check(tube.GetNumberOfPoints() > 100 and tube.GetNumberOfPolys() + tube.GetNumberOfStrips() > 0,
          "the ring tube is empty (%d points)" % tube.GetNumberOfPoints())
    bounds = tube.GetBounds()
    extent = max(bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4])
    check(size < extent < size + 2 * 1.5 + 1.0, "the tube spans %.2f mm for a %g mm ring" % (extent, size))

    # A fixed size: the field data say it, and the AP after the ring follows it.
    ring.AutoSize = 0
    ring.RingSize = 28
    ring.UpdatePipeline()
    fixed = fetch(ring)
    check(field(fixed, "RingSize") == 28.0, "RingSize 28 gave %g" % field(fixed, "RingSize"))
    check(abs(field(fixed, "AnteroposteriorDiameterAfterRing") - 21.0) <= 0.5,
          "AP after a 28 mm ring: %.3f" % field(fixed, "AnteroposteriorDiameterAfterRing"))

    # A posterior band moves the posterior annulus only.
    ring.RingType = "PosteriorBand"
    ring.UpdatePipeline()
    band = fetch(ring)
    _, band_moved = annulus_motion(band)
    check(0 < band_moved < moved, "the band moved %d annulus nodes (the ring %d)" % (band_moved, moved))
    band_tube = servermanager.Fetch(ring, idx=1)
    check(0 < band_tube.GetNumberOfPoints() < tube.GetNumberOfPoints(), "the band tube is not shorter")
    print("posterior band 28 mm: %d of %d annulus nodes moved" % (band_moved, annulus_nodes))

    # A bad size: an error naming it and an empty output.
    bad = Annuloplasty(Input=chordae, AutoSize=0, RingSize=31)  # noqa: F821
    text = update_catching_errors(bad)
    check("RingSize 31" in text, "no error names RingSize 31: %r" % text)
    check(fetch(bad).GetNumberOfPoints() == 0, "a bad RingSize still gave a valve")

    # Closure of the dilated valve without and with the (automatically sized, complete) ring.
    ring.RingType = "Complete"
    ring.AutoSize = 1
    unringed = closure_rows(chordae)
    ringed = closure_rows(ring)
    for name, rows in (("unringed", unringed), ("ringed", ringed)):
        print("dilated_annulus %s: converged %d at %.0f mmHg, CoaptationArea %.2f mm2, "
              "RegurgitantOrificeArea %.2f mm2" % (name, rows["Converged"], rows["PressureReached"],
                                                   rows["CoaptationArea"], rows["RegurgitantOrificeArea"]))
    check(ringed["Converged"] == 1 and unringed["Converged"] == 1, "a closure did not converge")
    # What the ring promises: the ringed valve coapts more and leaks less.
    check(ringed["CoaptationArea"] > unringed["CoaptationArea"],
          "the ringed valve does not coapt more (%.2f vs %.2f mm2)" % (
              ringed["CoaptationArea"], unringed["CoaptationArea"]))
    check(ringed["RegurgitantOrificeArea"] < unringed["RegurgitantOrificeArea"],
          "the ringed valve does not leak less (%.2f vs %.2f mm2)" % (
              ringed["RegurgitantOrificeArea"], unringed["RegurgitantOrificeArea"]))
    check_ring_after_resection()


def check_ring_after_resection():
    """P2 quadrangular resection, chordae, the automatic ring, closure at 120 mmHg."""
    from paraview.simple import CSVReader
    leaflet = PointCloudToLeaflet(Input=CSVReader(FileName=[mitraltest.sample("p2_prolapse")]))  # noqa: F821
    resection = ResectionClip(Input=leaflet, Technique="Quadrangular", Segment="P2")  # noqa: F821
    ring = Annuloplasty(Input=ChordaeGenerator(Input=resection))  # noqa: F821
    valve = fetch(ring)
    data = valve.GetPointData()
    line = data.GetArray("NSET_ANNULUS_SUTURE_LINE")
    check(line is not None, "no NSET_ANNULUS_SUTURE_LINE after a resection and a ring")
    members = [p for p in range(valve.GetNumberOfPoints()) if line.GetValue(p) == 1]
    sides = [data.GetArray("NSET_CUT_EDGE_%d" % k) for k in (1, 2)]
    check(len(members) >= 10 and all(sides[0].GetValue(p) or sides[1].GetValue(p) for p in members),
          "the suture line's %d nodes are not cut-edge nodes" % len(members))
    closure = ValveClosure(Input=ring)  # noqa: F821
    closure.UpdatePipeline(120.0)
    rows = measures(closure)
    strain = fetch(closure).GetCellData().GetArray("MembraneStrain").GetRange(0)[1]
    print("p2_prolapse, P2 resection and ring %g: converged %d, largest MembraneStrain %.3f, "
          "MaxMembraneStress %.1f MPa" % (field(valve, "RingSize"), rows["Converged"], strain,
                                          rows["MaxMembraneStress"]))
    check(rows["Converged"] == 1, "the ring after the resection did not converge")
    # Held where the suture left it, the suture line had stretched the element below the moved
    # annulus to a strain of 0.8 (at a 6 mm width); following the ring, the largest is 0.3.
    check(strain < 0.4, "largest MembraneStrain %.3f after the resection and the ring" % strain)


mitraltest.run(main)
