#!/usr/bin/env python3
"""Peer benchmark: the same adhesive GW impact solved with SciPy's solve_ivp (DOP853).

How to run (by hand, not in CI), from the crate root:

    cargo build --release
    python3 benches/peer_scipy.py                 # full run, about a minute
    python3 benches/peer_scipy.py --quick         # smoke test: one case, few repeats
    python3 benches/peer_scipy.py --out FILE.csv  # CSV elsewhere (default benches/peer_scipy_result.csv)

Needs Python 3 with numpy and scipy (mpmath, if present, is used for a few spot
checks of the quadrature). Nothing here is used by gwimpact at run time.

What it does
------------
1. Rebuilds the force law of MODEL.md section 3 in Python, independently of the
   Rust code: I_1.5(h) and G(h) by scipy.integrate.quad (algebraic-weight QAWS
   rule for the u^1.5 branch point, breaks at s = h for the kink of g(|s-h|)),
   I_0 in closed form (erfc). f_load and f_unload are tabulated on [-40, 40] as a
   piecewise Chebyshev interpolant (numpy.polynomial.chebyshev.chebinterpolate
   on each piece, evaluated by Clenshaw's recurrence). The table's max error
   against direct quadrature at random points is printed, with a bound of what
   that error can do to e, so the reader can see the table is not the limiting
   error. Outside the table, f is evaluated by direct quadrature (slow; it does
   not happen for the default cases).
2. Solves the impact in dimensionless units (h = d/sigma, tau = t/t_s, h'' = f(h,
   branch)) with scipy.integrate.solve_ivp(method='DOP853', rtol=tol, atol=tol),
   stroke by stroke: inward strokes on f_load end at the terminal event v = 0
   (direction +1); outward strokes on f_unload end at v = 0 (direction -1) or
   h = h0 (direction +1). At each v = 0 point the stick rule of MODEL.md section 4
   picks the next branch: f_unload > 0 -> out on unload, f_load < 0 -> in on
   load, else stuck. e = V_out / V_in at h = h0. As in gwimpact the step is capped
   at 4 / V_bound (V_bound^2 = V_in^2 + 4 Gam(inf) (8/3) pi A0 B0, an energy bound
   on the speed) so free flight cannot jump the contact zone (--no-max-step drops it).
3. For each surface of Table 1, each velocity and each tolerance it measures the
   median wall time per impact over N repeats (after a warm-up run; table build
   excluded) and |e - e_exact|, |h_min - h_min_exact| against gwimpact's exact
   energy solution (`gwimpact simulate --exact --format csv`), and takes
   gwimpact's own median time and error for dop853 at the same tolerance from
   `gwimpact work-precision` (matched by value). It also solves the impact
   "exactly" in Python (energy integral of the Python table, no time stepping)
   and prints how far that is from gwimpact's e_exact: the floor below which the
   two force laws cannot be compared.
4. Near each surface's sticking threshold v_c (`gwimpact threshold`) it runs the
   same comparison at a few multiples of v_c (default 0.5, 0.9, 0.99, 1.01, 1.1),
   where runs stick after several strokes: this exercises the stick rule, and
   the outcome, the number of reversals and the sticking point h_final of SciPy,
   gwimpact's ODE and the exact solution are compared. Any outcome that differs
   is reported as a WARNING on stderr.
The CSV (--out) holds one row per case and tolerance, column `study` = main or
threshold, with more columns than the printed tables (h_min errors, evaluation
counts, SciPy's minimum time, ratio_at_error, the Python exact solution).

What it measures and what it does not
-------------------------------------
- Time per impact of the whole stroke loop: solve_ivp set-up, steps, dense
  output, event location and the stick-rule logic, in CPython. solve_ivp is
  pure Python on numpy arrays of length 2: its per-step overhead (array
  allocation, norm, event checks) and the Python call per right-hand-side
  evaluation dominate: one RHS call costs ~4 us through solve_ivp's wrapper, of
  which the force itself (a 14-term Clenshaw sum, ~1 us) is about a quarter;
  the rest of the ~7-13 us per evaluation is the numpy work of each RK stage.
  The ratio is therefore mostly "interpreted solver on a 2-dof problem" against
  "compiled solver", not a statement about DOP853 or the force table.
- Errors are compared at equal rtol = atol, not at equal error: the two DOP853
  implementations have different step controllers (SciPy: safety 0.9, factor
  0.2..10; ode_solvers as used by gwimpact: 0.9, 0.333..6) and different event
  location (SciPy: brentq on the dense output; gwimpact: quintic Hermite plus
  Newton re-integration), so their errors at one tolerance differ. The CSV also
  gives gwimpact's fastest time that reaches the SciPy error (ratio_at_error).
- The timings are medians on a possibly shared machine; on a loaded machine the
  ratio for one case moved by up to a factor ~4 between runs (the CSV also
  keeps SciPy's minimum time). gwimpact is timed by its own `work-precision`
  (a separate process, run just before the SciPy runs of the same case). The
  binary is copied to a temporary directory at the start, so a concurrent
  rebuild cannot change it mid-run.
- Not measured: the force-table build, process start, or anything multi-threaded.
"""

