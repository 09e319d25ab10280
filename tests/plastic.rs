//! Elastic-plastic asperities (docs/MODEL.md section 11) through the dynamics:
//! Thornton's closed-form COR, the energy balance of the first bounce, the
//! elastic limit (Y very large) and the monotone trends.
//!
//! Tolerances: `--accuracy` promises |e - e_exact| <= DEFAULT_ACCURACY (1e-9)
//! at the default settings, and e is held to it against Thornton's closed form
//! (measured 1.9e-11) and the exact solution (measured 2.1e-10), h_min to it
//! relative to 1 + |h_min|; the energy balance to 1e-9 of the impact energy
//! (the work integrals are accurate to ~1e-12, the ODE's KE_out to the same
//! promise).

use gwimpact::dynamics::solver::DEFAULT_ACCURACY;
use gwimpact::input::parse_surfaces;
use gwimpact::model::Asperity;
use gwimpact::{Contact, Impact, Outcome, Scene, SceneSpec, Surface, builtin_surfaces, impact};

fn smooth() -> Surface {
    builtin_surfaces().remove(0)
}

/// sigma = 5 nm, the rest as the smooth HDI: summits yield at everyday speeds.
fn rough() -> Surface {
    let text = "name,eta,R,sigma,gamma,K,Y,eps,t\nrough,17.955e12,7.561e-6,5e-9,0.09,148.79e9,2.5e9,4e-10,8e-10\n";
    parse_surfaces("rough", text).unwrap().remove(0)
}

fn scene(surface: &Surface, spec: SceneSpec) -> Scene {
    Scene::new(surface, &spec).unwrap()
}

fn sphere(asperity: Asperity, adhesion: bool) -> SceneSpec {
    SceneSpec {
        contact: Contact::Sphere,
        asperity,
        adhesion,
        ..SceneSpec::default()
    }
}

fn gw(asperity: Asperity, adhesion: bool) -> SceneSpec {
    SceneSpec {
        asperity,
        adhesion,
        start_gap: 4e-8,
        ..SceneSpec::default()
    }
}

/// Thornton (1997): e(v / v_y) for the elastic-perfectly plastic sphere
/// without adhesion (docs/MODEL.md section 11), as `gwimpact validate` checks it.
use gwimpact::studies::validation::{thornton_e, thornton_v_y};

#[test]
fn thorntons_sphere_gives_the_closed_form_cor() {
    let s = smooth();
    let sc = scene(&s, sphere(Asperity::Thornton, false));
    let mass = sc.spec().mass;
    let v_y = thornton_v_y(&s, mass);
    assert!(thornton_e(&s, mass, 1.0) < 1.0);
    let mut worst: f64 = 0.0;
    for r in [
        0.3, 0.9, 0.999, 1.5, 2.0, 3.0, 7.0, 20.0, 60.0, 200.0, 600.0, 1000.0,
    ] {
        let v = r * v_y;
        let i = impact(&sc, v, None).unwrap();
        assert_eq!(i.outcome, Outcome::Rebound);
        let want = thornton_e(&s, mass, v);
        worst = worst.max((i.e - want).abs());
        assert!(
            (i.e - want).abs() <= DEFAULT_ACCURACY,
            "v/v_y = {r}: e {} closed form {want}",
            i.e
        );
        let (_, plastic) = i.losses.unwrap();
        if r < 1.0 {
            assert!(
                plastic.abs() <= 1e-12 * 0.5 * mass * v * v,
                "v/v_y {r}: {plastic}"
            );
        } else {
            assert!(plastic > 0.0);
        }
    }
    eprintln!("Thornton: worst |e - closed form| = {worst:.2e}");
}

/// KE_in - KE_out = pull-off work + plastic work for scenes without
/// rate-dependent terms, with and without adhesion.
fn assert_balance(sc: &Scene, v: f64) -> Impact {
    let i = impact(sc, v, None).unwrap();
    assert_eq!(i.outcome, Outcome::Rebound, "{v}");
    let m = sc.spec().mass;
    let (ke_in, ke_out) = (0.5 * m * v * v, 0.5 * m * i.v_out * i.v_out);
    let (pull_off, plastic) = i.losses.unwrap();
    let gap = (ke_in - ke_out) - (pull_off + plastic);
    assert!(
        gap.abs() <= 1e-9 * ke_in,
        "v {v}: KE_in - KE_out = {:e}, pull-off {pull_off:e} + plastic {plastic:e}: off by {:.2e} of KE_in",
        ke_in - ke_out,
        gap / ke_in
    );
    if !sc.spec().adhesion {
        assert_eq!(pull_off, 0.0);
    }
    eprintln!(
        "{} {} adhesion {}: v {v}: pull-off {pull_off:.4e} J, plastic {plastic:.4e} J, balance off by {:.1e} of KE_in",
        sc.spec().contact,
        sc.spec().asperity,
        sc.spec().adhesion,
        gap / ke_in
    );
    i
}

