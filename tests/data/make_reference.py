#!/usr/bin/env python3
"""Generate high-precision reference values for the Gaussian-weighted integrals.

All values are computed with mpmath at 40 significant decimal digits
(``mp.dps = 40``) and written to ``gw_reference.csv`` next to this script.

Notation: s is standard normal, phi(s) = exp(-s^2/2) / sqrt(2 pi).

Quantities (column ``quantity``), with ``n_or_eps0`` = n for I, eps0 otherwise:

* ``I``    I_n(h) = int_h^inf (s-h)^n phi(s) ds = int_0^inf u^n phi(h+u) du,
           n in {0, 0.5, 1, 1.5, 2, 2.5}.  Primary value from the closed form
           Gamma(n+1)/sqrt(2 pi) * exp(-h^2/4) * D_{-(n+1)}(h)  (mpmath.pcfd),
           cross-checked against mpmath.quad of the integral.
* ``G``    G(h)    = int_0^inf g(u) [phi(h+u) + phi(h-u)] du
* ``Psi``  Psi(h)  = int_0^inf [(2 Gam_inf - Lam(u)) phi(h+u) + Lam(u) phi(h-u)] du
* ``Wd2``  Wd2(h)  = int_0^inf u g(u) phi(h-u) du
* ``Wd1a`` Wd1a(h) = int_0^inf Gam(u) phi(h+u) du

with x = eps0/(eps0+u), g(u) = x^2 - x^8/4, Gam(u) = eps0 (27/28 - x + x^7/28),
Lam(u) = eps0 (x - x^7/28) = Gam_inf - Gam(u), Gam_inf = 27 eps0 / 28, and
eps0 in {0.4/0.246, 0.4/0.272, 0.4/0.291, 0.1, 10} (ratios formed exactly in
mpmath; written to the CSV with 17 significant digits).

The G/Psi/Wd2/Wd1a integrals are evaluated with tanh-sinh quadrature on
[0, inf) split at 0, |h|, |h|+-5, |h|+-10, |h|+-15 (those >= 0), at eps0,
at the points 1/|h|, 4/|h|, 16/|h| near 0 (where phi(h+-u) decays at rate
|h| for large |h|), and a final [|h|+15, inf) piece.  Each value is verified
by an independent Gauss-Legendre evaluation on a different split (|h|+-2,
+-4, +-7, +-12, +-20, c/|h| for c = 0.5, 2, 8, 32, eps0/2, 3 eps0); the I_n
quadratures are checked the same way (GL in the variable t = sqrt(u) for
non-integer n).  The script aborts unless every pair agrees to 1e-25
relative (or both values are < 1e-300); in practice they agree to ~1e-39.
Every piece is rescaled to O(1) before calling mpmath.quad (whose stopping
test is absolute), and pieces whose bound max(f) * width is below 1e-50 of
the integral are skipped; see quad_scaled().

The 70 h values are independent and are distributed over the available
CPUs with multiprocessing (measured: ~1m50 on 2 cores, ~2m35 on 1 core).

h grid: a fixed list of 40 values in [-50, 50] plus 30 pseudo-random values
uniform in [-50, 50] from random.Random(12345), rounded to 6 decimals.  Each
h is used as the exact binary64 value that the CSV text parses to, so a Rust
test reading the ``h`` column as f64 evaluates at exactly the same point.

Values are written with 20 significant digits in exponent notation; values
far below 1e-300 (down to ~1e-560) are written exactly as mpmath gives them.

The output is deterministic.  Rerun from the repository root with

    python3 tests/data/make_reference.py
"""

import multiprocessing
import os
import random
import sys
import time

import mpmath
from mpmath import mp, mpf

mp.dps = 40

HERE = os.path.dirname(os.path.abspath(__file__))
OUT_CSV = os.path.join(HERE, "gw_reference.csv")

REL_TOL = mpf("1e-25")
TINY = mpf("1e-300")

N_VALUES = ["0", "0.5", "1", "1.5", "2", "2.5"]

EPS0_VALUES = [
    mpf("0.4") / mpf("0.246"),
    mpf("0.4") / mpf("0.272"),
    mpf("0.4") / mpf("0.291"),
    mpf("0.1"),
    mpf("10"),
]

