"""scripts/plan_repair.py on one sample valve: every candidate closed and ranked, the CSV, the
plot and the state written, and the planning promise for that valve checked:
- p2_prolapse: a P2 repair (resection or neochordae) ranks above no repair;
- dilated_annulus: a ring ranks above no repair;
- normal_valve: no repair never ranks below a repair that removes tissue;
and the time it took (printed by plan_repair.py) is reported.

    /usr/bin/python3 TestPlanRepair.py PYTHON SCRIPT VALVE.csv OUT
"""
import csv
import os
import re
import subprocess
import sys


def main():
    python, script, valve, out = sys.argv[1:5]
    name = os.path.splitext(os.path.basename(valve))[0]
    run = subprocess.run([python, script, valve, "--out", out], stdout=subprocess.PIPE,
                         stderr=subprocess.STDOUT, universal_newlines=True, timeout=900)
    print(run.stdout)
    assert run.returncode == 0, "plan_repair exited with %d" % run.returncode
    with open(os.path.join(out, "plan.csv")) as handle:
        rows = list(csv.DictReader(handle))
    assert len(rows) == 15, "%d candidates, expected 15" % len(rows)
    timed = re.search(r"plan_repair: 15 candidates in ([0-9.]+) s on (\d+) worker", run.stdout)
    assert timed, "no time in the output"
    rings = sorted(float(r["RingSize"]) for r in rows if r["procedure"].startswith("ring-"))
    assert len(set(rings)) == 5 and rings[-1] - rings[0] == 8.0, "ring sizes %s" % rings
    for row in rows:
        assert row["status"] == "done", "%s: %s" % (row["procedure"], row["error"])
    converged = [r["closed.Converged"] == "1" for r in rows]
    assert converged == sorted(converged, reverse=True), "a candidate that did not converge ranks above one that did"
    assert rows[[r["procedure"] for r in rows].index("none")]["closed.Converged"] == "1", "the valve itself did not converge"
    ranks = [int(r["rank"]) for r in rows]
    assert ranks == sorted(ranks) == list(range(1, len(rows) + 1)), "ranks %s" % ranks
    for produced in ("plan.png", "plan.pvsm"):
        path = os.path.join(out, produced)
        assert os.path.getsize(path) > 1000, "%s missing or empty" % path
    rank = {r["procedure"]: int(r["rank"]) for r in rows}
    none = rank["none"]
    if name == "p2_prolapse":
        best = min(v for k, v in rank.items() if "P2" in k and ("quadrangular" in k or "neochordae" in k))
        assert best < none, "the best P2 repair ranks %d, no repair %d" % (best, none)
        print("holds: a P2 repair (rank %d) ranks above no repair (rank %d)" % (best, none))
    elif name == "dilated_annulus":
        best = min(v for k, v in rank.items() if k.startswith("ring-") or "+ring" in k)
        assert best < none, "the best ring ranks %d, no repair %d" % (best, none)
        print("holds: a ring (rank %d) ranks above no repair (rank %d)" % (best, none))
    elif name == "normal_valve":
        removing = [int(r["rank"]) for r in rows if float(r["removed_area"] or 0) > 0]
        assert all(none < k for k in removing), "no repair %d, tissue-removing repairs %s" % (none, removing)
        print("holds: no repair (rank %d) ranks above every repair that removes tissue %s" % (none, removing))
    print("15 candidates in %s s on %s worker processes" % timed.groups())
    print("PASSED")


try:
    main()
except Exception as error:
    print("FAILED: %s" % error)
    sys.exit(1)
