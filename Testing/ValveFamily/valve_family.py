#!/usr/bin/env python3
"""Deterministic family of varied synthetic mitral valves with ground truth.

Every valve is an ordered point cloud in the MitralKit convention
(docs/conventions.md): C columns x R rows, point index c*R + r, columns
counter-clockwise seen from the atrium, r = 0 on the annulus, r = R-1 on the
free edge, column 0 on the anterior leaflet; CSV header ``x,y,z``.  Beside each
cloud a JSON file holds the truth of the continuous model it was sampled from.
The family varies what a tracer and a patient vary: annulus size, shape and
saddle, leaflet heights, tilt and billow, prolapse of any scallop, asymmetric
commissures, where column 0 lies, uneven columns, tracing noise and folds,
closed (end-systolic) valves, and the pose of the scanner.  Nothing here is a
patient: the valves are formulas tuned to published dimensions.

Canonical frame of the generator (before the pose).  +z points from the
ventricle to the atrium.  The origin is the arc-length centroid of the
annulus and z = 0 its least-squares plane (both are made exact by a fixed-point
correction).  theta is counter-clockwise about +z, theta = 0 on +x; the
anterior leaflet is around +x, the posterior around -x.  The anterolateral
commissure is at theta_AL in [60, 100] deg, the posteromedial at theta_PM in
[260, 300] deg.  The anterior arc runs from theta_PM - 360 to theta_AL through
0, the posterior arc from theta_AL to theta_PM through 180.

Model.
* Annulus: a convex closed curve, elliptic (semi-axes a along x, b along y)
  or D-shaped (the anterior half a superellipse |x/a|^n + (y/b)^2 = 1, n > 2,
  flatter along the aorto-mitral curtain), re-centred on its centroid and
  described by its polar radius rho(theta).  Saddle z = (S/2) cos 2 psi, where
  psi maps the anterior arc linearly onto [-90, 90] deg and the posterior arc
  onto [90, 270] deg: high points at the middle of each arc, low points at the
  commissures.  a/b, the scale and S are solved (secant iteration) for the
  drawn AP / commissural ratio, commissural diameter (or, when dilated,
  perimeter) and annular height (max - min of z after the levelling).
* Leaflet height h (arc length annulus -> free edge), as a function of the
  position w in [0, 1] along each leaflet's arc.  Base b(w): the commissural
  heights of the two ends joined by a C1 smoothstep.  Envelope
  E(w) = (1 - |2w - 1|^n)^p, p = 1 a V-notch (C0) at the commissures, p = 2
  a U-notch (C1).  Anterior h = b + (h_A - b) E: one smooth bump.  Posterior
  h = b + (h_P - b) E M (1 - k g): M blends the scallop heights m1, 1, m3 of
  P1, P2, P3 (thirds by angle), g is a pair of narrow Gaussians at the two
  clefts, k <= 0.25 their depth.  The two deepest minima of h are then exactly
  the commissures (asserted; every cleft stays >= 1.5 mm above them).
* Open (diastolic) column, in the vertical half-plane at theta: a chord of
  length l down and inward at the tilt alpha from -z, plus a billow
  beta sin(pi s) along the chord normal toward the atrium, plus (prolapse only)
  a bulge B win(theta) phi(s) along +z, phi = sin(pi s)(1 - s)^2 peaking at s ~ 0.27.  alpha and
  beta blend the anterior and posterior values with (1 + cos psi) / 2.  l is
  solved (Newton) so that the arc length is h.  Every column stays in its own
  half-plane at a positive radius: one surface, no self-intersection, an open
  orifice.  Rows at arc-length fractions t + e t (1 - t), |e| <= 0.25.
* Closed (end-systolic) valve: a coaptation line Gamma(t), t in [0, 1] from
  the anterolateral to the posteromedial end, lies in the orifice: at the
  posterior angle phi(t) = theta_AL + t span_P it is the posterior annulus
  point moved inward by k_w h_env cos gamma and down by k_w h_env sin gamma
  (h_env a cleft-free lower envelope of the posterior height, so the posterior
  chord is at most k_w of its height).  The anterior free edge is Gamma offset
  by +g/2 along its horizontal normal (toward the anterior annulus), the
  posterior free edge by -g/2: a thin closed loop whose two sides lie g in
  [1.1, 1.6] mm apart.  Posterior column w ends on the posterior free edge at
  t = w; anterior column w on the anterior free edge at
  t = (1 - lam)(1 - w) + lam smoothstep(1 - w), lam in [0.4, 0.8], so that the
  anterior columns next to a commissure end next to it; a column exactly at a
  commissure ends on Gamma's end.  Each column is the straight
  chord plus a vertical billow beta sin(pi s) solved so that the arc length is
  h.  Seen from the atrium each leaflet is a graph over its own region and the
  two regions are separated by the gap, so the leaflets never cross
  (asserted on the mesh by an edge/triangle intersection test).
* Prolapse of one Carpentier scallop X: a window win = sin^2(pi v) over the
  scallop (v its local coordinate) elongates the height by dL win and, in an
  open valve, adds the atrial bulge; B (open) or dL (closed) is solved so that
  the scallop rises the drawn 2-6 mm above the annulus (prolapse_height_mm:
  the largest height of the scallop above its own annulus point along +z).
* Columns: column 0 at the anterior arc's angular midpoint plus an offset up
  to +-25 deg; then uniform, jittered (up to +-0.35 of a spacing) or fanned
  (denser near the commissures, as tracers do); optionally the nearest column
  snapped onto each commissure.
* Noise (non-smooth valves): isotropic Gaussian, sd 0.1-0.3 mm per axis, on
  every point; the points where a draw would bring consecutive points closer
  than 0.3 mm, flip a triangle or make the mesh cross itself are drawn again.  Folded valves move
  two free-edge-row neighbours (row R-2) past the free edge, so their quad folds
  over.  Pose: identity, a pure translation (canonical axes, annulus not at the
  origin) or a random rotation (uniform quaternion) and translation <= 100 mm.
* Draws: a valve's fixed values come from FAMILY, the rest from BASE_RANGES
  (CLOSED_RANGES for closed valves) with numpy's default_rng seeded by the
  valve's seed.  A draw breaking a constraint (orifice closing, a chord longer
  than its leaflet, a closed leaflet billowing 1.8 mm above its annulus, a
  commissural notch shallower than 30 % of the leaflets, rows closer than
  0.3 mm) is replaced by the next one; "attempts" in the truth counts them.

Sources.
* Carpentier A. Cardiac valve surgery - the "French correction".  J Thorac
  Cardiovasc Surg 1983;86:323-337: segments A1-A3 / P1-P3 (1 next to the
  anterolateral commissure), types I (dilated annulus) and II (prolapse).
* Ranganathan N, Lam JHC, Wigle ED, Silver MD.  Morphology of the human mitral
  valve II: the valve leaflets.  Circulation 1970;41:459-467: anterior leaflet
  one broad bump, posterior leaflet three scallops with clefts, short
  commissural leaflets.
* Levine RA et al.  The relationship of mitral annular shape to the diagnosis
  of mitral valve prolapse.  Circulation 1989;80:589-598: saddle-shaped
  annulus, high points anterior and posterior, low at the commissures.
* Freed LA et al.  Prevalence and clinical outcome of mitral-valve prolapse.
  N Engl J Med 1999;341:1-7: prolapse = leaflet more than 2 mm above the
  annulus.
* PMC7368231 (doi:10.1155/2020/3261714) Table 3 and "Normal Mitral Valve
  Anatomy and Measurements" Tab. 5-1 (Sonne et al.; Kwan et al.): AP 24-31 mm,
  commissural 28-40 mm, annular height 5.6-6.9 mm (the ranges drawn here are
  wider on purpose).
* Prescott et al., Vessel Plus 2019;3:13 (doi:10.20517/2574-1209.2018.70):
  leaflet heights 18 / 11 / 6 mm (anterior / posterior / commissures).
* Gade 2014 (the seed thesis): ordered traced clouds, 36 x 10.

Usage: /usr/bin/python3 Testing/ValveFamily/valve_family.py --out DIR [--only NAME]
Import: ``import valve_family; v = valve_family.build(name)`` returns a dict
with "points" ((C*R, 3) numpy array, output coordinates) and "truth".
"""
import argparse
import json
import os
import sys

import numpy as np

TWO_PI = 2.0 * np.pi
DEG = np.pi / 180.0
EZ = np.array([0.0, 0.0, 1.0])
SEGMENTS = ("A1", "A2", "A3", "P1", "P2", "P3")
MIN_STEP = 0.3             # mm between consecutive points of a column
ANNULUS_SAMPLES = 16384    # dense polar table and measures of the annulus
QUAD_THETA, QUAD_S = 700, 200   # area quadrature per Carpentier segment

# ----------------------------------------------------------------------------
# The family.  Each entry fixes what makes the valve what it is; everything it
# does not fix is drawn from BASE_RANGES with the valve's own seed.
# ----------------------------------------------------------------------------


def _spec(name, seed, C, R, **fixed):
    return dict(name=name, seed=seed, columns=C, rows=R, fixed=fixed)