from __future__ import annotations

import argparse
import atexit
import csv
import datetime
import io
import math
import os
import platform
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
import warnings
from dataclasses import dataclass

import numpy as np
import scipy
from numpy.polynomial import chebyshev as C
from scipy import integrate, optimize

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
INV_SQRT_2PI = 1.0 / math.sqrt(2.0 * math.pi)

# Defaults of gwimpact (MODEL.md section 9).
MASS = 1.6e-6
AREA = 1e-8
START_GAP = 6.5e-9
MAX_REVERSALS = 1000
MAX_TIME = 1e-3

# Table layout: [-40, 40] in pieces of width 0.5, degree 13 (gwimpact uses the
# same layout, but the values here come from a different quadrature and a
# different interpolation/evaluation code).
TABLE_LO, TABLE_HI, TABLE_PIECES, TABLE_DEGREE = -40.0, 40.0, 160, 13

# Gaussian window of the quadratures: phi(15)/phi(0) = 2e-49.
WINDOW = 15.0
QUAD = dict(epsabs=1e-300, epsrel=1e-13, limit=500)


# ---------------------------------------------------------------------------
# GW integrals by direct quadrature (MODEL.md sections 2-3)
# ---------------------------------------------------------------------------

def phi(s: float) -> float:
    return INV_SQRT_2PI * math.exp(-0.5 * s * s)


def i_n_direct(n: float, h: float) -> float:
    """I_n(h) = int_0^inf u^n phi(h + u) du by QUADPACK."""
    lo = max(0.0, -h - WINDOW)
    hi = max(0.0, -h) + WINDOW
    if lo == 0.0:
        # QAWS: int_0^hi phi(h+u) * u^n du, the branch point handled by the weight
        r, _ = integrate.quad(lambda u: phi(h + u), 0.0, hi, weight="alg", wvar=(n, 0.0), **QUAD)
    else:
        r, _ = integrate.quad(lambda u: u**n * phi(h + u), lo, hi, points=[-h], **QUAD)
    return r


def i0_closed(h: float) -> float:
    return 0.5 * math.erfc(h / math.sqrt(2.0))


def g_kernel(eps0: float, u: float) -> float:
    x = eps0 / (eps0 + u)
    x2 = x * x
    x4 = x2 * x2
    return x2 - 0.25 * x4 * x4


def big_g_direct(eps0: float, h: float) -> float:
    """G(h) = int g(|s - h|) phi(s) ds over s in [-15, 15], split at s = h."""
    tot = 0.0
    if h < WINDOW:
        tot += integrate.quad(lambda s: g_kernel(eps0, s - h) * phi(s), max(h, -WINDOW), WINDOW, **QUAD)[0]
    if h > -WINDOW:
        tot += integrate.quad(lambda s: g_kernel(eps0, h - s) * phi(s), -WINDOW, min(h, WINDOW), **QUAD)[0]
    return tot


@dataclass
class Groups:
    name: str
    A0: float
    B0: float
    R0: float
    eps0: float
    sigma: float
    K: float

    @property
    def hertz(self) -> float:
        return self.A0 / math.sqrt(self.R0)

    @property
    def adhesion(self) -> float:
        return 8.0 / 3.0 * math.pi * self.A0 * self.B0

    @property
    def pull_off(self) -> float:
        return 2.0 * math.pi * self.A0 * self.B0

    def load_direct(self, h: float) -> float:
        return self.hertz * i_n_direct(1.5, h) - self.adhesion * big_g_direct(self.eps0, h)

    def unload_direct(self, h: float) -> float:
        return self.load_direct(h) - self.pull_off * i0_closed(h)


