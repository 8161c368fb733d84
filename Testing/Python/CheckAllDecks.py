#!/usr/bin/python3
"""Every deck the test suite wrote in this run is read by meshio, an independent reader that
resolves every set id against the nodes and elements, and holds nodes and elements. ctest runs
it as decks.AllReadByMeshio, after the tests of the fixture `written_decks`, on exactly the
files those tests write (Testing/Python/CMakeLists.txt names them); a named deck that is missing
fails. CalculiX-dialect decks of the sample valves are solved by the ccx.* tests; Abaqus-dialect
decks use the Fung law and general contact, which ccx cannot run.

    /usr/bin/python3 CheckAllDecks.py DECK...
"""
import io
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from check_deck_meshio import without_springs  # noqa: E402
from meshio.abaqus._abaqus import read_buffer  # noqa: E402


def main():
    decks = sys.argv[1:]
    if not decks:
        print("FAILED: no decks named")
        return 1
    bad = []
    for deck in decks:
        if not os.path.isfile(deck):
            bad.append("%s: was not written" % deck)
            continue
        with open(deck) as handle:
            text, _ = without_springs(handle.read())
        try:
            mesh = read_buffer(io.StringIO(text))
            elements = sum(len(block.data) for block in mesh.cells)
            if len(mesh.points) == 0 or elements == 0:
                bad.append("%s: %d nodes, %d elements" % (deck, len(mesh.points), elements))
        except Exception as error:  # meshio raises on any inconsistency
            bad.append("%s: %s" % (deck, error))
    print("%d decks named, %d read by meshio" % (len(decks), len(decks) - len(bad)))
    for line in bad:
        print("BAD", line)
    if bad:
        print("FAILED: %d of %d decks missing or unreadable" % (len(bad), len(decks)))
        return 1
    print("PASSED")
    return 0


sys.exit(main())
