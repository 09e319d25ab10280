//! One sweep reduced to what the figures and the summary need, and where its
//! CORs disagree.
//!
//! ```text
//! compared:  e (ODE velocity ratio)  vs  e_energy = sqrt(W_r/W_d) (this model's energy ratio)
//!            vs  sqrt(e_paper) = sqrt(W_r*/W_d*) (the paper's bookkeeping, adhesion work added)
//! ```
//! e and e_energy agree to integrator accuracy on rebounds; they part where the
//! slider does not come back (e = 0 by definition, while an energy ratio at the
//! first h_min can still be positive). sqrt(e_paper) differs from both
//! everywhere adhesion matters, because the paper adds the adhesion energy to
//! the stored work instead of subtracting it (docs/MODEL.md sections 5 and 10).

use super::Regime;
use crate::dynamics::{Impact, Outcome};
use crate::model::Tally;

/// One surface's sweep, reduced to what the figures need.
#[derive(Debug, Clone)]
pub struct SweepSeries {
    /// the sweep's name (scene or surface)
    pub name: String,
    /// what differs from the default scene (for titles; empty when nothing)
    pub about: String,
    /// the converged sticking threshold of the same scene, when searched \[m/s\]
    pub v_crit: Option<f64>,
    /// impact speeds [m/s]
    pub velocity: Vec<f64>,
    /// velocity-ratio COR
    pub e: Vec<f64>,
    /// sqrt(W_r / W_d)
    pub e_energy: Vec<f64>,
    /// the paper's energy ratio (GW only)
    pub e_paper: Vec<Option<f64>>,
    /// first maximum approach \[sigma\]
    pub h_min: Vec<f64>,
    /// the slider came back
    pub rebound: Vec<bool>,
    /// a bearing run's class (`None`: not a bearing run)
    pub regime: Vec<Option<Regime>>,
    /// a bearing run's first e_1 at the zone's edge (NaN: no contact, or not
    /// a bearing run)
    pub e_1: Vec<f64>,
    /// a bearing run's contacts (NaN: not a bearing run)
    pub contacts: Vec<f64>,
    /// the impacts past each limit of the model, and their speeds (of every
    /// point pushed, kept whole by [`SweepSeries::decimated`])
    pub limits: Tally,
}

impl SweepSeries {
    /// The series of the impacts of one sweep.
    pub fn new(name: &str, impacts: &[Impact]) -> SweepSeries {
        let mut s = SweepSeries::empty(name);
        impacts.iter().for_each(|r| s.push(r));
        s
    }

    /// A series with no point yet.
    pub fn empty(name: &str) -> SweepSeries {
        SweepSeries {
            name: name.to_string(),
            about: String::new(),
            v_crit: None,
            velocity: Vec::new(),
            e: Vec::new(),
            e_energy: Vec::new(),
            e_paper: Vec::new(),
            h_min: Vec::new(),
            rebound: Vec::new(),
            regime: Vec::new(),
            e_1: Vec::new(),
            contacts: Vec::new(),
            limits: Tally::default(),
        }
    }

    /// Appends one impact.
    pub fn push(&mut self, r: &Impact) {
        self.velocity.push(r.velocity);
        self.e.push(r.e);
        self.e_energy.push(r.e_energy);
        self.e_paper.push(r.e_paper);
        self.h_min.push(r.h_min);
        self.rebound.push(r.outcome == Outcome::Rebound);
        self.regime.push(Regime::of(r));
        self.e_1.push(r.flight.map_or(f64::NAN, |f| f.e_1));
        self.contacts
            .push(r.flight.map_or(f64::NAN, |f| f.contacts as f64));
        self.limits.add(r.velocity, &r.limits());
    }

    /// True when the sweep's runs are bearing runs (their outcome, contacts
    /// and e_1 are what its figure draws).
    pub fn is_bearing(&self) -> bool {
        self.regime.iter().any(Option::is_some)
    }

    /// The spans of speed over which consecutive runs are of class `regime`, as
    /// (from, to) pairs, each from halfway to the previous run's speed to
    /// halfway to the next one's (the ends of the sweep at its ends; halfway
    /// in log v when `log`), so that the spans of all outcomes tile the range.
    pub fn regime_spans(&self, regime: Regime, log: bool) -> Vec<(f64, f64)> {
        let v = &self.velocity;
        let n = v.len();
        let mid = |i: usize| {
            if log {
                (v[i] * v[i + 1]).sqrt()
            } else {
                0.5 * (v[i] + v[i + 1])
            }
        };
        let mut out = Vec::new();
        let mut i = 0;
        while i < n {
            if self.regime[i] != Some(regime) {
                i += 1;
                continue;
            }
            let start = i;
            while i + 1 < n && self.regime[i + 1] == Some(regime) {
                i += 1;
            }
            let from = if start == 0 { v[0] } else { mid(start - 1) };
            let to = if i + 1 == n { v[n - 1] } else { mid(i) };
            out.push((from, to));
            i += 1;
        }
        out
    }

