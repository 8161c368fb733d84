"""The cohort on varied valves and deliberately bad clouds: every good case done, every bad one
a failed row with its reason, exit status 1 naming the count; a rerun skips the finished cases;
two MPI ranks share the queue and write the serial CSV (apart from timings and paths); the
procedures of filters this build lacks fail as rows, not as a crash.

    python3 TestCohortQueue.py serial PVBATCH COHORT_SCRIPT FAMILY_DIR WORK_DIR
    python3 TestCohortQueue.py mpi PVBATCH MPIRUN COHORT_SCRIPT WORK_DIR   (after serial)
"""
import csv
import glob
import json
import os
import random
import re
import shutil
import subprocess
import sys
import time
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mitraltest
from mitraltest import check

# Varied valves: a D-shaped 24 x 8 cloud in a random pose, asymmetric commissures (30 x 10),
# tracing noise on jittered columns (36 x 10), a closed valve in a random pose (40 x 10).
FAMILY = {"n02_dshape_24x8": (24, 8), "a03_asym_70_285_30x10": (30, 10),
          "x01_noisy_jitter_36x10": (36, 10), "c03_closed_posed_40x10": (40, 10)}
PROCEDURES = ["none", "quadrangular-P2"]
# Bad clouds and the reason their rows must give.
BAD = {"bad_empty": "is an empty file",
       "bad_shuffled": "no column count C x R shows a clear jump",
       "bad_nan": "non-finite"}
REPAIRS = {"ring-auto": "Annuloplasty", "ring-28": "Annuloplasty",
          "edge-to-edge-A2P2": "EdgeToEdgeRepair", "neochordae-P2": "ChordaeEdit",
          "rupture-P2": "ChordaeEdit", "quadrangular-P2+ring-auto": "Annuloplasty",
          "rupture-P2+neochordae-P2+ring-auto": "ChordaeEdit", "clefts+rupture-P2": "ScallopClefts"}


def write_cloud(path, points):
    with open(path, "w") as handle:
        handle.write("x,y,z\n")
        for p in points:
            handle.write("%s,%s,%s\n" % tuple(p))


def read_points(path):
    with open(path) as handle:
        return [line.strip().split(",") for line in handle.read().splitlines()[1:]]


def make_clouds(folder, family):
    os.makedirs(folder)
    for name in FAMILY:  # the CSV alone: C and R come from the order
        shutil.copy(os.path.join(family, name + ".csv"), folder)
    # A traced valve with a sidecar: C, R and both papillary tips known.
    shutil.copy(mitraltest.sample("normal_valve"), os.path.join(folder, "traced_normal.csv"))
    with open(mitraltest.sample("normal_valve", ".papillary.json")) as handle:
        known = json.load(handle)
    with open(os.path.join(folder, "traced_normal.json"), "w") as handle:
        json.dump({"columns": 36, "rows": 10, "papillary_muscle_1": known["papillary_muscle_1"],
                   "papillary_muscle_2": known["papillary_muscle_2"],
                   "notes": "sample valve with its papillary tips"}, handle)
    open(os.path.join(folder, "bad_empty.csv"), "w").close()
    points = read_points(mitraltest.sample("normal_valve"))
    shuffled = list(points)
    random.Random(5).shuffle(shuffled)
    write_cloud(os.path.join(folder, "bad_shuffled.csv"), shuffled)
    points[123][2] = "nan"
    write_cloud(os.path.join(folder, "bad_nan.csv"), points)


def cohort(args, out, procedures, *extra, ranks=0):
    command = [args["pvbatch"], args["script"], "--clouds", args["clouds"], "--procedures",
               ",".join(procedures), "--out", out, "--no-closure", "--resolution", "60x10"]
    if ranks:
        command = [args["mpirun"], "--allow-run-as-root", "--oversubscribe", "-np", str(ranks),
                   args["pvbatch"], "--symmetric"] + command[1:]
    started = time.perf_counter()
    run = subprocess.run(command + list(extra), stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                         universal_newlines=True, timeout=240)
    print("$ %s\n  -> exit %d in %.1f s" % (" ".join(command + list(extra)), run.returncode,
                                           time.perf_counter() - started))
    for line in run.stdout.splitlines():
        if line.startswith("cohort: ") and ("case" in line or "failed" in line):
            print("  | " + line.replace("ERROR", "error"))
    return run.returncode, run.stdout


