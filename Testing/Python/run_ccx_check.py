#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""Runs CalculiX on a MitralKit CalculiX deck and checks what it computed.

Usage: /usr/bin/python3 run_ccx_check.py DECK [--ccx PATH] [--timeout SECONDS]

In a temporary folder: `ccx -i job` must print "Job finished" and exit 0; the .frd results must
hold finite displacements for every step; every suture pair (a CUT_EDGE_1 node and the
CUT_EDGE_2 node whose prescribed target coincides with its own) must be closed to a gap below
1e-3 mm at the end of the suture step and still at the end of the analysis; and the last step
must end at the total time of all *STATIC steps, i.e. the pressure step reached the full load
the deck asks for (reported in MPa and mmHg). When the steps are damped dynamic, the damping
forces alpha m v at the end must carry less than 1 % of the pressure resultant: the motion has
settled onto the static equilibrium. Prints PASSED on success.
"""
import argparse
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

MMHG = 1.33322e-4  # MPa
GAP_LIMIT = 1e-3  # mm
SETTLED_SHARE = 0.01  # of the pressure resultant, the damping's at the end of a dynamic step


def data_lines(lines, start):
    """Data lines of the keyword at index start (comments skipped), and the next index."""
    out, i = [], start + 1
    while i < len(lines) and not (lines[i].startswith("*") and not lines[i].startswith("**")):
        if lines[i].strip() and not lines[i].startswith("**"):
            out.append([field.strip() for field in lines[i].split(",")])
        i += 1
    return out, i


def read_deck(path):
    """Nodes, node sets, steps (each its period, whether it is dynamic, prescribed suture
    displacements, the pressure its *DLOAD applies, None without one, and "full_load", the
    fraction of the step by which the *DLOAD's amplitude first reaches its peak, 1 without one),
    the peak pressure, grounded springs, shells and the inertia: the first *DENSITY, *DAMPING
    ALPHA (0 without one) and *SHELL SECTION thickness."""
    with open(path) as f:
        lines = f.read().splitlines()
    nodes, sets, steps, pressure = {}, {}, [], None
    springs, stiffness, spring_set, shells = {}, {}, None, []
    inertia = {"density": 0.0, "alpha": 0.0, "thickness": 0.0}
    used = set()
    amplitudes = {}  # name: the time of its first peak, as a fraction of the step
    i = 0
    while i < len(lines):
        line = lines[i]
        keyword = line.split(",")[0].strip().upper()
        if not line.startswith("*") or line.startswith("**"):
            i += 1
            continue
        rows, nxt = data_lines(lines, i)
        params = line.upper().replace(" ", "")
        if keyword == "*ELEMENT":  # every node an element uses (the .frd holds those)
            used.update(int(v) for row in rows for v in row[1:] if v)
        if keyword == "*NODE":
            for row in rows:
                nodes[int(row[0])] = tuple(float(v) for v in row[1:4])
        elif keyword == "*NSET":
            name = re.search(r"NSET=([A-Z0-9_]+)", params).group(1)
            sets[name] = [int(v) for row in rows for v in row if v]
        elif keyword == "*ELEMENT" and re.search(r"TYPE=S[34]R?(,|$)", params):
            shells += [[int(v) for v in row[1:]] for row in rows]
        elif keyword == "*ELEMENT" and "TYPE=SPRING1" in params:
            spring_set = re.search(r"ELSET=([A-Z0-9_]+)", params).group(1)
            springs[spring_set] = [int(row[1]) for row in rows]
        elif keyword == "*SPRING" and "NONLINEAR" not in params:  # not the neochord cables
            name = re.search(r"ELSET=([A-Z0-9_]+)", params).group(1)
            stiffness[name] = (int(rows[0][0]), float(rows[1][0]))
        elif keyword == "*DENSITY" and not inertia["density"]:
            inertia["density"] = float(rows[0][0])
        elif keyword == "*DAMPING" and not inertia["alpha"]:
            inertia["alpha"] = float(re.search(r"ALPHA=([-+0-9.EeDd]+)", params).group(1))
        elif keyword == "*SHELL SECTION" and not inertia["thickness"]:
            inertia["thickness"] = float(rows[0][0])
        elif keyword == "*AMPLITUDE":
            values = [float(v) for row in rows for v in row if v]
            pairs = list(zip(values[0::2], values[1::2]))
            peak = max(a for _, a in pairs)
            amplitudes[re.search(r"NAME=([A-Z0-9_]+)", params).group(1)] = next(
                t for t, a in pairs if a == peak)
        elif keyword == "*STEP":
            steps.append({"period": None, "prescribed": {}, "pressure": None, "full_load": 1.0})
        elif keyword in ("*STATIC", "*DYNAMIC") and steps:
            steps[-1]["period"] = float(rows[0][1]) if rows and len(rows[0]) > 1 else 1.0
            steps[-1]["dynamic"] = keyword == "*DYNAMIC"
        elif keyword == "*BOUNDARY" and steps:
            for row in rows:
                if row[0].isdigit() and len(row) == 4:
                    steps[-1]["prescribed"].setdefault(int(row[0]), [0.0, 0.0, 0.0])
                    steps[-1]["prescribed"][int(row[0])][int(row[1]) - 1] = float(row[3])
        elif keyword == "*DLOAD" and steps:
            pressure = steps[-1]["pressure"] = abs(float(rows[0][2]))
            named = re.search(r"AMPLITUDE=([A-Z0-9_]+)", params)
            if named:
                steps[-1]["full_load"] = amplitudes[named.group(1)]
        i = nxt
    grounded = [(node, stiffness[name][0], stiffness[name][1])
                for name, ids in springs.items() for node in ids]
    # Nodes on no element (a neochord cable's interior) are held and left out of the .frd.
    nodes = {n: p for n, p in nodes.items() if n in used}
    return nodes, sets, steps, pressure, grounded, shells, inertia


def area_vector(points):
    """Half the sum of the edge cross products of a polygon: its area times its unit normal."""
    area = [0.0, 0.0, 0.0]
    for a, b in zip(points, points[1:] + points[:1]):
        cross = (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])
        for k in range(3):
            area[k] += 0.5 * cross[k]
    return area


def pressure_resultant(shells, position, pressure):
    """The pressure's resultant (N) on the shells at the given node positions."""
    load = [0.0, 0.0, 0.0]
    for corners in shells:
        area = area_vector([position(n) for n in corners])
        for k in range(3):
            load[k] += pressure * area[k]
    return load


def damping_share(shells, position, pressure, velocities, inertia):
    """How much of the pressure the damping still carries at the end of a damped dynamic step:
    the sum over leaflet nodes of |alpha m v| (masses lumped from the shells' areas) over the
    pressure resultant; and the largest speed (mm/s)."""
    mass = {}
    for corners in shells:
        area = math.hypot(*area_vector([position(n) for n in corners]))
        for n in corners:
            mass[n] = mass.get(n, 0.0) + inertia["density"] * inertia["thickness"] * area / len(corners)
    damping = sum(inertia["alpha"] * m * math.hypot(*velocities[n]) for n, m in mass.items())
    load = math.hypot(*pressure_resultant(shells, position, pressure))
    return damping / max(load, 1e-300), max(math.hypot(*velocities[n]) for n in mass)


def read_results(path, name):
    """[(step, total time, {node: (x, y, z)})] for every result block NAME (e.g. DISP) of a .frd."""
    blocks, step, when, data = [], None, None, None
    with open(path) as f:
        for line in f:
            if line.startswith("    1PSTEP"):
                step = int(line.split()[-1])
            elif line.startswith("  100C"):
                when = float(line[12:24])
            elif line.startswith(" -4"):
                data = {} if line.split()[1] == name else None
            elif line.startswith(" -1") and data is not None:
                text = line[13:].rstrip("\n")
                values = tuple(float(text[k:k + 12]) for k in range(0, 36, 12))
                data[int(line[3:13])] = values
            elif line.startswith(" -3") and data is not None:
                blocks.append((step, when, data))
                data = None
    return blocks


def suture_pairs(nodes, sets, prescribed):
    """Each CUT_EDGE_1 node with the CUT_EDGE_2 node whose prescribed target is nearest."""
    def target(n):
        d = prescribed.get(n, (0.0, 0.0, 0.0))
        return tuple(nodes[n][k] + d[k] for k in range(3))
    side2 = sets.get("CUT_EDGE_2", [])
    pairs = []
    for a in sets.get("CUT_EDGE_1", []):
        ta = target(a)
        b = min(side2, key=lambda n: math.dist(ta, target(n)))
        pairs.append((a, b))
    return pairs


def worst_gap(nodes, pairs, displacements):
    def position(n):
        return tuple(nodes[n][k] + displacements[n][k] for k in range(3))
    return max((math.dist(position(a), position(b)) for a, b in pairs), default=0.0)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("deck")
    parser.add_argument("--ccx", default="/usr/bin/ccx")
    parser.add_argument("--timeout", type=float, default=600.0)
    args = parser.parse_args()
    nodes, sets, steps, pressure, grounded, shells, inertia = read_deck(args.deck)
    settling = bool(steps) and steps[-1].get("dynamic") and pressure
    assert steps, "the deck has no *STEP"
    work = tempfile.mkdtemp(prefix="mitralkit-ccx-")
    try:
        shutil.copy(args.deck, os.path.join(work, "job.inp"))
        env = dict(os.environ)
        env.setdefault("OMP_NUM_THREADS", str(os.cpu_count() or 1))
        start = time.time()
        run = subprocess.run([args.ccx, "-i", "job"], cwd=work, env=env, capture_output=True,
                             text=True, timeout=args.timeout)
        seconds = time.time() - start
        log = run.stdout + run.stderr
        errors = [line.strip() for line in log.splitlines() if "*ERROR" in line]
        print(f"ccx ran {seconds:.1f} s (OMP_NUM_THREADS={env['OMP_NUM_THREADS']}), "
              f"exit code {run.returncode}")
        assert "Job finished" in log, "ccx did not finish: " + "; ".join(errors or log[-800:].splitlines())
        assert run.returncode == 0, f"ccx exit code {run.returncode}"
        blocks = read_results(os.path.join(work, "job.frd"), "DISP")
        velocities = read_results(os.path.join(work, "job.frd"), "VELO") if settling else []
    finally:
        shutil.rmtree(work, ignore_errors=True)

    assert blocks, "no displacement results in job.frd"
    for step, when, data in blocks:
        assert len(data) == len(nodes), f"step {step}: {len(data)} displaced nodes of {len(nodes)}"
        for n, u in data.items():
            assert all(math.isfinite(v) for v in u), f"step {step}: node {n} displacement {u}"
    last_step, last_time, last = blocks[-1]
    biggest = max(math.sqrt(sum(v * v for v in u)) for u in last.values())
    expected_time = sum(step["period"] or 1.0 for step in steps)
    assert last_step == len(steps), f"results end in step {last_step} of {len(steps)}"
    assert abs(last_time - expected_time) < 1e-6 * expected_time, \
        f"the analysis stopped at total time {last_time} of {expected_time}"
    dynamic = sum(1 for step in steps if step.get("dynamic"))
    kind = "static" if not dynamic else "damped dynamic" if dynamic == len(steps) else \
        f"({len(steps) - dynamic} static, then {dynamic} damped dynamic)"
    print(f"{len(steps)} {kind} steps completed; largest displacement {biggest:.4g} mm")
    if pressure is not None:
        print(f"pressure step reached its full load {pressure:.6g} MPa = {pressure / MMHG:.4g} mmHg")

    def position(n):
        return [nodes[n][k] + last[n][k] for k in range(3)]
    if settling:
        # Settled: at the end of the hold the damping forces alpha m v are a sliver of the load.
        assert velocities and velocities[-1][0] == len(steps), "no velocities for the last step"
        share, fastest = damping_share(shells, position, pressure, velocities[-1][2], inertia)
        print(f"damping carries {100 * share:.2g} % of the pressure resultant at the end "
              f"(largest speed {fastest:.3g} mm/s)")
        assert share < SETTLED_SHARE, "the damped motion has not settled onto the equilibrium"
    if grounded and pressure:
        # The follower pressure's resultant on the deformed leaflets against the springs' pull.
        load = pressure_resultant(shells, position, pressure)
        spring = [0.0, 0.0, 0.0]
        for node, dof, k in grounded:
            spring[dof - 1] += k * last[node][dof - 1]
        share = math.hypot(*spring) / max(math.hypot(*load), 1e-300)
        print(f"stabilising springs ({len(grounded)}) carry {100 * share:.2g} % of the "
              f"{math.hypot(*load):.4g} N pressure resultant")
    pairs = suture_pairs(nodes, sets, steps[0]["prescribed"]) if "CUT_EDGE_1" in sets else []
    if pairs:
        suture_end = [data for step, when, data in blocks if step == 1][-1]
        gap_suture = worst_gap(nodes, pairs, suture_end)
        gap_final = worst_gap(nodes, pairs, last)
        print(f"{len(pairs)} suture pairs: largest gap {gap_suture:.3g} mm after the suture step, "
              f"{gap_final:.3g} mm at the end")
        assert gap_suture < GAP_LIMIT and gap_final < GAP_LIMIT, "a suture pair stays open"
    print("PASSED")
    return 0


if __name__ == "__main__":
    sys.exit(main())
