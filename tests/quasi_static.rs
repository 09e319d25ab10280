//! The paper's quasi-static energies (MODEL.md section 5): identities against
//! independent reference values, limits, and the paper's qualitative claims
//! checked on the reproduced curves (h in [-3, 3], 121 points, as `curves`).
//! Where the reproduction disagrees with the paper's text the test asserts
//! what the curves show, and docs/results.md says so.

use gwimpact::builtin_surfaces;
use gwimpact::model::Groups;
use gwimpact::model::quasi_static::{Works, separations, works};
use std::f64::consts::PI;

fn curves() -> Vec<(String, Groups, Vec<Works>)> {
    let hs = separations(-3.0, 3.0, 121).unwrap();
    builtin_surfaces()
        .iter()
        .map(|s| {
            let g = s.groups();
            (
                s.name.clone(),
                g,
                hs.iter().map(|&h| works(&g, h)).collect(),
            )
        })
        .collect()
}

fn at(ws: &[Works], h: f64) -> Works {
    *ws.iter()
        .find(|w| (w.h - h).abs() < 1e-9)
        .expect("grid point")
}

/// Reference rows (quantity, param, h) -> value from tests/data/gw_reference.csv.
fn reference(quantity: &str, param: f64, h: f64) -> Option<f64> {
    include_str!("data/gw_reference.csv")
        .lines()
        .skip(1)
        .find_map(|l| {
            let c: Vec<&str> = l.split(',').collect();
            let (p, hh): (f64, f64) = (c[1].parse().ok()?, c[2].parse().ok()?);
            (c[0] == quantity && (p - param).abs() < 1e-12 * param.abs().max(1.0) && hh == h)
                .then(|| c[3].parse().ok())
                .flatten()
        })
}

#[test]
fn works_match_independent_reference_integrals() {
    // W_d* = 0.4 A0 R0^-1/2 I_2.5 + c (Wd1a + Wd2), W_l* = 2 pi A0 B0 I_1, W_r* = W_d* - W_l*,
    // each term from the 40-digit references, so the identity is checked, not restated.
    let mut checked = 0;
    for s in builtin_surfaces() {
        let g = s.groups();
        let c = 8.0 / 3.0 * PI * g.a0 * g.b0;
        for h in [-3.0, -2.0, -1.0, -0.5, 0.0, 0.5, 1.0, 2.0, 3.0, 5.0, 10.0] {
            let (Some(i25), Some(i1), Some(a), Some(b)) = (
                reference("I", 2.5, h),
                reference("I", 1.0, h),
                reference("Wd1a", g.eps0, h),
                reference("Wd2", g.eps0, h),
            ) else {
                continue;
            };
            let wd = 0.4 * g.a0 / g.r0.sqrt() * i25 + c * (a + b);
            let wl = 2.0 * PI * g.a0 * g.b0 * i1;
            let w = works(&g, h);
            assert!((w.wd / wd - 1.0).abs() < 1e-12, "{} W_d*({h})", s.name);
            assert!((w.wl / wl - 1.0).abs() < 1e-12, "{} W_l*({h})", s.name);
            assert!(
                (w.wr - (wd - wl)).abs() < 1e-12 * wd,
                "{} W_r*({h})",
                s.name
            );
            assert!((w.e - (wd - wl) / wd).abs() < 1e-11, "{} e({h})", s.name);
            checked += 1;
        }
    }
    assert!(checked >= 3 * 8, "reference points found: {checked}");
}

#[test]
fn e_paper_tends_to_one_far_from_contact() {
    for (name, g, _) in curves() {
        // 1 - e = W_l/W_d ~ phi(h)/h^2 / (eps0^2/h) -> 0: below 1e-6 by h = 5, 1e-15 by h = 10.
        assert!(1.0 - works(&g, 5.0).e < 1e-6, "{name}");
        assert!(1.0 - works(&g, 10.0).e < 1e-15, "{name}");
        let e: Vec<f64> = [3.0, 4.0, 5.0, 7.0, 10.0]
            .iter()
            .map(|&h| works(&g, h).e)
            .collect();
        assert!(
            e.windows(2).all(|p| p[1] >= p[0]),
            "{name}: e increases towards 1: {e:?}"
        );
    }
}

#[test]
fn claim_w_d_grows_below_zero_and_levels_off_above() {
    for (name, _, ws) in curves() {
        let below: Vec<&Works> = ws.iter().filter(|w| w.h <= 0.0).collect();
        assert!(
            below.windows(2).all(|p| p[1].wd < p[0].wd),
            "{name}: W_d grows as h falls below 0"
        );
        let above: Vec<f64> = ws.iter().filter(|w| w.h >= 0.5).map(|w| w.wd).collect();
        let (lo, hi) = above
            .iter()
            .fold((f64::MAX, 0.0_f64), |(a, b), &x| (a.min(x), b.max(x)));
        assert!(
            hi / lo < 1.15,
            "{name}: W_d within 15% over [0.5, 3] ({lo:e}..{hi:e})"
        );
    }
}

