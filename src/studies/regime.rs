//! How a bearing run ended, as the studies tell runs apart (docs/MODEL.md
//! section 14): its outcome, with a run that never touched (flies from the
//! start, 0 contacts) a class of its own, so that along v_in the first change
//! is where contact starts.
//!
//! ```text
//! no contact   flies, 0 contacts (the flying certificate held at t = 0)
//! flies        flies after one contact or more
//! stuck        stuck at a contact
//! bouncing     neither by the horizon or the step budget
//! ```

use crate::dynamics::{Impact, Outcome};

/// The class of a bearing run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Regime {
    /// flies from the start: no contact
    NoContact,
    /// flies after one contact or more
    Flies,
    /// stuck at a contact
    Stuck,
    /// still bouncing at the horizon (or the step budget)
    Bouncing,
}

impl Regime {
    /// Every class, in the order of the legends and of the map's codes.
    pub const ALL: [Regime; 4] = [
        Regime::NoContact,
        Regime::Flies,
        Regime::Stuck,
        Regime::Bouncing,
    ];

    /// The class of impact `r`; `None` unless it is a bearing run.
    pub fn of(r: &Impact) -> Option<Regime> {
        let f = r.flight?;
        Some(match r.outcome {
            Outcome::Flies if f.contacts == 0 => Regime::NoContact,
            Outcome::Flies => Regime::Flies,
            Outcome::Stuck => Regime::Stuck,
            _ => Regime::Bouncing,
        })
    }

    /// Its name in tables, CSVs and legends.
    pub fn label(self) -> &'static str {
        match self {
            Regime::NoContact => "no contact",
            Regime::Flies => "flies",
            Regime::Stuck => "stuck",
            Regime::Bouncing => "bouncing",
        }
    }

    /// Its colour in the figures (an index of the plots' palette): cyan,
    /// green, orange, brown, apart from the limits' grey, red and purple.
    pub fn colour(self) -> usize {
        match self {
            Regime::NoContact => 9,
            Regime::Flies => 2,
            Regime::Stuck => 1,
            Regime::Bouncing => 5,
        }
    }
}

impl std::fmt::Display for Regime {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str(self.label())
    }
}
