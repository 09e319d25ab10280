//! The exact engine's stays in contact ([`Run::contacts`]) against the
//! ODE's, on rebounds and stuck runs of the elastic ensemble and sphere
//! (energy tables and closed forms) and the elastic-plastic laws (the
//! march), with and without adhesion.
//!
//! Tolerances: h_min is held as tests/simulate.rs and tests/plastic.rs hold
//! it, to DEFAULT_ACCURACY (1 + |h_min|) (1e-9, the `--accuracy` promise);
//! the peak force, the law's at h_min, to the error that h_min carries into
//! it, |df/dh| DEFAULT_ACCURACY (1 + |h_min|) (df/dh by a central
//! difference), plus DEFAULT_ACCURACY |f| for the ODE's force tables against
//! the exact engine's -dE/dh. The ODE's speeds at the zone's edge are not
//! its step ends: they are read off the step's quintic Hermite interpolant
//! (strokes.rs), over free-flight steps capped at 4 sigma, which the
//! tolerances do not shorten. The step ends conserve the energy of the
//! elastic ensemble to 1e-16 (of F_s sigma), the quintic's speed at the edge
//! only to 1e-11 (at 2 mm/s on the smooth HDI: a relative error of 1.2e-8),
//! and at rtol 1e-14 the differences stay at 1e-9 relative. So the speeds
//! are held to [`SPEED_TOL`] = 1e-7 relative, the interpolant's error
//! (measured worst 5.7e-8: the Kogut-Etsion ensemble at 1 mm/s); the
//! error h_min carries into a speed at the edge next to a reversal is added
//! (a stay that barely enters the zone). The exact engine's own are checked
//! apart, against the energy integral (the first entry of an elastic
//! ensemble conserves E_load + KE to rounding).
//! The exact solution itself is accurate to ~1e-12 (its tables and work
//! integrals).

use gwimpact::dynamics::solver::DEFAULT_ACCURACY;
use gwimpact::dynamics::{Run, StopRule, walk};
use gwimpact::input::parse_surfaces;
use gwimpact::model::{Asperity, Branch};
use gwimpact::{Contact, Outcome, Scene, SceneSpec, Surface, builtin_surfaces, exact};

/// sigma = 5 nm, the rest as the smooth HDI: summits yield at everyday
/// speeds (as tests/plastic.rs).
fn rough() -> Surface {
    let text = "name,eta,R,sigma,gamma,K,Y,eps,t\nrough,17.955e12,7.561e-6,5e-9,0.09,148.79e9,2.5e9,4e-10,8e-10\n";
    parse_surfaces("rough", text).unwrap().remove(0)
}

fn scene(surface: &Surface, contact: Contact, asperity: Asperity, adhesion: bool) -> Scene {
    let spec = SceneSpec {
        contact,
        asperity,
        adhesion,
        ..SceneSpec::default()
    };
    Scene::new(surface, &spec).unwrap()
}

/// The ODE's speeds at the zone's edge, relative, away from a reversal (see
/// the module's doc).
const SPEED_TOL: f64 = 1e-7;

/// Checks the stays of both engines at `v` [m/s]; returns the outcome and
/// the worst (speed, h_min, force) errors over their tolerances.
fn compare(sc: &Scene, v: f64, what: &str) -> (Outcome, [f64; 3]) {
    let ode = walk(sc, v, StopRule::AtStart, None).unwrap();
    let x: Run = exact(sc, v).unwrap();
    let at = format!("{what} at {v} m/s");
    assert_eq!(
        (ode.outcome, ode.reversals),
        (x.outcome, x.reversals),
        "{at}"
    );
    assert!(!x.contacts.is_empty(), "{at}: no stay");
    assert_eq!(
        ode.contacts.len(),
        x.contacts.len(),
        "{at}: {:?} vs {:?}",
        ode.contacts,
        x.contacts
    );
    let law = sc.law();
    let edge = match law.contact() {
        // stroke_walk::CONTACT_ZONE_H
        Contact::Gw => gwimpact::dynamics::scene::MIN_START_H0,
        Contact::Sphere => 0.0,
    };
    let mut worst = [0.0f64; 3];
    for (o, e) in ode.contacts.iter().zip(&x.contacts) {
        assert_eq!(o.reversals, e.reversals, "{at}: {o:?} vs {e:?}");
        // no time in the exact solution, and nothing rate-dependent to lose
        assert!(
            e.tau_in.is_nan() && e.tau_out.is_nan() && e.contact_time.is_nan(),
            "{at}: {e:?}"
        );
        assert_eq!(e.losses, Default::default(), "{at}: {e:?}");
        assert!(e.v_in < 0.0, "{at}: {e:?}");
        assert_eq!(o.v_out.is_nan(), e.v_out.is_nan(), "{at}: {o:?} vs {e:?}");
        let h_tol = DEFAULT_ACCURACY * (1.0 + e.h_min.abs());
        // the speed at the edge near a reversal is sqrt(2 f (edge - h_min)):
        // the error h_min carries moves it by h_tol / (2 (edge - h_min)), relative
        let speed_tol = SPEED_TOL + h_tol / (2.0 * (edge - e.h_min));
        // an entry the ODE did not locate is NaN (see Stay::tau_in)
        let mut dv: f64 = 0.0;
        if o.v_in.is_finite() {
            dv = (o.v_in - e.v_in).abs() / e.v_in.abs();
        }
        if e.v_out.is_finite() {
            assert!(e.v_out > 0.0, "{at}: {e:?}");
            dv = dv.max((o.v_out - e.v_out).abs() / e.v_out);
        }
        let dh = (o.h_min - e.h_min).abs();
        let step = 1e-6 * (1.0 + e.h_min.abs());
        let f = |h: f64| law.force(h, 0.0, Branch::Load, e.h_min);
        let slope = (f(e.h_min + step) - f(e.h_min - step)) / (2.0 * step);
        let f_tol = slope.abs() * h_tol + DEFAULT_ACCURACY * e.peak_force.abs();
        let df = (o.peak_force - e.peak_force).abs();
        let errs = [dv / speed_tol, dh / h_tol, df / f_tol];
        assert!(
            errs.iter().all(|&r| r <= 1.0),
            "{at}: {errs:?} of the tolerances\n{o:?}\n{e:?}"
        );
        for (w, r) in worst.iter_mut().zip(errs) {
            *w = w.max(r);
        }
    }
    (x.outcome, worst)
}