#[test]
fn claim_rougher_stores_more_holds_only_for_h_above_minus_one() {
    // The paper: "rough head-disk surfaces are much more capable of storing
    // deformation work". By its labels (smooth rougher than supersmooth) this
    // holds for h >= -1; the curves cross between h = -2.75 and -1 and below
    // h = -2.75 the order is reversed (supersmooth has the largest sigma and
    // the smallest eps0, so the most summits in contact at a given h).
    let c = curves();
    let (s, i, u) = (&c[0].2, &c[1].2, &c[2].2);
    for k in 0..s.len() {
        let h = s[k].h;
        if h >= -1.0 {
            assert!(
                s[k].wd > i[k].wd && i[k].wd > u[k].wd,
                "h = {h}: smooth > intermediate > supersmooth"
            );
        }
        if h <= -2.75 {
            assert!(
                s[k].wd < i[k].wd && i[k].wd < u[k].wd,
                "h = {h}: order reversed"
            );
        }
    }
}

#[test]
fn claim_w_l_grows_as_h_falls() {
    for (name, _, ws) in curves() {
        assert!(ws.windows(2).all(|p| p[1].wl < p[0].wl), "{name}");
    }
}

#[test]
fn claim_w_r_maximum_at_half_and_zero_at_minus_one_does_not_hold() {
    // The paper: W_r peaks at h = 0.5 and falls to almost zero near h = -1.
    // Reproduced: W_r has a *minimum* between h = -1.25 and -0.5 (9% to 25% of
    // its value at h = 2), rises again for lower h, and its local maximum is
    // near h = 2.25 to 2.5, not 0.5.
    for (name, _, ws) in curves() {
        let inner: Vec<&Works> = ws.iter().filter(|w| w.h >= -2.0 && w.h <= 0.5).collect();
        let min = inner.iter().min_by(|a, b| a.wr.total_cmp(&b.wr)).unwrap();
        assert!(
            min.h >= -1.25 && min.h <= -0.5,
            "{name}: W_r minimum at {}",
            min.h
        );
        assert!(
            min.wr < 0.3 * at(&ws, 2.0).wr,
            "{name}: the minimum is deep"
        );
        assert!(
            at(&ws, -3.0).wr > 5.0 * min.wr,
            "{name}: W_r rises again below the minimum"
        );
        let max = ws
            .iter()
            .filter(|w| w.h >= 0.0)
            .max_by(|a, b| a.wr.total_cmp(&b.wr))
            .unwrap();
        assert!(
            max.h > 2.0 && max.h < 2.75,
            "{name}: W_r maximum at {}",
            max.h
        );
        assert!(
            at(&ws, 0.5).wr < at(&ws, 1.0).wr,
            "{name}: no maximum at h = 0.5"
        );
    }
}

#[test]
fn claim_e_falls_toward_zero_near_minus_one_holds_with_a_floor() {
    // e falls from 1 as h falls, to a minimum near h = -1: 0.038 (smooth),
    // 0.089 (intermediate), 0.12 (supersmooth) - "almost zero" only for smooth -
    // and then rises again below the minimum (0.26 to 0.41 at h = -3).
    for (name, _, ws) in curves() {
        let falling: Vec<&Works> = ws.iter().filter(|w| w.h >= -0.5).collect();
        assert!(
            falling.windows(2).all(|p| p[1].e > p[0].e),
            "{name}: e increases with h above -0.5"
        );
        let min = ws.iter().min_by(|a, b| a.e.total_cmp(&b.e)).unwrap();
        assert!(
            min.h >= -1.25 && min.h <= -0.5,
            "{name}: e minimum at {}",
            min.h
        );
        assert!(min.e < 0.13, "{name}: e_min = {}", min.e);
        assert!(
            at(&ws, -3.0).e > 2.0 * min.e,
            "{name}: e rises again below h = -1"
        );
    }
    assert!(
        curves()[0].2.iter().map(|w| w.e).fold(1.0, f64::min) < 0.04,
        "smooth: e_min < 0.04"
    );
}

/// The e_paper table an impact reads (Scene::e_paper) against the quadrature of
/// `works`: within 1e-12 relative on every piece of [-40, 40] (three points per
/// piece, ends included) and on every fifth piece of the extension down to -440.
#[test]
fn e_paper_table_matches_the_quadrature() {
    use gwimpact::model::quasi_static::{PAPER_LAYOUT, PaperTable};
    let w = (PAPER_LAYOUT.hi - PAPER_LAYOUT.lo) / PAPER_LAYOUT.pieces as f64;
    let mut worst: f64 = 0.0;
    for s in builtin_surfaces() {
        let g = s.groups();
        let table = PaperTable::new(g);
        for i in (0..PAPER_LAYOUT.pieces).filter(|i| *i >= 800 || i % 5 == 0) {
            let lo = PAPER_LAYOUT.lo + i as f64 * w;
            for f in [0.0, 0.37, 0.999_999] {
                let h = lo + f * w;
                let (t, q) = (table.e(h), works(&g, h).e);
                let rel = ((t - q) / q).abs();
                // measured 2.3e-14 (the pieces reach rounding): held to 4x that
                assert!(rel <= 1e-13, "{} at h = {h}: {t} vs {q} ({rel:e})", s.name);
                worst = worst.max(rel);
            }
        }
    }
    eprintln!("e_paper table: worst relative error {worst:e}");
}