FAMILY = [
    _spec("n01_baseline_36x10", 101, 36, 10, shape="elliptic", cd=34.0, ratio=0.80, saddle=6.0,
          al=90.0, pm=270.0, h_ant=20.0, h_post=12.5, hc_al=6.5, hc_pm=6.5, notch="U",
          tilt_ant=20.0, tilt_post=20.0, billow_ant=1.0, billow_post=1.0, offset=0.0,
          grading=0.0, layout="uniform", pose="identity",
          description="Baseline: symmetric commissures at 90/270 deg, column 0 at the anterior "
                      "midpoint, even columns and rows, identity pose (the thesis layout)."),
    _spec("n02_dshape_24x8", 102, 24, 8, shape="D", dexp=3.4, notch="V", layout="uniform",
          pose="random", description="D-shaped annulus (flat anterior side), coarse 24 x 8 tracing."),
    _spec("n03_flat_48x12", 103, 48, 12, saddle=0.0, layout="jittered", pose="random",
          description="Flat annulus (saddle height 0), jittered columns."),
    _spec("n04_saddle10_40x10", 104, 40, 10, saddle=10.0, layout="fanned", pose="random",
          description="Deep saddle (10 mm), columns fanned toward the commissures."),
    _spec("n05_small_tilt10_30x9", 105, 30, 9, cd=24.0, ratio=0.78, h_ant=17.0, h_post=10.0,
          hc_al=4.0, hc_pm=4.5, tilt_ant=10.0, tilt_post=12.0, layout="jittered",
          pose="translation",
          description="Small annulus (24 mm), nearly vertical leaflets (tilt 10 deg), canonical "
                      "axes with the annulus off the origin."),
    _spec("n06_tilt50_36x12", 106, 36, 12, cd=40.0, ratio=0.70, h_ant=16.0, h_post=10.5,
          hc_al=4.5, hc_pm=5.0, tilt_ant=32.0, tilt_post=50.0, billow_ant=2.0,
          billow_post=1.0, offset=20.0, layout="uniform", pose="random",
          description="Strongly tilted funnel (posterior 50 deg), short leaflets, column 0 "
                      "20 deg off the anterior midpoint."),
    _spec("n07_large_cd42_72x16", 107, 72, 16, cd=42.0, ratio=0.66, hc_al=5.5, hc_pm=6.0,
          layout="fanned", pose="random",
          description="Large annulus (42 mm), dense 72 x 16 tracing, fanned columns."),
    _spec("n08_tall_48x14", 108, 48, 14, cd=38.0, ratio=0.74, h_ant=28.0, h_post=17.0,
          hc_al=8.0, hc_pm=7.0, tilt_ant=10.0, tilt_post=24.0, billow_ant=3.5,
          layout="jittered", pose="random",
          description="Tall leaflets (28 / 17 / 8 mm), strong anterior billow."),
    _spec("n09_short_36x8", 109, 36, 8, cd=30.0, ratio=0.72, h_ant=16.0, h_post=9.0,
          hc_al=3.0, hc_pm=3.5, notch="V", billow_ant=0.0, billow_post=0.0, layout="uniform",
          snap=True, pose="random",
          description="Short leaflets (16 / 9 / 3 mm), no billow, a column on each commissure."),
    _spec("n10_offcentre_24x16", 110, 24, 16, hc_al=5.0, hc_pm=5.5, layout="uniform",
          pose="translation",
          description="Canonical axes, annulus off the origin, few columns with many rows."),
    _spec("p01_prolapse_A1_30x10", 201, 30, 10, prolapse="A1", prolapse_height=3.0,
          layout="jittered", pose="random", description="A1 prolapse."),
    _spec("p02_prolapse_A2_48x12", 202, 48, 12, prolapse="A2", prolapse_height=6.0, h_ant=22.0,
          prolapse_elongation=5.0,
          noise=0.1, layout="uniform", pose="random",
          description="A2 prolapse, tracing noise 0.1 mm."),
    _spec("p03_prolapse_A3_36x12", 203, 36, 12, prolapse="A3", prolapse_height=2.5,
          layout="fanned", pose="random", description="A3 prolapse, fanned columns."),
    _spec("p04_prolapse_P1_40x9", 204, 40, 9, prolapse="P1", prolapse_height=4.0, al=64.0,
          pm=292.0, layout="jittered", pose="random",
          description="P1 prolapse with asymmetric commissures (64 / 292 deg)."),
    _spec("p05_prolapse_P2_36x10", 205, 36, 10, prolapse="P2", prolapse_height=4.5,
          h_post=12.0, prolapse_elongation=5.0, layout="uniform", offset=0.0, pose="identity",
          description="P2 prolapse (the common Carpentier type II), identity pose."),
    _spec("p06_prolapse_P3_72x14", 206, 72, 14, prolapse="P3", prolapse_height=3.5,
          hc_al=5.0, hc_pm=5.5, layout="fanned", pose="random",
          description="P3 prolapse, dense 72 x 14 tracing."),
    _spec("d01_dilated_p160_48x12", 301, 48, 12, perimeter=160.0, ratio=0.90, saddle=3.0,
          h_ant=24.0, h_post=14.0, layout="jittered", pose="random",
          description="Carpentier type I: dilated, rounder, flatter annulus, perimeter 160 mm."),
    _spec("d02_dilated_p138_36x10", 302, 36, 10, perimeter=138.0, ratio=0.87, saddle=4.0,
          noise=0.2, layout="uniform", pose="random",
          description="Dilated annulus, perimeter 138 mm, tracing noise 0.2 mm."),
    _spec("a01_asym_60_300_36x10", 401, 36, 10, al=60.0, pm=300.0, offset=15.0,
          layout="uniform", pose="random",
          description="Narrow anterior arc: commissures at 60 / 300 deg."),
    _spec("a02_asym_100_260_40x12", 402, 40, 12, al=100.0, pm=260.0, layout="fanned",
          pose="random", description="Wide anterior arc: commissures at 100 / 260 deg."),
    _spec("a03_asym_70_285_30x10", 403, 30, 10, al=70.0, pm=285.0, offset=-25.0, snap=True,
          layout="jittered", pose="random",
          description="Skewed commissures 70 / 285 deg, column 0 25 deg off the anterior "
                      "midpoint, a column on each commissure."),
    _spec("x01_noisy_jitter_36x10", 501, 36, 10, noise=0.3, layout="jittered", pose="random",
          description="Tracing noise 0.3 mm, jittered columns."),
    _spec("x02_noisy_fold_36x12", 502, 36, 12, noise=0.15, fold=True, layout="uniform",
          pose="random", description="Tracing noise 0.15 mm and a genuine fold at the free edge."),
    _spec("x03_noisy_fold_fanned_30x10", 503, 30, 10, noise=0.25, fold=True, layout="fanned",
          pose="translation",
          description="Tracing noise 0.25 mm, fanned columns and a fold at the free edge."),
    _spec("c01_closed_36x10", 601, 36, 10, closed=True, al=90.0, pm=270.0, offset=0.0,
          layout="uniform", pose="identity",
          description="Closed (end-systolic) valve, symmetric commissures, identity pose."),
    _spec("c02_closed_asym_48x12", 602, 48, 12, closed=True, al=66.0, pm=288.0,
          layout="jittered", pose="translation",
          description="Closed valve with asymmetric commissures (66 / 288 deg)."),
    _spec("c03_closed_posed_40x10", 603, 40, 10, closed=True, layout="fanned", pose="random",
          description="Closed valve in a random pose, fanned columns."),
    _spec("c04_closed_billow_P2_36x12", 604, 36, 12, closed=True, prolapse="P2",
          prolapse_height=3.0, layout="uniform", pose="random",
          description="Closed valve with a billowing P2 scallop 3 mm above the annulus "
                      "(coaptation kept)."),
]
NAMES = [v["name"] for v in FAMILY]

# Draw ranges: (low, high) uniform, or a tuple of choices.
BASE_RANGES = dict(
    shape=("elliptic", "D"), dexp=(3.0, 5.0), cd=(28.0, 38.0), ratio=(0.68, 0.82),
    saddle=(3.0, 8.0), al=(60.0, 100.0), pm=(260.0, 300.0),
    h_ant=(18.0, 26.0), h_post=(10.5, 15.0), hc_al=(4.0, 7.0), hc_pm=(4.0, 7.0),
    notch=("V", "U"), flat_ant=(2.0, 2.6), flat_post=(2.5, 4.0),
    scallop_p1=(0.8, 1.0), scallop_p3=(0.8, 1.0), cleft=(0.05, 0.25),
    tilt_ant=(10.0, 25.0), tilt_post=(18.0, 40.0), billow_ant=(0.5, 3.0),
    billow_post=(0.5, 2.5), offset=(-25.0, 25.0), jitter=(0.2, 0.35),
    fan_strength=(1.2, 2.5), fan_width=(15.0, 30.0), grading=(-0.25, 0.25),
    prolapse_elongation=(2.5, 5.0), prolapse_height=(2.0, 6.0),
    reach=(0.78, 0.88), chord_angle=(50.0, 64.0), gap=(1.1, 1.6), edge_map=(0.4, 0.8),
)
# Closed valves: coaptation needs long enough leaflets and a V notch.
CLOSED_RANGES = dict(h_ant=(19.0, 23.0), h_post=(12.0, 15.0), ratio=(0.65, 0.78), flat_ant=(2.4, 3.0),
                     cd=(30.0, 36.0), notch=("V",), cleft=(0.03, 0.10),
                     scallop_p1=(0.92, 1.0), scallop_p3=(0.92, 1.0))
