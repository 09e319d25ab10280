//! The rows of `threshold` with the air bearing: one per change of outcome
//! along v_in ([`crate::studies::transitions`]).

use super::PastLimits;
use crate::output::csv::Sci;
use crate::studies::transitions::Transitions;
use serde::Serialize;

/// One row of `threshold` with the bearing: a transition.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct TransitionRow {
    /// surface name (a row of the surfaces CSV)
    pub surface: String,
    /// the transition's rank along v_in, from 1 (the first, from `no
    /// contact`, is where contact starts)
    pub transition: usize,
    /// where the outcome changes [m/s]: the geometric midpoint of the final bracket
    pub v_transition: Sci,
    /// the final bracket's lower end [m/s] (outcome `below` there)
    pub v_lo: Sci,
    /// its upper end [m/s] (outcome `above` there)
    pub v_hi: Sci,
    /// the bearing run's class at v_lo: `no contact` (flies from the start),
    /// `flies` (after contact), `stuck` or `bouncing`
    pub below: String,
    /// its contacts at v_lo \[1\]
    pub contacts_below: usize,
    /// the class at v_hi (as `below`)
    pub above: String,
    /// its contacts at v_hi \[1\]
    pub contacts_above: usize,
    /// the model's limits the first contact at v_hi passed, by name:
    /// `yield` (elastic law only), `area`, `summits`, separated by spaces;
    /// `none` for none (docs/MODEL.md, where the model holds)
    pub past_limits: PastLimits,
    /// bearing runs the whole search took (the same on every row of a surface)
    pub runs: usize,
}

/// The rows of the search `t` of surface `surface`.
pub fn transition_rows(surface: &str, t: &Transitions) -> Vec<TransitionRow> {
    t.list
        .iter()
        .enumerate()
        .map(|(k, x)| TransitionRow {
            surface: surface.to_string(),
            transition: k + 1,
            v_transition: Sci(x.velocity()),
            v_lo: Sci(x.v_lo),
            v_hi: Sci(x.v_hi),
            below: x.below.0.to_string(),
            contacts_below: x.below.1,
            above: x.above.0.to_string(),
            contacts_above: x.above.1,
            past_limits: PastLimits(x.limits.clone()),
            runs: t.runs,
        })
        .collect()
}