H_FIXED = [
    -50, -45, -40, -39.9, -35, -30, -25, -20, -15, -10, -7, -5, -3, -2, -1.5,
    -1, -0.75, -0.5, -0.25, 0, 0.25, 0.5, 0.75, 1, 1.5, 2, 3, 5, 7, 10, 15,
    20, 25, 30, 35, 38, 39.9, 40, 45, 50,
]


def h_values():
    rng = random.Random(12345)
    extra = [round(rng.uniform(-50.0, 50.0), 6) for _ in range(30)]
    return [float(h) for h in H_FIXED] + extra


SQRT2PI = mpmath.sqrt(2 * mpmath.pi)


def phi(s):
    return mpmath.exp(-s * s / 2) / SQRT2PI


# ---------------------------------------------------------------------------
# Quadrature helpers
# ---------------------------------------------------------------------------

def _points(a, offsets, near_zero, extra=()):
    """Sorted breakpoints >= 0 for a peak at u = a, ending with +inf."""
    pts = {mpf(0), a}
    for d in offsets:
        for p in (a - d, a + d):
            if p > 0:
                pts.add(p)
    if a > 1:
        for c in near_zero:
            pts.add(c / a)
    for p in extra:
        if p > 0:
            pts.add(mpf(p))
    pts = sorted(pts)
    return pts + [mpmath.inf]


def points_main(h, extra=()):
    return _points(abs(h), (5, 10, 15), (1, 4, 16), extra)


def points_check(h, extra=()):
    return _points(abs(h), (2, 4, 7, 12, 20), (0.5, 2, 8, 32), extra)


SKIP_REL = mpf("1e-50")


def quad_scaled(f, pts, method):
    """Sum over consecutive [a, b] in pts of int_a^b f  (f > 0).

    mpmath.quad stops once its error estimate is below ~10^-dps in ABSOLUTE
    terms, which is useless for integrands of size e^-1250.  Each piece is
    therefore divided by the largest f found on 9 sample points of the
    piece (on every piece the integrand is a monotone Gaussian factor times
    a slowly varying one, so this is the right order of magnitude),
    integrated, and scaled back.

    Pieces are integrated in decreasing order of the bound
    max(f) * width (width 1 for the [a, inf) tail, which starts >= 15
    standard deviations past the Gaussian peak); a piece whose bound is
    below 1e-50 of the integral accumulated so far cannot affect the result
    at the 40-digit working precision and is skipped.
    """
    pieces = []
    for a, b in zip(pts[:-1], pts[1:]):
        if b == mpmath.inf:
            samples = [a + mpf(k) / 4 for k in range(9)]
            width = mpf(1)
        else:
            samples = [a + (b - a) * k / 8 for k in range(9)]
            width = b - a
        scale = max(f(p) for p in samples)
        if scale > 0:
            pieces.append((scale * width, scale, a, b))
    pieces.sort(key=lambda t: t[0], reverse=True)
    total = mpf(0)
    for bound, scale, a, b in pieces:
        if bound < SKIP_REL * total:
            break  # this and all remaining pieces are negligible
        inv = 1 / scale
        total += scale * mpmath.quad(lambda u: f(u) * inv, [a, b],
                                     method=method)
    return total


def integrate(f, h, extra_main=(), extra_check=()):
    """Integrate f over [0, inf) twice (different splits/methods); return
    the main (tanh-sinh) value and the check (Gauss-Legendre) value."""
    v1 = quad_scaled(f, points_main(h, extra_main), "tanh-sinh")
    v2 = quad_scaled(f, points_check(h, extra_check), "gauss-legendre")
    return v1, v2


class Mismatch(Exception):
    """Two independent evaluations of a reference value disagree."""


# largest relative discrepancy seen so far in this process
MAX_REL = {"value": mpf(0), "where": None}


def check_agree(a, b, what):
    """Assert a and b agree to REL_TOL relative, or are both < TINY."""
    scale = max(abs(a), abs(b))
    rel = abs(a - b) / scale if scale != 0 else mpf(0)
    if rel > MAX_REL["value"]:
        MAX_REL["value"] = rel
        MAX_REL["where"] = what
    if rel <= REL_TOL:
        return
    if abs(a) < TINY and abs(b) < TINY:
        return
    raise Mismatch("mismatch for %s: %s vs %s (rel %s)"
                   % (what, mpmath.nstr(a, 30), mpmath.nstr(b, 30),
                      mpmath.nstr(rel, 5)))