# ---------------------------------------------------------------------------
# Piecewise Chebyshev table
# ---------------------------------------------------------------------------

class ChebTable:
    """p_i(t) = sum_k c_ik T_k(t), t = 2 (h - h_i)/w - 1 on piece i; Clenshaw evaluation."""

    def __init__(self, coeffs: np.ndarray, lo: float, hi: float, fallback):
        self.lo, self.hi = lo, hi
        self.n = coeffs.shape[0]
        self.w = (hi - lo) / self.n
        self.inv_w = 1.0 / self.w
        self.coeffs = coeffs
        # reversed tuples of plain floats for a fast pure-Python Clenshaw loop
        self.rev = [tuple(float(c) for c in row[:0:-1]) for row in coeffs]
        self.c0 = [float(row[0]) for row in coeffs]
        self.fallback = fallback
        self.n_fallback = 0
        # antiderivative from lo: F(h) = cum[i] + (w/2) chebval(t, cint_i)
        self.cint = [C.chebint(row, lbnd=-1.0) * (0.5 * self.w) for row in coeffs]
        piece = np.array([C.chebval(1.0, ci) for ci in self.cint])
        self.cum = np.concatenate(([0.0], np.cumsum(piece)))

    @staticmethod
    def node_h(lo: float, hi: float, pieces: int, degree: int) -> np.ndarray:
        """The h of every node: Chebyshev points of the first kind per piece (chebinterpolate's)."""
        w = (hi - lo) / pieces
        t = C.chebpts1(degree + 1)
        mids = lo + (np.arange(pieces) + 0.5) * w
        return mids[:, None] + 0.5 * w * t[None, :]

    @classmethod
    def from_node_values(cls, values: np.ndarray, lo, hi, degree, fallback):
        """values[i, j] = f at node_h[i, j]; coefficients via chebinterpolate."""
        pieces = values.shape[0]
        t = C.chebpts1(degree + 1)
        rows = []
        for i in range(pieces):
            lookup = dict(zip(t.tolist(), values[i].tolist()))
            # chebinterpolate evaluates its func at exactly chebpts1(degree + 1)
            rows.append(C.chebinterpolate(lambda x: np.array([lookup[float(v)] for v in x]), degree))
        return cls(np.array(rows), lo, hi, fallback)

    def __call__(self, h: float) -> float:
        x = (h - self.lo) * self.inv_w
        if not (0.0 <= x <= self.n):
            self.n_fallback += 1
            return self.fallback(h)
        i = int(x)
        if i == self.n:
            i -= 1
        t = 2.0 * (x - i) - 1.0
        t2 = t + t
        b1 = 0.0
        b2 = 0.0
        for c in self.rev[i]:
            b1, b2 = c + t2 * b1 - b2, b1
        return self.c0[i] + t * b1 - b2

    def antiderivative(self, h: float) -> float:
        """int_lo^h p (exact for the polynomial pieces); h inside the table."""
        if not (self.lo <= h <= self.hi):
            raise ValueError(f"h = {h} outside the table")
        x = (h - self.lo) * self.inv_w
        i = min(int(x), self.n - 1)
        t = 2.0 * (x - i) - 1.0
        return float(self.cum[i] + C.chebval(t, self.cint[i]))


_I15_NODES = None


def build_law(gr: Groups):
    """f_load and f_unload tables of one surface (I_1.5 nodes are shared)."""
    global _I15_NODES
    nodes = ChebTable.node_h(TABLE_LO, TABLE_HI, TABLE_PIECES, TABLE_DEGREE)
    if _I15_NODES is None:
        _I15_NODES = np.vectorize(lambda h: i_n_direct(1.5, h))(nodes)
    big_g = np.vectorize(lambda h: big_g_direct(gr.eps0, h))(nodes)
    i0 = np.vectorize(i0_closed)(nodes)
    load = gr.hertz * _I15_NODES - gr.adhesion * big_g
    unload = load - gr.pull_off * i0
    lt = ChebTable.from_node_values(load, TABLE_LO, TABLE_HI, TABLE_DEGREE, gr.load_direct)
    ut = ChebTable.from_node_values(unload, TABLE_LO, TABLE_HI, TABLE_DEGREE, gr.unload_direct)
    return lt, ut


