"""AbaqusWriter from pvpython as users call it: SaveData('x.inp', ...) and AbaqusWriter(...), both
dialects, read back by meshio with the same node, element and set counts; a resected valve
gets its suture step; a failed write leaves an existing deck untouched."""
import os
import shutil
import sys
import tempfile
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mitraltest
from mitraltest import check, fetch, members


def meshio_counts(path):
    """meshio's view of a deck; the CalculiX dialect's grounded SPRING1 stabilisers (no part of
    the valve mesh, unknown to meshio 5) are left out first, as check_deck_meshio.py does."""
    import io
    from meshio.abaqus._abaqus import read_buffer
    from check_deck_meshio import without_springs
    with open(path) as handle:
        text, springs = without_springs(handle.read())
    mesh = read_buffer(io.StringIO(text))
    cells = {}
    for block in mesh.cells:
        cells[block.type] = cells.get(block.type, 0) + len(block.data)
    return len(mesh.points), cells, mesh.point_sets, mesh.cell_sets


def exposed_properties():
    """The vtkAbaqusWriter properties of the AbaqusWriter proxy (XML/AbaqusWriter.xml), but its
    input and file name."""
    import xml.etree.ElementTree as ElementTree
    xml = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "XML", "AbaqusWriter.xml")
    writer = next(ElementTree.parse(xml).iter("WriterProxy"))
    return [prop.get("name") for prop in writer
            if prop.tag.endswith("VectorProperty") and prop.get("name") != "FileName"]