    /// True when the sweep shows a change from no rebound to rebound (a
    /// threshold search over its range has something to find).
    pub fn has_transition(&self) -> bool {
        self.rebound.windows(2).any(|w| !w[0] && w[1])
    }

    /// At most about `4 * buckets` points for drawing, keeping the features:
    /// the points are cut into `buckets` runs of consecutive speeds, and each
    /// run keeps its first and last point, the points where e is least and
    /// greatest, and both sides of every change of outcome.
    pub fn decimated(&self, buckets: usize) -> SweepSeries {
        let n = self.velocity.len();
        if n <= 4 * buckets.max(1) {
            return self.clone();
        }
        let size = n.div_ceil(buckets);
        let mut keep = vec![false; n];
        for start in (0..n).step_by(size) {
            let end = (start + size).min(n);
            let run = start..end;
            let by_e = |a: &usize, b: &usize| self.e[*a].total_cmp(&self.e[*b]);
            for i in [start, end - 1] {
                keep[i] = true;
            }
            keep[run.clone().min_by(by_e).unwrap_or(start)] = true;
            keep[run.max_by(by_e).unwrap_or(start)] = true;
        }
        for i in 1..n {
            if self.rebound[i] != self.rebound[i - 1] {
                (keep[i - 1], keep[i]) = (true, true);
            }
        }
        if self.is_bearing() {
            // a bearing sweep's figure draws its outcome bands, e_1 and contacts
            for start in (0..n).step_by(size) {
                let run = start..(start + size).min(n);
                for key in [&self.e_1, &self.contacts] {
                    let by = |a: &usize, b: &usize| key[*a].total_cmp(&key[*b]);
                    keep[run.clone().min_by(by).unwrap_or(start)] = true;
                    keep[run.clone().max_by(by).unwrap_or(start)] = true;
                }
            }
            for i in 1..n {
                if self.regime[i] != self.regime[i - 1] {
                    (keep[i - 1], keep[i]) = (true, true);
                }
            }
        }
        let pick = |v: &[f64]| -> Vec<f64> { (0..n).filter(|&i| keep[i]).map(|i| v[i]).collect() };
        SweepSeries {
            name: self.name.clone(),
            about: self.about.clone(),
            v_crit: self.v_crit,
            velocity: pick(&self.velocity),
            e: pick(&self.e),
            e_energy: pick(&self.e_energy),
            e_paper: (0..n)
                .filter(|&i| keep[i])
                .map(|i| self.e_paper[i])
                .collect(),
            h_min: pick(&self.h_min),
            rebound: (0..n)
                .filter(|&i| keep[i])
                .map(|i| self.rebound[i])
                .collect(),
            regime: (0..n)
                .filter(|&i| keep[i])
                .map(|i| self.regime[i])
                .collect(),
            e_1: pick(&self.e_1),
            contacts: pick(&self.contacts),
            limits: self.limits.clone(),
        }
    }

    /// sqrt(e_paper), NaN where there is none (sphere).
    pub fn sqrt_paper(&self) -> Vec<f64> {
        self.e_paper
            .iter()
            .map(|p| p.map_or(f64::NAN, |p| p.max(0.0).sqrt()))
            .collect()
    }

    /// Speed ranges where |a - b| > tol, as (from, to) pairs.
    pub fn disagreement(&self, a: &[f64], b: &[f64], tol: f64) -> Vec<(f64, f64)> {
        let mut out: Vec<(f64, f64)> = Vec::new();
        let mut open: Option<f64> = None;
        for (i, v) in self.velocity.iter().enumerate() {
            let bad = (a[i] - b[i]).abs() > tol;
            match (bad, open) {
                (true, None) => open = Some(*v),
                (false, Some(start)) => {
                    out.push((start, self.velocity[i - 1]));
                    open = None;
                }
                _ => {}
            }
        }
        if let (Some(start), Some(last)) = (open, self.velocity.last()) {
            out.push((start, *last));
        }
        out
    }

    /// Ranges where the velocity-ratio COR and the paper's sqrt(e_paper) differ by more than tol.
    pub fn paper_disagreement(&self, tol: f64) -> Vec<(f64, f64)> {
        self.disagreement(&self.e, &self.sqrt_paper(), tol)
    }

    /// Ranges where e and e_energy differ by more than tol.
    pub fn energy_disagreement(&self, tol: f64) -> Vec<(f64, f64)> {
        self.disagreement(&self.e, &self.e_energy, tol)
    }
}
