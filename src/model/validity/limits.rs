//! The limits of docs/MODEL.md section 8 an impact can pass, and their tally: a study
//! reports each limit once, with how many of its impacts passed it and over
//! which speeds, not once per impact.

use super::light::{AREA_LIMIT, MIN_SUMMITS, MIN_SUMMITS_IN_CONTACT};

/// One limit of the model (docs/MODEL.md section 8).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ModelLimit {
    /// summits past the CEB yield interference with the elastic law
    Yield,
    /// real contact area A_r / A_n past [`AREA_LIMIT`]
    Area,
    /// too few summits for the ensemble average to be a statistic
    Summits,
}

impl ModelLimit {
    /// Every limit, in the order they are reported.
    pub const ALL: [ModelLimit; 3] = [ModelLimit::Yield, ModelLimit::Area, ModelLimit::Summits];

    /// What the impacts past this limit do, after "N of M impacts".
    pub fn passed(self) -> String {
        match self {
            ModelLimit::Yield => "drive summits past the CEB yield interference (elastic model past its validity; see the yield_fraction column)".into(),
            ModelLimit::Area => format!(
                "reach a real contact area above {:.0} % of the nominal at h_min (GW's light contact of independent summits past its validity; see the area_fraction column)",
                100.0 * AREA_LIMIT
            ),
            ModelLimit::Summits => format!(
                "have fewer than {MIN_SUMMITS_IN_CONTACT:.0} summits in contact at h_min or fewer than {MIN_SUMMITS:.0} on the area: the ensemble average is not a statistic (see the summits_in_contact column)"
            ),
        }
    }

    /// A short name for tables and figure keys.
    pub fn label(self) -> String {
        match self {
            ModelLimit::Yield => "past yield".into(),
            ModelLimit::Area => format!("A_r/A_n > {:.0} %", 100.0 * AREA_LIMIT),
            ModelLimit::Summits => format!("< {MIN_SUMMITS_IN_CONTACT:.0} summits in contact"),
        }
    }

    /// Its name in a map file's `past_limits` column: `yield`, `area`, `summits`.
    pub fn name(self) -> &'static str {
        match self {
            ModelLimit::Yield => "yield",
            ModelLimit::Area => "area",
            ModelLimit::Summits => "summits",
        }
    }

    /// The limit called `name` (as [`ModelLimit::name`] writes it).
    pub fn named(name: &str) -> Option<ModelLimit> {
        ModelLimit::ALL.into_iter().find(|l| l.name() == name)
    }

    fn index(self) -> usize {
        self as usize
    }
}

/// How many impacts passed each limit, and the speeds [m/s] at which they did.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Tally {
    /// impacts counted
    pub total: usize,
    /// per limit (in [`ModelLimit::ALL`] order): impacts past it, and their lowest and highest speed
    past: [(usize, f64, f64); 3],
}

impl Tally {
    /// Counts one impact at `velocity` that passed `limits`.
    pub fn add(&mut self, velocity: f64, limits: &[ModelLimit]) {
        self.total += 1;
        for l in limits {
            let p = &mut self.past[l.index()];
            *p = if p.0 == 0 {
                (1, velocity, velocity)
            } else {
                (p.0 + 1, p.1.min(velocity), p.2.max(velocity))
            };
        }
    }

    /// The tally of these impacts and `other`'s together.
    pub fn merged(&self, other: &Tally) -> Tally {
        let mut t = self.clone();
        t.total += other.total;
        for (p, q) in t.past.iter_mut().zip(other.past) {
            *p = match (p.0, q.0) {
                (_, 0) => *p,
                (0, _) => q,
                _ => (p.0 + q.0, p.1.min(q.1), p.2.max(q.2)),
            };
        }
        t
    }

    /// Impacts past `limit`.
    pub fn count(&self, limit: ModelLimit) -> usize {
        self.past[limit.index()].0
    }

    /// The lowest and highest speed [m/s] past `limit` (`None`: no impact).
    pub fn speeds(&self, limit: ModelLimit) -> Option<(f64, f64)> {
        let (n, lo, hi) = self.past[limit.index()];
        (n > 0).then_some((lo, hi))
    }

    /// The limits whose span of speeds (lowest to highest past it) holds `v`.
    pub fn covering(&self, v: f64) -> Vec<ModelLimit> {
        ModelLimit::ALL
            .into_iter()
            .filter(|&l| self.speeds(l).is_some_and(|(lo, hi)| lo <= v && v <= hi))
            .collect()
    }

    /// Per limit (in [`ModelLimit::ALL`] order) the line "NAME: N of M
    /// impacts ..." when an impact passed it.
    pub fn lines(&self, name: &str) -> [Option<String>; 3] {
        ModelLimit::ALL.map(|l| {
            (self.count(l) > 0).then(|| {
                format!(
                    "{name}: {} of {} impacts {}",
                    self.count(l),
                    self.total,
                    l.passed()
                )
            })
        })
    }

    /// One warning per limit passed: "warning: NAME: N of M impacts ...".
    pub fn warnings(&self, name: &str) -> Vec<String> {
        self.lines(name)
            .into_iter()
            .flatten()
            .map(|l| format!("warning: {l}"))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Fifty impacts past the same limit make one line, with their count.
    #[test]
    fn one_line_per_limit_not_per_impact() {
        let mut t = Tally::default();
        for k in 0..50 {
            t.add(0.01 * (k + 1) as f64, &[ModelLimit::Area]);
        }
        t.add(2.0, &[ModelLimit::Area, ModelLimit::Yield]);
        t.add(3.0, &[]);
        let w = t.warnings("smooth");
        assert_eq!(w.len(), 2);
        assert!(w[0].starts_with("warning: smooth: 1 of 52 impacts drive summits past"));
        assert!(
            w[1].starts_with(
                "warning: smooth: 51 of 52 impacts reach a real contact area above 10 %"
            )
        );
        assert_eq!(t.speeds(ModelLimit::Area), Some((0.01, 2.0)));
        assert_eq!(t.speeds(ModelLimit::Summits), None);
    }
}