CLEFT_WIDTH = 0.035        # Gaussian width of a cleft, in units of the posterior arc
SCALLOP_BLEND = 0.06       # half width of the scallop-height blend at a cleft


# ----------------------------------------------------------------------------
# Small helpers
# ----------------------------------------------------------------------------

def smoothstep(x):
    x = np.clip(x, 0.0, 1.0)
    return x * x * (3.0 - 2.0 * x)


def simpson_weights(n):
    """Weights of Simpson's rule on n (odd) equally spaced nodes of [0, 1]."""
    w = np.ones(n)
    w[1:-1:2], w[2:-1:2] = 4.0, 2.0
    return w / (3.0 * (n - 1))


S_NODES = np.linspace(0.0, 1.0, 257)
S_WEIGHTS = simpson_weights(257)


def _bulge_profile():
    """phi(s) = sin(pi s)(1 - s)^2 scaled to a peak of 1 (the prolapse bulge, peak s ~ 0.27)."""
    s = np.linspace(0.0, 1.0, 200001)
    peak = (np.sin(np.pi * s) * (1.0 - s) ** 2).max()
    return lambda t: np.sin(np.pi * t) * (1.0 - t) ** 2 / peak, \
        lambda t: (np.pi * np.cos(np.pi * t) * (1.0 - t) ** 2
                   - 2.0 * np.sin(np.pi * t) * (1.0 - t)) / peak


BULGE, BULGE_DS = _bulge_profile()


def wrap(angle):
    return np.mod(angle, TWO_PI)


def rotation_from_quaternion(q):
    w, x, y, z = q / np.linalg.norm(q)
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def polyline_length(points, closed=False):
    p = np.concatenate([points, points[:1]]) if closed else points
    return float(np.linalg.norm(np.diff(p, axis=0), axis=1).sum())


# ----------------------------------------------------------------------------
# Annulus
# ----------------------------------------------------------------------------

class Annulus:
    """Closed saddle curve annulus(theta), centred and levelled in the canonical frame."""

    def __init__(self, a, b, dexp, amplitude, theta_al, theta_pm, samples=ANNULUS_SAMPLES):
        self.a, self.b, self.dexp, self.amplitude = a, b, dexp, amplitude
        self.theta_al, self.theta_pm = theta_al, theta_pm
        self.span_ant = wrap(theta_al - theta_pm)
        self.span_post = TWO_PI - self.span_ant
        psi = TWO_PI * np.arange(samples) / samples
        c = np.cos(psi)
        x = np.where(c > 0.0, a * np.abs(c) ** (2.0 / dexp), a * c)
        self._shape = np.stack([x, b * np.sin(psi)], axis=1)
        self._grid = TWO_PI * np.arange(samples) / samples
        self.offset = self._shape.mean(axis=0)
        self.plane = np.zeros(3)            # z -= plane . (x, y, 1)
        for _ in range(40):                 # centroid -> 0, least-squares plane -> z = 0
            self._table()
            pts = self(self._grid)
            mid = 0.5 * (pts + np.roll(pts, -1, axis=0))
            weight = np.linalg.norm(np.roll(pts, -1, axis=0) - pts, axis=1)
            centre = weight @ mid / weight.sum()
            rel = mid - centre
            m = (rel[:, :2] * weight[:, None]).T @ rel[:, :2]
            slope = np.linalg.solve(m, (rel[:, :2] * weight[:, None]).T @ rel[:, 2])
            self.offset = self.offset + centre[:2]
            self.plane = self.plane + np.array([slope[0], slope[1], centre[2]])
            if max(np.abs(centre).max(), np.abs(slope).max()) < 1e-13:
                break
        self._table()

    def _table(self):
        rel = self._shape - self.offset
        angle = wrap(np.arctan2(rel[:, 1], rel[:, 0]))
        order = np.argsort(angle)
        self._angle, self._rho = angle[order], np.hypot(rel[order, 0], rel[order, 1])

    def rho(self, theta):
        return np.interp(wrap(theta), self._angle, self._rho, period=TWO_PI)

    def psi(self, theta):
        """Saddle phase: anterior arc -> [-pi/2, pi/2], posterior -> [pi/2, 3 pi/2]."""
        a = wrap(np.asarray(theta, dtype=float) - self.theta_pm)
        ant = a <= self.span_ant
        return np.where(ant, -0.5 * np.pi + np.pi * a / self.span_ant,
                        0.5 * np.pi + np.pi * (a - self.span_ant) / self.span_post)

    def __call__(self, theta):
        theta = np.asarray(theta, dtype=float)
        r = self.rho(theta)
        x, y = r * np.cos(theta), r * np.sin(theta)
        z = 0.5 * self.amplitude * np.cos(2.0 * self.psi(theta))
        z = z - (self.plane[0] * x + self.plane[1] * y + self.plane[2])
        return np.stack([x, y, z], axis=-1)

    # --- measures ---------------------------------------------------------
    def perimeter(self):
        return polyline_length(self(self._grid), closed=True)

    def anterior_midpoint(self):
        """Annulus point halfway by arc length along the anterior arc."""
        theta = self.theta_pm + self.span_ant * np.linspace(0.0, 1.0, 8193)
        pts = self(theta)
        cum = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(pts, axis=0), axis=1))])
        return self(np.interp(0.5 * cum[-1], cum, theta))

    def diameters(self):
        """(commissural, AP): commissure-to-commissure distance; AP from the anterior midpoint,
        perpendicular to the commissural line in the annulus plane, to the posterior annulus."""
        c1, c2 = self(self.theta_al), self(self.theta_pm)
        cd = float(np.linalg.norm(c1 - c2))
        mid = self.anterior_midpoint()[:2]
        u = (c1 - c2)[:2] / np.linalg.norm((c1 - c2)[:2])
        v = np.array([u[1], -u[0]])
        if v @ (-mid) < 0.0:
            v = -v
        post = self(self.theta_al + self.span_post * np.linspace(0.0, 1.0, 8193))[:, :2] - mid
        side = v[0] * post[:, 1] - v[1] * post[:, 0]
        k = np.nonzero(np.sign(side[:-1]) != np.sign(side[1:]))[0]
        hits = []
        for j in k:
            f = side[j] / (side[j] - side[j + 1])
            hits.append(post[j] + f * (post[j + 1] - post[j]))
        hits = [h for h in hits if h @ v > 0.0]
        ap = float(max(np.linalg.norm(h) for h in hits))
        return cd, ap

    def annular_height(self):
        z = self(self._grid)[:, 2]
        return float(z.max() - z.min())


def solve_annulus(p):
    """(a, b, saddle amplitude) giving the drawn AP/commissural ratio, size and annular height."""
    angles = (p["al"] * DEG, p["pm"] * DEG)

    def measure(q, b, amp):
        ann = Annulus(q * b, b, p["dexp"], amp, *angles, samples=4096)
        cd, ap = ann.diameters()
        size = ann.perimeter() if p.get("perimeter") else cd
        return ap / cd, size, ann.annular_height()

    target_size = p["perimeter"] if p.get("perimeter") else p["cd"]
    b = target_size / (np.pi if p.get("perimeter") else 2.0)
    amp = p["saddle"]
    q_prev, r_prev = 0.7, None
    q = 0.8
    for _ in range(80):     # secant on the ratio, rescaling size and saddle at every step
        ratio, size, height = measure(q, b, amp)
        b *= target_size / size
        if height > 0.0:
            amp *= p["saddle"] / height
        if r_prev is not None:
            if abs(ratio - p["ratio"]) < 1e-11 and abs(size / target_size - 1.0) < 1e-11 \
                    and abs(height - p["saddle"]) < 1e-10:
                break
            slope = (ratio - r_prev) / (q - q_prev) if q != q_prev else 1.0
            q_prev, r_prev = q, ratio
            q = float(np.clip(q - (ratio - p["ratio"]) / slope, 0.3, 1.5))
        else:
            q_prev, r_prev = q, ratio
            q = q + 0.02
    else:
        raise RuntimeError("annulus solve did not converge")
    return q * b, b, amp


# ----------------------------------------------------------------------------
# Parameter draw
# ----------------------------------------------------------------------------

def _draw_one(rng, key, ranges):
    r = ranges[key]
    if isinstance(r[0], str):
        return str(r[int(rng.integers(len(r)))])
    return float(rng.uniform(r[0], r[1]))