def check_table(gr: Groups, lt: ChebTable, ut: ChebTable, h_range, n_random: int, rng) -> dict:
    """Max |table - direct quadrature| at random points: all of [-40, 40] and the impact range."""
    pts_all = rng.uniform(TABLE_LO, TABLE_HI, n_random)
    pts_imp = rng.uniform(h_range[0], h_range[1], n_random)
    out = {}
    for label, pts in (("all", pts_all), ("impact", pts_imp)):
        el = max(abs(lt(h) - gr.load_direct(h)) for h in pts)
        eu = max(abs(ut(h) - gr.unload_direct(h)) for h in pts)
        out[label] = max(el, eu)
    out["f_scale"] = max(abs(lt(h)) for h in np.linspace(h_range[0], h_range[1], 400))
    return out


# ---------------------------------------------------------------------------
# The impact: SciPy DOP853 with events, and the Python exact energy solution
# ---------------------------------------------------------------------------

@dataclass
class Run:
    outcome: str
    e: float
    h_min: float
    reversals: int
    h_final: float
    nfev: int = 0
    nsteps: int = 0


def speed_bound(gr: Groups, v_in: float) -> float:
    well = 2.0 * (27.0 * gr.eps0 / 28.0) * gr.adhesion
    return math.sqrt(v_in * v_in + 2.0 * well)


def simulate_scipy(lt, ut, h0, v_in, tol, max_step, tau_max, max_reversals=MAX_REVERSALS) -> Run:
    def rhs_load(t, y):
        return (y[1], lt(y[0]))

    def rhs_unload(t, y):
        return (y[1], ut(y[0]))

    def rev_in(t, y):  # v: - -> +, end of an inward stroke
        return y[1]

    rev_in.terminal = True
    rev_in.direction = 1.0

    def rev_out(t, y):  # v: + -> -, end of an outward stroke
        return y[1]

    rev_out.terminal = True
    rev_out.direction = -1.0

    def back_at_h0(t, y):
        return y[0] - h0

    back_at_h0.terminal = True
    back_at_h0.direction = 1.0

    tau, h, v = 0.0, h0, -v_in
    load = True
    reversals = 0
    h_min = math.nan
    nfev = nsteps = 0
    while True:
        if load:
            sol = integrate.solve_ivp(rhs_load, (tau, tau_max), (h, v), method="DOP853",
                                      rtol=tol, atol=tol, events=(rev_in,), max_step=max_step)
        else:
            sol = integrate.solve_ivp(rhs_unload, (tau, tau_max), (h, v), method="DOP853",
                                      rtol=tol, atol=tol, events=(rev_out, back_at_h0), max_step=max_step)
        nfev += sol.nfev
        nsteps += len(sol.t) - 1
        if sol.status < 0:
            raise RuntimeError(f"solve_ivp failed: {sol.message}")
        if sol.status == 0:
            return Run("captured", 0.0, h_min, reversals, float(sol.y[0][-1]), nfev, nsteps)
        if not load and len(sol.t_events[1]):
            v_out = float(sol.y_events[1][0][1])
            return Run("rebound", v_out / v_in, h_min, reversals, h0, nfev, nsteps)
        tau = float(sol.t_events[0][0])
        h = float(sol.y_events[0][0][0])
        v = 0.0
        reversals += 1
        if reversals == 1:
            h_min = h
        if ut(h) > 0.0:
            load = False
        elif lt(h) < 0.0:
            load = True
        else:
            return Run("stuck", 0.0, h_min, reversals, h, nfev, nsteps)
        if reversals >= max_reversals:
            return Run("captured", 0.0, h_min, reversals, h, nfev, nsteps)


