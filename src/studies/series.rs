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

use crate::dynamics::{Impact, Outcome};

/// One surface's sweep, reduced to what the figures need.
#[derive(Debug, Clone)]
pub struct SweepSeries {
    /// the sweep's name (scene or surface)
    pub name: String,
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
}

impl SweepSeries {
    /// The series of the impacts of one sweep.
    pub fn new(name: &str, impacts: &[Impact]) -> SweepSeries {
        SweepSeries {
            name: name.to_string(),
            velocity: impacts.iter().map(|r| r.velocity).collect(),
            e: impacts.iter().map(|r| r.e).collect(),
            e_energy: impacts.iter().map(|r| r.e_energy).collect(),
            e_paper: impacts.iter().map(|r| r.e_paper).collect(),
            h_min: impacts.iter().map(|r| r.h_min).collect(),
            rebound: impacts
                .iter()
                .map(|r| r.outcome == Outcome::Rebound)
                .collect(),
        }
    }

    /// The sweep's estimate of the threshold: midpoint of the last no-rebound /
    /// first rebound pair, when the sweep shows exactly one such change.
    pub fn threshold_estimate(&self) -> Option<f64> {
        let changes: Vec<usize> = (1..self.rebound.len())
            .filter(|&i| self.rebound[i] != self.rebound[i - 1])
            .collect();
        match changes.as_slice() {
            [i] if self.rebound[*i] => Some(0.5 * (self.velocity[i - 1] + self.velocity[*i])),
            _ => None,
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