def main():
    mitraltest.load_plugin(globals())
    from paraview.simple import CSVReader, Delete, SaveData
    folder = tempfile.mkdtemp(prefix="mitralkit-decks-")
    try:
        for case in mitraltest.SAMPLE_CASES:
            leaflet = PointCloudToLeaflet(Input=CSVReader(FileName=[mitraltest.sample(case)]))
            valve = ChordaeGenerator(Input=leaflet)
            mesh = fetch(valve)
            abaqus = os.path.join(folder, case + ".inp")
            SaveData(abaqus, proxy=valve, Dialect="Abaqus")
            calculix = os.path.join(folder, case + "_ccx.inp")
            writer = AbaqusWriter(Input=valve, FileName=calculix, Dialect="CalculiX")
            writer.UpdatePipeline()
            for path in (abaqus, calculix):
                nodes, cells, point_sets, cell_sets = meshio_counts(path)
                check(nodes == mesh.GetNumberOfPoints(), "%s: meshio reads %d nodes" % (path, nodes))
                check(cells.get("triangle", 0) == 3360, "%s: %s" % (path, cells))
                check(cells.get("line", 0) == 720, "%s: %s" % (path, cells))
                for name in ("ANNULUS", "FREE_EDGE", "PAPILLARY_1", "PAPILLARY_2"):
                    check(name in point_sets or name.lower() in point_sets, "%s: node set %s missing" % (path, name))
                for name in ("ANTERIOR", "POSTERIOR", "P2", "CHORDAE_MAIN", "CHORDAE_SUB"):
                    check(name in cell_sets or name.lower() in cell_sets, "%s: element set %s missing" % (path, name))
            with open(abaqus) as handle:
                text = handle.read().upper()
            for keyword in ("*HEADING", "*ANISOTROPIC HYPERELASTIC, FUNG-ORTHOTROPIC", "*SHELL SECTION",
                            "*ORIENTATION", "*SOLID SECTION", "*AMPLITUDE", "*DSLOAD", "*FRICTION",
                            "NLGEOM", "*DENSITY"):
                check(keyword in text, "%s lacks %s" % (abaqus, keyword))
            check("*STEP" in text and "SUTURE" not in text.split("*STEP", 1)[1][:200],
                  "an intact valve must not get a suture step")
            print("%s: Abaqus and CalculiX decks read back by meshio (%d nodes)" % (case, mesh.GetNumberOfPoints()))

        # A resected valve: cut-edge sets and a suture step before the cardiac cycle.
        leaflet = PointCloudToLeaflet(Input=CSVReader(FileName=[mitraltest.sample("p2_prolapse")]))
        repaired = ChordaeGenerator(Input=ResectionClip(Input=leaflet, Segment="P2"))
        deck = os.path.join(folder, "repaired.inp")
        SaveData(deck, proxy=repaired)
        _, _, point_sets, _ = meshio_counts(deck)
        check(any(k.upper() == "CUT_EDGE_1" for k in point_sets), "CUT_EDGE_1 missing")
        with open(deck) as handle:
            text = handle.read().upper()
        check(text.find("SUTURE") > 0 and text.find("SUTURE") < text.rfind("*DSLOAD"), "no suture step first")

        # An unwritable path is an error naming the deck, and nothing is created or damaged.
        # The deck's folder is a regular file: no one, root included, can create a file below
        # it (a folder without write permission would not stop root, as CI runs).
        locked = os.path.join(folder, "locked")
        os.mkdir(locked)
        stand_in = os.path.join(locked, "decks")
        with open(stand_in, "w") as handle:
            handle.write("precious\n")
        unwritable = os.path.join(stand_in, "valve.inp")
        writer = AbaqusWriter(Input=repaired, FileName=unwritable)
        code, error = mitraltest.write_catching_errors(writer)
        Delete(writer)
        check(code != 0 and unwritable in error and "Not a directory" in error,
              "an unwritable path: error code %d, %r" % (code, error))
        with open(stand_in) as handle:
            check(handle.read() == "precious\n", "a failed write damaged the file in its way")
        check(os.listdir(locked) == ["decks"], "a failed write left %s" % os.listdir(locked))
        print("an unwritable path: %s" % error.strip().rsplit(": ", 1)[-1])
        existing = os.path.join(locked, "valve.inp")
        with open(existing, "w") as handle:
            handle.write("precious\n")
        # Points only (vertex cells) cannot become a deck: an error, and the old file stays.
        from paraview.simple import TableToPoints
        points = TableToPoints(Input=CSVReader(FileName=[mitraltest.sample("normal_valve")]),
                               XColumn="x", YColumn="y", ZColumn="z")
        SaveData(existing, proxy=points)
        with open(existing) as handle:
            check(handle.read() == "precious\n", "a failed write damaged the existing deck")
        check(sorted(os.listdir(locked)) == ["decks", "valve.inp"], "a temporary file was left behind")

        # PrintSelf names every property the proxy has, with its value.
        writer = AbaqusWriter(Input=repaired, FileName=existing, Dialect="CalculiX",
                              ShellSectionPoints=7, CalculixLeafletSpring=0.00025,
                              CalculixChordae="Cables")
        printed = str(mitraltest.deck_writer(writer))
        names = ["FileName"] + exposed_properties()
        check(len(names) > 20, "only %d writer properties found" % len(names))
        lines = [line.strip() for line in printed.splitlines()]
        missing = [n for n in names
                   if not any(line.startswith((n + ":", n + " (")) for line in lines)]
        check(not missing, "PrintSelf leaves out %s:\n%s" % (missing, printed))
        for text in ("Dialect: CalculiX", "ShellSectionPoints: 7", "CalculixLeafletSpring: 0.00025",
                     "PeakSystolicPressure: 120 mmHg", "CalculixLeafletLaw: Yeoh",
                     "CalculixChordae: Cables"):
            check(text in printed, "PrintSelf lacks %r:\n%s" % (text, printed))
        # The cables reach the deck: no beam is left, each chain is one SPRINGA.
        cabled = os.path.join(folder, "cables.inp")
        SaveData(cabled, proxy=repaired, Dialect="CalculiX", CalculixChordae="Cables")
        with open(cabled) as handle:
            text = handle.read()
        check("TYPE=B31" not in text and "*ELEMENT, TYPE=SPRINGA, ELSET=CHORD_CABLE_" in text,
              "CalculixChordae Cables still writes beams")
        Delete(writer)
        print("PrintSelf covers the %d properties of the writer" % len(names))
    finally:
        shutil.rmtree(folder, ignore_errors=True)


mitraltest.run(main)
