"""Writes the CalculiX decks the ccx tests solve: the three sample valves, intact and after a
P2 quadrangular resection, leaflet + chordae, with the default writer properties (the intact
dilated valve at half the peak pressure, see below), and the normal valve with the default
A2-P2 edge-to-edge stitch, with its P2 chordae cut, with P2 neochordae, with scallop clefts
and with an annuloplasty ring.

    pvpython WriteSampleDecks.py OUTPUT_DIR
"""
import os
import sys
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mitraltest


def main():
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    mitraltest.load_plugin(globals())
    from paraview.simple import CSVReader, SaveData
    for case in mitraltest.SAMPLE_CASES:
        leaflet = PointCloudToLeaflet(Input=CSVReader(FileName=[mitraltest.sample(case)]))
        # The intact dilated valve, with its commissures detected at +-90 deg, stops at about
        # 75 % of 120 mmHg in ccx 2.20 (too many cutbacks): its deck is solved to 60 mmHg.
        fraction = 0.5 if case == "dilated_annulus" else 1.0
        SaveData(os.path.join(out, case + ".inp"), proxy=ChordaeGenerator(Input=leaflet),
                 Dialect="CalculiX", CalculixPressureFraction=fraction)
        clip = ResectionClip(Input=leaflet, BoxCenter=[-12, 0, -3], BoxSize=[14, 8, 32])
        SaveData(os.path.join(out, case + "_p2_resection.inp"), proxy=ChordaeGenerator(Input=clip),
                 Dialect="CalculiX")
        print("wrote the CalculiX decks of", case)
    # A repair procedure beyond resection: the default A2-P2 stitch on the normal valve.
    valve = ChordaeGenerator(Input=PointCloudToLeaflet(
        Input=CSVReader(FileName=[mitraltest.sample("normal_valve")])))
    SaveData(os.path.join(out, "normal_valve_edge_to_edge.inp"), proxy=EdgeToEdgeRepair(Input=valve),
             Dialect="CalculiX")
    # And a flail P2: its chordae cut (ChordaeEdit).
    SaveData(os.path.join(out, "normal_valve_rupture_p2.inp"),
             proxy=ChordaeEdit(Input=valve, CutChordae=1, Segment="P2"), Dialect="CalculiX")
    # Four ePTFE neochordae on P2, its native chordae cut (ChordaeEdit).
    SaveData(os.path.join(out, "normal_valve_neochordae_p2.inp"),
             proxy=ChordaeEdit(Input=valve, Segment="P2", AddNeochordae=1, NeochordCount=4),
             Dialect="CalculiX")
    # And the posterior scallops separated by clefts to half the leaflet height (ScallopClefts).
    SaveData(os.path.join(out, "normal_valve_clefts.inp"),
             proxy=ScallopClefts(Input=valve, CleftDepth=0.5), Dialect="CalculiX")
    # And a complete saddle annuloplasty ring, sized by the valve (AutoSize): its deck's steps
    # are damped dynamics (CalculixProcedure Automatic).
    SaveData(os.path.join(out, "normal_valve_ring.inp"), proxy=Annuloplasty(Input=valve),
             Dialect="CalculiX")
    print("wrote the CalculiX decks of normal_valve with an edge-to-edge stitch, a flail P2, P2 "
          "neochordae, scallop clefts and an annuloplasty ring")


mitraltest.run(main)
