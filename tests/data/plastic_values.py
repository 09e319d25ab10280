#!/usr/bin/env python3
"""Reference values of the elastic-plastic asperity laws (MODEL.md section 11)
at d_c = d_y = 2 sigma, in mpmath at 30 digits: the
values src/model/plastic.rs tests against, printed as the
nearest f64 (shortest round trip). Run: python3 tests/data/plastic_values.py

Dimensionless as in src/model/plastic.rs: interference d in sigma, force in
K sqrt(R) sigma^1.5 (Hertz is d^1.5), squared contact radius a^2 in R sigma.
Residual interference after loading to d_m: d_r = d_m - P_m / a_m.
"""
import mpmath as mp

mp.mp.dps = 30
D_C = mp.mpf(2)

# Kogut and Etsion (2002), their exponents with the prefactors rescaled so that
# each fit meets the one before it: (upper end of w, force prefactor and
# exponent, area prefactor and exponent); past w = 110 force and area grow like w.
C6, A6 = mp.mpf(6) ** mp.mpf("0.162"), mp.mpf(6) ** mp.mpf("-0.010")
KE_FITS = [(6, 1, "1.425", 1, "1.136"), (110, C6, "1.263", A6, "1.146")]


def kogut_etsion(d):
    w = d / D_C
    if w <= 1:
        return d ** mp.mpf(1.5), d
    for top, cp, ep, ca, ea in KE_FITS:
        if w <= top:
            return D_C ** mp.mpf(1.5) * cp * w ** mp.mpf(ep), D_C * ca * w ** mp.mpf(ea)
    p110, a110 = kogut_etsion(110 * D_C)
    return p110 * w / 110, a110 * w / 110


def thornton(d):
    if d <= D_C:
        return d ** mp.mpf(1.5), d
    p = D_C ** mp.mpf(1.5) + mp.mpf(1.5) * mp.sqrt(D_C) * (d - D_C)
    return p, (2 * p + D_C ** mp.mpf(1.5)) / (3 * mp.sqrt(D_C))


def residual(law, d):
    p, a2 = law(d)
    return max(mp.mpf(0), d - p / mp.sqrt(a2))


if __name__ == "__main__":
    for w in [2, 50, 200]:
        p, a2 = kogut_etsion(w * D_C)
        print(f"KE w = {w}: P = {float(p)!r}, a^2 = {float(a2)!r}, d_r = {float(residual(kogut_etsion, w * D_C))!r}")
    p, a2 = thornton(mp.mpf(6))
    print(f"Thornton d = 6: P = {float(p)!r}, a^2 = {float(a2)!r}, d_r = {float(residual(thornton, mp.mpf(6)))!r}")
