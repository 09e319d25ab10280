//! Viscoelastic summits (docs/MODEL.md section 12): the single sphere against
//! Mueller and Poeschel's Pade approximant and Schwager and Poeschel's
//! small-x limit; the energy balance with the viscous work for every contact
//! and term; A -> 0 is the paper's law; e falls as A rises, and without
//! adhesion as the speed rises; stiff and extreme constants end in a stated
//! outcome.

use gwimpact::dynamics::Terms;
use gwimpact::dynamics::solver::DEFAULT_ACCURACY;
use gwimpact::model::Branch;
use gwimpact::studies::validation::{C1, pade_e, sphere_e};
use gwimpact::{Contact, Outcome, Scene, SceneSpec, Surface, builtin_surfaces, impact};

fn smooth() -> Surface {
    builtin_surfaces()[0].clone()
}

fn scene(contact: Contact, adhesion: bool, terms: Terms) -> Scene {
    let spec = SceneSpec {
        contact,
        adhesion,
        terms,
        ..SceneSpec::default()
    };
    Scene::new(&smooth(), &spec).unwrap()
}

fn viscoelastic(a: f64) -> Terms {
    Terms {
        viscoelastic: Some(a),
        ..Terms::default()
    }
}

/// The approximant is good to about 1e-3 at x = 2 (Mueller and Poeschel),
/// so 2e-3 is the bound there; at small x the approximant is far
/// better than that and so must the simulation be: the deviation is held to
/// 2e-3 everywhere and printed, and below x = 0.3 to 1e-4 (the approximant's
/// own error there is O(x^4) ~ 1e-5 by its construction from the series).
#[test]
fn the_sphere_follows_mueller_and_poeschels_pade_approximant() {
    let s = smooth();
    let xs = [0.01, 0.02, 0.05, 0.1, 0.2, 0.3, 0.5, 0.7, 1.0, 1.5, 2.0];
    for x in xs {
        let e = sphere_e(&s, x).unwrap();
        let dev = e - pade_e(x);
        eprintln!(
            "x = {x}: e = {e:.8}, Pade {:.8}, deviation {dev:+.3e}",
            pade_e(x)
        );
        assert!(dev.abs() <= 2e-3, "x = {x}: e = {e}, Pade {}", pade_e(x));
        if x < 0.3 {
            assert!(dev.abs() <= 1e-4, "x = {x}: e = {e}, Pade {}", pade_e(x));
        }
    }
}

/// (1 - e)/x^2 -> C1: at x = 0.01 the next term is O(x^2) ~ 1e-4 of C1 and
/// the accuracy's share is 1e-9 / x^2 = 1e-5, so 1e-3 holds with room.
#[test]
fn the_small_x_limit_is_schwager_and_poeschels() {
    for s in builtin_surfaces() {
        let x = 0.01;
        let e = sphere_e(&s, x).unwrap();
        let c1 = (1.0 - e) / (x * x);
        eprintln!("{}: (1 - e)/x^2 = {c1:.6} at x = 0.01 (C1 = {C1})", s.name);
        assert!((c1 - C1).abs() <= 1e-3, "{}: {c1}", s.name);
    }
}

/// KE_in - KE_out - pull-off work - viscous work - damper work, relative to
/// KE_in, for a single-bounce rebound (`None` otherwise).
fn balance(scene: &Scene, v: f64) -> Option<f64> {
    let r = impact(scene, v, None).unwrap();
    if r.outcome != Outcome::Rebound || r.reversals != 1 {
        return None;
    }
    let (law, h0) = (scene.law(), scene.dimless().h0);
    let joules = scene.force_scale() * scene.surface().sigma;
    let pull_off = (law.work(r.h_min, h0, Branch::Load, None)
        - law.work(r.h_min, h0, Branch::Unload, Some(r.h_min)))
        * joules;
    let m = scene.spec().mass;
    let (ke_in, ke_out) = (0.5 * m * v * v, 0.5 * m * r.v_out * r.v_out);
    let lost = pull_off + r.viscous_work.unwrap() + r.damper_work.unwrap_or(0.0);
    Some((ke_in - ke_out - lost) / ke_in)
}

