//! Touchdown and takeoff (docs/MODEL.md section 15): the folds against an
//! independent evaluation by direct quadrature (the reference of
//! `validate`, `studies::validation::touchdown`), the trends, the k_b / A_n
//! invariance, the refusals.

use gwimpact::dynamics::BearingSpec;
use gwimpact::studies::touchdown::folds;
use gwimpact::studies::validation::touchdown::{AREA, agreement, bearing_scene, reference};
use gwimpact::{Error, Scene, SceneSpec, Surface, builtin_surfaces};

fn scene(surface: &Surface, frequency: f64, load: Option<f64>) -> Scene {
    bearing_scene(surface, AREA, frequency, load).unwrap()
}

/// d_TD and d_TO to the tables' error over the bearing's stiffness, the
/// spacings to golden section's resolution (the tolerances of
/// `validation::touchdown::errors`), on linear and stiffening bearings.
#[test]
fn the_folds_agree_with_direct_quadrature_and_golden_section() {
    for s in builtin_surfaces() {
        for (f_b, load) in [
            (2e5, None),
            (5e5, None),
            (1e6, None),
            (5e5, Some(0.5)),
            (1e6, Some(2.0)),
        ] {
            let ratio = agreement(&scene(&s, f_b, load)).unwrap();
            assert!(ratio <= 1.0, "{} {f_b:e} {load:?}: {ratio}", s.name);
        }
    }
}

/// The supersmooth HDI's steepest attraction is weaker than a 1 MHz bearing
/// on 1.5e-9 m^2: no fold, by both routes, and the refusal names the range.
#[test]
fn a_bearing_stiffer_than_the_attraction_has_no_touchdown_fold() {
    let sc = scene(&builtin_surfaces()[2], 1e6, None);
    assert!(reference(&sc).is_none());
    let Err(Error::Failed { message, .. }) = folds(&sc) else {
        panic!("a fold")
    };
    assert!(
        message.contains("no touchdown fold") && message.contains(" m"),
        "{message}"
    );
}

fn hysteresis(s: &Surface, f_b: f64) -> f64 {
    folds(&scene(s, f_b, None)).unwrap().hysteresis()
}

#[test]
fn the_hysteresis_shrinks_as_the_bearing_stiffens_and_as_gamma_falls() {
    for s in builtin_surfaces() {
        let stiffer: Vec<f64> = [1e5, 2e5, 5e5, 8e5].map(|f| hysteresis(&s, f)).into();
        assert!(
            stiffer.windows(2).all(|w| w[1] < w[0]),
            "{}: {stiffer:?}",
            s.name
        );
        let weaker: Vec<f64> = [1.0, 0.8, 0.6, 0.5]
            .map(|x| {
                hysteresis(
                    &Surface {
                        gamma: x * s.gamma,
                        ..s.clone()
                    },
                    5e5,
                )
            })
            .into();
        assert!(
            weaker.windows(2).all(|w| w[1] < w[0]),
            "{}: {weaker:?}",
            s.name
        );
    }
}

/// Mass and area doubled at the same f_b: k_b / A_n is the same, so is every
/// flying height and spacing (the same dimensionless problem; the last
/// bisection step may differ by rounding, which enters d_f squared).
#[test]
fn only_k_b_over_a_n_enters() {
    for s in builtin_surfaces() {
        let one = folds(&scene(&s, 5e5, None)).unwrap();
        let spec = SceneSpec {
            mass: 2.0 * SceneSpec::default().mass,
            ..bearing_scene(&s, 2.0 * AREA, 5e5, None)
                .unwrap()
                .spec()
                .clone()
        };
        let two = folds(&Scene::new(&s, &spec).unwrap()).unwrap();
        for (a, b) in [
            (one.touchdown.flying, two.touchdown.flying),
            (one.takeoff.flying, two.takeoff.flying),
            (one.landing.spacing, two.landing.spacing),
        ] {
            assert!((a - b).abs() <= 1e-12 * a.abs(), "{}: {a} vs {b}", s.name);
        }
        // a different ratio (the mass alone doubled) moves the folds
        let heavier = SceneSpec {
            mass: 2.0 * SceneSpec::default().mass,
            ..scene(&s, 5e5, None).spec().clone()
        };
        let three = folds(&Scene::new(&s, &heavier).unwrap()).unwrap();
        assert!((three.touchdown.flying - one.touchdown.flying).abs() > 1e-3);
    }
}

#[test]
fn without_a_bearing_it_is_refused_as_an_input_error() {
    let sc = Scene::new(&builtin_surfaces()[0], &SceneSpec::default()).unwrap();
    let e = folds(&sc).unwrap_err();
    assert!(e.is_input_error(), "{e}");
    assert!(e.to_string().contains("bearing"), "{e}");
    let sphere = SceneSpec {
        contact: gwimpact::Contact::Sphere,
        bearing: Some(BearingSpec::linear(5e5, 0.05)),
        ..SceneSpec::default()
    };
    let e = folds(&Scene::new(&builtin_surfaces()[0], &sphere).unwrap()).unwrap_err();
    assert!(e.is_input_error() && e.to_string().contains("GW"), "{e}");
}