#[test]
fn the_first_bounce_balances_pull_off_and_plastic_work() {
    let (s, r) = (smooth(), rough());
    for adhesion in [false, true] {
        for law in [Asperity::Thornton, Asperity::KogutEtsion] {
            let sc = scene(&s, sphere(law, adhesion));
            for v in [0.05, 0.3, 1.0, 3.0] {
                assert_balance(&sc, v);
            }
        }
        let sc = scene(&r, gw(Asperity::KogutEtsion, adhesion));
        for v in [0.3, 1.0, 3.0] {
            assert_balance(&sc, v);
        }
    }
}

/// Y -> large: the KE law tends to the elastic one. At Y = 4.2e9 Pa the onset
/// (14 sigma) lies in the far tail at a 3 m/s impact (a 1e-11 fraction of the
/// touching summits yields), so the plastic correction is computed and must
/// change e by at most 1e-12; from Y = 5e9 Pa no summit's weight counts and
/// the elastic tables alone are used (bit for bit) up to 3 m/s; Y = 1e12 Pa
/// for both contacts. The sphere's yielding law evaluates Hertz as d sqrt(d),
/// the elastic one as d^1.5 (an ulp apart), so where a step's acceptance (the
/// error estimate or the energy check) sits at its threshold the two runs take
/// different steps and part by the integrator's error: there the limit is
/// shown by the exact solutions (to 1e-12) and each run is held to the
/// accuracy asked.
#[test]
fn kogut_etsion_with_a_very_large_yield_strength_is_elastic() {
    let tail = Surface {
        y: 4.2e9,
        ..rough()
    };
    let (el, ke) = (
        scene(&tail, gw(Asperity::Elastic, true)),
        scene(&tail, gw(Asperity::KogutEtsion, true)),
    );
    let (x, y) = (
        impact(&el, 3.0, None).unwrap(),
        impact(&ke, 3.0, None).unwrap(),
    );
    assert!(y.losses.unwrap().1 != 0.0, "the correction was computed");
    assert!((x.e - y.e).abs() <= 1e-12, "{} vs {}", x.e, y.e);
    let cases = [
        (
            5e9,
            gw(Asperity::Elastic, true),
            gw(Asperity::KogutEtsion, true),
        ),
        (
            1e12,
            gw(Asperity::Elastic, true),
            gw(Asperity::KogutEtsion, true),
        ),
        (
            1e12,
            sphere(Asperity::Elastic, true),
            sphere(Asperity::KogutEtsion, true),
        ),
    ];
    for (big, elastic, plastic) in cases {
        let hard = Surface { y: big, ..rough() };
        let (a, b) = (scene(&hard, elastic), scene(&hard, plastic));
        for v in [0.05, 0.5, 3.0] {
            let (x, y) = (impact(&a, v, None).unwrap(), impact(&b, v, None).unwrap());
            let path = |i: &Impact| (i.stats.n_eval, i.stats.n_rejected, i.stats.n_redone);
            if path(&x) == path(&y) {
                assert!((x.e - y.e).abs() <= 1e-12, "{big} {v}: {} vs {}", x.e, y.e);
            } else {
                let (xa, xb) = (
                    gwimpact::exact(&a, v).unwrap(),
                    gwimpact::exact(&b, v).unwrap(),
                );
                assert!(
                    (xa.e - xb.e).abs() <= 1e-12,
                    "{big} {v}: {} vs {}",
                    xa.e,
                    xb.e
                );
                assert!(
                    (x.e - xa.e).abs() <= DEFAULT_ACCURACY
                        && (y.e - xb.e).abs() <= DEFAULT_ACCURACY
                );
            }
            assert!((x.h_min - y.h_min).abs() <= 1e-12 * x.h_min.abs());
            assert_eq!(y.losses.unwrap().1, 0.0);
        }
    }
}