def exact_python(lt, ut, h0, v_in, max_reversals=MAX_REVERSALS, dh=0.01) -> Run:
    """Energy solution of the Python table: KE(x) = KE_start + F(x) - F(h_start) on one branch."""
    load = True
    h = h0
    ke = 0.5 * v_in * v_in
    reversals = 0
    h_min = math.nan
    xtol = 1e-15
    while True:
        tab = lt if load else ut
        d = -1.0 if load else 1.0
        f_start = tab.antiderivative(h)
        kef = lambda x: ke + tab.antiderivative(x) - f_start
        slope = lambda x: d * tab(x)  # dKE/dpath
        a = h
        ke_a, s_a = ke, slope(a)
        root = None
        while True:
            b = a + d * dh
            last = (not load) and b >= h0
            if last:
                b = h0
            ke_b, s_b = kef(b), slope(b)
            if ke_b <= 0.0:
                left = a
                if ke_a <= 0.0:  # starting at a reversal: move to the KE maximum inside the step
                    left = optimize.brentq(slope, a, b, xtol=xtol) if s_a * s_b < 0 else a
                root = optimize.brentq(kef, left, b, xtol=xtol, rtol=4 * np.finfo(float).eps)
                break
            if s_a < 0.0 < s_b:
                m = optimize.brentq(slope, a, b, xtol=xtol)
                if kef(m) <= 0.0:
                    root = optimize.brentq(kef, a, m, xtol=xtol, rtol=4 * np.finfo(float).eps)
                    break
            if last:
                return Run("rebound", math.sqrt(2.0 * ke_b) / v_in, h_min, reversals, h0)
            a, ke_a, s_a = b, ke_b, s_b
        reversals += 1
        if reversals == 1:
            h_min = root
        if ut(root) > 0.0:
            load = False
        elif lt(root) < 0.0:
            load = True
        else:
            return Run("stuck", 0.0, h_min, reversals, root)
        if reversals >= max_reversals:
            return Run("captured", 0.0, h_min, reversals, root)
        h, ke = root, 0.0


# ---------------------------------------------------------------------------
# gwimpact
# ---------------------------------------------------------------------------

def gw(binary, *args) -> list[dict]:
    out = subprocess.run([binary, *args], check=True, capture_output=True, text=True).stdout
    return list(csv.DictReader(io.StringIO(out)))


def surfaces(binary) -> dict[str, Groups]:
    rows = gw(binary, "surfaces", "--format", "csv")
    return {r["name"]: Groups(r["name"], float(r["A0"]), float(r["B0"]), float(r["R0"]),
                              float(r["eps0"]), float(r["sigma"]), float(r["K"])) for r in rows}


def machine() -> str:
    cpu = "unknown cpu"
    try:
        with open("/proc/cpuinfo") as fh:
            for line in fh:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return (f"{platform.platform()}; {cpu}; nproc {os.cpu_count()}; "
            f"Python {platform.python_version()}, numpy {np.__version__}, scipy {scipy.__version__}")


