"""The whole chain, with ParaView's distributed pipeline, writes the same deck as a serial run.

    mpirun -np 2 pvbatch TestDistributedDeck.py write parallel.inp   (reader data on rank 0 only)
    pvpython TestDistributedDeck.py write serial.inp
    pvpython TestDistributedDeck.py compare parallel.inp serial.inp  (identical apart from the heading)
"""
import os
import sys
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mitraltest
from mitraltest import check, deck_body


def write(path):
    mitraltest.load_plugin(globals())
    from paraview.simple import CSVReader, SaveData
    leaflet = PointCloudToLeaflet(Input=CSVReader(FileName=[mitraltest.sample("p2_prolapse")]))
    chordae = ChordaeGenerator(Input=leaflet)
    clip = ResectionClip(Input=chordae, Segment="P2")
    repaired = ChordaeGenerator(Input=clip)
    SaveData(path, proxy=repaired, Dialect="Abaqus")
    SaveData(path.replace(".inp", "_ccx.inp"), proxy=repaired, Dialect="CalculiX")


def compare(a, b):
    for suffix in ("", "_ccx"):
        pa, pb = a.replace(".inp", suffix + ".inp"), b.replace(".inp", suffix + ".inp")
        la, lb = deck_body(pa), deck_body(pb)
        check(len(la) > 1000, "%s is too short to be a valve deck" % pa)
        diff = [k for k, (x, y) in enumerate(zip(la, lb)) if x != y]
        check(len(la) == len(lb) and not diff,
              "%s and %s differ (%d vs %d lines, first difference at line %s)" % (
                  pa, pb, len(la), len(lb), diff[0] if diff else "-"))
        print("%s == %s (%d lines)" % (pa, pb, len(la)))


def main():
    if sys.argv[1] == "write":
        write(sys.argv[2])
    else:
        compare(sys.argv[2], sys.argv[3])


mitraltest.run(main)
