#!/usr/bin/env python3
"""The sticking threshold v_c of the single adhesive sphere from its closed-form
potentials (MODEL.md sections 3 to 5), in mpmath at 40 digits: the reference of
tests/threshold.rs. Run: python3 tests/data/sphere_threshold.py (needs mpmath).

Dimensionless, as gwimpact: h = d / sigma, forces in F_s = K sqrt(R) sigma^1.5,
V = v / v_s with v_s = sqrt(F_s sigma / m). With c_a = (8/3) pi R gamma / F_s,
c_p = 2 pi R gamma / F_s, eps0 = eps / sigma and Lam(u) = eps0 (x - x^7/28),
x = eps0 / (eps0 + u), Gam(inf) = 27 eps0 / 28:

    E_load(h)   = (-h)_+^2.5 / 2.5 - c_a Lam(h)                  (h >= 0)
                = (-h)^2.5 / 2.5 - c_a (2 Gam(inf) - Lam(-h))     (h < 0)
    E_unload(h) = E_load(h) - c_p (-h)_+

The first approach ends at h_min with E_load(h_min) = V^2/2 + E_load(h0). On
the way out E_unload falls from h_min to a single minimum and rises to h0
(f_unload > 0 deep in contact, < 0 near and beyond its edge), so the slider
climbs out iff E_unload(h_min) > E_unload(h0); and if the first outward stroke
fails every later one fails too (each starts lower on E_unload: the pull-off
work is lost at every unloading). So v_c solves E_unload(h_min) = E_unload(h0).
"""
import mpmath as mp

mp.mp.dps = 40
SURFACES = {  # Table 1 (MODEL.md section 1): R [m], sigma [m]
    "smooth": (mp.mpf("7.561e-6"), mp.mpf("0.246e-9")),
    "intermediate": (mp.mpf("6.712e-6"), mp.mpf("0.272e-9")),
    "supersmooth": (mp.mpf("6.311e-6"), mp.mpf("0.291e-9")),
}
GAMMA, K, EPS = mp.mpf("0.09"), mp.mpf("148.79e9"), mp.mpf("4e-10")
MASS, START_GAP = mp.mpf("1.6e-6"), mp.mpf("6.5e-9")


def threshold(R, sigma):
    fs = K * mp.sqrt(R) * sigma ** mp.mpf(1.5)
    ca, cp = 8 * mp.pi * R * GAMMA / (3 * fs), 2 * mp.pi * R * GAMMA / fs
    eps0 = EPS / sigma
    lam = lambda u: eps0 * (eps0 / (eps0 + u) - (eps0 / (eps0 + u)) ** 7 / 28)
    gam_inf = 27 * eps0 / 28

    def e_load(h):
        if h >= 0:
            return -ca * lam(h)
        return (-h) ** mp.mpf(2.5) / mp.mpf(2.5) - ca * (2 * gam_inf - lam(-h))

    def e_unload(h):
        return e_load(h) - cp * max(-h, 0)

    h0 = START_GAP / sigma
    # E_unload(h_min) - E_unload(h0): negative just below the contact edge, positive deep in it
    g = lambda h: e_unload(h) - e_unload(h0)
    lo, hi = mp.mpf(-1e6), mp.mpf(-1e-30)
    assert g(lo) > 0 > g(hi)
    for _ in range(300):  # bisection: g changes sign once on (lo, hi)
        mid = (lo + hi) / 2
        lo, hi = (mid, hi) if g(mid) > 0 else (lo, mid)
    h_min = (lo + hi) / 2
    f_unload = (-h_min) ** mp.mpf(1.5) - ca * (eps0 / (eps0 - h_min)) ** 2 * (1 - (eps0 / (eps0 - h_min)) ** 6 / 4) - cp
    assert f_unload > 0, "the slider leaves h_min outwards"
    v_in = mp.sqrt(2 * (e_load(h_min) - e_load(h0)))
    return v_in * mp.sqrt(fs * sigma / MASS), h_min


if __name__ == "__main__":
    for name, (R, sigma) in SURFACES.items():
        v_c, h_min = threshold(R, sigma)
        print(f"{name}: v_c = {mp.nstr(v_c, 15)} m/s (h_min = {mp.nstr(h_min, 12)} sigma)")
