//! The exact energy solution against the marcher it replaced.
//!
//! `marched` below is the former `exact::solve`, kept here verbatim: every
//! stroke marched in steps of 0.05 sigma (widened by |h|/40 past |h| = 40),
//! roots and extrema refined by bisection to adjacent floats. The current
//! solution (coefficient bounds and Newton on the table pieces) must give the
//! same outcome and reversal count, and e, h_min and h_final within 1e-12, on
//! the built-in surfaces over 1e-3..10 m/s (and deep in contact up to
//! 1000 m/s), the sphere, without adhesion, with preloads, next to the
//! sticking threshold, and on random scenes. The stretches where the sign
//! of f - p is taken as certain, and the bound on |f - p| that sets the
//! march's long steps, are checked on random scenes.

mod common;
use gwimpact::Engine;
use gwimpact::model::{Branch, Energy};
use gwimpact::studies::Termination;
use gwimpact::{
    Contact, Limit, Outcome, Run, Scene, SceneSpec, Surface, Terms, builtin_surfaces, exact,
    threshold, velocities,
};
use proptest::prelude::*;
use rayon::prelude::*;

/// The largest difference allowed in h_min, and in e where e is well conditioned.
const TOL: f64 = 1e-12;

/// The largest difference allowed in h_final: after n reversals a root carries
/// the rounding of all before it, amplified where the force at a reversal is
/// small (the last reversals before the slider sticks).
const TOL_FINAL: f64 = 1e-9;

/// How a stroke ends.
enum End {
    Root(f64),
    Reached(f64),
}

struct Path<'a> {
    energy: &'a Energy,
    branch: Branch,
    preload: f64,
    total: f64,
    dir: f64,
}

impl Path<'_> {
    fn ke(&self, h: f64) -> (f64, f64) {
        let (e, de) = self.energy.eval(h, self.branch);
        let u = e + self.preload * h;
        let du = de + self.preload;
        (self.total - u, -self.dir * du)
    }

    fn bisect(&self, mut a: f64, mut b: f64, slope: bool) -> f64 {
        let val = |h: f64| {
            let (k, d) = self.ke(h);
            if slope { d } else { k }
        };
        let positive_a = val(a) > 0.0;
        for _ in 0..200 {
            let m = 0.5 * (a + b);
            if m == a || m == b {
                break;
            }
            if (val(m) > 0.0) == positive_a {
                a = m;
            } else {
                b = m;
            }
        }
        b
    }

    fn first_end(&self, start: f64, stop: Option<f64>) -> End {
        let mut a = start;
        let (mut ke_a, mut d_a) = self.ke(a);
        loop {
            let step = 0.05 * (a.abs() / 40.0).max(1.0);
            let mut b = a + self.dir * step;
            let last = stop.is_some_and(|s| self.dir * (b - s) >= 0.0);
            if let (true, Some(s)) = (last, stop) {
                b = s;
            }
            let (ke_b, d_b) = self.ke(b);
            if ke_b <= 0.0 {
                let left = if ke_a > 0.0 {
                    a
                } else {
                    self.bisect(a, b, true)
                };
                return End::Root(self.bisect(left, b, false));
            }
            if d_a < 0.0 && d_b > 0.0 {
                let m = self.bisect(a, b, true);
                if self.ke(m).0 <= 0.0 {
                    return End::Root(self.bisect(a, m, false));
                }
            }
            if last {
                return End::Reached(ke_b);
            }
            (a, ke_a, d_a) = (b, ke_b, d_b);
        }
    }
}

