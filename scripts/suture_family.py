"""The suture of a P2 resection on every valve of a family: how far the suture stretches the cut
edges, and the largest membrane stress of the closed valve, resected and resected with the
automatic ring; prints a Markdown table.

    PYTHONPATH=build/lib/python /usr/bin/python3 scripts/suture_family.py build/valve_family

The suture stretch is the largest ratio, over the kept elements' edges along a cut side, of the
edge's length with SutureDisplacement applied to its length before. The family is the one
`Testing/ValveFamily/valve_family.py --out DIR` writes (the test suite's fixture family.Generate
writes it to build/valve_family); each valve is meshed at 120 x 15 as the repair plan meshes it.
"""
import argparse
import glob
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

CANDIDATES = ("quadrangular-P2", "quadrangular-P2+ring-auto")


def suture_stretch(resected):
    """Largest stretch of a cut-side edge by the suture's prescribed motion."""
    points, data = resected.GetPoints(), resected.GetPointData()
    suture = data.GetArray("SutureDisplacement")
    sides = [data.GetArray(name) for name in ("NSET_CUT_EDGE_1", "NSET_CUT_EDGE_2")]
    if suture is None or None in sides:
        return float("nan")
    worst = 0.0
    for c in range(resected.GetNumberOfCells()):
        cell = resected.GetCell(c)
        n = cell.GetNumberOfPoints()
        for k in range(n if n >= 3 else 0):
            a, b = cell.GetPointId(k), cell.GetPointId((k + 1) % n)
            if not any(side.GetValue(a) and side.GetValue(b) for side in sides):
                continue
            x, y = points.GetPoint(a), points.GetPoint(b)
            u, v = suture.GetTuple3(a), suture.GetTuple3(b)
            before = sum((y[i] - x[i]) ** 2 for i in range(3)) ** 0.5
            after = sum((y[i] + v[i] - x[i] - u[i]) ** 2 for i in range(3)) ** 0.5
            worst = max(worst, after / before) if before > 0.0 else worst
    return worst


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("family", help="folder of the family's NAME.csv clouds")
    parser.add_argument("--only", default="", help="comma-separated valve names (default: all)")
    args = parser.parse_args()
    from mitralkit import MitralKitFilters as filters
    import cohort
    import plan_repair

    clouds = sorted(glob.glob(os.path.join(args.family, "*.csv")))
    only = [name for name in args.only.split(",") if name]
    clouds = [c for c in clouds if not only or os.path.splitext(os.path.basename(c))[0] in only]
    if not clouds:
        sys.exit("suture_family.py: no NAME.csv clouds in %s" % args.family)
    print("| valve | suture stretch | %s |" % " | ".join(
        "%s: largest stress (MPa)" % c for c in CANDIDATES))
    print("|---|---|" + "---|" * len(CANDIDATES))
    started = time.perf_counter()
    for cloud in clouds:
        name = os.path.splitext(os.path.basename(cloud))[0]
        valve = plan_repair.build_valve(filters, cloud, (120, 15))
        messages = cohort.Messages()
        source = plan_repair.producer(valve.leaflet)
        for _, function, match in cohort.parse_procedure(CANDIDATES[0], filters):
            algorithm = function(filters, messages, match)
            algorithm.SetInputConnection(source.GetOutputPort(0))
            messages.update(algorithm, match.group(0))
            source = algorithm
        cells = ["%.2f" % suture_stretch(source.GetOutputDataObject(0))]
        for candidate in CANDIDATES:
            row, _ = plan_repair.close_candidate(filters, valve, candidate)
            value = lambda key: float(row.get("closed." + key, "nan"))
            cells.append("%.3g%s" % (value("MaxMembraneStress"), "" if value("Converged") == 1.0
                                     else " (stopped at %.0f mmHg)" % value("PressureReached")))
        print("| %s | %s |" % (name, " | ".join(cells)), flush=True)
    print("\n%d valves in %.0f s" % (len(clouds), time.perf_counter() - started))


if __name__ == "__main__":
    main()
