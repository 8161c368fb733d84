"""ChordaeGenerator's papillary properties survive a ParaView state: set, saved as .pvsm, loaded
into a fresh session, the proxy and its VTK object agree, and the chordae hang from the set tips
where AutoPlacePapillaryMuscles is off and from the estimated tips where it is on, even with
tips set (setting a tip never turns the automatic placement off behind the proxy's back).

    pvpython TestChordaeStateRoundTrip.py save FOLDER   # builds the chain, checks, saves
    pvpython TestChordaeStateRoundTrip.py load FOLDER   # a new pvpython: loads and checks again

Needs the `mitralkit` package on PYTHONPATH, to read the VTK objects' own properties.
"""
import os
import sys
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mitraltest
from mitraltest import check, fetch

# Below the annulus plane (z = 0), on either side of the valve: the sample's documented tips
# and a second pair that differs from every estimate.
MANUAL = {"PapillaryMuscle1": [-4.2, 10.2, -30.590021], "PapillaryMuscle2": [-4.2, -10.2, -30.590021]}
IGNORED = {"PapillaryMuscle1": [3.0, 7.5, -21.25], "PapillaryMuscle2": [3.0, -7.5, -21.25]}


def reported_tips(proxy):
    data = fetch(proxy)
    return [list(data.GetFieldData().GetArray(name).GetTuple3(0)) for name in ("PapillaryTip1", "PapillaryTip2")]


def tip_nodes(proxy):
    """The positions of the two tip nodes (NSET_PAPILLARY_1/2) in the output."""
    data = fetch(proxy)
    tips = []
    for name in ("NSET_PAPILLARY_1", "NSET_PAPILLARY_2"):
        members = data.GetPointData().GetArray(name)
        ids = [k for k in range(data.GetNumberOfPoints()) if members.GetValue(k) == 1]
        check(len(ids) == 1, "%s has %d nodes" % (name, len(ids)))
        tips.append(list(data.GetPoint(ids[0])))
    return tips


def check_agrees(proxy, label, auto, tips):
    """Proxy and VTK object hold the same AutoPlacePapillaryMuscles and tips."""
    from mitralkit import MitralKitFilters  # noqa: F401 (wraps the plugin's classes for Python)
    vtk_object = proxy.GetClientSideObject()
    check(vtk_object.IsA("vtkChordaeGenerator") and hasattr(vtk_object, "GetAutoPlacePapillaryMuscles"),
          "%s: the VTK object is not a wrapped vtkChordaeGenerator: %s" % (label, type(vtk_object)))
    check(proxy.AutoPlacePapillaryMuscles == auto,
          "%s: the proxy has AutoPlacePapillaryMuscles %s" % (label, proxy.AutoPlacePapillaryMuscles))
    check(bool(vtk_object.GetAutoPlacePapillaryMuscles()) == bool(auto),
          "%s: the VTK object has AutoPlacePapillaryMuscles %s, the proxy %s"
          % (label, vtk_object.GetAutoPlacePapillaryMuscles(), proxy.AutoPlacePapillaryMuscles))
    for name, value in tips.items():
        in_proxy = list(proxy.GetPropertyValue(name))
        in_object = list(getattr(vtk_object, "Get" + name)())
        check(in_proxy == value and in_object == value,
              "%s: %s is %s in the proxy and %s in the VTK object, set %s" % (label, name, in_proxy, in_object, value))


def check_chain(find):
    manual, ignored, reference = find("ManualTips"), find("TipsSetAutoOn"), find("AutoTips")
    check_agrees(manual, "ManualTips", 0, MANUAL)
    check_agrees(ignored, "TipsSetAutoOn", 1, IGNORED)
    set_tips = [MANUAL["PapillaryMuscle1"], MANUAL["PapillaryMuscle2"]]
    check(reported_tips(manual) == set_tips, "ManualTips reports %s, set %s" % (reported_tips(manual), set_tips))
    check(tip_nodes(manual) == set_tips, "ManualTips hangs its chordae from %s" % tip_nodes(manual))
    estimated = reported_tips(reference)
    for other in (set_tips, [IGNORED["PapillaryMuscle1"], IGNORED["PapillaryMuscle2"]]):
        check(all(max(abs(a - b) for a, b in zip(tip, given)) > 0.1 for tip, given in zip(estimated, other)),
              "the estimated tips %s lie at set ones %s: the test cannot tell them apart" % (estimated, other))
    check(reported_tips(ignored) == estimated,
          "TipsSetAutoOn reports %s, the estimate is %s" % (reported_tips(ignored), estimated))
    check(tip_nodes(ignored) == tip_nodes(reference), "TipsSetAutoOn's tip nodes are not the estimate's")
    print("manual tips %s; automatic tips %s (with tips set too)" % (set_tips, estimated))


def main():
    step, folder = sys.argv[1:3]
    state = os.path.join(folder, "chordae.pvsm")
    mitraltest.load_plugin(globals())
    from paraview.simple import CSVReader, FindSource, LoadState, SaveState
    if step == "save":
        cloud = CSVReader(registrationName="Cloud", FileName=[mitraltest.sample("normal_valve")])
        leaflet = PointCloudToLeaflet(registrationName="Leaflet", Input=cloud)  # noqa: F821
        ChordaeGenerator(registrationName="AutoTips", Input=leaflet)  # noqa: F821
        manual = ChordaeGenerator(registrationName="ManualTips", Input=leaflet)  # noqa: F821
        manual.AutoPlacePapillaryMuscles = 0
        manual.PapillaryMuscle1 = MANUAL["PapillaryMuscle1"]
        manual.PapillaryMuscle2 = MANUAL["PapillaryMuscle2"]
        ignored = ChordaeGenerator(registrationName="TipsSetAutoOn", Input=leaflet)  # noqa: F821
        ignored.AutoPlacePapillaryMuscles = 1
        ignored.PapillaryMuscle1 = IGNORED["PapillaryMuscle1"]
        ignored.PapillaryMuscle2 = IGNORED["PapillaryMuscle2"]
        check_chain(FindSource)
        SaveState(state)
        check(os.path.getsize(state) > 1000, "no state written to %s" % state)
        print("saved %s" % state)
    elif step == "load":
        check(FindSource("ManualTips") is None, "the session is not fresh")
        LoadState(state)
        check_chain(FindSource)
        print("loaded %s: proxies and VTK objects agree" % state)
    else:
        raise SystemExit("unknown step %r (save or load)" % step)


mitraltest.run(main)