/// The former exact solution, marched.
fn marched(scene: &Scene, velocity: f64) -> Run {
    let energy = scene.energy();
    let d = scene.dimless();
    let v_in = velocity / scene.velocity_scale();
    let max_reversals = scene.spec().max_reversals;
    let p = d.preload;
    let mut branch = Branch::Load;
    let mut h = d.h0;
    let mut ke = 0.5 * v_in * v_in;
    let mut reversals = 0;
    let mut h_min = f64::NAN;
    let finish = |outcome, v_out: f64, h_min: f64, reversals, h_final| Run {
        outcome,
        v_out,
        e: v_out / v_in,
        h_min,
        reversals,
        h_final,
        viscous_work: None,
        damper_work: None,
        limit: (outcome == Outcome::Captured).then_some(Limit::Reversals),
        timing: None,
        stopped: gwimpact::dynamics::Stopped::of(outcome, Some(Limit::Reversals)),
        contacts: Vec::new(),
        interface_loss: 0.0,
        v_final: 0.0,
        total_losses: Default::default(),
        interface: Default::default(),
        certain_tau: f64::NAN,
    };
    loop {
        let (e_start, _) = energy.eval(h, branch);
        let path = Path {
            energy,
            branch,
            preload: p,
            total: ke + e_start + p * h,
            dir: if branch == Branch::Load { -1.0 } else { 1.0 },
        };
        let stop = (branch == Branch::Unload).then_some(d.h0);
        match path.first_end(h, stop) {
            End::Reached(ke_out) => {
                let v_out = (2.0 * ke_out).sqrt();
                return finish(Outcome::Rebound, v_out, h_min, reversals, d.h0);
            }
            End::Root(hr) => {
                reversals += 1;
                if reversals == 1 {
                    h_min = hr;
                }
                let f_load = -energy.eval(hr, Branch::Load).1 - p;
                let f_unload = -energy.eval(hr, Branch::Unload).1 - p;
                branch = if f_unload > 0.0 {
                    Branch::Unload
                } else if f_load < 0.0 {
                    Branch::Load
                } else {
                    return finish(Outcome::Stuck, 0.0, h_min, reversals, hr);
                };
                if reversals >= max_reversals {
                    return finish(Outcome::Captured, 0.0, h_min, reversals, hr);
                }
                h = hr;
                ke = 0.0;
            }
        }
    }
}

/// The largest differences of one set of impacts.
#[derive(Debug, Default, Clone, Copy)]
struct Worst {
    impacts: usize,
    /// |de| where e is well conditioned (noise below TOL)
    e: f64,
    /// the largest |de| / (TOL + noise) anywhere
    e_ratio: f64,
    h_min: f64,
    h_final: f64,
}

impl Worst {
    fn merge(self, o: Worst) -> Worst {
        Worst {
            impacts: self.impacts + o.impacts,
            e: self.e.max(o.e),
            e_ratio: self.e_ratio.max(o.e_ratio),
            h_min: self.h_min.max(o.h_min),
            h_final: self.h_final.max(o.h_final),
        }
    }
}

/// The rounding noise of e. V_out^2 / 2 = T - U(h0) is a difference of two
/// numbers of the size of T = V_in^2 / 2 + |U(h0)|, so it carries a few ulps of
/// T, and e = sqrt(2 KE_out) / V_in turns an error dKE into de = dKE / (e V_in^2):
/// ill conditioned just above v_c, where e -> 0. (A root that moves by one ulp
/// moves T by about as much.)
fn e_noise(scene: &Scene, v: f64, e: f64) -> f64 {
    if e == 0.0 {
        return 0.0;
    }
    let d = scene.dimless();
    let v_in = v / scene.velocity_scale();
    let u0 = scene.energy().eval(d.h0, Branch::Load).0 + d.preload * d.h0;
    let t = 0.5 * v_in * v_in + u0.abs();
    64.0 * f64::EPSILON * t / (e * v_in * v_in)
}