# ---------------------------------------------------------------------------
# Quantities
# ---------------------------------------------------------------------------
#
# For a given h, all integrands share phi(h+u) and phi(h-u), and for a given
# eps0 they share x(u), g(u), Gam(u), Lam(u).  mpmath.quad evaluates the same
# nodes u for the same interval, so these building blocks are memoised by u
# (purely a speed-up; every value is still computed at mp.dps = 40).

class Gauss:
    """phi(h+u) and phi(h-u), memoised by u, for one fixed h."""

    def __init__(self, h):
        self.h = h
        self._p = {}
        self._m = {}

    def plus(self, u):
        v = self._p.get(u)
        if v is None:
            v = self._p[u] = phi(self.h + u)
        return v

    def minus(self, u):
        v = self._m.get(u)
        if v is None:
            v = self._m[u] = phi(self.h - u)
        return v


class Kernel:
    """g(u), Gam(u), Lam(u), memoised by u, for one fixed eps0."""

    def __init__(self, eps0):
        self.eps0 = eps0
        self.gam_inf = mpf(27) / 28 * eps0
        self._c = {}

    def _get(self, u):
        v = self._c.get(u)
        if v is None:
            eps0 = self.eps0
            x = eps0 / (eps0 + u)
            x2 = x * x
            x7 = x2 * x2 * x2 * x
            g = x2 - x7 * x / 4
            lam = eps0 * (x - x7 / 28)
            gam = eps0 * (mpf(27) / 28 - x + x7 / 28)
            v = self._c[u] = (g, gam, lam)
        return v

    def g(self, u):
        return self._get(u)[0]

    def gam(self, u):
        return self._get(u)[1]

    def lam(self, u):
        return self._get(u)[2]


def I_closed(n, h):
    return (mpmath.gamma(n + 1) / SQRT2PI * mpmath.exp(-h * h / 4)
            * mpmath.pcfd(-(n + 1), h))


def I_quad(n, h, gs):
    """Two quadrature values of I_n(h): tanh-sinh on the main split, and
    Gauss-Legendre on the check split.  For non-integer n the GL evaluation
    uses u = t^2 (integrand 2 t^(2n+1) phi(h+t^2)) to remove the u^n
    endpoint singularity, which GL cannot resolve to 1e-25."""
    if n == 0:
        f = gs.plus
    else:
        f = lambda u: u ** n * gs.plus(u)
    v1 = quad_scaled(f, points_main(h), "tanh-sinh")
    if n == int(n):
        v2 = quad_scaled(f, points_check(h), "gauss-legendre")
    else:
        f2 = lambda t: 2 * t ** (2 * n + 1) * phi(h + t * t)
        tpts = [mpmath.sqrt(p) for p in points_check(h)]
        v2 = quad_scaled(f2, tpts, "gauss-legendre")
    return v1, v2


def integrands(k, gs):
    """The four eps0-dependent integrands for kernel k and Gaussians gs."""
    two_gam_inf = 2 * k.gam_inf
    return {
        "G": lambda u: k.g(u) * (gs.plus(u) + gs.minus(u)),
        "Psi": lambda u: ((two_gam_inf - k.lam(u)) * gs.plus(u)
                          + k.lam(u) * gs.minus(u)),
        "Wd2": lambda u: u * k.g(u) * gs.minus(u),
        "Wd1a": lambda u: k.gam(u) * gs.plus(u),
    }


def fmt_value(v):
    return mpmath.nstr(v, 20, min_fixed=0, max_fixed=0, strip_zeros=False,
                       show_zero_exponent=True)


def fmt_eps0(e):
    return mpmath.nstr(e, 17, min_fixed=-mpmath.inf, max_fixed=mpmath.inf,
                       strip_zeros=False)


# ---------------------------------------------------------------------------
# Spot checks
# ---------------------------------------------------------------------------

