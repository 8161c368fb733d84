#!/usr/bin/env python3
"""Deterministic generator of synthetic diastolic mitral-valve point clouds.

Three *synthetic* sample valves for MitralKit (real patient data are not
public): normal, Carpentier type I dilated annulus, Carpentier type II P2
prolapse.  Nothing is random; two runs write byte-identical files.

Convention (mm).  +z points from the ventricle to the atrium (the free edge lies
below the annulus).  theta = 0 is the anterior midpoint A2 on +x, theta grows
counter-clockwise about +z, P2 is at theta = pi.  C columns x R rows, point
index c*R + r, column c at theta_c = 2 pi c / C, r = 0 annulus, R-1 free edge.

Model.
* Annulus: ellipse with semi-axes a = AP/2 (x), b = CD/2 (y), sampled at polar
  angle theta (radius a b / sqrt((b cos)^2 + (a sin)^2)), saddle height
  z = (h/2) cos 2 theta: high at A2 and P2, low at the commissures.
* Leaflet height (arc length annulus -> free edge): L = Lc + (La - Lc) max(cos
  theta, 0) + (Lp - Lc) max(-cos theta, 0) with L(0) = La (anterior), L(pi) = Lp
  (posterior) and a notch at the commissures, L(+-pi/2) = Lc: the two leaflets
  are lowest where they meet, as in real valves, so the commissures can be
  found from the data.
* Column: in the half-plane of theta a chord runs down and inward at ALPHA from
  -z (an open funnel), plus a billow beta sin(pi s), s in [0, 1], along the
  normal toward the atrial side (up and toward the axis).  The chord length is
  solved (Newton) so that the arc length is L; rows are equally spaced in arc
  length.  Each column stays in its own half-plane at radius > 0: one closed
  surface, no seam, no self-intersection.
* P2 prolapse: w = 1 within 30 deg of pi, a C2 quintic smoothstep to 0 at
  70 deg; L -> (1 - w) L + w 17 mm and beta -> (1 - w) 1 mm + w 5 mm: enough
  billow that the closed valve's P2 rises above the 2 mm of clinical prolapse
  (ValveClosure, 120 mmHg, default chordae).
* Papillary tips: below the commissures, moved inward to y = +-0.6 b and
  posteriorly to x = -0.3 a (the muscles stand off the posterolateral wall,
  not under the anterior leaflet), at the depth below the mean annulus height
  (bisection) that centres the free-edge-to-nearer-tip distances on 22 mm.
  Tip 1 (anterolateral) has y > 0, tip 2 (posteromedial) y < 0.

Sources.
* PMC7368231 (doi:10.1155/2020/3261714) Table 3, controls: AP 24-29 mm,
  commissural 34-39 mm, annular height 5.6-6.9 mm.  Normal 3-D echo: AP
  30.8 +- 4.4, commissural 35.1 +- 4.9 mm (Sonne et al.); 24 +- 1 / 28 +- 1 mm
  (Kwan et al.), both in "Normal Mitral Valve Anatomy and Measurements" Tab. 5-1.
* Prescott et al., Vessel Plus 2019;3:13 (doi:10.20517/2574-1209.2018.70):
  FE valve with leaflet heights 18 / 11 / 6 mm (anterior / posterior /
  commissures) on an elliptical 34 x 24 mm annulus.
* Gade 2014 (seed thesis) section 2.1.3, its ref. [11]: papillary tip to
  leaflet distance 22 +- 5 mm.

Usage: /usr/bin/python3 Data/make_sample_valves.py [--out DIR] [--columns C]
       [--rows R] [--case NAME]   (no options: the three 36 x 10 cases here)
"""
import argparse
import functools
import json
import os

import numpy as np

ALPHA = np.radians(20.0)      # funnel angle of the chord from -z, inward
TIP_INWARD = 0.6              # tip |y| as a fraction of the commissural semi-axis
TIP_POSTERIOR = 0.3           # tip -x as a fraction of the AP semi-axis
TIP_RANGE = (17.0, 27.0)      # 22 +- 5 mm (Gade 2014, 2.1.3)
MIN_STEP = 0.5                # mm between consecutive points of a column