/// The rounding noise of h_final after `reversals` roots: each root carries a
/// few ulps of the energy scale T (as in [`e_noise`]) into the next stroke, so
/// the last one is off by up to `reversals` such errors in energy, which move
/// the root by dE / |f - p| (f on either branch at h_final: tiny where the
/// slider comes to rest at the edge of the stick region, where h_final is ill
/// conditioned). Measured: where this exceeds TOL_FINAL (a stuck scene of 183
/// reversals with f - p ~ 1e-11 at its end) the two solutions differ by 1.2e-9
/// against 1.4e-6; elsewhere by at most 3.6e-12.
fn final_noise(scene: &Scene, v: f64, x: &Run) -> f64 {
    let d = scene.dimless();
    let v_in = v / scene.velocity_scale();
    let e = scene.energy();
    let u0 = e.eval(d.h0, Branch::Load).0 + d.preload * d.h0;
    let t = 0.5 * v_in * v_in + u0.abs();
    let net = |b: Branch| (-e.eval(x.h_final, b).1 - d.preload).abs();
    let force = net(Branch::Load).min(net(Branch::Unload));
    4.0 * f64::EPSILON * t * f64::from(x.reversals) / force
}

/// Both solutions at `v`: same outcome and reversals, h_min within TOL, e
/// within TOL plus its rounding noise, h_final within TOL_FINAL or its
/// rounding noise, the larger.
fn compare(scene: &Scene, v: f64, what: &str) -> Worst {
    let new = exact(scene, v).unwrap();
    let old = marched(scene, v);
    let at = format!("{what} v = {v:e}: new {new:?}, marched {old:?}");
    assert_eq!(new.outcome, old.outcome, "outcome, {at}");
    assert_eq!(new.reversals, old.reversals, "reversals, {at}");
    let diff = |a: f64, b: f64| if a == b { 0.0 } else { (a - b).abs() };
    let noise = e_noise(scene, v, old.e);
    let final_tol = TOL_FINAL.max(final_noise(scene, v, &old));
    let de = diff(new.e, old.e);
    let w = Worst {
        impacts: 1,
        e: if noise < TOL { de } else { 0.0 },
        e_ratio: de / (TOL + noise),
        h_min: diff(new.h_min, old.h_min),
        h_final: diff(new.h_final, old.h_final),
    };
    assert!(
        w.e_ratio <= 1.0 && w.h_min <= TOL && w.h_final <= final_tol,
        "{w:?} (e noise {noise:e}, h_final tolerance {final_tol:e}), {at}"
    );
    w
}

/// `compare` over speeds, in parallel.
fn compare_all(scene: &Scene, vs: &[f64], what: &str) -> Worst {
    vs.par_iter()
        .map(|&v| compare(scene, v, what))
        .reduce(Worst::default, Worst::merge)
}

fn scene(surface: &Surface, spec: SceneSpec) -> Scene {
    Scene::new(surface, &spec).unwrap()
}

#[test]
fn builtin_surfaces_over_four_decades_of_speed() {
    let vs = velocities(1e-3, 10.0, 4000, true).unwrap();
    for s in builtin_surfaces() {
        let w = compare_all(&scene(&s, SceneSpec::default()), &vs, &s.name);
        eprintln!("{}: {w:?}", s.name);
    }
}

#[test]
fn sphere_without_adhesion_and_with_preloads() {
    let vs = velocities(1e-3, 10.0, 200, true).unwrap();
    for s in builtin_surfaces() {
        let specs = [
            (
                "sphere",
                SceneSpec {
                    contact: Contact::Sphere,
                    ..SceneSpec::default()
                },
            ),
            (
                "sphere, no adhesion",
                SceneSpec {
                    contact: Contact::Sphere,
                    adhesion: false,
                    ..SceneSpec::default()
                },
            ),
            (
                "no adhesion",
                SceneSpec {
                    adhesion: false,
                    ..SceneSpec::default()
                },
            ),
            (
                "preload 0.05 N",
                SceneSpec {
                    terms: Terms {
                        preload: Some(0.05),
                        damping: None,
                        viscoelastic: None,
                    },
                    ..SceneSpec::default()
                },
            ),
            (
                "preload 5 N, start gap 12 nm",
                SceneSpec {
                    start_gap: 12e-9,
                    terms: Terms {
                        preload: Some(5.0),
                        damping: None,
                        viscoelastic: None,
                    },
                    ..SceneSpec::default()
                },
            ),
        ];
        for (name, spec) in specs {
            let what = format!("{} {name}", s.name);
            let w = compare_all(&scene(&s, spec), &vs, &what);
            eprintln!("{what}: {w:?}");
        }
    }
}