def draw_parameters(spec, attempt_rng):
    """All parameters of one attempt: drawn in a fixed order, then the spec's fixed values."""
    fixed = spec["fixed"]
    closed = bool(fixed.get("closed", False))
    ranges = dict(BASE_RANGES, **(CLOSED_RANGES if closed else {}))
    p = {key: _draw_one(attempt_rng, key, ranges) for key in sorted(ranges)}
    p.update({k: v for k, v in fixed.items() if k != "description"})
    p.setdefault("closed", False)
    p.setdefault("prolapse", None)
    p.setdefault("perimeter", None)
    p.setdefault("noise", 0.0)
    p.setdefault("fold", False)
    p.setdefault("snap", False)
    if p["shape"] == "elliptic":
        p["dexp"] = 2.0
    if p["perimeter"]:
        p["cd"] = None
    if p["prolapse"] is None:
        p["prolapse_height"] = p["prolapse_elongation"] = None
    if p["layout"] != "jittered":
        p["jitter"] = None
    if p["layout"] != "fanned":
        p["fan_strength"] = p["fan_width"] = None
    if closed:
        for key in ("tilt_ant", "tilt_post", "billow_ant", "billow_post"):
            p[key] = None
    else:
        p["reach"] = p["chord_angle"] = p["gap"] = p["edge_map"] = None
    return p


# ----------------------------------------------------------------------------
# The valve model
# ----------------------------------------------------------------------------

def _envelope(w, n, p):
    return (1.0 - np.abs(2.0 * w - 1.0) ** n) ** p


class ValveModel:
    """The continuous leaflet surface of one parameter set (canonical frame)."""

    def __init__(self, p, a, b, amplitude):
        self.p = p
        self.closed = p["closed"]
        self.ann = Annulus(a, b, p["dexp"], amplitude, p["al"] * DEG, p["pm"] * DEG)
        self.theta_al, self.theta_pm = p["al"] * DEG, p["pm"] * DEG
        self.span = (self.ann.span_ant, self.ann.span_post)
        self.notch = 1.0 if p["notch"] == "V" else 2.0
        self.bulge = 0.0          # open prolapse bulge B (solved)
        self.elongation = p["prolapse_elongation"] or 0.0
        if self.closed:
            self._build_coaptation()
        if p["prolapse"]:
            self._solve_prolapse()

    # --- positions along the annulus ------------------------------------
    def theta(self, side, w):
        """side 0 anterior (w from PM to AL), 1 posterior (w from AL to PM), 2 commissure."""
        side, w = np.broadcast_arrays(np.asarray(side), np.asarray(w, dtype=float))
        ant = self.theta_pm + w * self.span[0]
        post = self.theta_al + w * self.span[1]
        comm = np.where(w < 0.5, self.theta_al, self.theta_pm)
        return np.where(side == 0, ant, np.where(side == 1, post, comm))

    def locate(self, theta, tol=1e-9):
        """(side, w) of angles theta; within tol of a commissure: side 2, w 0 (AL) / 1 (PM)."""
        a = wrap(np.asarray(theta, dtype=float) - self.theta_pm)
        side = np.where(a < self.span[0], 0, 1)
        w = np.where(side == 0, a / self.span[0], (a - self.span[0]) / self.span[1])
        at_al = np.abs(a - self.span[0]) < tol
        at_pm = (a < tol) | (a > TWO_PI - tol)
        side = np.where(at_al | at_pm, 2, side)
        w = np.where(at_al, 0.0, np.where(at_pm, 1.0, w))
        return side, w

    def _blend(self, side, w):
        """(1 + cos psi) / 2: 1 at the anterior middle, 0 at the posterior middle."""
        psi = np.where(side == 0, -0.5 * np.pi + np.pi * w, 0.5 * np.pi + np.pi * w)
        return np.where(side == 2, 0.5, 0.5 * (1.0 + np.cos(psi)))

    def segment_index(self, side, w):
        """0..5 for A1 A2 A3 P1 P2 P3 (-1 at a commissure) and the local coordinate v."""
        side, w = np.broadcast_arrays(np.asarray(side), np.asarray(w, dtype=float))
        k = np.minimum((3.0 * w).astype(int), 2)
        v = 3.0 * w - k
        idx = np.where(side == 0, 2 - k, 3 + k)
        return np.where(side == 2, -1, idx), v

    def prolapse_window(self, side, w):
        if not self.p["prolapse"]:
            return np.zeros(np.shape(w))
        idx, v = self.segment_index(side, w)
        return np.where(idx == SEGMENTS.index(self.p["prolapse"]), np.sin(np.pi * v) ** 2, 0.0)

    # --- leaflet height ---------------------------------------------------
    def base_height(self, side, w, smooth=False):
        p = self.p
        side, w = np.broadcast_arrays(np.asarray(side), np.asarray(w, dtype=float))
        ant_base = p["hc_pm"] + (p["hc_al"] - p["hc_pm"]) * smoothstep(w)
        ant = ant_base + (p["h_ant"] - ant_base) * _envelope(w, p["flat_ant"], self.notch)
        post_base = p["hc_al"] + (p["hc_pm"] - p["hc_al"]) * smoothstep(w)
        env = _envelope(w, p["flat_post"], self.notch)
        blend, width = (0.15, 0.10) if smooth else (SCALLOP_BLEND, CLEFT_WIDTH)
        s1 = smoothstep((w - (1.0 / 3.0 - blend)) / (2 * blend))
        s2 = smoothstep((w - (2.0 / 3.0 - blend)) / (2 * blend))
        scallops = p["scallop_p1"] * (1 - s1) + s1 * (1 - s2) + p["scallop_p3"] * s2
        clefts = np.exp(-((w - 1.0 / 3.0) / width) ** 2) + np.exp(-((w - 2.0 / 3.0) / width) ** 2)
        shape = env * scallops * (1.0 - p["cleft"] * clefts)
        post = post_base + (p["h_post"] - post_base) * shape
        comm = np.where(w < 0.5, p["hc_al"], p["hc_pm"])
        return np.where(side == 0, ant, np.where(side == 1, post, comm))

    def height(self, side, w):
        return self.base_height(side, w) + self.elongation * self.prolapse_window(side, w)

    # --- closed valve: coaptation line ------------------------------------
    def _build_coaptation(self):
        p = self.p
        t = np.linspace(0.0, 1.0, 4001)
        phi = self.theta_al + t * self.span[1]
        rim = self.ann(phi)
        reach = p["reach"] * self.base_height(np.ones_like(t, dtype=int), t, smooth=True)
        gamma = p["chord_angle"] * DEG
        radial = np.stack([np.cos(phi), np.sin(phi), np.zeros_like(phi)], axis=1)
        line = rim - (reach * np.cos(gamma))[:, None] * radial - (reach * np.sin(gamma))[:, None] * EZ
        tangent = np.gradient(line, t, axis=0)
        normal = np.stack([-tangent[:, 1], tangent[:, 0], np.zeros_like(t)], axis=1)
        normal /= np.linalg.norm(normal, axis=1)[:, None]
        mid = self.ann.anterior_midpoint()
        assert normal[2000] @ (mid - line[2000]) > 0.0, "coaptation normal not anterior"
        half = 0.5 * p["gap"]
        self.coapt_t, self.coapt = t, line
        self.coapt_normal = normal
        self.edge_ant, self.edge_post = line + half * normal, line - half * normal

    def _on(self, table, t):
        return np.stack([np.interp(t, self.coapt_t, table[:, k]) for k in range(3)], axis=-1)

    # --- columns ------------------------------------------------------------
    def columns(self, side, w):
        """Geometry of the columns at (side, w): a dict used by points()."""
        side, w = np.broadcast_arrays(np.asarray(side), np.asarray(w, dtype=float))
        side, w = side.ravel(), w.ravel()
        theta = self.theta(side, w)
        start = self.ann(theta)
        h = self.height(side, w)
        col = dict(side=side, w=w, theta=theta, start=start, h=h)
        if self.closed:
            lam = self.p["edge_map"]       # anterior columns near a commissure end near it
            t_ant = (1.0 - lam) * (1.0 - w) + lam * smoothstep(1.0 - w)
            end = np.where((side == 0)[:, None], self._on(self.edge_ant, t_ant),
                           np.where((side == 1)[:, None], self._on(self.edge_post, w),
                                    self._on(self.coapt, w)))
            chord = end - start
            length = np.linalg.norm(chord, axis=1)
            col.update(chord=chord, ratio=length / h, ok=length < h)
            if not np.all(col["ok"]):          # infeasible: _feasible() rejects it
                col["beta"] = np.zeros_like(h)
                return col
            beta = h.copy()
            for _ in range(100):           # Newton from the right: arc length == h
                vz = chord[:, 2, None] + beta[:, None] * np.pi * np.cos(np.pi * S_NODES)
                speed = np.sqrt((chord[:, :2] ** 2).sum(axis=1)[:, None] + vz ** 2)
                f = speed @ S_WEIGHTS - h
                fp = (vz * np.pi * np.cos(np.pi * S_NODES) / speed) @ S_WEIGHTS
                step = f / fp
                beta = beta - step
                if np.abs(step).max() < 1e-12:
                    break
            col["beta"] = beta
        else:
            blend = self._blend(side, w)
            alpha = (self.p["tilt_post"] + (self.p["tilt_ant"] - self.p["tilt_post"]) * blend) * DEG
            beta = self.p["billow_post"] + (self.p["billow_ant"] - self.p["billow_post"]) * blend
            radial = np.stack([np.cos(theta), np.sin(theta), np.zeros_like(theta)], axis=1)
            down = -np.sin(alpha)[:, None] * radial - np.cos(alpha)[:, None] * EZ
            normal = -np.cos(alpha)[:, None] * radial + np.sin(alpha)[:, None] * EZ
            bulge = self.bulge * self.prolapse_window(side, w)
            def velocity(ell):
                return (ell[:, None, None] * down[:, None, :]
                        + (beta[:, None] * np.pi * np.cos(np.pi * S_NODES))[:, :, None] * normal[:, None, :]
                        + (bulge[:, None] * BULGE_DS(S_NODES))[:, :, None] * EZ)
            # The arc length is convex in l and grows without bound: a root with l > 0 exists
            # when the billow and bulge alone are shorter than h; Newton from the right finds it.
            ok = np.linalg.norm(velocity(np.zeros_like(h)), axis=2) @ S_WEIGHTS < h
            ell = np.where(ok, h, 0.0)
            for _ in range(100):
                vel = velocity(ell)
                speed = np.linalg.norm(vel, axis=2)
                f = speed @ S_WEIGHTS - h
                fp = ((vel * down[:, None, :]).sum(axis=2) / speed) @ S_WEIGHTS
                step = np.where(ok, f / np.where(ok, fp, 1.0), 0.0)
                ell = ell - step
                if np.abs(step).max() < 1e-12:
                    break
            col["ok"] = ok
            col.update(alpha=alpha, beta=beta, down=down, normal=normal, bulge=bulge, ell=ell)
        return col

    def points(self, col, s):
        """Surface points (n_columns, n_s, 3) at column parameters s (1-D or per column)."""
        s = np.asarray(s, dtype=float)
        if s.ndim == 1:
            s = np.broadcast_to(s, (len(col["h"]), len(s)))
        sin = np.sin(np.pi * s)
        if self.closed:
            return (col["start"][:, None, :] + s[:, :, None] * col["chord"][:, None, :]
                    + (col["beta"][:, None] * sin)[:, :, None] * EZ)
        return (col["start"][:, None, :] + (col["ell"][:, None] * s)[:, :, None] * col["down"][:, None, :]
                + (col["beta"][:, None] * sin)[:, :, None] * col["normal"][:, None, :]
                + (col["bulge"][:, None] * BULGE(s))[:, :, None] * EZ)

    def row_parameters(self, col, fractions):
        """Column parameters s of the points at the given arc-length fractions."""
        s = np.linspace(0.0, 1.0, 4097)
        pts = self.points(col, s)
        cum = np.concatenate([np.zeros((len(col["h"]), 1)),
                              np.cumsum(np.linalg.norm(np.diff(pts, axis=1), axis=2), axis=1)], axis=1)
        cum /= cum[:, -1:]
        return np.stack([np.interp(fractions, cum[k], s) for k in range(len(col["h"]))])

    # --- prolapse ---------------------------------------------------------
    def rise(self, side, w, samples=401):
        """Largest height of each column above its own annulus point (along +z)."""
        col = self.columns(side, w)
        z = self.points(col, np.linspace(0.0, 1.0, samples))[:, :, 2]
        return np.where(col["ok"], z.max(axis=1) - col["start"][:, 2], np.inf)

    def _segment_grid(self, index, n=41):
        side = 0 if index < 3 else 1
        k = 2 - index if index < 3 else index - 3
        return np.full(n, side), (k + np.linspace(0.0, 1.0, n)) / 3.0

    def prolapse_height(self):
        return float(self.rise(*self._segment_grid(SEGMENTS.index(self.p["prolapse"]))).max())

    def prolapse_height_above_plane(self):
        """Largest height of the prolapsing scallop above the least-squares annulus plane."""
        col = self.columns(*self._segment_grid(SEGMENTS.index(self.p["prolapse"])))
        return float(self.points(col, np.linspace(0.0, 1.0, 401))[:, :, 2].max())

    def _solve_prolapse(self):
        target = self.p["prolapse_height"]
        name = "bulge" if not self.closed else "elongation"
        lo, hi = 0.0, 2.0
        while True:
            setattr(self, name, hi)
            if self.prolapse_height() > target:
                break
            lo, hi = hi, 2.0 * hi
            assert hi < 100.0, "prolapse height out of reach"
        for _ in range(40):
            mid = 0.5 * (lo + hi)
            setattr(self, name, mid)
            lo, hi = (mid, hi) if self.prolapse_height() < target else (lo, mid)
        setattr(self, name, 0.5 * (lo + hi))

    # --- truth ----------------------------------------------------------------
    def segment_areas(self):
        """Area of each Carpentier segment: triangulated fine grid, Richardson-extrapolated."""
        areas = {}
        for index, name in enumerate(SEGMENTS):
            side = 0 if index < 3 else 1
            k = 2 - index if index < 3 else index - 3
            col = self.columns(np.full(QUAD_THETA + 1, side),
                               (k + np.linspace(0.0, 1.0, QUAD_THETA + 1)) / 3.0)
            grid = self.points(col, np.linspace(0.0, 1.0, QUAD_S + 1))
            fine, coarse = _grid_area(grid), _grid_area(grid[::2, ::2])
            areas[name] = (4.0 * fine - coarse) / 3.0
            assert abs(fine - coarse) < 2e-3 * fine, f"area quadrature of {name} not converged"
        return areas


