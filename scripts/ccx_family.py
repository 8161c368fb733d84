#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""CalculiX on the valve family: the CalculiX deck of every valve and procedure, solved by ccx,
and one table row per case.

    PYTHONPATH=build/lib/python /usr/bin/python3 scripts/ccx_family.py --out OUT
        [--only n01_baseline_36x10,p05_prolapse_P2_36x10] [--procedures none,quadrangular-P2]
        [--timeout 300] [--threads 2] [--resolution 120x15]

The family comes from Testing/ValveFamily/valve_family.py (OUT/family, written once; the
members chosen are copied to OUT/clouds, without the generator's truth files), the decks from
scripts/cohort.py (--dialect CalculiX --no-closure, OUT/decks), and each deck is solved in its
own folder OUT/runs/CASE by `ccx -i job` with a wall-clock limit. A row says how far the
pressure step got: `Job finished` or how ccx stopped (its last *ERROR line, or the limit), the
pressure reached (the last converged increment of the step that carries the *DLOAD, as a
fraction of the time by which the *DLOAD's amplitude peaks, read from the deck: the whole step
without an amplitude, the first half of a damped dynamic step; times
the deck's peak pressure), the increments and the cutbacks
(attempts that did not converge, marked U in the .sta file) ccx needed, and the wall-clock time. The table goes to stdout and
to OUT/ccx_family.md; the exit status is the number of cases that did not reach full pressure.
"""
import argparse
import csv
import os
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "Testing", "Python"))

from run_ccx_check import MMHG, read_deck  # noqa: E402  (the deck reader of the ccx tests)


def read_status(path):
    """([(step, increment, step time)] of every converged increment, the count of attempts ccx
    cut back) of a .sta file; an attempt that did not converge is marked with a U."""
    rows, cutbacks = [], 0
    if not os.path.exists(path):
        return rows, cutbacks
    with open(path) as handle:
        for line in handle:
            fields = line.split()
            if len(fields) == 7 and fields[0].isdigit():
                if fields[2].endswith("U"):
                    cutbacks += 1
                else:
                    rows.append((int(fields[0]), int(fields[1]), float(fields[5])))
    return rows, cutbacks


def solve(deck, folder, timeout, threads):
    """One ccx run; its row (status, pressure reached, increments, cutbacks, seconds)."""
    os.makedirs(folder, exist_ok=True)
    job = os.path.join(folder, "job.inp")
    shutil.copy(deck, job)
    env = dict(os.environ, OMP_NUM_THREADS=str(threads))
    started = time.perf_counter()
    try:
        run = subprocess.run(["ccx", "-i", "job"], cwd=folder, env=env, stdout=subprocess.PIPE,
                             stderr=subprocess.STDOUT, universal_newlines=True, timeout=timeout)
        log, code = run.stdout, run.returncode
    except subprocess.TimeoutExpired as expired:  # its output comes as bytes even in text mode
        output = expired.stdout or b""
        log = output.decode(errors="replace") if isinstance(output, bytes) else output
        code = None
    seconds = time.perf_counter() - started
    with open(os.path.join(folder, "ccx.log"), "w") as handle:
        handle.write(log)
    steps = read_deck(job)[2]
    loaded = [k for k, step in enumerate(steps) if step["pressure"] is not None]
    status, cutbacks = read_status(os.path.join(folder, "job.sta"))
    reached, peak = 0.0, 0.0
    if loaded:
        index = loaded[-1]
        period, peak = steps[index]["period"] or 1.0, steps[index]["pressure"]
        times = [row[2] for row in status if row[0] == index + 1]
        # The pressure is full once the *DLOAD's amplitude peaks (a damped dynamic step's rises
        # over the first half of its step, then holds); without an amplitude, at the step's end.
        ramp = steps[index]["full_load"] * period
        reached = min(1.0, max(times) / ramp) if times else 0.0
    errors = [line.strip() for line in log.splitlines() if "*ERROR" in line]
    if code is None:
        outcome = "stopped at the %d s limit" % timeout
    elif "Job finished" in log and code == 0:
        outcome = "Job finished"
    else:
        outcome = errors[-1] if errors else "exit %s" % code
    return {"status": outcome, "pressure": reached, "mmhg": reached * peak / MMHG,
            "increments": len(status), "cutbacks": cutbacks,
            "seconds": seconds}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", required=True)
    parser.add_argument("--only", default="", help="comma-separated family members (default all)")
    parser.add_argument("--procedures", default="none,quadrangular-P2,triangular-A2",
                        help="cohort procedures (default none,quadrangular-P2,triangular-A2)")
    parser.add_argument("--timeout", type=int, default=300, help="seconds per ccx run")
    parser.add_argument("--threads", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--resolution", default="120x15")
    args = parser.parse_args()
    family, clouds = os.path.join(args.out, "family"), os.path.join(args.out, "clouds")
    decks = os.path.join(args.out, "decks")
    if not os.path.isdir(family):
        subprocess.run([sys.executable, os.path.join(ROOT, "Testing", "ValveFamily",
                                                     "valve_family.py"), "--out", family],
                       check=True, stdout=subprocess.DEVNULL)
    members = [m for m in args.only.split(",") if m] or sorted(
        name[:-4] for name in os.listdir(family) if name.endswith(".csv"))
    os.makedirs(clouds, exist_ok=True)
    for member in members:
        if not os.path.exists(os.path.join(family, member + ".csv")):
            parser.error("no family member %s in %s" % (member, family))
        shutil.copy(os.path.join(family, member + ".csv"), clouds)
    cohort = subprocess.run([sys.executable, os.path.join(HERE, "cohort.py"), "--clouds", clouds,
                             "--procedures", args.procedures, "--out", decks, "--dialect",
                             "CalculiX", "--no-closure", "--resolution", args.resolution],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            universal_newlines=True)
    with open(os.path.join(decks, "metrics.csv"), newline="") as handle:
        cases = [row for row in csv.DictReader(handle)]
    lines = ["| case | procedure | ccx | pressure reached | increments | cutbacks | wall s |",
             "|---|---|---|---|---|---|---|"]
    print("\n".join(lines), flush=True)
    short = 0
    for case in sorted(cases, key=lambda row: (row["valve"], row["procedure"])):
        name = "%s_%s" % (case["valve"], case["procedure"])
        if case["status"] != "done" or not case["deck"]:
            row = "| %s | %s | no deck: %s | — | — | — | — |" % (
                case["valve"], case["procedure"], case["error"])
            short += 1
        else:
            result = solve(case["deck"], os.path.join(args.out, "runs", name), args.timeout,
                           args.threads)
            full = result["pressure"] >= 1.0 - 1e-9 and result["status"] == "Job finished"
            short += 0 if full else 1
            row = "| %s | %s | %s | %.1f %% (%.1f mmHg) | %d | %d | %.0f |" % (
                case["valve"], case["procedure"], result["status"].replace("|", "/"),
                100.0 * result["pressure"], result["mmhg"], result["increments"],
                result["cutbacks"], result["seconds"])
        lines.append(row)
        print(row, flush=True)
    with open(os.path.join(args.out, "ccx_family.md"), "w") as handle:
        handle.write("\n".join(lines) + "\n")
    print("ccx_family: %d of %d cases reached full pressure (cohort exit %d)" % (
        len(cases) - short, len(cases), cohort.returncode))
    return min(short, 125)


if __name__ == "__main__":
    sys.exit(main())