/// Rebounds and stuck runs over the engines' cases; each kind must occur.
fn check(cases: &[(Scene, &str, Vec<f64>)]) {
    let (mut rebounds, mut stuck) = (0, 0);
    let mut worst = [0.0f64; 3];
    for (sc, what, speeds) in cases {
        for &v in speeds {
            let (outcome, w) = compare(sc, v, what);
            rebounds += (outcome == Outcome::Rebound) as u32;
            stuck += (outcome == Outcome::Stuck) as u32;
            for (a, b) in worst.iter_mut().zip(w) {
                *a = a.max(b);
            }
        }
    }
    eprintln!("worst (speed, h_min, peak force) errors over their tolerances: {worst:.2?}");
    assert!(
        rebounds >= 2 && stuck >= 2,
        "{rebounds} rebounds, {stuck} stuck"
    );
}

#[test]
fn elastic_stays_agree_with_the_ode() {
    let mut cases = Vec::new();
    for s in builtin_surfaces() {
        cases.push((
            scene(&s, Contact::Gw, Asperity::Elastic, true),
            "elastic GW",
            vec![0.002, 0.01, 0.1, 1.0],
        ));
    }
    let smooth = builtin_surfaces().remove(0);
    cases.push((
        scene(&smooth, Contact::Sphere, Asperity::Elastic, true),
        "elastic sphere",
        vec![5e-5, 1e-4, 1e-3, 0.1],
    ));
    check(&cases);
}

#[test]
fn elastic_plastic_stays_agree_with_the_ode() {
    let smooth = builtin_surfaces().remove(0);
    let mut cases = Vec::new();
    for law in [Asperity::Thornton, Asperity::KogutEtsion] {
        cases.push((
            scene(&smooth, Contact::Sphere, law, true),
            "plastic sphere",
            vec![5e-5, 8e-5, 1e-3, 0.1, 1.0],
        ));
    }
    let spec = SceneSpec {
        asperity: Asperity::KogutEtsion,
        start_gap: 4e-8,
        ..SceneSpec::default()
    };
    cases.push((
        Scene::new(&rough(), &spec).unwrap(),
        "Kogut-Etsion GW",
        vec![1e-3, 1.6e-3, 0.3, 1.0],
    ));
    check(&cases);
}

/// The exact engine's speed at the first entry conserves the energy
/// V^2/2 + E_load(h) of the elastic ensemble from the start gap, to rounding
/// (independent of the ODE).
#[test]
fn the_exact_entry_speed_conserves_the_energy() {
    for s in builtin_surfaces() {
        let sc = scene(&s, Contact::Gw, Asperity::Elastic, true);
        let (energy, h0) = (sc.energy(), sc.dimless().h0);
        // the GW contact zone's edge (stroke_walk::CONTACT_ZONE_H)
        let edge = gwimpact::dynamics::scene::MIN_START_H0;
        for v in [0.001, 0.01, 0.1, 1.0, 10.0] {
            let v_in = v / sc.velocity_scale();
            let stay = exact(&sc, v).unwrap().contacts[0];
            let before = 0.5 * v_in * v_in + energy.eval(h0, Branch::Load).0;
            let after = 0.5 * stay.v_in * stay.v_in + energy.eval(edge, Branch::Load).0;
            // rounding of the sum, relative to its terms
            let size = 0.5 * v_in * v_in + energy.eval(edge, Branch::Load).0.abs();
            assert!(
                (after - before).abs() <= 1e-13 * size,
                "{} at {v}: {after} vs {before}",
                s.name
            );
        }
    }
}