def fmt(x, spec=".2e"):
    return "-" if x is None or (isinstance(x, float) and math.isnan(x)) else format(x, spec)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="smoke test: smooth, 0.05 m/s, tol 1e-8, 3 repeats")
    ap.add_argument("--out", default=os.path.join(ROOT, "benches", "peer_scipy_result.csv"))
    ap.add_argument("--gwimpact", default=os.path.join(ROOT, "target", "release", "gwimpact"))
    ap.add_argument("--surfaces", nargs="+", default=["smooth", "intermediate", "supersmooth"])
    ap.add_argument("--velocities", nargs="+", type=float, default=[0.05, 0.1])
    ap.add_argument("--tolerances", nargs="+", type=float, default=[1e-6, 1e-8, 1e-10, 1e-12])
    ap.add_argument("--repeats", type=int, default=31, help="timed SciPy runs per case (median)")
    ap.add_argument("--gw-repeats", type=int, default=51, help="--repeats passed to gwimpact work-precision")
    ap.add_argument("--check-points", type=int, default=300, help="random points for the table check")
    ap.add_argument("--no-max-step", action="store_true", help="do not cap the SciPy step as gwimpact does")
    ap.add_argument("--threshold-factors", nargs="*", type=float, default=[0.5, 0.9, 0.99, 1.01, 1.1],
                    help="also run at these multiples of gwimpact's sticking threshold v_c (none: skip)")
    ap.add_argument("--threshold-tolerances", nargs="+", type=float, default=[1e-8, 1e-10])
    ap.add_argument("--threshold-repeats", type=int, default=7)
    a = ap.parse_args(argv)
    if a.quick:
        a.surfaces, a.velocities, a.tolerances = ["smooth"], [0.05], [1e-8]
        a.repeats, a.gw_repeats, a.check_points = 3, 5, 40
        a.threshold_factors, a.threshold_tolerances, a.threshold_repeats = [0.99], [1e-8], 3
    if not os.access(a.gwimpact, os.X_OK):
        print(f"{a.gwimpact} not found: run `cargo build --release` first", file=sys.stderr)
        return 2
    warnings.simplefilter("error", integrate.IntegrationWarning)  # a quadrature that misses 1e-13 is a failure
    # a private copy: others may rebuild target/release while this runs
    tmp = tempfile.mkdtemp(prefix="peer_scipy_")
    atexit.register(shutil.rmtree, tmp, True)
    stamp = datetime.datetime.fromtimestamp(os.path.getmtime(a.gwimpact)).isoformat(timespec="seconds")
    a.gwimpact = shutil.copy2(a.gwimpact, os.path.join(tmp, "gwimpact"))

    date = datetime.datetime.now().astimezone().isoformat(timespec="seconds")
    mach = machine()
    print(f"# peer_scipy.py  {date}\n# {mach}\n# gwimpact binary built {stamp}\n")
    rng = np.random.default_rng(20240601)
    groups = surfaces(a.gwimpact)

    # Spot checks of the quadrature (MODEL.md section 2 values; mpmath if available).
    print(f"I_1.5(0) = {i_n_direct(1.5, 0.0):.12f} (0.43001999366), I_1.5(1) = {i_n_direct(1.5, 1.0):.9f} "
          f"(0.07566818), I_2.5(0) = {i_n_direct(2.5, 0.0):.9f} (0.61663422), "
          f"I_1(0) sqrt(2 pi) - 1 = {i_n_direct(1.0, 0.0) / INV_SQRT_2PI - 1:.1e}")
    try:
        import mpmath as mp
        mp.mp.dps = 30
        worst = 0.0
        for h in (-30.0, -10.0, -3.0, 0.5, 4.0):
            ref = mp.quad(lambda u: u**1.5 * mp.npdf(h + u), sorted({0, max(0, -h), max(0, -h) + 8, max(0, -h) + 40}))
            worst = max(worst, abs(i_n_direct(1.5, h) / float(ref) - 1))
            e0 = groups[a.surfaces[0]].eps0
            gk = lambda s: (lambda x: x**2 - x**8 / 4)(e0 / (e0 + abs(s - h))) * mp.npdf(s)
            ref = mp.quad(gk, sorted({-20, h, 20} | {-20 if h < -20 else h}))
            worst = max(worst, abs(big_g_direct(e0, h) / float(ref) - 1))
        print(f"quad vs mpmath (30 digits), I_1.5 and G at 5 points: max relative difference {worst:.1e}")
    except ImportError:
        pass
    print()

    ctx = dict(binary=a.gwimpact, groups=groups, laws={}, rng=rng, date=date, machine=mach,
               check_points=a.check_points, no_max_step=a.no_max_step)
    rows = []
    for name in a.surfaces:
        for vel in a.velocities:
            rows += measure(ctx, name, vel, a.tolerances, a.repeats, a.gw_repeats)
        print()

    # Near the sticking threshold: stuck runs with several strokes exercise the stick rule.
    th_rows = []
    if a.threshold_factors:
        crit = {r["surface"]: float(r["v_crit"]) for r in gw(a.gwimpact, "threshold", "--surface", "all", "--format", "csv")}
        print(f"near the sticking threshold (gwimpact threshold: v_c = "
              + ", ".join(f"{n} {crit[n]:.6g}" for n in a.surfaces) + " m/s), tol "
              + ", ".join(f"{t:.0e}" for t in a.threshold_tolerances))
        for name in a.surfaces:
            for fac in a.threshold_factors:
                th_rows += measure(ctx, name, float(f"{crit[name] * fac:.6g}"), a.threshold_tolerances,
                                   a.threshold_repeats, a.threshold_repeats, v_c=crit[name])
        print()

    print(f"# {date}\n# {mach}\n# median of {a.repeats} SciPy runs, gwimpact work-precision --repeats {a.gw_repeats}\n")
    print(markdown_main(rows))
    print("\nerror e = |e - e_exact| against gwimpact's exact energy solution; times are medians per impact")
    if th_rows:
        print(f"\nnear the sticking threshold (median of {a.threshold_repeats} runs each):\n")
        print(markdown_threshold(th_rows))

    write_csv(a.out, [dict(study="main", **r) for r in rows] + [dict(study="threshold", **r) for r in th_rows])
    print(f"\nwrote {a.out} (column study: main = the table above, threshold = the runs near v_c)")
    bad = [r for r in rows + th_rows if not (r["scipy_outcome"] == r["gw_outcome"] == r["outcome_exact"]
                                            == r["outcome_exact_python"])
           or not (r["scipy_reversals"] == r["gw_reversals"] == r["reversals_exact"])]
    for r in bad:
        print(f"WARNING: outcome differs: {r['surface']} v = {r['velocity']} tol {r['tolerance']:.0e}: scipy "
              f"{r['scipy_outcome']} ({r['scipy_reversals']}), gwimpact {r['gw_outcome']} ({r['gw_reversals']}), "
              f"exact {r['outcome_exact']} ({r['reversals_exact']}), Python exact {r['outcome_exact_python']}",
              file=sys.stderr)
    return 0