#[test]
fn e_falls_as_the_yield_strength_falls() {
    let base = smooth();
    for law in [Asperity::Thornton, Asperity::KogutEtsion] {
        for v in [0.05, 0.5] {
            let es: Vec<f64> = [1e10, 5e9, 2.5e9, 1e9, 5e8]
                .iter()
                .map(|&y| {
                    let s = Surface { y, ..base.clone() };
                    impact(&scene(&s, sphere(law, false)), v, None).unwrap().e
                })
                .collect();
            assert!(es.windows(2).all(|w| w[1] < w[0]), "{law} at {v}: {es:?}");
        }
    }
}

/// The exact energy solution (each stroke's work integral, no time stepping)
/// against the ODE: same outcome and reversals, e within the ODE's promised
/// accuracy.
#[test]
fn the_exact_solution_agrees_with_the_ode() {
    let (s, r) = (smooth(), rough());
    let mut cases: Vec<(Scene, Vec<f64>)> = Vec::new();
    for adhesion in [false, true] {
        for law in [Asperity::Thornton, Asperity::KogutEtsion] {
            let speeds = vec![5e-5, 8e-5, 8.5e-5, 1e-4, 1e-3, 0.01, 0.1, 1.0, 3.0];
            cases.push((scene(&s, sphere(law, adhesion)), speeds));
        }
    }
    cases.push((
        scene(&r, gw(Asperity::KogutEtsion, true)),
        vec![1e-3, 1.6e-3, 0.3, 1.0, 3.0],
    ));
    let mut worst: f64 = 0.0;
    for (sc, speeds) in &cases {
        for &v in speeds {
            let (o, x) = (
                impact(sc, v, None).unwrap(),
                gwimpact::exact(sc, v).unwrap(),
            );
            let what = format!(
                "{} {} adhesion {} at {v}",
                sc.spec().contact,
                sc.spec().asperity,
                sc.spec().adhesion
            );
            assert_eq!((o.outcome, o.reversals), (x.outcome, x.reversals), "{what}");
            assert!(
                (o.e - x.e).abs() <= DEFAULT_ACCURACY,
                "{what}: e {} exact {}",
                o.e,
                x.e
            );
            assert!(
                (o.h_min - x.h_min).abs() <= DEFAULT_ACCURACY * (1.0 + x.h_min.abs()),
                "{what}: h_min"
            );
            worst = worst.max((o.e - x.e).abs());
        }
    }
    eprintln!("plastic laws: worst |e - e_exact| = {worst:.2e}");
}

#[test]
fn thresholds_by_both_engines_agree() {
    use gwimpact::Engine;
    let sc = scene(&smooth(), sphere(Asperity::Thornton, true));
    let (lo, hi, tol) = (1e-6, 1e-2, 1e-8);
    let ode = gwimpact::threshold(&sc, lo, hi, tol, Engine::Ode).unwrap();
    let exact = gwimpact::threshold(&sc, lo, hi, tol, Engine::Exact).unwrap();
    let width = ode.v_hi - ode.v_lo;
    assert!(
        (ode.v_crit - exact.v_crit).abs() <= 2.0 * width,
        "{ode:?} {exact:?}"
    );
}

/// The quasi-static W_p*(h) of `curves --asperity` is the first bounce's
/// plastic work of an impact that reaches h_min = h (without adhesion nothing
/// acts above the contact, so the two integrals cover the same range).
#[test]
fn the_quasi_static_plastic_work_is_the_impacts() {
    use gwimpact::model::quasi_static::{plastic_law, plastic_work};
    let r = Surface {
        gamma: 0.0,
        ..rough()
    };
    let sc = scene(&r, gw(Asperity::KogutEtsion, false));
    let law = plastic_law(&r, Asperity::KogutEtsion).unwrap();
    let joules = sc.spec().area * r.k * r.sigma;
    for v in [1.0, 3.0] {
        let i = impact(&sc, v, None).unwrap();
        let dynamic = i.losses.unwrap().1;
        let quasi = plastic_work(law.as_ref(), i.h_min) * joules;
        assert!(
            (dynamic - quasi).abs() <= 1e-9 * 0.5 * sc.spec().mass * v * v,
            "{v}: impact {dynamic:e} J, W_p*(h_min) {quasi:e} J"
        );
    }
    assert_eq!(
        plastic_work(plastic_law(&r, Asperity::Elastic).unwrap().as_ref(), -3.0),
        0.0
    );
    assert!(plastic_law(&r, Asperity::Thornton).is_err());
}

