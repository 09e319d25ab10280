//! `threshold` with the air bearing: every change of outcome along v_in
//! between the bracket's ends (docs/MODEL.md section 14). With a bearing,
//! sticking can be a band (the slider flies after k contacts just below and
//! just above it, and sticks at its k-th inside), so there is no single
//! threshold: the search lists
//! the transitions, each with the classes on its sides ([`Regime`]; the first,
//! from `no contact`, is where contact starts).
//!
//! ```text
//! class(v)  = the regime of the bearing run at v (its contacts kept for the report)
//! scan      : geometric in [lo, hi], consecutive speeds SCAN_SPACING (1 %)
//!             apart, at least MIN_SCAN_POINTS, in parallel
//! refine    : every scan interval whose ends' classes differ is bisected in
//!             log v until (b - a) / b <= rel_tol; a midpoint of a third class
//!             splits it (both parts are refined), so a chain of changes
//!             inside one scan interval is found whole
//! ```
//! How the spacing was chosen: on the smooth HDI with A_n = 1.5e-9 m^2 and a
//! 500 kHz bearing, 0.01 to 1 m/s, the slider sticks in 17 bands, each
//! inside the speeds where it flies after k contacts (flies, k -> stuck, k ->
//! flies, k: the same class on both sides, so nothing outside a band points
//! to it); the narrowest is 2.5 % wide, the widest 6.5 % (a
//! 200-point sweep sees some of them at one point). A scan of 64 points (7.6 % apart) found eleven of
//! them; 1 % finds all 17. A band narrower than the spacing can still be missed:
//! narrow the bracket to look closer (the spacing is relative, so a narrower
//! bracket is scanned with the same points per decade, at least
//! MIN_SCAN_POINTS).

use super::Regime;
use super::monitor::Monitor;
use super::threshold::check;
use crate::dynamics::{Engine, Scene, impact_by};
use crate::error::{Error, Result};
use crate::model::ModelLimit;
use rayon::prelude::*;

/// The scan's relative spacing of consecutive speeds (see the module's note).
pub const SCAN_SPACING: f64 = 0.01;

/// The fewest speeds the scan tries (the sticking threshold's scan).
pub const MIN_SCAN_POINTS: usize = 32;

/// The scan's speeds over [lo, hi]: geometric, at most [`SCAN_SPACING`]
/// apart, at least [`MIN_SCAN_POINTS`].
pub fn scan_points(lo: f64, hi: f64) -> usize {
    let steps = ((hi / lo).ln() / SCAN_SPACING.ln_1p()).ceil();
    (steps as usize + 1).max(MIN_SCAN_POINTS)
}

/// What a bearing run at one speed is, for the search: its class (what is
/// compared) and contacts (what is reported).
type Class = (Regime, usize);

/// A bracket of speeds and the classes at its ends: (a, class a, b, class b).
type Bracket = (f64, Class, f64, Class);

/// One change of outcome along v_in.
#[derive(Debug, Clone, PartialEq)]
pub struct Transition {
    /// the final bracket's lower end [m/s] (of class `below`)
    pub v_lo: f64,
    /// its upper end [m/s] (of class `above`)
    pub v_hi: f64,
    /// the class below and its contacts
    pub below: (Regime, usize),
    /// the class above and its contacts
    pub above: (Regime, usize),
    /// the limits of the model the first contact at v_hi passes
    /// (docs/MODEL.md, where the model holds)
    pub limits: Vec<ModelLimit>,
}

impl Transition {
    /// The geometric midpoint of the final bracket [m/s].
    pub fn velocity(&self) -> f64 {
        (self.v_lo * self.v_hi).sqrt()
    }
}

/// The result of a search: the transitions in order of speed, and the runs
/// it took.
#[derive(Debug, Clone, PartialEq)]
pub struct Transitions {
    /// every change of outcome found, slowest first
    pub list: Vec<Transition>,
    /// bearing runs simulated (the scan's, the bisections', one per transition
    /// for its limits)
    pub runs: usize,
    /// the class at the bracket's lower end
    pub first: (Regime, usize),
}