def law_of(ctx, name):
    """Tables of one surface, built once and checked once (build time excluded from all timings)."""
    if name not in ctx["laws"]:
        gr = ctx["groups"][name]
        t0 = time.perf_counter()
        lt, ut = build_law(gr)
        t_build = time.perf_counter() - t0
        chk = check_table(gr, lt, ut, (-15.0, START_GAP / gr.sigma), ctx["check_points"], ctx["rng"])
        print(f"{name}: table built in {t_build:.1f} s; max |table - quadrature| at {ctx['check_points']} random "
              f"points: {chk['all']:.1e} on [-40, 40], {chk['impact']:.1e} on [-15, h0] (|f| there up to "
              f"{chk['f_scale']:.1e})")
        ctx["laws"][name] = (lt, ut, chk)
    return ctx["laws"][name]


def measure(ctx, name, vel, tolerances, repeats, gw_repeats, v_c=None) -> list[dict]:
    """SciPy and gwimpact on one impact, at each tolerance."""
    binary = ctx["binary"]
    gr = ctx["groups"][name]
    lt, ut, chk = law_of(ctx, name)
    t_s = math.sqrt(MASS * gr.sigma / (AREA * gr.K))
    v_s = gr.sigma / t_s
    h0 = START_GAP / gr.sigma
    tau_max = MAX_TIME / t_s
    v_in = vel / v_s
    ex = gw(binary, "simulate", "--surface", name, "--velocity", repr(vel), "--exact", "--format", "csv")[0]
    e_exact = float(ex["e_exact"])
    h_min_exact = float(ex["h_min_exact"])
    out_exact, rev_exact = ex["outcome_exact"], int(ex["reversals_exact"])
    py = exact_python(lt, ut, h0, v_in)
    # |delta e| <= 2 (h0 - h_min) max|delta f| / (e V_in^2): the worst the table error can do to e
    e_bound = 2.0 * (h0 - py.h_min) * chk["impact"] / (e_exact * v_in * v_in) if e_exact > 0 else math.nan
    print(f"  {name} v = {vel} m/s" + (f" ({vel / v_c:.4g} v_c)" if v_c else "")
          + f": exact e gwimpact {e_exact!r} ({out_exact}, {rev_exact} rev.), Python table {py.e!r} "
          f"({py.outcome}, {py.reversals} rev.): |diff| {abs(py.e - e_exact):.1e}, h_min |diff| "
          f"{abs(py.h_min - h_min_exact):.1e}" + (f"; table error can move e by <= {e_bound:.1e}" if e_exact > 0 else ""))
    # work-precision measures the error of e, which a run that does not come
    # back does not have (it refuses such speeds): those rows compare outcomes only
    wp = [r for r in gw(binary, "work-precision", "--surface", name, "--velocity", repr(vel),
                        "--repeats", str(gw_repeats)) if r["solver"] == "dop853"] \
        if out_exact == "rebound" else []
    max_step = math.inf if ctx["no_max_step"] else 4.0 / speed_bound(gr, v_in)
    rows = []
    for tol in tolerances:
        match = [r for r in wp if abs(float(r["tolerance"]) / tol - 1.0) < 1e-9]
        g = match[0] if match else None
        gsim = gw(binary, "simulate", "--surface", name, "--velocity", repr(vel), "--solver", "dop853",
                  "--rtol", repr(tol), "--atol", repr(tol), "--format", "csv")[0]
        first = simulate_scipy(lt, ut, h0, v_in, tol, max_step, tau_max)  # warm-up and the measured run
        times = []
        for _ in range(repeats):
            t1 = time.perf_counter()
            simulate_scipy(lt, ut, h0, v_in, tol, max_step, tau_max)
            times.append(time.perf_counter() - t1)
        t_sp = statistics.median(times)
        err = abs(first.e - e_exact)
        g_time = float(g["wall_time_s"]) if g else math.nan
        g_err = float(g["error_e"]) if g else math.nan
        # gwimpact's fastest dop853 run at least as accurate as SciPy's
        ok = [float(r["wall_time_s"]) for r in wp if float(r["error_e"]) <= err]
        row = dict(
            surface=name, velocity=vel, v_over_vc=vel / v_c if v_c else math.nan, tolerance=tol,
            scipy_time_s=t_sp, scipy_time_min_s=min(times), scipy_error_e=err,
            scipy_error_h_min=abs(first.h_min - h_min_exact),
            scipy_nfev=first.nfev, scipy_nsteps=first.nsteps,
            scipy_outcome=first.outcome, scipy_reversals=first.reversals, scipy_e=first.e,
            scipy_h_final=first.h_final,
            gw_time_s=g_time, gw_error_e=g_err,
            gw_error_h_min=float(g["error_h_min"]) if g else math.nan,
            gw_n_eval=int(g["n_eval"]) if g else -1, gw_n_steps=int(g["n_steps"]) if g else -1,
            gw_outcome=gsim["outcome"], gw_reversals=int(gsim["reversals"]), gw_e=float(gsim["e"]),
            gw_h_final=float(gsim["h_final"]),
            gw_outcome_matches=g["outcome_matches"] if g else "",
            e_scipy_minus_e_gw=first.e - float(gsim["e"]),
            ratio=t_sp / g_time if g else math.nan,
            ratio_at_error=t_sp / min(ok) if ok else math.nan,
            e_exact=e_exact, h_min_exact=h_min_exact, outcome_exact=out_exact, reversals_exact=rev_exact,
            e_exact_python=py.e, h_min_exact_python=py.h_min, outcome_exact_python=py.outcome,
            h_final_exact_python=py.h_final,
            table_error=chk["impact"], table_e_bound=e_bound, date=ctx["date"], machine=ctx["machine"],
        )
        rows.append(row)
        same = first.outcome == out_exact and first.reversals == rev_exact
        print(f"    tol {tol:.0e}: scipy {t_sp * 1e3:.2f} ms, err {err:.1e}, {first.nfev} evals, {first.outcome} "
              f"({first.reversals}) | gwimpact {g_time * 1e6:.1f} us, err {g_err:.1e}, {gsim['outcome']} "
              f"({gsim['reversals']}) | ratio {row['ratio']:.0f}" + ("" if same else "  OUTCOME MISMATCH"))
    return rows


