//! The force and energy tables against direct quadrature of their definitions.
//!
//! The crate docs (How it works) promise <= 1e-10 relative to the peak force magnitude over the
//! whole range. This test is stricter: at every h the error must be <= [`TOL`]
//! times the larger of |f(h)| and the adhesion force scale (8/3) pi A0 B0 (the
//! size of the attractive part), so the deep-contact region (|f| up to 5e-2)
//! does not loosen the check where the force is small.

use gwimpact::model::Branch;
use gwimpact::{Scene, SceneSpec, builtin_surfaces};

/// The tables' own error, held to a small multiple of what they reach (measured
/// 3.9e-15 for the force and 6.8e-15 for the potential, relative to
/// max(|f|, adhesion scale); the promise of 1e-10 leaves them far inside it).
const TOL: f64 = 2e-14;

/// The potential table's derivative against the force (measured 1.7e-11: the
/// derivative of a degree-13 interpolant loses about three digits).
const SLOPE_TOL: f64 = 5e-11;

/// The default scene of each built-in surface; each owns its force law
/// (`scene.elastic()`) and its potentials (`scene.energy()`).
fn scenes() -> Vec<(String, Scene)> {
    builtin_surfaces()
        .iter()
        .map(|s| {
            let scene = Scene::new(s, &SceneSpec::default()).unwrap();
            (s.name.clone(), scene)
        })
        .collect()
}

/// A dense grid over the table [-40, 40], offset so it does not sit on table
/// nodes or piece boundaries. (Past |h| = 40 the closed forms are asymptotic
/// series, checked against mpmath in gw_integrals.rs; deep in contact, on
/// [-1000, -40], the far force tables interpolate them: checked below, with the
/// joins.)
fn grid() -> impl Iterator<Item = f64> {
    (0..8000).map(|k| -40.0 + 0.01 * k as f64 + 1.234e-4)
}

#[test]
fn force_tables_match_quadrature_on_both_branches() {
    for (name, scene) in scenes() {
        let law = scene.elastic();
        let scale = law.coef.adhesion;
        let mut worst: f64 = 0.0;
        for h in grid() {
            let load = law.load_direct(h);
            let unload = load - law.pull_off_direct(h);
            let e_load = (law.load(h) - load).abs() / load.abs().max(scale);
            let e_unload = (law.unload(h) - unload).abs() / unload.abs().max(scale);
            worst = worst.max(e_load).max(e_unload);
            assert!(
                e_load <= TOL && e_unload <= TOL,
                "{name} h = {h}: {e_load:e} {e_unload:e}"
            );
        }
        eprintln!("{name}: worst table error {worst:e} (relative to max(|f|, adhesion scale))");
    }
}

#[test]
fn energy_tables_match_quadrature_and_differentiate_to_the_force() {
    for (name, scene) in scenes() {
        let law = scene.elastic();
        let energy = scene.energy();
        let scale = law.coef.adhesion;
        let (mut worst_e, mut worst_f) = (0.0f64, 0.0f64);
        for h in grid() {
            let (e_l, de_l) = energy.eval(h, Branch::Load);
            let (e_u, de_u) = energy.eval(h, Branch::Unload);
            let direct_l = law.energy_load_direct(h);
            let direct_u = direct_l - law.pull_off_work_direct(h);
            assert!(
                (e_l - direct_l).abs() <= TOL * direct_l.abs().max(scale),
                "{name} E_load({h})"
            );
            assert!(
                (e_u - direct_u).abs() <= TOL * direct_u.abs().max(scale),
                "{name} E_unload({h})"
            );
            // dE/dh = -f: the energy table's derivative is an independent force.
            let f_l = law.load_direct(h);
            let f_u = f_l - law.pull_off_direct(h);
            worst_e = worst_e
                .max((e_l - direct_l).abs() / direct_l.abs().max(scale))
                .max((e_u - direct_u).abs() / direct_u.abs().max(scale));
            worst_f = worst_f
                .max((de_l + f_l).abs() / f_l.abs().max(scale))
                .max((de_u + f_u).abs() / f_u.abs().max(scale));
            assert!(
                (de_l + f_l).abs() <= SLOPE_TOL * f_l.abs().max(scale),
                "{name} E_load'({h}) = {de_l:e} vs -{f_l:e}"
            );
            assert!(
                (de_u + f_u).abs() <= SLOPE_TOL * f_u.abs().max(scale),
                "{name} E_unload'({h})"
            );
        }
        eprintln!(
            "{name}: worst potential error {worst_e:e}, its derivative against -f {worst_f:e}"
        );
    }
}

/// The far force tables against the series they interpolate, both branches,
/// on [-1000, -40]. Degree 13 on pieces of width 8 at least 40 from the
/// nearest singularity (near h = 0) converges like 20^-14, so only rounding
/// remains: checked to 1e-13 of |f| (|f| >= c_h 40^1.5 there). (The potential
/// keeps the series there: the exact solution is the reference.)
#[test]
fn far_tables_match_the_series_deep_in_contact() {
    for (name, scene) in scenes() {
        let law = scene.elastic();
        let mut worst: f64 = 0.0;
        for k in 0..9600 {
            let h = -1000.0 + 0.1 * k as f64 + 3.21e-3;
            let load = law.load_direct(h);
            let unload = load - law.pull_off_direct(h);
            for (got, want) in [(law.load(h), load), (law.unload(h), unload)] {
                let rel = (got - want).abs() / want.abs();
                worst = worst.max(rel);
                assert!(rel <= 1e-13, "{name} h = {h}: {got:e} vs {want:e}");
            }
        }
        eprintln!("{name}: worst far-table error {worst:e} (relative)");
    }
}

#[test]
fn asymptotic_branches_join_the_tables_continuously() {
    // At the adjacent floats on either side of each table's end (h = -1000, -40, 40) the
    // representations agree.
    for (name, scene) in scenes() {
        let law = scene.elastic();
        for edge in [-1000.0f64, -40.0, 40.0] {
            // the adjacent floats on either side (f moves by < 1e-14 of itself between them)
            let (towards_zero, away) = if edge < 0.0 {
                (edge.next_up(), edge.next_down())
            } else {
                (edge.next_down(), edge.next_up())
            };
            let inside = law.load(towards_zero);
            let outside = law.load(away);
            assert!(
                (inside - outside).abs() <= TOL * inside.abs().max(law.coef.adhesion),
                "{name} at {edge}"
            );
        }
    }
}
