#!/usr/bin/env python3
"""Independent checks of the golden outputs (tests/golden/*.csv).

Run by hand from the crate root when the golden files are regenerated (needs
numpy, scipy and mpmath; a few minutes):

    python3 tests/golden/check.py

It reads the golden CSVs and checks their numbers against solutions that share
no code with gwimpact (see tests/golden/README.md for what each file passed):

- the GW ensemble's force law rebuilt in Python by benches/peer_scipy.py (SciPy
  quadrature, numpy Chebyshev tables on [-40, 40]), extended here by a far
  table on [-1000, -40] from the same quadrature and, above h = 40, by the
  potential difference integrated directly; the impact solved by the energy
  integral of that table (no time stepping), with a preload term;
- the damped threshold by SciPy's DOP853 at rtol = atol = 1e-12 on the same
  Python table (the energy solution does not apply with damping);
- the paper's quasi-static works of MODEL.md section 5 by mpmath quadrature;
- the single sphere's potentials in closed form (mpmath), and Thornton's closed
  form for his elastic-perfectly plastic sphere (MODEL.md section 11).

Each check prints its worst difference and the tolerance it is held to; the
script exits 1 if any check fails.
"""

from __future__ import annotations

import csv
import math
import os
import sys

import mpmath as mp
import numpy as np
from scipy import integrate, optimize

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "benches"))
import peer_scipy as peer  # noqa: E402  (the independent Python force law)

# Table 1 (MODEL.md section 1), typed in: the script reads no file of gwimpact's inputs.
TABLE1 = {
    "smooth": dict(eta=17.955e12, R=7.561e-6, sigma=0.246e-9),
    "intermediate": dict(eta=17.983e12, R=6.712e-6, sigma=0.272e-9),
    "supersmooth": dict(eta=18.183e12, R=6.311e-6, sigma=0.291e-9),
}
GAMMA, K, Y, EPS = 0.09, 148.79e9, 2.5e9, 4e-10
MASS, AREA, START_GAP = 1.6e-6, 1e-8, 6.5e-9

FAILURES: list[str] = []


def report(what: str, worst: float, tol: float, cases: int) -> None:
    ok = worst <= tol
    print(f"{'ok  ' if ok else 'FAIL'} {what}: {cases} cases, worst {worst:.2e} (held to {tol:.0e})")
    if not ok:
        FAILURES.append(what)


def golden(name: str) -> list[dict]:
    with open(os.path.join(HERE, name)) as f:
        return list(csv.DictReader(f))


def groups(name: str, gamma: float = GAMMA) -> peer.Groups:
    s = TABLE1[name]
    return peer.Groups(name, s["eta"] * s["R"] * s["sigma"], gamma / (K * s["sigma"]),
                       s["R"] / s["sigma"], EPS / s["sigma"], s["sigma"], K)


# ---------------------------------------------------------------------------
# The GW law of one surface: main table [-40, 40] (peer_scipy), far table
# [-1000, -40] (same quadrature), and above 40 the direct potential.
# ---------------------------------------------------------------------------

class Law:
    FAR_LO, FAR_HI, FAR_PIECES = -1000.0, -40.0, 120

    def __init__(self, gr: peer.Groups):
        self.gr = gr
        self.lt, self.ut = peer.build_law(gr)
        nodes = peer.ChebTable.node_h(self.FAR_LO, self.FAR_HI, self.FAR_PIECES, 13)
        load = np.vectorize(gr.load_direct)(nodes)
        unload = load - gr.pull_off * np.vectorize(peer.i0_closed)(nodes)
        self.flt = peer.ChebTable.from_node_values(load, self.FAR_LO, self.FAR_HI, 13, gr.load_direct)
        self.fut = peer.ChebTable.from_node_values(unload, self.FAR_LO, self.FAR_HI, 13, gr.unload_direct)
        self._above = {}

    def force(self, h: float, load: bool) -> float:
        if h >= -40.0:
            return (self.lt if load else self.ut)(h)
        return (self.flt if load else self.fut)(h)

    def anti(self, h: float, load: bool) -> float:
        """integral_{-40}^h f (h <= 40): from -40, so that no large constant
        rounds the small works near contact."""
        far, main = (self.flt, self.lt) if load else (self.fut, self.ut)
        if h <= -40.0:
            return far.antiderivative(h) - far.antiderivative(-40.0)
        return main.antiderivative(h)

    def above(self, h0: float) -> float:
        """integral_40^h0 f_load (both branches: no summit touches above 40)."""
        if h0 <= 40.0:
            return 0.0
        if h0 not in self._above:
            g = self.gr
            self._above[h0] = integrate.quad(lambda h: -g.adhesion * peer.big_g_direct(g.eps0, h),
                                             40.0, h0, epsabs=0.0, epsrel=1e-13, limit=500)[0]
        return self._above[h0]