def markdown(head, cells) -> str:
    # no "|" inside cells: the table is pasted into markdown
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    lines += ["| " + " | ".join(c) + " |" for c in cells]
    return "\n".join(lines)


def markdown_main(rows) -> str:
    head = ("surface", "v [m/s]", "tol", "scipy time [s]", "scipy error e", "gwimpact time [s]",
            "gwimpact error e", "ratio scipy/gw", "evals scipy/gw", "outcome scipy/gw/exact")
    return markdown(head, [[
        r["surface"], f"{r['velocity']:g}", f"{r['tolerance']:.0e}", fmt(r["scipy_time_s"], ".3e"),
        fmt(r["scipy_error_e"]), fmt(r["gw_time_s"], ".3e"), fmt(r["gw_error_e"]), fmt(r["ratio"], ".0f"),
        f"{r['scipy_nfev']}/{r['gw_n_eval']}",
        f"{r['scipy_outcome']}/{r['gw_outcome']}/{r['outcome_exact']}"] for r in rows])


def markdown_threshold(rows) -> str:
    head = ("surface", "v [m/s]", "v/v_c", "tol", "outcome (reversals) scipy / gw / exact", "e scipy", "e gw",
            "e exact", "h_final scipy", "h_final gw", "h_final exact (Python)", "scipy time [s]",
            "gw time [s]", "ratio")
    return markdown(head, [[
        r["surface"], f"{r['velocity']:g}", f"{r['v_over_vc']:.4f}", f"{r['tolerance']:.0e}",
        f"{r['scipy_outcome']} ({r['scipy_reversals']}) / {r['gw_outcome']} ({r['gw_reversals']}) / "
        f"{r['outcome_exact']} ({r['reversals_exact']})",
        f"{r['scipy_e']:.10f}", f"{r['gw_e']:.10f}", f"{r['e_exact']:.10f}",
        f"{r['scipy_h_final']:.8f}", f"{r['gw_h_final']:.8f}", f"{r['h_final_exact_python']:.8f}",
        fmt(r["scipy_time_s"], ".3e"), fmt(r["gw_time_s"], ".3e"), fmt(r["ratio"], ".0f")] for r in rows])


def write_csv(path, rows):
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    with open(path, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)


if __name__ == "__main__":
    sys.exit(main())