NORMAL_LEAFLETS = dict(anterior=20.0, posterior=12.5, commissural=7.5, billow=1.0)
CASES = {
    "normal_valve": dict(ap=28.0, cd=34.0, saddle=6.0, prolapse=False,
                         description="Normal diastolic mitral valve (synthetic)."),
    "dilated_annulus": dict(ap=36.0, cd=42.0, saddle=4.5, prolapse=False,
                            description="Carpentier type I: dilated, flattened "
                            "annulus with normal leaflets (synthetic)."),
    "p2_prolapse": dict(ap=28.0, cd=34.0, saddle=6.0, prolapse=True,
                        description="Carpentier type II: P2 prolapse, elongated "
                        "billowing P2 scallop on a normal annulus (synthetic)."),
}
# Expected ranges, asserted at generation time.
NORMAL_RANGES = dict(ap=(24, 31), cd=(28, 39), saddle=(5.6, 6.9), anterior=(18, 23),
                     posterior=(11, 14), commissural=(6, 8))
RANGES = {
    "normal_valve": NORMAL_RANGES,
    "dilated_annulus": dict(NORMAL_RANGES, ap=(34, 38), cd=(40, 44), saddle=(4, 5)),
    "p2_prolapse": dict(NORMAL_RANGES, posterior=(16, 18)),
}
PROLAPSE = dict(inner=np.radians(30.0), outer=np.radians(70.0), height=17.0, billow=5.0)


def _params(case):
    if case not in CASES:
        raise ValueError(f"unknown case {case!r}; choose from {sorted(CASES)}")
    return dict(CASES[case], **NORMAL_LEAFLETS)


def prolapse_weight(theta):
    """C2 window: 1 within PROLAPSE['inner'] of pi, 0 beyond PROLAPSE['outer']."""
    phi = np.abs(np.asarray(theta) % (2 * np.pi) - np.pi)     # distance from P2
    t = np.clip((PROLAPSE["outer"] - phi) / (PROLAPSE["outer"] - PROLAPSE["inner"]), 0, 1)
    return t ** 3 * (10 - 15 * t + 6 * t ** 2)


def annulus(case, theta):
    """Annulus points (n, 3) on the saddle ellipse at polar angles theta."""
    p = _params(case)
    a, b = p["ap"] / 2, p["cd"] / 2
    rho = a * b / np.hypot(b * np.cos(theta), a * np.sin(theta))
    return np.stack([rho * np.cos(theta), rho * np.sin(theta),
                     p["saddle"] / 2 * np.cos(2 * theta)], axis=-1)


def leaflet_height(case, theta):
    """Arc length from annulus to free edge (mm): each leaflet a cosine arch over
    its half of the annulus, meeting the other in a notch at the commissures."""
    p = _params(case)
    lc = p["commissural"]
    height = (lc + (p["anterior"] - lc) * np.maximum(np.cos(theta), 0.0)
              + (p["posterior"] - lc) * np.maximum(-np.cos(theta), 0.0))
    if p["prolapse"]:
        w = prolapse_weight(theta)
        height = (1 - w) * height + w * PROLAPSE["height"]
    return height


def billow(case, theta):
    """Peak atrial-side bulge of each column (mm)."""
    p = _params(case)
    w = prolapse_weight(theta) if p["prolapse"] else np.zeros_like(theta)
    return (1 - w) * p["billow"] + w * PROLAPSE["billow"]