def _grid_area(grid):
    a, b, c, d = grid[:-1, :-1], grid[1:, :-1], grid[1:, 1:], grid[:-1, 1:]
    return float(0.5 * (np.linalg.norm(np.cross(b - a, c - a), axis=2).sum()
                        + np.linalg.norm(np.cross(c - a, d - a), axis=2).sum()))


# ----------------------------------------------------------------------------
# Column angles
# ----------------------------------------------------------------------------

def column_angles(model, p, C, rng):
    theta_mid = 0.5 * (model.theta_pm - TWO_PI + model.theta_al)
    theta0 = theta_mid + p["offset"] * DEG
    if p["layout"] == "uniform":
        theta = theta0 + TWO_PI * np.arange(C) / C
    elif p["layout"] == "jittered":
        jitter = rng.uniform(-p["jitter"], p["jitter"], C)
        jitter[0] = 0.0
        theta = theta0 + TWO_PI * (np.arange(C) + jitter) / C
    else:   # fanned: density 1 + f (exp(-(d_AL/sigma)^2) + exp(-(d_PM/sigma)^2))
        grid = theta0 + TWO_PI * np.arange(20001) / 20000
        sigma = p["fan_width"] * DEG
        dist = lambda c: np.abs(wrap(grid - c + np.pi) - np.pi)
        density = 1.0 + p["fan_strength"] * (np.exp(-(dist(model.theta_al) / sigma) ** 2)
                                             + np.exp(-(dist(model.theta_pm) / sigma) ** 2))
        cdf = np.concatenate([[0.0], np.cumsum(0.5 * (density[1:] + density[:-1]))])
        theta = np.interp(np.arange(C) / C, cdf / cdf[-1], grid)
    theta = wrap(theta)
    if p["snap"]:
        for target in (model.theta_al, model.theta_pm):
            d = np.abs(wrap(theta - target + np.pi) - np.pi)
            k = int(np.argmin(d))
            assert k != 0, "column 0 would move onto a commissure"
            theta[k] = target
    step = wrap(np.diff(np.concatenate([theta, theta[:1]])))
    assert step.min() > 0.3 * TWO_PI / C and abs(step.sum() - TWO_PI) < 1e-9, "bad column angles"
    return theta


# ----------------------------------------------------------------------------
# Mesh checks
# ----------------------------------------------------------------------------

def mesh_triangles(C, R):
    tris = []
    for c in range(C):
        c2 = (c + 1) % C
        for r in range(R - 1):
            v00, v10, v11, v01 = c * R + r, c2 * R + r, c2 * R + r + 1, c * R + r + 1
            tris += [(v00, v10, v11), (v00, v11, v01)]
    return np.array(tris)