/// The yield strengths of the grid below: the paper's 2.5 GPa down to its 30th.
const YIELD_STRENGTHS: [f64; 5] = [2.5e9, 1.25e9, 5e8, 2e8, 2.5e9 / 30.0];

/// The speeds of the grid [m/s].
const GRID_SPEEDS: [f64; 7] = [0.01, 0.03, 0.1, 0.3, 1.0, 3.0, 10.0];

/// The scenes of the grid: the 5 nm surface (start gap 40 nm) and the smooth
/// HDI of Table 1 (default start gap), each as the GW ensemble and as the
/// sphere, with the yield strength `y`.
fn grid_scenes(y: f64, asperity: Asperity, adhesion: bool) -> Vec<(String, Scene)> {
    let mut out = Vec::new();
    for (surface, start_gap) in [(rough(), 4e-8), (smooth(), 6.5e-9)] {
        let s = Surface { y, ..surface };
        for contact in [Contact::Gw, Contact::Sphere] {
            let spec = SceneSpec {
                contact,
                asperity,
                adhesion,
                start_gap,
                ..SceneSpec::default()
            };
            out.push((format!("{} {contact} Y {y:e}", s.name), scene(&s, spec)));
        }
    }
    out
}

/// e and the plastic work [J] over the grid's speeds (rebounds only: a stuck
/// run has e = 0 and its plastic work is that of its first bounce).
fn grid_row(sc: &Scene) -> Vec<(f64, f64, f64)> {
    GRID_SPEEDS
        .iter()
        .map(|&v| {
            let i = impact(sc, v, None).unwrap();
            let plastic = i.losses.map_or(0.0, |l| l.1);
            (i.e, plastic, 0.5 * sc.spec().mass * v * v)
        })
        .collect()
}

/// Without adhesion, Kogut-Etsion summits never return more than they
/// stored: over 0.01 to 10 m/s and yield strengths from the paper's to its
/// 30th, on the 5 nm and the paper's smooth surface, ensemble and sphere,
/// the plastic work is >= 0, e is at most the elastic law's, and e falls (or
/// stays, where nothing yields) as Y falls. The ODE's error in e is within
/// the promised accuracy, so the comparisons allow it twice.
#[test]
fn kogut_etsion_dissipates_and_falls_with_the_yield_strength() {
    let tol = 2.0 * DEFAULT_ACCURACY;
    let elastic: Vec<Vec<(f64, f64, f64)>> = grid_scenes(2.5e9, Asperity::Elastic, false)
        .iter()
        .map(|(_, sc)| grid_row(sc))
        .collect();
    let mut previous: Option<Vec<Vec<(f64, f64, f64)>>> = None;
    for y in YIELD_STRENGTHS {
        let rows: Vec<Vec<(f64, f64, f64)>> = grid_scenes(y, Asperity::KogutEtsion, false)
            .iter()
            .map(|(name, sc)| {
                let row = grid_row(sc);
                for ((e, plastic, ke_in), v) in row.iter().zip(GRID_SPEEDS) {
                    assert!(
                        *plastic >= -1e-12 * ke_in,
                        "{name} at {v}: plastic work {plastic:e} J"
                    );
                    assert!(*e <= 1.0 + DEFAULT_ACCURACY, "{name} at {v}: e {e}");
                }
                row
            })
            .collect();
        for (k, row) in rows.iter().enumerate() {
            for (j, &(e, _, _)) in row.iter().enumerate() {
                assert!(
                    e <= elastic[k][j].0 + tol,
                    "scene {k} Y {y:e} at {}: e {e} above elastic {}",
                    GRID_SPEEDS[j],
                    elastic[k][j].0
                );
                if let Some(p) = &previous {
                    assert!(
                        e <= p[k][j].0 + tol,
                        "scene {k} at {}: e rose from {} to {e} as Y fell to {y:e}",
                        GRID_SPEEDS[j],
                        p[k][j].0
                    );
                }
            }
        }
        previous = Some(rows);
    }
}