def exact_gw(law: Law, h0: float, v_in: float, preload: float = 0.0, dh: float = 0.01):
    """(outcome, e, h_min, reversals) from the energy integral of the Python law:
    KE(x) = KE_start + integral_start^x (f - p) dh on one branch (MODEL.md section 6)."""
    top = min(h0, 40.0)
    # enter the table at `top` with the work of the attraction above it
    ke = 0.5 * v_in * v_in - law.above(h0) + preload * (h0 - top)
    load, h, reversals, h_min = True, top, 0, math.nan
    while True:
        d = -1.0 if load else 1.0
        a0 = law.anti(h, load)
        kef = lambda x: ke + (law.anti(x, load) - a0) - preload * (x - h)
        slope = lambda x: d * (law.force(x, load) - preload)
        a, ke_a, s_a = h, ke, slope(h)
        root = None
        while True:
            b = a + d * dh * max(1.0, abs(a) / 40.0)
            last = (not load) and b >= top
            if last:
                b = top
            ke_b, s_b = kef(b), slope(b)
            if ke_b <= 0.0:
                left = a
                if ke_a <= 0.0 and s_a * s_b < 0:
                    left = optimize.brentq(slope, a, b, xtol=1e-15)
                root = optimize.brentq(kef, left, b, xtol=1e-15, rtol=8.9e-16)
                break
            if s_a < 0.0 < s_b:
                m = optimize.brentq(slope, a, b, xtol=1e-15)
                if kef(m) <= 0.0:
                    root = optimize.brentq(kef, a, m, xtol=1e-15, rtol=8.9e-16)
                    break
            if last:
                out = ke_b + law.above(h0) - preload * (h0 - top)
                if out <= 0.0:
                    return ("stuck?", 0.0, h_min, reversals)  # cannot happen above the contact zone
                return ("rebound", math.sqrt(2.0 * out) / v_in, h_min, reversals)
            a, ke_a, s_a = b, ke_b, s_b
        reversals += 1
        if reversals == 1:
            h_min = root
        if law.force(root, False) - preload > 0.0:
            load = False
        elif law.force(root, True) - preload < 0.0:
            load = True
        else:
            return ("stuck", 0.0, h_min, reversals)
        if reversals >= 1000:
            return ("captured", 0.0, h_min, reversals)
        h, ke = root, 0.0


def scales(gr: peer.Groups, mass: float = MASS, area: float = AREA):
    fs = area * K
    v_s = math.sqrt(fs * gr.sigma / mass)
    return fs, v_s


# ---------------------------------------------------------------------------
# checks
# ---------------------------------------------------------------------------

def check_sweep_and_simulate(laws: dict) -> None:
    worst, n, mismatch = 0.0, 0, []
    rows = golden("sweep.csv") + golden("simulate.csv")
    for r in rows:
        law = laws[r["surface"]]
        _, v_s = scales(law.gr)
        v = float(r["velocity"])
        out, e, h_min, rev = exact_gw(law, START_GAP / law.gr.sigma, v / v_s)
        if (out, rev) != (r["outcome"], int(r["reversals"])):
            mismatch.append(f"{r['surface']} {v}: {out} ({rev}) vs {r['outcome']} ({r['reversals']})")
        worst = max(worst, abs(e - float(r["e"])), abs(h_min - float(r["h_min"])) / max(1.0, abs(h_min)))
        n += 1
    for m in mismatch:
        print("  mismatch", m)
    # the ODE's promise at the default accuracy, plus the two tables' difference (< 1e-13)
    report("sweep.csv and simulate.csv: e and h_min against the Python energy solution", worst if not mismatch else math.inf, 1e-9, n)
    r = golden("simulate.csv")[0]
    law = laws["smooth"]
    _, v_s = scales(law.gr)
    _, e, _, _ = exact_gw(law, START_GAP / law.gr.sigma, 0.05 / v_s)
    report("simulate.csv: e_exact (gwimpact's energy solution) against the Python one", abs(e - float(r["e_exact"])), 1e-12, 1)