/// Every change of outcome of the bearing scene `scene` in [lo, hi] to
/// `rel_tol`, each run by `engine`; `monitor` sees every run and can stop
/// the search.
pub fn transitions(
    scene: &Scene,
    lo: f64,
    hi: f64,
    rel_tol: f64,
    engine: Engine,
    monitor: &dyn Monitor,
) -> Result<Transitions> {
    check(lo, hi, rel_tol)?;
    let class = |v: f64| -> Result<Class> {
        if monitor.cancelled() {
            return Err(Error::Interrupted);
        }
        let r = impact_by(scene, v, engine)?;
        monitor.step();
        let regime = Regime::of(&r).expect("a bearing scene's run is a bearing run");
        Ok((regime, r.flight.map_or(0, |f| f.contacts)))
    };
    let n = scan_points(lo, hi);
    let scan: Vec<f64> = (0..n)
        .map(|i| lo * (hi / lo).powf(i as f64 / (n - 1) as f64))
        .collect();
    let classes = scan
        .par_iter()
        .map(|&v| class(v))
        .collect::<Result<Vec<Class>>>()?;
    let changes: Vec<Bracket> = (1..n)
        .filter(|&i| classes[i].0 != classes[i - 1].0)
        .map(|i| (scan[i - 1], classes[i - 1], scan[i], classes[i]))
        .collect();
    let refined = changes
        .par_iter()
        .map(|&start| refine(start, rel_tol, &class))
        .collect::<Result<Vec<_>>>()?;
    let mut runs = n + refined.iter().map(|(_, r)| r).sum::<usize>();
    let mut brackets: Vec<Bracket> = refined.into_iter().flat_map(|(b, _)| b).collect();
    brackets.sort_by(|x, y| x.0.total_cmp(&y.0));
    let list = brackets
        .into_iter()
        .map(|(v_lo, below, v_hi, above)| {
            runs += 1;
            Ok(Transition {
                v_lo,
                v_hi,
                below,
                above,
                limits: impact_by(scene, v_hi, engine)?.limits(),
            })
        })
        .collect::<Result<Vec<_>>>()?;
    Ok(Transitions {
        list,
        runs,
        first: classes[0],
    })
}

/// Bisects the bracket `(a, class a, b, class b)` (regimes differ) in log v
/// until (b - a) / b <= rel_tol; a midpoint of a third class splits it, and
/// both parts are refined. The final brackets, in no order, and the runs taken.
fn refine(
    start: Bracket,
    rel_tol: f64,
    class: &(impl Fn(f64) -> Result<Class> + Sync),
) -> Result<(Vec<Bracket>, usize)> {
    let mut pending = vec![start];
    let mut done = Vec::new();
    let mut runs = 0;
    while let Some((mut a, mut ca, mut b, mut cb)) = pending.pop() {
        while (b - a) / b > rel_tol {
            let m = (a * b).sqrt();
            if m <= a || m >= b {
                break; // adjacent floats: no narrower bracket exists
            }
            runs += 1;
            let cm = class(m)?;
            if cm.0 == ca.0 {
                (a, ca) = (m, cm);
            } else {
                if cm.0 != cb.0 {
                    pending.push((m, cm, b, cb));
                }
                (b, cb) = (m, cm);
            }
        }
        done.push((a, ca, b, cb));
    }
    Ok((done, runs))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A made-up class along v: no contact below 1, flies to 1.5 (its
    /// contacts rise from 1 to 2 at 1.3: not a change of outcome), stuck above.
    fn class(v: f64) -> Result<Class> {
        Ok(match v {
            v if v < 1.0 => (Regime::NoContact, 0),
            v if v < 1.3 => (Regime::Flies, 1),
            v if v < 1.5 => (Regime::Flies, 2),
            _ => (Regime::Stuck, 2),
        })
    }

    #[test]
    fn a_midpoint_of_a_third_class_splits_the_bracket_and_both_changes_are_refined() {
        // the first midpoint, sqrt(0.5 * 3) = 1.22, flies: between no contact and stuck
        let (a, b) = (0.5, 3.0);
        let start = (a, class(a).unwrap(), b, class(b).unwrap());
        let (mut found, runs) = refine(start, 1e-9, &class).unwrap();
        found.sort_by(|x, y| x.0.total_cmp(&y.0));
        assert_eq!(found.len(), 2, "{found:?}");
        for ((a, ca, b, cb), (edge, below, above)) in found.iter().zip([
            (1.0, (Regime::NoContact, 0), (Regime::Flies, 1)),
            (1.5, (Regime::Flies, 2), (Regime::Stuck, 2)),
        ]) {
            assert!(*a < edge && edge <= *b && (b - a) / b <= 1e-9, "{a} {b}");
            assert_eq!((*ca, *cb), (below, above));
        }
        // about log2(ln(3 / 0.5) / 1e-9) = 31 halvings for each
        assert!((55..70).contains(&runs), "{runs}");
    }

    #[test]
    fn the_scan_is_one_percent_apart_and_at_least_32_points() {
        let n = scan_points(1e-3, 1.0);
        let step = (1e3f64).powf(1.0 / (n - 1) as f64) - 1.0;
        assert!(
            step <= SCAN_SPACING && step > 0.99 * SCAN_SPACING,
            "{n} {step}"
        );
        assert_eq!(scan_points(1.0, 1.01), MIN_SCAN_POINTS);
    }
}
