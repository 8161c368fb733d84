#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""Reads a MitralKit deck (either dialect) with meshio and checks its node and element counts.

Usage: /usr/bin/python3 check_deck_meshio.py DECK NODES ELEMENTS

meshio is an independent reader: it resolves every *NSET/*ELSET id against the *NODE and
*ELEMENT ids, so a deck it reads with the expected counts has consistent 1-based ids. meshio does
not know CalculiX's grounded SPRING1 elements (the static stabiliser of the CalculiX dialect,
no part of the valve mesh) nor its SPRINGA neochord cables (each doubling a neochord's beams);
their blocks are left out before reading, and counted apart.
Prints PASSED on success.
"""
import io
import sys

from meshio.abaqus._abaqus import read_buffer


def without_springs(text):
    """The deck without its *ELEMENT, TYPE=SPRING1 and SPRINGA blocks, and the number of springs
    left out."""
    kept, springs, skipping = [], 0, False
    for line in text.splitlines(keepends=True):
        if line.startswith("*") and not line.startswith("**"):
            words = line.upper().replace(" ", "")
            skipping = words.startswith("*ELEMENT,") and (
                "TYPE=SPRING1" in words or "TYPE=SPRINGA" in words)
        elif skipping and line.strip():
            springs += 1
        if not skipping:
            kept.append(line)
    return "".join(kept), springs


def main():
    if len(sys.argv) != 4:
        print(__doc__)
        return 2
    deck, nodes, elements = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
    with open(deck) as f:
        text, springs = without_springs(f.read())
    mesh = read_buffer(io.StringIO(text))
    cells = sum(len(block.data) for block in mesh.cells)
    types = {}
    for block in mesh.cells:
        types[block.type] = types.get(block.type, 0) + len(block.data)
    print(f"{deck}: {len(mesh.points)} nodes, {cells} elements {types}, "
          f"{len(mesh.point_sets)} node sets, {len(mesh.cell_sets)} element sets, "
          f"{springs} stabilising springs left out")
    assert len(mesh.points) == nodes, f"expected {nodes} nodes, meshio read {len(mesh.points)}"
    assert cells == elements, f"expected {elements} elements, meshio read {cells}"
    for name, ids in mesh.point_sets.items():
        assert len(ids) > 0, f"node set {name} is empty"
    print("PASSED")
    return 0


if __name__ == "__main__":
    sys.exit(main())
