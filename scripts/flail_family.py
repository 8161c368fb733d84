#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""A flail P2 on every valve of a family: each valve as traced, with scallop clefts and its P2
chordae cut, and with neochordae on P2 as well, closed by ValveClosure at 120 mmHg; prints a
Markdown table of ProlapseHeightP2, the regurgitant orifice and the pressure reached.

    PYTHONPATH=build/lib/python /usr/bin/python3 scripts/flail_family.py build/valve_family

The family is the one `Testing/ValveFamily/valve_family.py --out DIR` writes (the test suite's
fixture `family.Generate` writes it to build/valve_family). Each valve is meshed at 120 x 15 as
the repair plan meshes it, its column count from its sidecar.
"""
import argparse
import glob
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

CANDIDATES = ("none", "clefts+rupture-P2", "clefts+rupture-P2+neochordae-P2")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("family", help="folder of the family's NAME.csv clouds")
    parser.add_argument("--only", default="", help="comma-separated valve names (default: all)")
    parser.add_argument("--check", action="store_true",
                        help="exit with status 1 unless every closure reaches 120 mmHg")
    args = parser.parse_args()
    from mitralkit import MitralKitFilters as filters
    import plan_repair

    clouds = sorted(glob.glob(os.path.join(args.family, "*.csv")))
    only = [name for name in args.only.split(",") if name]
    if only:
        clouds = [c for c in clouds if os.path.splitext(os.path.basename(c))[0] in only]
    if not clouds:
        sys.exit("flail_family.py: no NAME.csv clouds in %s" % args.family)
    print("| valve | as traced: ProlapseHeightP2, orifice | clefts, P2 cut | + neochordae P2 |")
    print("|---|---|---|---|")
    started = time.perf_counter()
    counts = {"converged": 0, "closures": 0, "flail above 2 mm": 0, "flail rises": 0}
    for cloud in clouds:
        name = os.path.splitext(os.path.basename(cloud))[0]
        valve = plan_repair.build_valve(filters, cloud, (120, 15))
        cells, heights = [], []
        for candidate in CANDIDATES:
            row, _ = plan_repair.close_candidate(filters, valve, candidate)
            value = lambda key: float(row.get("closed." + key, "nan"))
            reached = value("PressureReached")
            converged = value("Converged") == 1.0
            counts["closures"] += 1
            counts["converged"] += converged
            heights.append(value("ProlapseHeightP2"))
            cells.append("%.2f mm, %.1f mm²%s" % (
                heights[-1], value("RegurgitantOrificeArea"),
                "" if converged else " (**stopped at %.0f mmHg**)" % reached))
        counts["flail above 2 mm"] += heights[1] > 2.0
        counts["flail rises"] += heights[1] > heights[0]
        print("| %s | %s |" % (name, " | ".join(cells)), flush=True)
    print("\n%d valves, %d of %d closures converged at 120 mmHg; the flail P2 above 2 mm on %d, "
          "higher than as traced on %d; %.0f s" % (
              len(clouds), counts["converged"], counts["closures"], counts["flail above 2 mm"],
              counts["flail rises"], time.perf_counter() - started))
    if args.check:
        failed = counts["closures"] - counts["converged"]
        print("PASSED" if failed == 0 else "FAILED: %d closures stopped short of 120 mmHg" % failed)
        sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