def brackets_hold(rows, outcome_at) -> tuple[float, int]:
    """0 when every row's bracket has no rebound at v_lo and a rebound at v_hi."""
    bad = 0
    for r in rows:
        lo, hi = float(r["v_lo"]), float(r["v_hi"])
        if outcome_at(r, lo) == "rebound" or outcome_at(r, hi) != "rebound":
            print(f"  bracket [{lo}, {hi}] of {r['surface']} is not a transition")
            bad += 1
    return (0.0 if bad == 0 else math.inf), len(rows)


def check_thresholds(laws: dict) -> None:
    def at(r, v, preload=0.0):
        law = laws[r["surface"]]
        _, v_s = scales(law.gr)
        return exact_gw(law, float(r["start_gap"]) / law.gr.sigma, v / v_s, preload)[0]

    rows = golden("threshold.csv")
    for gap in ["3nm", "6.5nm", "20nm", "1um"]:
        rows += golden(f"threshold_gap_{gap}.csv")
    w, n = brackets_hold(rows, at)
    report("threshold*.csv: each final bracket sticks at v_lo and rebounds at v_hi (Python energy solution)", w, 0.0, n)
    rows = golden("threshold_preload.csv")
    w, n = brackets_hold(rows, lambda r, v: at(r, v, preload=float(r["preload"]) / (AREA * K)))
    report("threshold_preload.csv: the bracket, with the preload in the energy solution", w, 0.0, n)


def damped_outcome(law: Law, h0: float, v_in: float, c_d: float, tol: float = 1e-12) -> str:
    """SciPy DOP853 with damping on the Python table: h'' = f(h, branch) - c_d h'."""
    def stroke(load):
        def rhs(t, y):
            return (y[1], law.force(y[0], load) - c_d * y[1])
        return rhs

    def rev(t, y):
        return y[1]

    rev.terminal = True

    def back(t, y):
        return y[0] - h0

    back.terminal, back.direction = True, 1.0
    h, v, load = h0, -v_in, True
    for _ in range(1000):
        rev.direction = 1.0 if load else -1.0
        events = (rev,) if load else (rev, back)
        sol = integrate.solve_ivp(stroke(load), (0.0, 1e7), (h, v), method="DOP853", rtol=tol,
                                  atol=tol, events=events, max_step=4.0 / max(v_in, 1e-3))
        if not load and len(sol.t_events[1]):
            return "rebound"
        h, v = float(sol.y_events[0][0][0]), 0.0
        # past h0 and back inside one step: no sign change of h - h0 at the
        # step's ends, so solve_ivp sees only the turn; the crossing came first
        if not load and h >= h0:
            return "rebound"
        if law.force(h, False) > 0.0:
            load = False
        elif law.force(h, True) < 0.0:
            load = True
        else:
            return "stuck"
    return "captured"


def check_damped(laws: dict) -> None:
    rows = golden("threshold_damped.csv")

    def at(r, v):
        law = laws[r["surface"]]
        fs, v_s = scales(law.gr)
        return damped_outcome(law, START_GAP / law.gr.sigma, v / v_s, float(r["damping"]) * v_s / fs)

    w, n = brackets_hold(rows, at)
    report("threshold_damped.csv: the bracket, by SciPy DOP853 at rtol 1e-12 with the damper", w, 0.0, n)


def check_curves() -> None:
    mp.mp.dps = 30
    worst, n = 0.0, 0
    for r in golden("curves.csv"):
        s = TABLE1[r["surface"]]
        a0 = mp.mpf(s["eta"]) * s["R"] * s["sigma"]
        b0 = mp.mpf(GAMMA) / (K * s["sigma"])
        r0 = mp.mpf(s["R"]) / s["sigma"]
        eps0 = mp.mpf(EPS) / s["sigma"]
        h = mp.mpf(r["h"])
        phi = lambda x: mp.exp(-x * x / 2) / mp.sqrt(2 * mp.pi)
        c = mp.mpf(8) / 3 * mp.pi * a0 * b0

        def gam(u):
            x = eps0 / (eps0 + u)
            return eps0 * (mp.mpf(27) / 28 - x + x**7 / 28)

        def g(u):
            x = eps0 / (eps0 + u)
            return x**2 - x**8 / 4

        brk = [0, eps0, 10 * eps0, 1, mp.inf]
        wd1 = mp.quad(lambda u: (mp.mpf(0.4) * a0 / mp.sqrt(r0) * u**2.5 + c * gam(u)) * phi(h + u), brk)
        wd2 = c * mp.quad(lambda u: u * g(u) * phi(h - u), brk)
        wl = 2 * mp.pi * a0 * b0 * mp.quad(lambda u: u * phi(h + u), [0, mp.inf])
        e = (wd1 + wd2 - wl) / (wd1 + wd2)
        for name, want in [("wd1", wd1), ("wd2", wd2), ("wl", wl), ("e", e)]:
            worst = max(worst, abs(float(r[name]) / float(want) - 1.0))
            n += 1
    report("curves.csv: W_d1*, W_d2*, W_l*, e_paper against mpmath quadrature (relative)", worst, 1e-12, n)