def make_cloud(case, columns=36, rows=10):
    """Return the (columns*rows, 3) cloud of `case`, index c*rows + r."""
    if columns < 8 or rows < 4:
        raise ValueError("need columns >= 8 and rows >= 4")
    theta = 2 * np.pi * np.arange(columns) / columns
    base, length, bulge = annulus(case, theta), leaflet_height(case, theta), billow(case, theta)
    s = np.linspace(0.0, 1.0, 1001)
    bump = (bulge[:, None] * np.pi * np.cos(np.pi * s)) ** 2   # |d(billow)/ds|^2

    def integrate(f):  # cumulative trapezoid rule along s, per column
        steps = 0.5 * (f[:, 1:] + f[:, :-1]) * np.diff(s)
        return np.concatenate([np.zeros((columns, 1)), np.cumsum(steps, axis=1)], axis=1)

    chord = length.copy()
    for _ in range(12):  # Newton: arc length(chord) == leaflet height
        speed = np.sqrt(chord[:, None] ** 2 + bump)
        chord -= (integrate(speed)[:, -1] - length) / integrate(chord[:, None] / speed)[:, -1]
    cum = integrate(np.sqrt(chord[:, None] ** 2 + bump))
    radial = np.stack([np.cos(theta), np.sin(theta), np.zeros(columns)], axis=-1)
    up = np.array([0.0, 0.0, 1.0])
    down_in = -np.sin(ALPHA) * radial - np.cos(ALPHA) * up          # chord direction
    atrial = -np.cos(ALPHA) * radial + np.sin(ALPHA) * up           # billow normal
    cloud = np.empty((columns, rows, 3))
    for c in range(columns):
        s_rows = np.interp(np.linspace(0.0, cum[c, -1], rows), cum[c], s)
        cloud[c] = (base[c] + np.outer(s_rows * chord[c], down_in[c])
                    + np.outer(bulge[c] * np.sin(np.pi * s_rows), atrial[c]))
        cloud[c, 0] = base[c]
    return cloud.reshape(columns * rows, 3)


@functools.lru_cache(maxsize=None)
def _tips(case):
    p = _params(case)
    theta = 2 * np.pi * np.arange(720) / 720
    edge = make_cloud(case, 360, 4)[3::4]               # dense free edge
    x, y = -TIP_POSTERIOR * p["ap"] / 2, TIP_INWARD * p["cd"] / 2
    z_mean = annulus(case, theta)[:, 2].mean()
    low, high = z_mean - edge[:, 2].max(), 80.0         # depth bracket (mm)
    for _ in range(60):  # bisection: centre of the distance range == 22 mm
        depth = 0.5 * (low + high)
        tips = np.array([[x, y, z_mean - depth], [x, -y, z_mean - depth]])
        dist = np.linalg.norm(edge[:, None] - tips[None], axis=2).min(axis=1)
        low, high = (depth, high) if dist.min() + dist.max() < sum(TIP_RANGE) else (low, depth)
    return tuple(map(tuple, tips))


def papillary_tips(case):
    """(tip1, tip2): anterolateral (y > 0) and posteromedial (y < 0) tips."""
    tip1, tip2 = _tips(case)
    return np.array(tip1), np.array(tip2)


def measure(case, cloud, columns, rows):
    """Measured figures of a cloud; landmarks taken at the nearest columns."""
    grid = cloud.reshape(columns, rows, 3)
    ring = grid[:, 0]
    lengths = np.linalg.norm(np.diff(grid, axis=1), axis=2).sum(axis=1)
    near = lambda angle: int(round(angle / (2 * np.pi) * columns)) % columns
    tips = np.stack(papillary_tips(case))
    tip_dist = np.linalg.norm(grid[:, -1, None, :] - tips[None], axis=2).min(axis=1)
    return dict(ap=np.ptp(ring[:, 0]), cd=np.ptp(ring[:, 1]), saddle=np.ptp(ring[:, 2]),
                anterior=lengths[near(0)], posterior=lengths[near(np.pi)],
                commissural=0.5 * (lengths[near(np.pi / 2)] + lengths[near(-np.pi / 2)]),
                tip_min=tip_dist.min(), tip_max=tip_dist.max())