/// The balance closes to the accuracy asked (1e-9 of the impact energy,
/// the bound; the default accuracy bounds |de| by 1e-9, and the
/// energy error of the run is of the same order) for both contacts, with
/// and without adhesion, damping and preload.
#[test]
fn energy_balances_with_the_viscous_work_for_every_contact_and_term() {
    let mut checked = 0;
    let mut worst: f64 = 0.0;
    for contact in [Contact::Gw, Contact::Sphere] {
        // the sphere's time scale is ~3e4 times the ensemble's
        let scale = if contact == Contact::Sphere { 3e4 } else { 1.0 };
        for adhesion in [true, false] {
            for (damping, preload) in [
                (None, None),
                (Some(0.3), None),
                (None, Some(0.01)),
                (Some(0.3), Some(0.01)),
            ] {
                let damping = damping.map(|c: f64| {
                    if contact == Contact::Sphere {
                        c * 1e-3
                    } else {
                        c
                    }
                });
                for a in [1e-11, 1e-9] {
                    let s = scene(
                        contact,
                        adhesion,
                        Terms {
                            damping,
                            preload,
                            viscoelastic: Some(a * scale),
                        },
                    );
                    for v in [0.1, 0.5, 2.0] {
                        if let Some(err) = balance(&s, v) {
                            checked += 1;
                            worst = worst.max(err.abs());
                            assert!(
                                err.abs() <= 1e-9,
                                "{contact} adhesion {adhesion} damping {damping:?} preload {preload:?} A {a} v {v}: {err:e}"
                            );
                        }
                    }
                }
            }
        }
    }
    eprintln!("worst energy balance {worst:.3e} over {checked} rebounds");
    assert!(checked >= 60, "only {checked} single-bounce rebounds");
}

/// A -> 0 is the paper's law. The viscous loss is linear in A: at A = 1e-16 s
/// (2e-7 t_s) it still moves e by 1.2e-8 at 0.05 m/s, just above v_c (it takes
/// 1.7e-8 of the impact energy). At A = 1e-20 s that is ~1e-12, so what
/// remains is the integration of a third state (a different step sequence),
/// bounded by the accuracy. Held to 1e-10 as the issue asks.
#[test]
fn a_vanishing_constant_gives_the_elastic_law() {
    for contact in [Contact::Gw, Contact::Sphere] {
        for adhesion in [true, false] {
            let elastic = scene(contact, adhesion, Terms::default());
            let tiny = scene(contact, adhesion, viscoelastic(1e-20));
            for v in [0.05, 0.2, 1.0, 5.0] {
                let (e0, e1) = (
                    impact(&elastic, v, None).unwrap(),
                    impact(&tiny, v, None).unwrap(),
                );
                assert_eq!(e0.outcome, e1.outcome, "{contact} {adhesion} {v}");
                assert!(
                    (e0.e - e1.e).abs() <= 1e-10,
                    "{contact} adhesion {adhesion} v {v}: {} vs {}",
                    e0.e,
                    e1.e
                );
            }
        }
    }
}

/// A = 0 is no viscoelastic term at all: bit for bit the elastic numbers.
#[test]
fn a_constant_of_zero_is_the_elastic_law_bit_for_bit() {
    let elastic = scene(Contact::Gw, true, Terms::default());
    let zero = scene(Contact::Gw, true, viscoelastic(0.0));
    for v in [0.05, 0.3, 2.0] {
        let (a, b) = (
            impact(&elastic, v, None).unwrap(),
            impact(&zero, v, None).unwrap(),
        );
        assert_eq!(a, b, "v = {v}");
    }
}