def quad_of_triangle(C, R):
    k = np.arange(2 * C * (R - 1)) // 2
    return np.stack([k // (R - 1), k % (R - 1)], axis=1)


def intersections(points, tris):
    """Vertices (edge 2 + triangle 3) of each mesh edge crossing a triangle it does not
    touch (Moller-Trumbore), as an (n, 5) array."""
    edges = np.unique(np.sort(np.concatenate([tris[:, [0, 1]], tris[:, [1, 2]], tris[:, [0, 2]]]),
                              axis=1), axis=0)
    p0, p1 = points[edges[:, 0]], points[edges[:, 1]]
    emin, emax = np.minimum(p0, p1), np.maximum(p0, p1)
    t0, t1, t2 = points[tris[:, 0]], points[tris[:, 1]], points[tris[:, 2]]
    tmin, tmax = np.minimum(np.minimum(t0, t1), t2), np.maximum(np.maximum(t0, t1), t2)
    hits = [np.zeros((0, 5), dtype=int)]
    for start in range(0, len(edges), 256):
        sl = slice(start, start + 256)
        overlap = np.all((emin[sl, None, :] <= tmax[None]) & (emax[sl, None, :] >= tmin[None]), axis=2)
        ei, ti = np.nonzero(overlap)
        ei = ei + start
        shared = np.any(edges[ei][:, :, None] == tris[ti][:, None, :], axis=(1, 2))
        ei, ti = ei[~shared], ti[~shared]
        if len(ei) == 0:
            continue
        orig, direc = p0[ei], p1[ei] - p0[ei]
        e1, e2 = t1[ti] - t0[ti], t2[ti] - t0[ti]
        pv = np.cross(direc, e2)
        det = (e1 * pv).sum(axis=1)
        ok = np.abs(det) > 1e-14
        inv = np.where(ok, 1.0 / np.where(ok, det, 1.0), 0.0)
        tv = orig - t0[ti]
        u = (tv * pv).sum(axis=1) * inv
        qv = np.cross(tv, e1)
        v = (direc * qv).sum(axis=1) * inv
        t = (e2 * qv).sum(axis=1) * inv
        eps = 1e-9
        hit = ok & (u > eps) & (v > eps) & (u + v < 1 - eps) & (t > eps) & (t < 1 - eps)
        hits.append(np.concatenate([edges[ei[hit]], tris[ti[hit]]], axis=1))
    return np.concatenate(hits)


def flipped_triangles(points, reference, tris):
    n = np.cross(points[tris[:, 1]] - points[tris[:, 0]], points[tris[:, 2]] - points[tris[:, 0]])
    m = np.cross(reference[tris[:, 1]] - reference[tris[:, 0]],
                 reference[tris[:, 2]] - reference[tris[:, 0]])
    return np.nonzero((n * m).sum(axis=1) <= 0.0)[0]


def _point_polyline_distance(q, line):
    a, b = line[:-1], line[1:]
    ab = b - a
    t = np.clip(((q[:, None, :] - a[None]) * ab[None]).sum(axis=2) / (ab * ab).sum(axis=1)[None], 0, 1)
    foot = a[None] + t[:, :, None] * ab[None]
    return np.linalg.norm(q[:, None, :] - foot, axis=2).min(axis=1)


# ----------------------------------------------------------------------------
# Build one valve
# ----------------------------------------------------------------------------

def _spec_of(name):
    for spec in FAMILY:
        if spec["name"] == name:
            return spec
    raise KeyError(f"unknown valve {name!r}; choose from {NAMES}")


def _feasible(model, p, R):
    """Why a parameter set is rejected, or None."""
    hc = max(p["hc_al"], p["hc_pm"])
    if hc > 0.7 * min(p["h_ant"], p["h_post"]):
        return "commissural notch too shallow"
    step = np.diff(_row_fractions(p, R)).min()
    if min(p["hc_al"], p["hc_pm"]) * step < MIN_STEP + 0.02:
        return "rows too close on the commissural columns"
    n = 240
    side = np.repeat([0, 1], n)
    w = np.tile(np.linspace(0.0, 1.0, n), 2)
    col = model.columns(side, w)
    if not np.all(col["ok"]):
        return "no column shape of the leaflet's height"
    outside = model.prolapse_window(side, w) == 0.0
    h = col["h"]
    if h[side == 0].max() > 28.0 + 1e-9 or h[side == 1].max() > 17.0 + 1e-9:
        return "leaflet taller than the family's range"
    pts = model.points(col, np.linspace(0.0, 1.0, 101))
    rise = pts[:, :, 2].max(axis=1) - col["start"][:, 2]
    if model.closed:
        if col["ratio"].max() > 0.96:
            return "closed valve: a chord is too long for its leaflet"
        if rise[outside].max() > 1.8:
            return "closed valve: a leaflet billows 2 mm above the annulus"
    else:
        radius = np.hypot(pts[..., 0], pts[..., 1])
        if radius.min() < max(2.5, 0.15 * model.ann._rho.min()):
            return "open valve: the orifice closes"
        if (col["ell"] / h).min() < 0.35:
            return "open valve: chord too short"
        if rise[outside].max() > 1.0:
            return "open valve: a leaflet rises above its annulus"
        if np.any(pts[:, -1, 2] >= col["start"][:, 2]):
            return "open valve: a free edge above its annulus point"
    return None


def _row_fractions(p, R):
    t = np.linspace(0.0, 1.0, R)
    return t + p["grading"] * t * (1.0 - t)


def _pose(p, rng):
    kind = p["pose"]
    rot, shift = np.eye(3), np.zeros(3)
    axis, angle = [0.0, 0.0, 1.0], 0.0
    if kind == "translation":
        d = rng.normal(size=3)
        shift = d / np.linalg.norm(d) * rng.uniform(10.0, 60.0)
    elif kind == "random":
        q = rng.normal(size=4)
        q /= np.linalg.norm(q)
        if q[0] < 0:
            q = -q
        rot = rotation_from_quaternion(q)
        angle = 2.0 * np.arccos(np.clip(q[0], -1, 1)) / DEG
        axis = list(q[1:] / np.linalg.norm(q[1:]))
        d = rng.normal(size=3)
        shift = d / np.linalg.norm(d) * rng.uniform(20.0, 100.0)
    else:
        assert kind == "identity"
    return rot, shift, dict(pose_kind=kind, rotation_axis=[float(x) for x in axis],
                            rotation_angle_deg=float(angle),
                            translation=[float(x) for x in shift])


def build(name):
    """Build valve `name`: dict(points=(C*R, 3) output coordinates, truth=dict, ...)."""
    spec = _spec_of(name)
    C, R = spec["columns"], spec["rows"]
    rng = np.random.default_rng([spec["seed"], 0])
    reasons = []
    for attempt in range(400):
        p = draw_parameters(spec, rng)
        a, b, amplitude = solve_annulus(p)
        model = ValveModel(p, a, b, amplitude)
        why = _feasible(model, p, R)
        if why is None:
            break
        reasons.append(why)
    else:
        raise RuntimeError(f"{name}: no feasible draw ({sorted(set(reasons))})")
    p["attempts"] = attempt + 1
    p["semi_axis_x"], p["semi_axis_y"] = float(a), float(b)
    p["saddle_amplitude"] = float(amplitude)
    if model.p["prolapse"]:
        p["prolapse_bulge"] = float(model.bulge)
        p["prolapse_elongation"] = float(model.elongation)

    layout_rng = np.random.default_rng([spec["seed"], 1])
    theta = column_angles(model, p, C, layout_rng)
    side, w = model.locate(theta)
    col = model.columns(side, w)
    assert np.all(col["ok"]), f"{name}: a column has no shape of its height"
    s_rows = model.row_parameters(col, _row_fractions(p, R))
    clean = model.points(col, s_rows)                # (C, R, 3) canonical, noise-free
    cloud = clean.copy()

    fold_info = None
    if p["fold"]:
        fold_rng = np.random.default_rng([spec["seed"], 2])
        inner = [c for c in range(1, C - 1) if side[c] != 2 and side[c + 1] != 2
                 and side[c - 1] != 2 and (c + 2 > C - 1 or side[c + 2] != 2)]
        c = int(inner[int(fold_rng.integers(len(inner)))])
        moved = []
        for cc in (c, c + 1):
            edge, before = cloud[cc, R - 1], cloud[cc, R - 2]
            cloud[cc, R - 2] = edge + 0.6 * (edge - before)
            moved.append(cc * R + R - 2)
        fold_info = dict(columns=[c, c + 1], row=R - 2, points=moved)

    tris = mesh_triangles(C, R)
    reference = clean.reshape(-1, 3)
    noise_attempts = 0
    if p["noise"] > 0.0:
        # Gaussian noise; where it brings two consecutive points closer than MIN_STEP, folds a
        # triangle or makes the mesh cross itself, the points involved get a new draw.
        noise_rng = np.random.default_rng([spec["seed"], 3])
        noise = noise_rng.normal(0.0, p["noise"], cloud.shape).reshape(-1, 3)
        base = cloud.reshape(-1, 3)
        allowed = set(fold_info["points"]) if fold_info else set()
        for noise_attempts in range(1, 2001):
            noisy = base + noise
            grid = noisy.reshape(C, R, 3)
            short = np.nonzero(np.linalg.norm(np.diff(grid, axis=1), axis=2) < MIN_STEP + 1e-6)
            bad = set((short[0] * R + short[1]).tolist()) | set((short[0] * R + short[1] + 1).tolist())
            for k in flipped_triangles(noisy, reference, tris):
                if not allowed.intersection(tris[k].tolist()):
                    bad.update(tris[k].tolist())
            for hit in intersections(noisy, tris):
                if not allowed.intersection(hit.tolist()):
                    bad.update(hit.tolist())
            if not bad:
                break
            bad = np.array(sorted(bad))
            noise[bad] = noise_rng.normal(0.0, p["noise"], (len(bad), 3))
        else:
            raise RuntimeError(f"{name}: the noise keeps folding the mesh")
        cloud = noisy.reshape(C, R, 3)
    p["noise_attempts"] = noise_attempts

    rot, shift, pose = _pose(p, np.random.default_rng([spec["seed"], 4]))
    p.update(pose)
    canonical = cloud.reshape(-1, 3)
    points = canonical @ rot.T + shift
    truth = _truth(spec, p, model, theta, side, w, col, rot, shift, fold_info, points,
                   canonical, reference, tris)
    return dict(name=name, points=points, truth=truth, canonical=canonical,
                reference=reference, model=model)


def _truth(spec, p, model, theta, side, w, col, rot, shift, fold_info, points, canonical,
           reference, tris):
    C, R = spec["columns"], spec["rows"]
    ann = model.ann
    out = lambda x: (np.asarray(x) @ rot.T + shift)
    pose = np.eye(4)
    pose[:3, :3], pose[:3, 3] = rot, shift
    c_al, c_pm = ann(model.theta_al), ann(model.theta_pm)
    mid = ann.anterior_midpoint()
    cd, ap = ann.diameters()
    areas = model.segment_areas()
    x_axis = np.array([mid[0], mid[1], 0.0]) / np.hypot(mid[0], mid[1])
    axes = np.stack([x_axis, np.cross(EZ, x_axis), EZ]) @ rot.T     # rows in output coordinates
    frame = np.eye(4)
    frame[:3, :3], frame[:3, 3] = axes, -axes @ shift
    mid_angle = np.arctan2(mid[1], mid[0])
    seg_idx, _ = model.segment_index(side, w)
    labels = [SEGMENTS[k] if k >= 0 else ("AL" if ww < 0.5 else "PM")
              for k, ww in zip(seg_idx, w)]
    grid = np.linspace(0.0, 1.0, 2001)
    h_ant = model.height(np.zeros_like(grid, dtype=int), grid)
    h_post = model.height(np.ones_like(grid, dtype=int), grid)
    truth = dict(
        name=spec["name"], columns=C, rows=R, closed=bool(p["closed"]),
        smooth=bool(p["noise"] == 0.0), folded=bool(p["fold"]),
        description=spec["fixed"]["description"],
        pose=[float(v) for v in pose.ravel()],
        commissure_points=[[float(v) for v in out(c_al)], [float(v) for v in out(c_pm)]],
        commissure_angles_canonical=[float(p["al"]), float(p["pm"])],
        commissure_angles_valve_frame=[float(wrap(model.theta_al - mid_angle) / DEG),
                                       float(wrap(model.theta_pm - mid_angle) / DEG)],
        anterior_annulus_midpoint=[float(v) for v in out(mid)],
        atrial_normal=[float(v) for v in rot @ EZ],
        annulus_centroid=[float(v) for v in shift],
        valve_frame=[float(v) for v in frame.ravel()],
        anterior_area=float(areas["A1"] + areas["A2"] + areas["A3"]),
        posterior_area=float(areas["P1"] + areas["P2"] + areas["P3"]),
        leaflet_area=float(sum(areas.values())),
        segment_areas={k: float(v) for k, v in areas.items()},
        prolapse_segment=p["prolapse"],
        prolapse_height_mm=float(model.prolapse_height()) if p["prolapse"] else None,
        prolapse_height_above_plane_mm=(float(model.prolapse_height_above_plane())
                                        if p["prolapse"] else None),
        annulus_perimeter=float(ann.perimeter()),
        ap_diameter=float(ap), commissural_diameter=float(cd),
        annular_height=float(ann.annular_height()),
        leaflet_heights=dict(anterior_max=float(h_ant.max()), posterior_max=float(h_post.max()),
                             anterior_middle=float(h_ant[1000]), posterior_middle=float(h_post[1000]),
                             commissural_anterolateral=float(p["hc_al"]),
                             commissural_posteromedial=float(p["hc_pm"])),
        column_angles_canonical=[float(v / DEG) for v in theta],
        column_segments=labels,
        column_heights=[float(v) for v in col["h"]],
        noise_sd_mm=float(p["noise"]),
        fold=fold_info,
        parameters=None,
    )
    if model.closed:
        t = np.linspace(0.0, 1.0, 21)
        truth["coaptation_line"] = [[float(v) for v in out(x)] for x in model._on(model.coapt, t)]
        truth["free_edge_gap_mm"] = float(p["gap"])
    truth["checks"] = check(truth, points, canonical, reference, tris, model, side, w)
    truth["parameters"] = {k: (float(v) if isinstance(v, (float, np.floating)) else v)
                           for k, v in sorted(p.items())}
    return _rounded(truth)


def _rounded(x):
    if isinstance(x, dict):
        return {k: _rounded(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_rounded(v) for v in x]
    if isinstance(x, (float, np.floating)):
        return float(round(float(x), 6)) + 0.0
    if isinstance(x, np.integer):
        return int(x)
    if isinstance(x, np.bool_):
        return bool(x)
    return x


# ----------------------------------------------------------------------------
# Self-check
# ----------------------------------------------------------------------------

def check(truth, points, canonical, reference, tris, model, side, w):
    """Assert the convention and the truth on one valve; return a few measured figures."""
    C, R, name = truth["columns"], truth["rows"], truth["name"]
    p = model.p
    assert points.shape == (C * R, 3) and np.isfinite(points).all(), f"{name}: bad array"
    grid = points.reshape(C, R, 3)
    steps = np.linalg.norm(np.diff(grid, axis=1), axis=2)
    assert steps.min() >= MIN_STEP, f"{name}: points {steps.min():.3f} mm apart"
    pose = np.array(truth["pose"]).reshape(4, 4)
    rot = pose[:3, :3]
    assert np.allclose(rot @ rot.T, np.eye(3), atol=1e-12) and np.linalg.det(rot) > 0
    normal = np.array(truth["atrial_normal"])
    # Columns counter-clockwise about the atrial normal.
    ring = grid[:, 0]
    centre = ring.mean(axis=0)
    e1 = np.cross(normal, [1.0, 0.0, 0.0] if abs(normal[0]) < 0.9 else [0.0, 1.0, 0.0])
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(normal, e1)
    ang = np.arctan2((ring - centre) @ e2, (ring - centre) @ e1)
    inc = wrap(np.diff(np.concatenate([ang, ang[:1]])))
    assert inc.max() < np.pi and abs(inc.sum() - TWO_PI) < 1e-6, f"{name}: columns not CCW"
    # Column 0 on the anterior leaflet.
    assert side[0] == 0, f"{name}: column 0 not on the anterior leaflet"
    if not model.closed:
        lift = (grid[:, 0] - grid[:, -1]) @ normal
        assert lift.min() > 0.0, f"{name}: a free edge above its annulus point"
    # Commissures: the two deepest minima of the continuous height profile.
    n = 72000
    th = model.theta_pm + TWO_PI * np.arange(n) / n
    sd, ww = model.locate(th)
    h = model.height(sd, ww)
    minima = np.nonzero((h <= np.roll(h, 1)) & (h < np.roll(h, -1)))[0]
    order = minima[np.argsort(h[minima])]
    found = np.sort(wrap(th[order[:2]]))
    want = np.sort([model.theta_al, model.theta_pm])
    assert np.all(np.abs(found - want) < 3 * TWO_PI / n), f"{name}: commissures not the deepest minima"
    if len(order) > 2:
        assert h[order[2]] >= max(p["hc_al"], p["hc_pm"]) + 1.5, f"{name}: a cleft too deep"
    assert abs(model.height(2, 0.0) - p["hc_al"]) < 1e-12
    # ... and, sampled at the columns, the two deepest minima are the columns around them.
    hcol = np.array(truth["column_heights"])
    theta_c = np.array(truth["column_angles_canonical"]) * DEG
    low = [j for j in range(C) if hcol[j] <= hcol[j - 1] and hcol[j] < hcol[(j + 1) % C]]
    low = sorted(low, key=lambda j: hcol[j])[:2]
    for target in (model.theta_al, model.theta_pm):
        after = wrap(theta_c - target + 1e-9)
        around = {int(np.argmin(after)), int(np.argmax(after))}
        assert around.intersection(low), f"{name}: column heights miss a commissure"
    if p["snap"]:
        for target, hc in ((model.theta_al, p["hc_al"]), (model.theta_pm, p["hc_pm"])):
            k = int(np.argmin(np.abs(wrap(theta_c - target + np.pi) - np.pi)))
            assert abs(hcol[k] - hc) < 1e-9, f"{name}: commissural column not of the commissural height"
    # Polyline lengths follow the heights (noise-free cloud).
    ref = reference.reshape(C, R, 3)
    length = np.linalg.norm(np.diff(ref, axis=1), axis=2).sum(axis=1)
    ratio = length / np.array(truth["column_heights"])
    assert np.all((ratio > 0.95) & (ratio < 1.0 + 1e-6)), f"{name}: column length off its height"
    # Truth: landmarks on the output annulus, areas consistent.
    rel = np.array(truth["commissure_points"]) - np.array(truth["annulus_centroid"])
    assert np.allclose(rel @ rot, [model.ann(model.theta_al), model.ann(model.theta_pm)], atol=1e-9)
    seg = truth["segment_areas"]
    assert abs(sum(seg.values()) - truth["leaflet_area"]) < 1e-9 * truth["leaflet_area"]
    # Folds, flips and intersections.
    flips = flipped_triangles(canonical, reference, tris)
    hits = intersections(canonical, tris)
    crossings = len(hits)
    if p["fold"]:
        moved = set(truth["fold"]["points"])
        assert all(moved.intersection(h.tolist()) for h in hits), f"{name}: crossing off the fold"
        assert all(moved.intersection(tris[k].tolist()) for k in flips), f"{name}: flip off the fold"
        assert len(flips) > 0, f"{name}: the fold does not fold"
        quads = quad_of_triangle(C, R)[flips]
        truth["fold"]["flipped_quads"] = [[int(a), int(b)] for a, b in np.unique(quads, axis=0)]
    else:
        assert len(flips) == 0, f"{name}: {len(flips)} triangles flipped"
        assert crossings == 0, f"{name}: the mesh intersects itself ({crossings} crossings)"
    figures = dict(min_step_mm=float(steps.min()), self_intersections=int(crossings))
    # Closed valves: the two free edges 1-2 mm apart, never crossing.
    if model.closed:
        ant = [c for c in range(C) if side[c] == 0]
        post = [c for c in range(C) if side[c] == 1]
        fe_ant, fe_post = grid[ant, -1], grid[post, -1]
        gap = min(_point_polyline_distance(fe_ant, fe_post).min(),
                  _point_polyline_distance(fe_post, fe_ant).min())
        assert 1.0 <= gap <= 2.0, f"{name}: free edges {gap:.3f} mm apart"
        can = reference.reshape(C, R, 3)
        for cols, sign in ((ant, 1.0), (post, -1.0)):
            q = can[cols, -1]
            k = np.argmin(np.linalg.norm(q[:, None, :] - model.coapt[None], axis=2), axis=1)
            offset = ((q - model.coapt[k]) * model.coapt_normal[k]).sum(axis=1) * sign
            assert offset.min() > 0.25 * p["gap"], f"{name}: a free edge on the wrong side"
        figures["free_edge_gap_mm"] = float(gap)
    return figures


def key_parameters(p):
    keys = ("closed", "prolapse", "noise", "fold", "layout", "snap", "offset", "shape", "saddle",
            "al", "pm", "h_ant", "h_post", "hc_al", "hc_pm", "notch", "tilt_ant", "tilt_post",
            "billow_ant", "billow_post", "cd", "perimeter", "ratio", "pose_kind")
    return {k: p[k] for k in keys}


def summary_line(v):
    t = v["truth"]
    al, pm = t["commissure_angles_canonical"]
    flags = ("closed" if t["closed"] else "open") + \
        (" pose=" + t["parameters"]["pose_kind"]) + \
        (f" noise={t['noise_sd_mm']:.2f}" if not t["smooth"] else " smooth") + \
        (" folded" if t["folded"] else "") + \
        (f" prolapse={t['prolapse_segment']}({t['prolapse_height_mm']:.1f}mm)"
         if t["prolapse_segment"] else "")
    return (f"{t['name']:30s} {t['columns']:2d}x{t['rows']:<2d} perim {t['annulus_perimeter']:6.1f} "
            f"comm {al:5.1f}/{pm:5.1f} ant.area {t['anterior_area']:6.1f} {flags}")


def family_coverage(valves):
    """Assert that the whole family covers what it promises."""
    t = [v["truth"] for v in valves]
    p = [x["parameters"] for x in t]
    assert len(t) >= 24
    cs, rs = {x["columns"] for x in t}, {x["rows"] for x in t}
    assert {24, 36, 48, 72} <= cs and cs & {30, 40} and min(rs) == 8 and max(rs) == 16
    normal = [x for x in t if not x["parameters"]["perimeter"]]
    assert all(24.0 - 1e-3 <= x["commissural_diameter"] <= 42.0 + 1e-3 for x in normal)
    assert all(0.65 - 1e-3 <= x["ap_diameter"] / x["commissural_diameter"] <= 0.85 + 1e-3
               for x in normal)
    dilated = [x["annulus_perimeter"] for x in t if x["parameters"]["perimeter"]]
    assert len(dilated) >= 2 and all(130 <= d <= 165 for d in dilated)
    assert any(abs(d - 160) < 1 for d in dilated)
    saddles = [x["saddle"] for x in p]
    assert min(saddles) == 0.0 and max(saddles) == 10.0 and max(saddles) <= 10.0
    assert {x["shape"] for x in p} == {"elliptic", "D"}
    lh = [x["leaflet_heights"] for x in t]
    assert 16 - 1e-6 <= min(h["anterior_max"] for h in lh) and max(h["anterior_max"] for h in lh) <= 28 + 1e-6
    assert 9 - 1e-6 <= min(h["posterior_max"] for h in lh) and max(h["posterior_max"] for h in lh) <= 17 + 1e-6
    hcs = [x["hc_al"] for x in p] + [x["hc_pm"] for x in p]
    assert min(hcs) >= 3.0 and max(hcs) <= 8.0
    tilts = [v for x in p for v in (x["tilt_ant"], x["tilt_post"]) if v is not None]
    assert min(tilts) <= 10.5 and max(tilts) >= 49.5 and min(tilts) >= 10 and max(tilts) <= 50
    billows = [v for x in p for v in (x["billow_ant"], x["billow_post"]) if v is not None]
    assert min(billows) == 0.0 and max(billows) <= 4.0
    assert {x["prolapse_segment"] for x in t if x["prolapse_segment"]} == set(SEGMENTS)
    assert all(2 - 1e-3 <= x["prolapse_height_mm"] <= 6 + 1e-3 for x in t if x["prolapse_segment"])
    als = [x["al"] for x in p]
    pms = [x["pm"] for x in p]
    assert min(als) <= 62 and max(als) >= 98 and min(pms) <= 262 and max(pms) >= 298
    assert all(60 <= a <= 100 for a in als) and all(260 <= a <= 300 for a in pms)
    offsets = [abs(x["offset"]) for x in p]
    assert max(offsets) >= 24.9 and min(offsets) == 0.0 and max(offsets) <= 25.0
    assert {x["layout"] for x in p} == {"uniform", "jittered", "fanned"}
    noisy = [x["noise_sd_mm"] for x in t if not x["smooth"]]
    assert noisy and all(0.1 <= s <= 0.3 for s in noisy)
    assert 1 <= sum(x["folded"] for x in t) <= 2
    closed = [x for x in t if x["closed"]]
    assert len(closed) >= 3
    assert any(abs(x["parameters"]["al"] + x["parameters"]["pm"] - 360) > 5 for x in closed)
    assert any(x["parameters"]["pose_kind"] == "random" for x in closed)
    kinds = [x["pose_kind"] for x in p]
    assert kinds.count("random") > len(kinds) / 2 and kinds.count("identity") >= 2
    assert kinds.count("translation") >= 2


# ----------------------------------------------------------------------------
# Writing
# ----------------------------------------------------------------------------

def write_valve(v, out_dir):
    name = v["name"]
    values = np.round(v["points"], 6) + 0.0
    np.savetxt(os.path.join(out_dir, name + ".csv"), values, fmt="%.6f", delimiter=",",
               header="x,y,z", comments="")
    with open(os.path.join(out_dir, name + ".json"), "w") as handle:
        handle.write(json.dumps(v["truth"], indent=2) + "\n")


def family_index(valves):
    rows = []
    for v in valves:
        t = v["truth"]
        rows.append(_rounded(dict(
            name=t["name"], columns=t["columns"], rows=t["rows"], closed=t["closed"],
            smooth=t["smooth"], folded=t["folded"], prolapse_segment=t["prolapse_segment"],
            prolapse_height_mm=t["prolapse_height_mm"],
            commissure_angles_canonical=t["commissure_angles_canonical"],
            annulus_perimeter=t["annulus_perimeter"], commissural_diameter=t["commissural_diameter"],
            ap_diameter=t["ap_diameter"], annular_height=t["annular_height"],
            anterior_area=t["anterior_area"], posterior_area=t["posterior_area"],
            leaflet_heights=t["leaflet_heights"], noise_sd_mm=t["noise_sd_mm"],
            parameters=key_parameters(t["parameters"]), description=t["description"])))
    return rows


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--out", required=True, help="output folder")
    parser.add_argument("--only", choices=NAMES, help="build and write this valve only")
    args = parser.parse_args(argv)
    os.makedirs(args.out, exist_ok=True)
    valves = []
    for name in [args.only] if args.only else NAMES:
        v = build(name)
        write_valve(v, args.out)
        print(summary_line(v), flush=True)
        valves.append(v)
    if not args.only:
        family_coverage(valves)
        with open(os.path.join(args.out, "family.json"), "w") as handle:
            handle.write(json.dumps(family_index(valves), indent=2) + "\n")
        print(f"{len(valves)} valves and family.json written to {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