def check(case, cloud, columns, rows):
    """Assert the conventions and published ranges; return the measurements."""
    grid = cloud.reshape(columns, rows, 3)
    theta = 2 * np.pi * np.arange(columns) / columns
    assert cloud.shape == (columns * rows, 3) and np.isfinite(cloud).all()
    assert np.allclose(np.arctan2(grid[:, 0, 1], grid[:, 0, 0]) % (2 * np.pi),
                       theta, atol=1e-9), "annulus point off its polar angle"
    assert np.allclose(grid[:, 0], annulus(case, theta)), "annulus not on the saddle"
    # Published ranges on the exact laws at the landmark angles (any C).
    exact = dict(ap=CASES[case]["ap"], cd=CASES[case]["cd"], saddle=CASES[case]["saddle"],
                 anterior=leaflet_height(case, 0.0), posterior=leaflet_height(case, np.pi),
                 commissural=leaflet_height(case, np.pi / 2))
    for key, (lo, hi) in RANGES[case].items():
        assert lo <= exact[key] <= hi, f"{case}: {key} {exact[key]:.2f} not in [{lo}, {hi}]"
    if CASES[case]["prolapse"]:
        p2 = leaflet_height(case, np.pi + np.radians(np.linspace(-40, 40, 81)))
        assert p2.min() >= 16.0 and p2.max() <= 18.0, "P2 segment height off 16-18 mm"
    # The cloud follows the laws: polyline length within 2 % of the height law.
    steps = np.linalg.norm(np.diff(grid, axis=1), axis=2)
    ratio = steps.sum(axis=1) / leaflet_height(case, theta)
    assert np.all((ratio > 0.98) & (ratio < 1.0 + 1e-6)), "column length off its law"
    limit = min(MIN_STEP, 0.95 * leaflet_height(case, theta).min() / (rows - 1))
    assert steps.min() >= limit, f"points {steps.min():.3f} mm apart (< {limit:.3f})"
    assert np.linalg.norm(grid - np.roll(grid, -1, axis=0), axis=2).min() > 1e-3, \
        "consecutive columns coincide"
    rho = np.hypot(grid[..., 0], grid[..., 1])
    assert rho.min() > 2.0, "the leaflet reaches the valve axis (orifice closed)"
    assert np.all(grid[:, 1:, 2] < grid[:, :1, 2]), "leaflet rises above its annulus point"
    tip1, tip2 = papillary_tips(case)
    a, b = CASES[case]["ap"] / 2, CASES[case]["cd"] / 2
    for tip in (tip1, tip2):
        assert (tip[0] / a) ** 2 + (tip[1] / b) ** 2 < 1, "tip outside the annulus outline"
        assert tip[2] < grid[:, :, 2].min(), "tip not below the leaflets"
    assert tip1[1] > 0 > tip2[1]
    m = measure(case, cloud, columns, rows)
    assert TIP_RANGE[0] <= m["tip_min"] and m["tip_max"] <= TIP_RANGE[1], \
        f"{case}: tip distance {m['tip_min']:.2f}-{m['tip_max']:.2f} outside {TIP_RANGE}"
    return m


def write_case(case, out_dir, columns=36, rows=10):
    """Build, check and write <case>.csv and <case>.papillary.json."""
    cloud = make_cloud(case, columns, rows)
    summary = check(case, cloud, columns, rows)
    clean = lambda v: np.round(v, 6) + 0.0        # no "-0.000000"
    np.savetxt(os.path.join(out_dir, case + ".csv"), clean(cloud), fmt="%.6f",
               delimiter=",", header="x,y,z", comments="")
    tip1, tip2 = papillary_tips(case)
    meta = {"case": case,
            "papillary_muscle_1": [float(v) for v in clean(tip1)],
            "papillary_muscle_2": [float(v) for v in clean(tip2)],
            "columns": columns, "rows": rows,
            "description": CASES[case]["description"] + " Lengths in mm, +z toward"
            " the atrium, theta = 0 at A2 on +x."}
    with open(os.path.join(out_dir, case + ".papillary.json"), "w") as handle:
        handle.write(json.dumps(meta, indent=2) + "\n")
    return summary


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--out", default=os.path.dirname(os.path.abspath(__file__)))
    parser.add_argument("--columns", type=int, default=36)
    parser.add_argument("--rows", type=int, default=10)
    parser.add_argument("--case", choices=sorted(CASES), help="one case only")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    keys = ["ap", "cd", "saddle", "anterior", "posterior", "commissural", "tip_min", "tip_max"]
    print("| case | " + " | ".join(keys) + " |\n" + "|---" * (len(keys) + 1) + "|")
    for case in [args.case] if args.case else list(CASES):
        m = write_case(case, args.out, args.columns, args.rows)
        print(f"| {case} | " + " | ".join(f"{m[k]:.2f}" for k in keys) + " |")


if __name__ == "__main__":
    main()
