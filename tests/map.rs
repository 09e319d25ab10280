//! Maps in the library: a map point is `threshold` (or `impact_by`) of the
//! point's scene, the engines agree on every point of a small map within the
//! bisection tolerance, and the points come in canonical order (x fastest).

use gwimpact::error::Param;
use gwimpact::studies::Quiet;
use gwimpact::studies::map::{MapAxis, MapSpec, PointResult, Quantity, map};
use gwimpact::{Engine, Scene, SceneSpec, builtin_surfaces, impact_by, threshold};

const REL_TOL: f64 = 1e-6;

fn spec(x: &str, y: &str, engine: Engine) -> MapSpec {
    MapSpec {
        surface: builtin_surfaces()[0].clone(),
        scene: SceneSpec::default(),
        x: MapAxis::parse(Param::XAxis, x).unwrap(),
        y: MapAxis::parse(Param::YAxis, y).unwrap(),
        quantity: Quantity::VCrit,
        velocity: None,
        v_lo: 1e-3,
        v_hi: 1.0,
        rel_tol: REL_TOL,
        engine,
        surfaces_file: None,
    }
}

fn v_crit(r: &PointResult) -> &gwimpact::Threshold {
    match r {
        PointResult::VCrit(t) => t,
        PointResult::E(_) | PointResult::Folds(_) => panic!("a v_crit map"),
    }
}

#[test]
fn a_map_point_is_the_threshold_of_its_scene() {
    let m = spec("sigma=2e-10:4e-10:2", "mass=1e-6:3e-6:2", Engine::Ode);
    let points = map(&m, &Quiet).unwrap();
    let p = &points[3]; // sigma = 4e-10, mass = 3e-6
    assert_eq!((p.index, p.x, p.y), (3, 4e-10, 3e-6));
    let mut surface = builtin_surfaces()[0].clone();
    surface.sigma = 4e-10;
    let scene_spec = SceneSpec {
        mass: 3e-6,
        ..SceneSpec::default()
    };
    let scene = Scene::new(&surface, &scene_spec).unwrap();
    let t = threshold(&scene, 1e-3, 1.0, REL_TOL, Engine::Ode).unwrap();
    assert_eq!(v_crit(p.result.as_ref().unwrap()), &t);
    assert_eq!(p.spec, scene_spec);
    assert_eq!(p.max_time, Some(scene.max_time()));
}

#[test]
fn an_e_point_is_the_impact_of_its_scene() {
    let mut m = spec("velocity=0.02:0.1:2", "gamma=0.05:0.1:2", Engine::Exact);
    m.quantity = Quantity::E;
    let points = map(&m, &Quiet).unwrap();
    let mut surface = builtin_surfaces()[0].clone();
    surface.gamma = 0.1;
    let scene = Scene::new(&surface, &SceneSpec::default()).unwrap();
    let r = impact_by(&scene, 0.1, Engine::Exact).unwrap();
    let Ok(PointResult::E(p)) = &points[3].result else {
        panic!("an e map: {:?}", points[3]);
    };
    // (contact_time and time are NaN for the exact engine: compare the rest)
    assert_eq!(
        (p.outcome, p.e, p.e_energy, p.h_min, p.reversals),
        (r.outcome, r.e, r.e_energy, r.h_min, r.reversals)
    );
    assert_eq!(points[3].velocity, Some(0.1));
}

#[test]
fn exact_and_ode_maps_agree_within_the_bisection_tolerance() {
    let (x, y) = ("sigma=1.5e-10:6e-10:3:log", "gamma=0.03:0.15:3");
    let ode = map(&spec(x, y, Engine::Ode), &Quiet).unwrap();
    let ex = map(&spec(x, y, Engine::Exact), &Quiet).unwrap();
    assert_eq!(ode.len(), 9);
    for (a, b) in ode.iter().zip(&ex) {
        let (ta, tb) = (
            v_crit(a.result.as_ref().unwrap()),
            v_crit(b.result.as_ref().unwrap()),
        );
        assert!(
            a.failure().is_none() && b.failure().is_none(),
            "{a:?} {b:?}"
        );
        // each midpoint is within rel_tol/2 of its transition; the transitions agree
        assert!(
            (ta.v_crit - tb.v_crit).abs() <= REL_TOL * tb.v_crit,
            "point {}: ode {} exact {}",
            a.index,
            ta.v_crit,
            tb.v_crit
        );
    }
    // v_c rises with gamma and falls with sigma on this map
    let v = |i: usize| v_crit(ex[i].result.as_ref().unwrap()).v_crit;
    assert!(v(0) > v(1) && v(1) > v(2), "falls with sigma");
    assert!(v(0) < v(3) && v(3) < v(6), "rises with gamma");
}

#[test]
fn points_come_in_canonical_order_and_failures_keep_their_place() {
    // at sigma = 1 um the default start gap is inside contact: those points fail
    let m = spec("sigma=2.46e-10:1e-6:2", "gamma=0.05:0.09:2", Engine::Exact);
    let points = map(&m, &Quiet).unwrap();
    let grid = m.grid();
    for (i, p) in points.iter().enumerate() {
        assert_eq!((p.index, (p.x, p.y)), (i, grid.at(i)));
    }
    assert!(points[0].failure().is_none() && points[2].failure().is_none());
    for p in [&points[1], &points[3]] {
        assert!(p.failure().unwrap().contains("inside contact"), "{p:?}");
        assert!(p.value().is_nan());
    }
}