def table(out):
    with open(os.path.join(out, "metrics.csv"), newline="") as handle:
        return {(row["valve"], row["procedure"]): row for row in csv.DictReader(handle)}


def without_timing(rows):
    return {key: {k: v for k, v in row.items() if k not in ("seconds", "deck")} for key, row in rows.items()}


def main():
    mode = sys.argv[1]
    if mode == "serial":
        args = dict(zip(["pvbatch", "script", "family", "work"], sys.argv[2:6]))
    else:
        args = dict(zip(["pvbatch", "mpirun", "script", "work"], sys.argv[2:6]))
    work = args["work"]
    args["clouds"] = os.path.join(work, "clouds")
    good = list(FAMILY) + ["traced_normal"]
    cases = (len(good) + len(BAD)) * len(PROCEDURES)
    failures = len(BAD) * len(PROCEDURES)
    serial = os.path.join(work, "serial")
    if mode == "mpi":
        return parallel_run(args, serial, cases, failures)
    shutil.rmtree(work, ignore_errors=True)
    make_clouds(args["clouds"], args["family"])

    # Serial: every good case done, every bad one a row with its reason, exit status 1.
    status, output = cohort(args, serial, PROCEDURES)
    check(status == 1, "a cohort with failed cases exits with %d, not 1" % status)
    check("cohort: %d of %d cases failed" % (failures, cases) in output, "no failure count in the summary")
    check(re.search(r"%d cases: %d done, %d failed, 0 skipped" % (cases, cases - failures, failures), output),
          "summary line")
    check(len(re.findall(r"\[rank 0\] case \d+/%d " % cases, output)) == cases, "one progress line per case")
    rows = table(serial)
    check(len(rows) == cases, "%d rows, expected %d" % (len(rows), cases))
    for valve in good:
        for procedure in PROCEDURES:
            row = rows[(valve, procedure)]
            check(row["status"] == "done" and row["error"] == "", "%s %s: %s" % (valve, procedure, row["error"]))
            check(os.path.exists(row["deck"]), "deck of %s %s" % (valve, procedure))
            check(float(row["LeafletArea"]) > 200.0, "%s leaflet area %s" % (valve, row["LeafletArea"]))
    for valve, (columns, rows_expected) in FAMILY.items():  # inferred from the order
        check(rows[(valve, "none")]["columns"] == str(columns), "%s: columns %s, expected %d" % (
            valve, rows[(valve, "none")]["columns"], columns))
        check(rows[(valve, "none")]["rows"] == str(rows_expected), "%s: rows" % valve)
    check(rows[("traced_normal", "none")]["columns"] == "36", "sidecar columns")
    # The sidecar's tips are used: the resected valve loses leaflet area, the intact one none.
    check(float(rows[("traced_normal", "quadrangular-P2")]["LeafletArea"]) <
          float(rows[("traced_normal", "none")]["LeafletArea"]), "resection removes tissue")
    for valve, reason in BAD.items():
        for procedure in PROCEDURES:
            row = rows[(valve, procedure)]
            check(row["status"] == "failed" and reason in row["error"],
                  "%s %s: %r does not give %r" % (valve, procedure, row["error"], reason))
            check(row["deck"] == "", "a failed case has no deck")

    # A rerun skips the finished cases (their rows keep their timings) and tries the failed again.
    status, output = cohort(args, serial, PROCEDURES)
    check(status == 1, "rerun exit status %d" % status)
    check(re.search(r"%d cases: 0 done, %d failed, %d skipped" % (cases, failures, cases - failures), output),
          "rerun summary")
    again = table(serial)
    for valve in good:
        check(again[(valve, "none")]["seconds"] == rows[(valve, "none")]["seconds"], "%s was run again" % valve)
    # --force runs them all again.
    status, output = cohort(args, serial, PROCEDURES, "--force")
    check(re.search(r"%d cases: %d done, %d failed, 0 skipped" % (cases, cases - failures, failures), output),
          "--force summary")

    # Independent processes (as a scheduler starts them) sharing a run name: every case run
    # exactly once between them, and the serial CSV.
    shared = os.path.join(work, "independent")
    command = [args["pvbatch"], args["script"], "--clouds", args["clouds"], "--procedures",
               ",".join(PROCEDURES), "--out", shared, "--no-closure", "--resolution", "60x10",
               "--run-id", "job-1"]
    processes = [subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                  universal_newlines=True) for _ in range(2)]
    outputs = [process.communicate(timeout=240)[0] for process in processes]
    taken = [len(re.findall(r"\[rank 0\] case \d+/%d " % cases, output)) for output in outputs]
    print("two independent processes took %s cases" % taken)
    check(sum(taken) == cases, "independent processes ran %s cases, expected %d in all" % (taken, cases))
    check(all(process.returncode == 1 for process in processes), "independent exit status")
    independent, alone = without_timing(table(shared)), without_timing(table(serial))
    differences = ["%s %s: %s" % (key, name, (independent.get(key, {}).get(name), value))
                   for key, row in alone.items() for name, value in row.items()
                   if independent.get(key, {}).get(name) != value]
    check(independent.keys() == alone.keys() and not differences,
          "independent CSV differs from the serial one: %s" % "; ".join(differences[:8]))

    # Every repair procedure on every good valve, and a chained one: each case is done (its
    # filter is in this build), and its row carries the repair's figures.
    repairs = os.path.join(work, "repairs")
    status, output = cohort(args, repairs, list(REPAIRS))
    check(status == 1, "exit status %d with the bad clouds failing" % status)
    rows = table(repairs)
    for procedure, needed in REPAIRS.items():
        for valve in good:
            row = rows[(valve, procedure)]
            check(row["status"] == "done", "%s on %s (%s): %s %s" % (
                procedure, valve, needed, row["status"], row["error"]))
    for valve in good:  # the flail scallop repaired with neochordae under a ring
        row = rows[(valve, "rupture-P2+neochordae-P2+ring-auto")]
        check(float(row["NeochordCount"]) >= 1 and float(row["RingSize"]) >= 24,
              "%s: rupture, neochordae and ring: %s neochordae, ring %s" % (
                  valve, row["NeochordCount"], row["RingSize"]))
        row = rows[(valve, "clefts+rupture-P2")]  # two clefts, in ValveMetrics' row
        check(float(row["CleftCount"]) == 2 and float(row["CleftLength"]) > 0,
              "%s: clefts: %s clefts, %s mm" % (valve, row["CleftCount"], row["CleftLength"]))
    print("%d repair cases done on %d valves" % (len(REPAIRS) * len(good), len(good)))
    # The same in the CalculiX dialect: both dialects' decks of every repair are then read back
    # by meshio (decks.AllReadByMeshio).
    calculix = os.path.join(work, "repairs_calculix")
    status, output = cohort(args, calculix, list(REPAIRS), "--dialect", "CalculiX")
    rows = table(calculix)
    for procedure in REPAIRS:
        for valve in good:
            check(rows[(valve, procedure)]["status"] == "done", "CalculiX %s on %s: %s" % (
                procedure, valve, rows[(valve, procedure)]["error"]))


def parallel_run(args, serial, cases, failures):
    """Two ranks on the serial run's clouds: the same CSV apart from timings and paths, and the
    queue gave both ranks cases."""
    parallel = os.path.join(args["work"], "parallel")
    shutil.rmtree(parallel, ignore_errors=True)
    status, output = cohort(args, parallel, PROCEDURES, ranks=2)
    check(status != 0, "the MPI run with failed cases exits with %d" % status)
    check("cohort: %d of %d cases failed" % (failures, cases) in output, "MPI failure count")
    check(without_timing(table(parallel)) == without_timing(table(serial)),
          "the MPI and serial CSVs differ")
    ranks = {json.load(open(p))["_rank"] for p in glob.glob(os.path.join(parallel, ".rows", "*.json"))}
    check(ranks == {0, 1}, "cases ran on ranks %s" % sorted(ranks))
    print("2 ranks wrote the serial CSV (%d cases); cases on ranks %s" % (cases, sorted(ranks)))


mitraltest.run(main)