#[test]
fn e_falls_as_the_constant_rises_at_a_fixed_speed() {
    for contact in [Contact::Gw, Contact::Sphere] {
        let scale = if contact == Contact::Sphere { 3e4 } else { 1.0 };
        for adhesion in [true, false] {
            for v in [0.1, 1.0, 5.0] {
                let es: Vec<f64> = [0.0, 1e-12, 1e-11, 1e-10, 1e-9]
                    .iter()
                    .map(|&a| {
                        impact(&scene(contact, adhesion, viscoelastic(a * scale)), v, None)
                            .unwrap()
                            .e
                    })
                    .collect();
                // each step of A changes e by far more than the accuracy
                assert!(
                    es.windows(2).all(|w| w[1] < w[0] - 10.0 * DEFAULT_ACCURACY),
                    "{contact} adhesion {adhesion} v {v}: {es:?}"
                );
            }
        }
    }
}

#[test]
fn without_adhesion_e_falls_as_the_speed_rises() {
    for contact in [Contact::Gw, Contact::Sphere] {
        let a = if contact == Contact::Sphere {
            3e-5
        } else {
            1e-9
        };
        let s = scene(contact, false, viscoelastic(a));
        let es: Vec<f64> = gwimpact::velocities(0.01, 10.0, 12, true)
            .unwrap()
            .iter()
            .map(|&v| impact(&s, v, None).unwrap().e)
            .collect();
        assert!(es.windows(2).all(|w| w[1] < w[0]), "{contact}: {es:?}");
    }
}

/// With adhesion e(v) rises from v_c, peaks and falls (the main job's figure).
#[test]
fn with_adhesion_e_rises_peaks_and_falls() {
    let s = scene(Contact::Gw, true, viscoelastic(1e-9));
    let vs = gwimpact::velocities(0.01, 10.0, 31, true).unwrap();
    let es: Vec<f64> = vs.iter().map(|&v| impact(&s, v, None).unwrap().e).collect();
    let (i, &peak) = es
        .iter()
        .enumerate()
        .max_by(|a, b| a.1.total_cmp(b.1))
        .unwrap();
    assert!(0 < i && i + 1 < es.len(), "peak at an end: {es:?}");
    assert_eq!(es[0], 0.0, "the slowest impact sticks");
    assert!(es[es.len() - 1] < peak - 0.05, "{es:?}");
}

/// A from 1e-3 to 1e3 time scales (overdamped summits at the top) on both
/// contacts, with and without adhesion, slow and fast: no panic, no NaN,
/// a stated outcome, and the energy never grows (e <= 1). (The sphere at
/// 30 m/s is V = 6e5 of its own speed scale: its overdamped summit's loss is
/// born with a sqrt(delta) singularity at the contact edge, which the offset
/// of the viscous state, `integrator::Stroke::viscous`, lets the solver pass.)
#[test]
fn stiff_and_extreme_constants_end_in_a_stated_outcome() {
    for contact in [Contact::Gw, Contact::Sphere] {
        for adhesion in [true, false] {
            let t_s = scene(contact, adhesion, Terms::default()).time_scale();
            for k in [-3.0, -1.0, 0.0, 1.0, 2.0, 3.0] {
                let a = t_s * 10f64.powf(k);
                let s = scene(contact, adhesion, viscoelastic(a));
                for v in [0.01, 1.0, 30.0] {
                    let r = impact(&s, v, None)
                        .unwrap_or_else(|e| panic!("{contact} {adhesion} A {a} v {v}: {e}"));
                    assert!(r.e.is_finite() && r.h_min.is_finite(), "{r:?}");
                    assert!(r.e <= 1.0, "{contact} {adhesion} A {a} v {v}: e = {}", r.e);
                    let w = r.viscous_work.unwrap();
                    assert!(w.is_finite() && w >= 0.0, "viscous work {w}");
                    if r.outcome == Outcome::Rebound {
                        assert!(r.e > 0.0);
                    }
                }
            }
        }
    }
}

/// Viscoelastic and yielding summits are not combined: refused with the reason.
#[test]
fn viscoelastic_and_plastic_summits_are_refused_together() {
    let spec = SceneSpec {
        asperity: gwimpact::model::Asperity::KogutEtsion,
        terms: viscoelastic(1e-10),
        ..SceneSpec::default()
    };
    let err = Scene::new(&smooth(), &spec).unwrap_err().to_string();
    assert!(
        err.contains("viscoelastic") && err.contains("not combined"),
        "{err}"
    );
}
