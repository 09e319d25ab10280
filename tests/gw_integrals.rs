//! The GW integrals and the adhesion convolutions against 40-digit mpmath
//! references (tests/data/make_reference.py), the closed forms of MODEL.md
//! section 2, and the identity d/dh I_{n+1} = -(n+1) I_n.

use gwimpact::model::gw::{INV_SQRT_2PI, big_g, i_n, i0_closed, phi, psi};
use gwimpact::model::quasi_static::{gam_moment, gap_moment};
use gwimpact::model::summit::Adhesion;

/// Relative tolerance for h in [-50, 50]: the crate docs (How it works) promise 1e-12; the
/// quadrature reaches 5.4e-14 (worst over the references), held to 4x that.
const REL: f64 = 2e-13;
/// Below this a reference is taken as vanishing (f64 loses relative precision
/// among subnormals): then the computed value must be below it too.
const TINY: f64 = 1e-280;

struct Ref {
    quantity: String,
    param: f64,
    h: f64,
    value: f64,
}

fn references() -> Vec<Ref> {
    let text = include_str!("data/gw_reference.csv");
    text.lines()
        .skip(1)
        .map(|l| {
            let c: Vec<&str> = l.split(',').collect();
            Ref {
                quantity: c[0].to_string(),
                param: c[1].parse().unwrap(),
                h: c[2].parse().unwrap(),
                value: c[3].parse().unwrap(),
            }
        })
        .collect()
}

fn check(what: &str, r: &Ref, got: f64) -> f64 {
    if r.value.abs() < TINY {
        assert!(
            got.abs() < TINY,
            "{what}({}, h = {}): {got:e}, reference vanishes",
            r.param,
            r.h
        );
        0.0
    } else {
        let rel = (got - r.value).abs() / r.value.abs();
        assert!(
            rel <= REL,
            "{what}({}, h = {}): {got:e} vs {:e}, rel {rel:e}",
            r.param,
            r.h,
            r.value
        );
        rel
    }
}

#[test]
fn gw_integrals_match_mpmath_to_1e_12_over_h_in_minus_50_to_50() {
    let refs = references();
    let (mut n, mut worst) = (0, 0.0f64);
    for r in refs.iter().filter(|r| r.quantity == "I") {
        worst = worst.max(check("I_n", r, i_n(r.param, r.h)));
        n += 1;
    }
    eprintln!("I_n: worst relative error {worst:e} over {n} references");
    assert!(n >= 6 * 60, "expected the full reference set, got {n} rows");
}

#[test]
fn adhesion_convolutions_match_mpmath_to_1e_12() {
    let refs = references();
    let (mut n, mut worst) = (0, 0.0f64);
    for r in refs.iter().filter(|r| r.quantity != "I") {
        let adh = Adhesion { eps0: r.param };
        let got = match r.quantity.as_str() {
            "G" => big_g(&adh, r.h),
            "Psi" => psi(&adh, r.h),
            "Wd2" => gap_moment(&adh, r.h),
            "Wd1a" => gam_moment(&adh, r.h),
            q => panic!("unknown quantity {q}"),
        };
        worst = worst.max(check(&r.quantity, r, got));
        n += 1;
    }
    eprintln!("G, Psi, moments: worst relative error {worst:e} over {n} references");
    assert!(
        n >= 4 * 5 * 60,
        "expected the full reference set, got {n} rows"
    );
}

#[test]
fn closed_forms_and_published_values_hold() {
    // the values MODEL.md section 2 gives, to their printed digits
    assert!((i_n(1.5, 0.0) - 0.43001999366).abs() < 5e-12);
    assert!((i_n(1.5, 1.0) - 0.07566818).abs() < 5e-9);
    assert!((i_n(2.5, 0.0) - 0.61663422).abs() < 5e-9);
    assert!((i_n(1.0, 0.0) / INV_SQRT_2PI - 1.0).abs() < REL);
    // I_0 = erfc(h/sqrt2)/2 and, where they are well conditioned (h <= 2),
    // I_1 = phi - h I_0 and I_2 = (1 + h^2) I_0 - h phi.
    for k in 0..=200 {
        let h = -50.0 + 0.25 * k as f64;
        let i0 = i0_closed(h);
        if i0 > TINY {
            assert!((i_n(0.0, h) / i0 - 1.0).abs() < REL, "I_0({h})");
        }
        if h <= 2.0 {
            let i1 = phi(h) - h * i0;
            let i2 = (1.0 + h * h) * i0 - h * phi(h);
            assert!((i_n(1.0, h) / i1 - 1.0).abs() < REL, "I_1({h})");
            assert!((i_n(2.0, h) / i2 - 1.0).abs() < REL, "I_2({h})");
        }
    }
}

#[test]
fn derivative_identity_holds_by_finite_differences() {
    // d/dh I_{n+1} = -(n+1) I_n; a 4th-order central difference with step 1e-3
    // has truncation error ~ (1e-3)^4 |I^(5)|/30 and rounding ~ 1e-16/1e-3, so 1e-11 relative.
    let d = 1e-3;
    for &n in &[0.0, 0.5, 1.0, 1.5] {
        for k in 0..=40 {
            let h = -10.0 + 0.5 * k as f64;
            let f = |x: f64| i_n(n + 1.0, x);
            let fd =
                (f(h - 2.0 * d) - 8.0 * f(h - d) + 8.0 * f(h + d) - f(h + 2.0 * d)) / (12.0 * d);
            let exact = -(n + 1.0) * i_n(n, h);
            assert!(
                (fd - exact).abs() <= 1e-10 * exact.abs() + 1e-14,
                "n = {n}, h = {h}: {fd:e} vs {exact:e}"
            );
        }
    }
}

#[test]
fn antiderivative_of_the_adhesion_kernel_is_exact() {
    // Gam(u) = integral_0^u g, checked by Gauss-Legendre; Gam(inf) = 27 eps0 / 28.
    let adh = Adhesion { eps0: 1.626 };
    let rule = gwimpact::numerics::quadrature::GaussLegendre::new(20);
    for &u in &[0.1, 1.0, 3.0, 10.0] {
        let q = gwimpact::numerics::quadrature::composite(
            &rule,
            0.0,
            u,
            |x| 0.25 * (1.626 + x),
            |x| adh.g(x),
        );
        assert!((q - adh.gam(u)).abs() < 1e-14, "u = {u}");
        assert!((adh.lam(u) - (adh.gam_inf() - adh.gam(u))).abs() < 1e-15);
    }
    assert!((adh.gam(1e12) - adh.gam_inf()).abs() < 1e-11);
    assert!(
        (adh.g(0.0) - 0.75).abs() < 1e-16,
        "g(0) = 3/4 gives (8/3) pi R gamma 3/4 = 2 pi R gamma"
    );
}