def check_sphere() -> None:
    """The elastic sphere with adhesion: its energy solution from the closed-form potentials."""
    mp.mp.dps = 40
    r = golden("simulate_sphere.csv")[0]
    s = TABLE1[r["surface"]]
    sigma, R = mp.mpf(s["sigma"]), mp.mpf(s["R"])
    fs = K * mp.sqrt(R) * sigma**1.5
    ca, cp = mp.mpf(8) / 3 * mp.pi * R * GAMMA / fs, 2 * mp.pi * R * GAMMA / fs
    eps0 = EPS / sigma
    lam = lambda u: eps0 * (eps0 / (eps0 + u) - (eps0 / (eps0 + u))**7 / 28)
    gam_inf = 27 * eps0 / 28

    def energy(h, load):
        e = (max(-h, 0))**2.5 / 2.5 - ca * (lam(h) if h >= 0 else 2 * gam_inf - lam(-h))
        return e if load else e - cp * max(-h, 0)

    h0 = mp.mpf(START_GAP) / sigma
    v_s = mp.sqrt(fs * sigma / MASS)
    v_in = mp.mpf(r["velocity"]) / v_s
    # first approach: 1/2 V^2 + E(h0) = E(h_min), h_min < 0 (KE grows all the way down to contact)
    total = v_in**2 / 2 + energy(h0, True)
    # (deep in contact E_load rises monotonically as h falls; the root is far below the well)
    lo, hi = mp.mpf(-1e4), mp.mpf(-1)
    for _ in range(200):
        mid = (lo + hi) / 2
        if energy(mid, True) > total:
            lo = mid
        else:
            hi = mid
    h_min = (lo + hi) / 2
    # outward on the unloading branch: KE(h) = E_unload(h_min) - E_unload(h) must stay > 0 to h0
    top = energy(h_min, False)
    barrier = max(energy(x, False) for x in mp.linspace(h_min, h0, 4001)[1:])
    assert top > barrier, "the golden scene rebounds"
    e = mp.sqrt(2 * (top - energy(h0, False))) / v_in
    report("simulate_sphere.csv: e and h_min against the closed-form energy solution",
           max(abs(float(e) - float(r["e"])), abs(float(h_min) - float(r["h_min"]))), 1e-9, 1)


def check_thornton() -> None:
    worst, n = 0.0, 0
    for r in golden("sweep_thornton.csv"):
        s = TABLE1[r["surface"]]
        e_star = 0.75 * K
        d_y = (math.pi * 1.6 * Y / (2 * e_star)) ** 2 * s["R"]
        w_y = 8.0 / 15.0 * e_star * math.sqrt(s["R"]) * d_y**2.5
        x = min(1.0, math.sqrt(2 * w_y / MASS) / float(r["velocity"]))
        e = 1.0 if x >= 1.0 else (math.sqrt(6 * math.sqrt(3) / 5) * math.sqrt(1 - x * x / 6)
                                  * (x / (x + 2 * math.sqrt(6 / 5 - x * x / 5))) ** 0.25)
        worst = max(worst, abs(e - float(r["e"])))
        n += 1
    report("sweep_thornton.csv: e against Thornton's closed form", worst, 1e-9, n)


def main() -> int:
    laws = {name: Law(groups(name)) for name in TABLE1}
    check_curves()
    check_sphere()
    check_thornton()
    check_sweep_and_simulate(laws)
    check_thresholds(laws)
    check_damped(laws)
    if FAILURES:
        print(f"{len(FAILURES)} check(s) failed")
        return 1
    print("every check passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