#[test]
fn deep_in_contact_up_to_the_fastest_speed_accepted() {
    // 10..1000 m/s: h_min from about -400 to -15000 (GW), -2e6 (sphere),
    // where the solution takes its root from the certain sign of f - p.
    let vs = velocities(10.0, 1000.0, 40, true).unwrap();
    for s in builtin_surfaces() {
        for (name, contact, adhesion) in [
            ("GW", Contact::Gw, true),
            ("GW, no adhesion", Contact::Gw, false),
            ("sphere", Contact::Sphere, true),
            ("sphere, no adhesion", Contact::Sphere, false),
        ] {
            let spec = SceneSpec {
                contact,
                adhesion,
                ..SceneSpec::default()
            };
            let what = format!("{} {name}", s.name);
            let w = compare_all(&scene(&s, spec), &vs, &what);
            eprintln!("{what}: {w:?}");
        }
    }
}

#[test]
fn captured_at_the_reversal_limit_after_the_same_reversals() {
    // With a 2 N preload the smooth HDI sticks after 17 or 18 reversals; below
    // that limit the run is captured, and every root up to it must agree.
    let s = &builtin_surfaces()[0];
    for max_reversals in [1, 2, 5, 12, 1000] {
        let spec = SceneSpec {
            max_reversals,
            terms: Terms {
                preload: Some(2.0),
                damping: None,
                viscoelastic: None,
            },
            ..SceneSpec::default()
        };
        let sc = scene(s, spec);
        let w = compare_all(&sc, &[0.001, 0.01, 0.03], "preload 2 N");
        let expected = if max_reversals < 17 {
            Outcome::Captured
        } else {
            Outcome::Stuck
        };
        assert_eq!(exact(&sc, 0.01).unwrap().outcome, expected);
        eprintln!("preload 2 N, max_reversals {max_reversals}: {w:?}");
    }
}

#[test]
fn next_to_the_sticking_threshold() {
    for s in builtin_surfaces() {
        for preload in [None, Some(0.05)] {
            let spec = SceneSpec {
                terms: Terms {
                    preload,
                    damping: None,
                    viscoelastic: None,
                },
                ..SceneSpec::default()
            };
            let sc = scene(&s, spec);
            let t = threshold(&sc, 1e-3, 1.0, 1e-12, Engine::Exact).unwrap();
            assert_eq!(t.termination, Termination::Converged, "{}", s.name);
            let mut vs = vec![t.v_lo, t.v_hi, t.v_crit];
            for k in 2..=12 {
                let x = 10f64.powi(-k);
                vs.extend([t.v_crit * (1.0 - x), t.v_crit * (1.0 + x)]);
            }
            let what = format!("{} preload {preload:?} (v_c = {:e})", s.name, t.v_crit);
            let w = compare_all(&sc, &vs, &what);
            eprintln!("{what}: {w:?}");
        }
    }
}

/// A value spread evenly in log10 between `lo` and `hi`.
fn log_uniform(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    (lo.log10()..hi.log10()).prop_map(|x| 10f64.powf(x))
}