/// With adhesion the plastic work stays >= 0 on the same grid (the LJ term on
/// the flattened tip is conservative over a full approach and separation);
/// e may exceed the elastic law's (the pull-off hold acts over a shorter way).
#[test]
fn with_adhesion_kogut_etsion_dissipates() {
    for y in YIELD_STRENGTHS {
        for (name, sc) in grid_scenes(y, Asperity::KogutEtsion, true) {
            for ((_, plastic, ke_in), v) in grid_row(&sc).iter().zip(GRID_SPEEDS) {
                assert!(
                    *plastic >= -1e-12 * ke_in,
                    "{name} at {v}: plastic work {plastic:e} J"
                );
            }
        }
    }
}

mod common;

proptest::proptest! {
    // Deep impacts cross thousands of table rows (22675 at 1000 m/s), built
    // once per surface and shared by the cases after: a few cases.
    #![proptest_config(common::proptest_config(10))]

    /// Kogut-Etsion on the built-in surfaces at any speed up to the 1000 m/s
    /// limit (h_min down to -22675 sigma), with or without adhesion: a single
    /// bounce with no rate-dependent term has e_energy = e and closes
    /// KE_in - KE_out = pull-off + plastic work, and the exact solution gives
    /// the ODE's e, each to the promised accuracy (the works are exact on the
    /// tables, so the ODE's error is what is left: 1e-9 of e, of KE_in for the
    /// balance). Past h_m = -1000 the works were quadratures over panels
    /// hundreds of sigma wide until 2026-12-23: e_energy - e was 3.05e-5 at
    /// 33.3 m/s without adhesion.
    #[test]
    fn deep_kogut_etsion_bounces_balance(
        which in 0usize..3,
        adhesion in proptest::bool::ANY,
        log_v in (0.05f64).ln()..(1000f64).ln(),
    ) {
        let s = gwimpact::builtin_surfaces().remove(which);
        let spec = SceneSpec { asperity: Asperity::KogutEtsion, adhesion, ..SceneSpec::default() };
        let sc = scene(&s, spec);
        let v = log_v.exp();
        let i = assert_balance(&sc, v);
        proptest::prop_assert!(
            (i.e_energy - i.e).abs() <= DEFAULT_ACCURACY,
            "{} adhesion {adhesion} at {v} m/s: e {} e_energy {}", s.name, i.e, i.e_energy
        );
        let x = gwimpact::exact(&sc, v).unwrap();
        proptest::prop_assert!(
            (x.e - i.e).abs() <= DEFAULT_ACCURACY,
            "{} adhesion {adhesion} at {v} m/s: e {} exact {}", s.name, i.e, x.e
        );
        eprintln!("{} adhesion {adhesion} at {v:.4} m/s: h_min {:.1}, |e_energy - e| {:.1e}, |e_exact - e| {:.1e}",
            s.name, i.h_min, (i.e_energy - i.e).abs(), (x.e - i.e).abs());
    }
}

/// A run deeper than the correction table reaches is refused with one line
/// naming the speed and the depth, not computed past the table.
#[test]
fn an_impact_deeper_than_the_table_is_refused() {
    let spec = SceneSpec {
        asperity: Asperity::KogutEtsion,
        mass: 1e-4,
        ..SceneSpec::default()
    };
    let err = impact(&scene(&smooth(), spec), 1000.0, None).unwrap_err();
    let text = err.to_string();
    assert!(err.is_input_error(), "{text}");
    assert!(
        text.contains("impact speed = 1000") && text.contains("-32768 sigma"),
        "{text}"
    );
}

/// The speeds the independent check reported on the smooth HDI (30.1 and
/// 33.3 m/s without adhesion, 49.3 m/s with it: h_min -992, -1083 and -1526)
/// and the speed limit (h_min -22675), with the same checks as the property
/// above.
#[test]
fn the_reported_deep_bounces_balance() {
    for (v, adhesion) in [(30.1, false), (33.3, false), (49.3, true), (1000.0, true)] {
        let spec = SceneSpec {
            asperity: Asperity::KogutEtsion,
            adhesion,
            ..SceneSpec::default()
        };
        let sc = scene(&smooth(), spec);
        let i = assert_balance(&sc, v);
        let x = gwimpact::exact(&sc, v).unwrap();
        assert!(
            (i.e_energy - i.e).abs() <= DEFAULT_ACCURACY && (x.e - i.e).abs() <= DEFAULT_ACCURACY,
            "{v} m/s adhesion {adhesion}: e {} e_energy {} exact {}",
            i.e,
            i.e_energy,
            x.e
        );
    }
}
