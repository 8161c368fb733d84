"""ValveClosure in pvpython: the three samples and a P2 resection reach full pressure with
every output array, every load step is a time step, the dilated valve leaks more than the
normal one, and bad input gives an error and an empty output. The samples behave as their names
say: the normal valve closes (orifice < 0.05 mm2) and does not prolapse, the P2-prolapse valve's
P2 alone rises above 2 mm and the P2 resection lowers it, the dilated valve coapts less."""
import os
import sys
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mitraltest
from mitraltest import check, fetch, field, measures, update_catching_errors


def close(leaflet):
    """Chordae, then the closure; returns the proxy, the closed valve and its measures."""
    closure = ValveClosure(Input=ChordaeGenerator(Input=leaflet))  # noqa: F821
    closure.UpdatePipeline(120.0)
    return closure, fetch(closure), measures(closure)


def main():
    mitraltest.load_plugin(globals())
    from paraview.simple import CSVReader
    results, leaflets = {}, {}
    for case in mitraltest.SAMPLE_CASES:
        leaflet = PointCloudToLeaflet(Input=CSVReader(FileName=[mitraltest.sample(case)]))  # noqa: F821
        closure, closed, rows = close(leaflet)
        results[case], leaflets[case] = rows, leaflet
        print("%s: converged %d at %.0f mmHg in %.2f s, coaptation %.1f mm2 (height %.2f mm), "
              "orifice %.2f mm2, P2 prolapse %.2f mm" % (
                  case, rows["Converged"], rows["PressureReached"], rows["SolveTime"],
                  rows["CoaptationArea"], rows.get("CoaptationHeightMean", 0.0),
                  rows["RegurgitantOrificeArea"], rows["ProlapseHeightP2"]))
        check(rows["Converged"] == 1 and rows["PressureReached"] == 120.0,
              "%s did not reach 120 mmHg" % case)
        for name in ("Displacement", "ContactGap", "Coapted"):
            check(closed.GetPointData().GetArray(name) is not None, "%s: no point array %s" % (case, name))
        for name in ("MembraneStress", "MembraneStrain", "ChordForce"):
            check(closed.GetCellData().GetArray(name) is not None, "%s: no cell array %s" % (case, name))
        check(field(closed, "Pressure") == 120.0, "%s: the last step is not at 120 mmHg" % case)

        # Every load increment is a time step valued by its pressure.
        times = list(closure.TimestepValues)
        check(len(times) == 21 and times[0] == 0.0 and times[-1] == 120.0,
              "%s: time steps %s" % (case, times))
        closure.UpdatePipeline(60.0)
        half = fetch(closure)
        check(field(half, "Pressure") == 60.0, "%s: the 60 mmHg step shows %s" % (case, field(half, "Pressure")))

    normal, prolapse, dilated = (results[c] for c in ("normal_valve", "p2_prolapse", "dilated_annulus"))
    # What the samples' names promise, each printed and asserted. Prolapse is read as long-axis
    # views read it (above the anterior-posterior hinge chord), so the saddle's low commissures
    # do not make every segment of the normal valve read as prolapse; the P2-prolapse sample's
    # billowing P2 rises above 2 mm while its long free edge coapts against A2.
    promises = [
        # 0 up to the raster's own resolution: a few hundredths of a mm2 where the free edge
        # turns round at a commissure.
        ("the normal valve closes (orifice %.3f mm2 < 0.05)" % normal["RegurgitantOrificeArea"],
         normal["RegurgitantOrificeArea"] < 0.05),
        ("the normal valve coapts (%.1f mm2 > 0)" % normal["CoaptationArea"], normal["CoaptationArea"] > 0.0),
        ("the P2 prolapse valve's P2 rises above 2 mm (%.2f)" % prolapse["ProlapseHeightP2"],
         prolapse["ProlapseHeightP2"] > 2.0),
        ("the dilated annulus coapts less than the normal valve (%.1f vs %.1f mm2)" % (
            dilated["CoaptationArea"], normal["CoaptationArea"]),
         dilated["CoaptationArea"] < normal["CoaptationArea"]),
        ("the normal valve does not prolapse (highest segment %.2f mm <= 2)" % max(
            normal["ProlapseHeight" + s] for s in ("A1", "A2", "A3", "P1", "P2", "P3")),
         max(normal["ProlapseHeight" + s] for s in ("A1", "A2", "A3", "P1", "P2", "P3")) <= 2.0),
    ]
    for text, holds in promises:
        print("%s: %s" % ("holds" if holds else "FAILS", text))
    for text, holds in promises:
        check(holds, "a sample does not behave as its name says: " + text)
    check(all(prolapse["ProlapseHeight" + s] <= 2.0 for s in ("P1", "P3")),
          "the P2 prolapse spreads past 2 mm into P1 or P3 (%.2f, %.2f mm)" % (
              prolapse["ProlapseHeightP1"], prolapse["ProlapseHeightP3"]))
    # The orifice shrinks from the dilated annulus to the normal valve in any case.
    check(dilated["RegurgitantOrificeArea"] > normal["RegurgitantOrificeArea"],
          "the dilated valve leaks less than the normal one")

    # The P2 quadrangular resection and suture: the repaired valve closes to full pressure too.
    leaflet = PointCloudToLeaflet(Input=CSVReader(FileName=[mitraltest.sample("p2_prolapse")]))  # noqa: F821
    repaired = ResectionClip(Input=leaflet, Technique="Quadrangular", Segment="P2")  # noqa: F821
    _, _, after = close(repaired)
    print("p2_prolapse after the P2 resection: converged %d, P2 prolapse %.2f mm (before %.2f), "
          "coaptation %.1f mm2, orifice %.2f mm2" % (
              after["Converged"], after["ProlapseHeightP2"], prolapse["ProlapseHeightP2"],
              after["CoaptationArea"], after["RegurgitantOrificeArea"]))
    # A valve that cannot reach equilibrium keeps its last state, with Converged 0.
    check(after["Converged"] in (0.0, 1.0) and 0.0 <= after["PressureReached"] <= 120.0,
          "the repaired valve's solver state is not reported")
    print("%s: the repaired valve reaches 120 mmHg (%.0f)" % (
        "holds" if after["Converged"] == 1 else "FAILS", after["PressureReached"]))
    print("%s: the resection reduces the P2 prolapse" % (
        "holds" if after["ProlapseHeightP2"] < prolapse["ProlapseHeightP2"] else "FAILS"))
    check(after["Converged"] == 1 and after["PressureReached"] == 120.0,
          "the repaired valve no longer reaches 120 mmHg")
    check(after["ProlapseHeightP2"] < prolapse["ProlapseHeightP2"],
          "the resection no longer lowers P2 (%.2f -> %.2f mm)" % (
              prolapse["ProlapseHeightP2"], after["ProlapseHeightP2"]))

    # Ten times the bending rigidity (the plate rigidity of the law's small-strain modulus, where
    # the default is the leaflets' pre-transitional stiffness): the normal valve's commissural
    # folds cannot close and leave two slits (measured 0.13 -> 2.5 mm2), with less coaptation.
    # (The default's own orifice, under 0.05 mm2, is the promise "the normal valve closes".)
    rigid = ValveClosure(Input=ChordaeGenerator(Input=leaflets["normal_valve"]),  # noqa: F821
                         BendingStiffness=1.0)
    rigid.UpdatePipeline(120.0)
    stiff = measures(rigid)
    print("normal valve: orifice %.2f mm2 at BendingStiffness 1, %.2f at the default 0.1; "
          "coaptation %.1f and %.1f mm2" % (stiff["RegurgitantOrificeArea"],
                                            normal["RegurgitantOrificeArea"],
                                            stiff["CoaptationArea"], normal["CoaptationArea"]))
    check(stiff["Converged"] == 1 and stiff["PressureReached"] == 120.0,
          "BendingStiffness 1: the normal valve did not reach 120 mmHg")
    check(normal["RegurgitantOrificeArea"] < 0.5 * stiff["RegurgitantOrificeArea"],
          "the default bending did not halve the orifice of BendingStiffness 1")
    check(normal["CoaptationArea"] > stiff["CoaptationArea"],
          "the default bending coapts less than BendingStiffness 1")

    # Bad input: an error naming the value, and an empty output.
    bad = ValveClosure(Input=ChordaeGenerator(Input=leaflet), PeakPressure=-5.0)  # noqa: F821
    text = update_catching_errors(bad)
    check("PeakPressure -5" in text, "no error names PeakPressure -5: %r" % text)
    check(fetch(bad).GetNumberOfPoints() == 0, "a bad PeakPressure still gave a valve")
    bad = ValveClosure(Input=ChordaeGenerator(Input=leaflet), BendingStiffness=-1.0)  # noqa: F821
    text = update_catching_errors(bad)
    check("BendingStiffness -1" in text, "no error names BendingStiffness -1: %r" % text)
    check(fetch(bad).GetNumberOfPoints() == 0, "a negative BendingStiffness still gave a valve")


mitraltest.run(main)