/// Random surfaces and scenes as in `tests/properties.rs`, with a preload
/// (none half of the time) and the sphere now and then.
fn random_scene() -> impl Strategy<Value = (Surface, SceneSpec)> {
    let surface = (
        log_uniform(1e12, 1e14),
        log_uniform(1e-6, 50e-6),
        log_uniform(0.1e-9, 3e-9),
        prop_oneof![1 => Just(0.0), 3 => 0.0..0.5f64],
        log_uniform(1e10, 5e11),
        0.2e-9..0.6e-9f64,
    )
        .prop_map(|(eta, r, sigma, gamma, k, eps)| Surface {
            name: "random".into(),
            eta,
            r,
            sigma,
            gamma,
            k,
            y: 2.5e9,
            eps,
            t: 1e-9,
            nu: 0.3,
        });
    (
        surface,
        log_uniform(1e-7, 1e-4),
        log_uniform(1e-9, 1e-7),
        8.0..60.0f64,
        prop_oneof![1 => Just(None), 1 => log_uniform(1e-4, 10.0).prop_map(Some)],
        prop_oneof![5 => Just(Contact::Gw), 1 => Just(Contact::Sphere)],
    )
        .prop_map(|(s, mass, area, h0, preload, contact)| {
            let spec = SceneSpec {
                mass,
                area,
                start_gap: h0 * s.sigma,
                contact,
                terms: Terms {
                    preload,
                    damping: None,
                    viscoelastic: None,
                },
                ..SceneSpec::default()
            };
            (s, spec)
        })
}

/// f - p at h on both branches, from the potential (f = -dE/dh).
fn net_forces(energy: &Energy, p: f64, h: f64) -> [f64; 2] {
    [Branch::Load, Branch::Unload].map(|b| -energy.eval(h, b).1 - p)
}

proptest! {
    #![proptest_config(common::proptest_config(64))]

    /// The stretches the solution trusts without looking: f - p > 0 at and
    /// below `repulsive_below` (down to 1e4 times deeper), and for the sphere
    /// f - p <= 0 from h = 0 up, strictly unless nothing pulls.
    #[test]
    fn the_certain_signs_hold((surface, spec) in random_scene(), t in 0.0..1.0f64) {
        let sc = scene(&surface, spec);
        let (energy, p) = (sc.energy(), sc.dimless().preload);
        let signs = energy.certain_sign(p);
        let edge = signs.repulsive_below;
        prop_assert!(edge < 0.0);
        for h in [edge, edge * (1.0 + t), edge * 10f64.powf(4.0 * t) - 40.0 * t] {
            for f in net_forces(energy, p, h) {
                prop_assert!(f > 0.0, "f - p = {f} at h = {h} (edge {edge})");
            }
        }
        if signs.attractive_above.is_finite() {
            prop_assert_eq!(sc.spec().contact, Contact::Sphere);
            for h in [0.0, 1e3 * t, 1e-3 * t] {
                for f in net_forces(energy, p, h) {
                    if signs.flat_above {
                        prop_assert_eq!(f, 0.0);
                    } else {
                        prop_assert!(f < 0.0, "f - p = {f} at h = {h}");
                    }
                }
            }
        }
    }

    /// The bound that lets the march take long steps: |f - p| <= F(lo) at
    /// every h >= lo, on both branches, from below the repulsive edge to far
    /// out of contact.
    #[test]
    fn the_force_bound_holds(
        (surface, spec) in random_scene(),
        depth in 0.0..1.0f64,
        t in proptest::collection::vec(0.0..1.0f64, 8),
    ) {
        let sc = scene(&surface, spec);
        let (energy, p) = (sc.energy(), sc.dimless().preload);
        let edge = energy.certain_sign(p).repulsive_below;
        let lo = (3.0 * edge - 5.0) * depth + 60.0 * (1.0 - depth) * t[0] - 30.0 * t[1];
        let bound = energy.force_bound(lo, p);
        for (i, u) in t.iter().enumerate() {
            // lo itself, then points spread over 100 sigma above it
            let h = if i == 0 { lo } else { lo + 100.0 * u * u };
            for f in net_forces(energy, p, h) {
                prop_assert!(f.abs() <= bound, "|f - p| = {} at h = {h} > {bound} (lo {lo})", f.abs());
            }
        }
    }

    #[test]
    fn random_scenes_agree((surface, spec) in random_scene()) {
        let sc = scene(&surface, spec.clone());
        let vs = velocities(1e-3, 3.0, 24, true).unwrap();
        compare_all(&sc, &vs, &format!("{surface:?} {spec:?}"));
    }
}