def spot_checks():
    """Known values (truncated decimals given in the brief) of I_n(h)."""
    checks = [
        # name, computed, expected, absolute tolerance (expected is truncated)
        ("I_1.5(0)", I_closed(mpf("1.5"), mpf(0)), mpf("0.43001999366"),
         mpf("1e-11")),
        ("I_1.5(1)", I_closed(mpf("1.5"), mpf(1)), mpf("0.07566818"),
         mpf("1e-8")),
        ("I_2.5(0)", I_closed(mpf("2.5"), mpf(0)), mpf("0.61663422"),
         mpf("1e-8")),
        ("I_1(0)", I_closed(mpf(1), mpf(0)), 1 / SQRT2PI, mpf("1e-38")),
    ]
    for name, got, expect, tol in checks:
        ok = abs(got - expect) <= tol
        print("spot check %-9s = %s  (expected %s, tol %s)  %s"
              % (name, mpmath.nstr(got, 25), mpmath.nstr(expect, 25),
                 mpmath.nstr(tol, 1), "OK" if ok else "FAIL"))
        if not ok:
            sys.exit("ABORT: spot check %s failed" % name)


QUANTITIES = ("G", "Psi", "Wd2", "Wd1a")
KERNELS = [Kernel(e) for e in EPS0_VALUES]
EPS0_STR = [fmt_eps0(e) for e in EPS0_VALUES]


def values_for_h(hf):
    """All reference values at one h (a float); returns (values, max_rel)
    where values maps (quantity, parameter string, h) -> mpf."""
    MAX_REL["value"], MAX_REL["where"] = mpf(0), None
    h = mpf(hf)
    gs = Gauss(h)
    values = {}
    for ns in N_VALUES:
        n = mpf(ns)
        v = I_closed(n, h)
        q1, q2 = I_quad(n, h, gs)
        check_agree(v, q1, "I n=%s h=%r (closed vs tanh-sinh)" % (ns, hf))
        check_agree(v, q2, "I n=%s h=%r (closed vs gauss-legendre)" % (ns, hf))
        values["I", ns, hf] = v
    for k, es in zip(KERNELS, EPS0_STR):
        k._c.clear()  # the kernel memo is only useful within one h
        fs = integrands(k, gs)
        for name in QUANTITIES:
            v1, v2 = integrate(fs[name], h, extra_main=(k.eps0,),
                               extra_check=(k.eps0 / 2, 3 * k.eps0))
            check_agree(v1, v2, "%s eps0=%s h=%r" % (name, es, hf))
            values[name, es, hf] = v1
    return values, (MAX_REL["value"], MAX_REL["where"])


def main():
    t0 = time.time()
    spot_checks()
    hs = h_values()
    values = {}
    max_rel = (mpf(0), None)
    # The h values are independent, so they are farmed out to worker
    # processes; imap keeps the order and every value is computed
    # identically in whichever process, so the output is deterministic.
    try:
        ncpu = len(os.sched_getaffinity(0))
    except AttributeError:  # not available on macOS / Windows
        ncpu = os.cpu_count() or 1
    nproc = max(1, min(ncpu, 8))
    try:
        with multiprocessing.Pool(nproc) as pool:
            for i, (vals, mr) in enumerate(pool.imap(values_for_h, hs), 1):
                values.update(vals)
                if mr[0] > max_rel[0]:
                    max_rel = mr
                if i % 10 == 0:
                    print("%2d/%d h values done (%.1f s)"
                          % (i, len(hs), time.time() - t0))
    except Mismatch as exc:
        sys.exit("ABORT: %s" % exc)

    rows = [("I", ns, hf) for ns in N_VALUES for hf in hs]
    rows += [(name, es, hf) for name in QUANTITIES for es in EPS0_STR
             for hf in hs]
    with open(OUT_CSV, "w", newline="\n") as fh:
        fh.write("quantity,n_or_eps0,h,value\n")
        for key in rows:
            q, par, hf = key
            fh.write("%s,%s,%r,%s\n" % (q, par, hf, fmt_value(values[key])))

    print("max relative discrepancy between evaluations: %s  (%s)"
          % (mpmath.nstr(max_rel[0], 3), max_rel[1]))
    print("wrote %d rows to %s using %d processes in %.1f s"
          % (len(rows), OUT_CSV, nproc, time.time() - t0))


if __name__ == "__main__":
    main()
