//! Figures and summaries built from sweeps and curves: COR against speed, dynamic
//! against quasi-static COR, and where they disagree.
//!
//! ```text
//! compared:  e (ODE velocity ratio)  vs  e_energy = sqrt(W_r/W_d) (this model's energy ratio)
//!            vs  sqrt(e_paper) = sqrt(W_r*/W_d*) (the paper's bookkeeping, adhesion work added)
//! ```
//! e and e_energy agree to integrator accuracy on rebounds; they part where the
//! slider does not come back (e = 0 by definition, while an energy ratio at the
//! first h_min can still be positive). sqrt(e_paper) differs from both
//! everywhere adhesion matters, because the paper adds the adhesion energy to
//! the stored work instead of subtracting it (MODEL.md section 4).

use crate::error::Result;
use crate::impact::Impact;
use crate::plot::{Panel, Series, Style, render_svg};
use crate::quasi_static::Works;
use crate::scene::Scene;
use crate::simulate::Outcome;

/// One surface's sweep, reduced to what the figures need.
#[derive(Debug, Clone)]
pub struct SweepSeries {
    pub name: String,
    pub velocity: Vec<f64>,
    pub e: Vec<f64>,
    pub e_energy: Vec<f64>,
    pub e_paper: Vec<Option<f64>>,
    pub h_min: Vec<f64>,
    pub rebound: Vec<bool>,
}

impl SweepSeries {
    pub fn new(name: &str, results: &[(Scene, Impact)]) -> SweepSeries {
        SweepSeries {
            name: name.to_string(),
            velocity: results.iter().map(|(s, _)| s.velocity).collect(),
            e: results.iter().map(|(_, r)| r.e).collect(),
            e_energy: results.iter().map(|(_, r)| r.e_energy).collect(),
            e_paper: results.iter().map(|(_, r)| r.e_paper).collect(),
            h_min: results.iter().map(|(_, r)| r.h_min).collect(),
            rebound: results
                .iter()
                .map(|(_, r)| r.outcome == Outcome::Rebound)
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

    fn sqrt_paper(&self) -> Vec<f64> {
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

fn xy(x: &[f64], y: &[f64]) -> Vec<(f64, f64)> {
    x.iter().copied().zip(y.iter().copied()).collect()
}

fn series(label: String, x: &[f64], y: &[f64], style: Style) -> Series {
    Series {
        label,
        points: xy(x, y),
        style,
        colour: None,
    }
}

/// The four CORs of one sweep against `x`: e, e_energy, e_paper and sqrt(e_paper).
fn cor_series(s: &SweepSeries, x: &[f64]) -> Vec<Series> {
    let paper: Vec<f64> = s.e_paper.iter().map(|p| p.unwrap_or(f64::NAN)).collect();
    vec![
        series("e (ODE, v_out/v_in)".into(), x, &s.e, Style::Line),
        series(
            "e_energy = sqrt(W_r/W_d)".into(),
            x,
            &s.e_energy,
            Style::Dashed,
        ),
        series(
            "sqrt(e_paper) at h_min".into(),
            x,
            &s.sqrt_paper(),
            Style::Points,
        ),
        series(
            "e_paper = W_r*/W_d* at h_min".into(),
            x,
            &paper,
            Style::Dashed,
        ),
    ]
}

/// e, e_energy, e_paper and sqrt(e_paper) against speed, one panel per sweep, thresholds marked.
pub fn sweep_figure(all: &[SweepSeries], log: bool) -> Result<String> {
    let panels: Vec<Panel> = all
        .iter()
        .map(|s| Panel {
            title: format!("{}: COR against impact speed", s.name),
            x_label: "impact speed v_in [m/s]".into(),
            y_label: "coefficient of restitution [-]".into(),
            series: cor_series(s, &s.velocity),
            log_x: log,
            log_y: false,
            markers: s
                .threshold_estimate()
                .map(|v| vec![(v, format!("v_c ~ {v:.4} m/s"))])
                .unwrap_or_default(),
        })
        .collect();
    render_svg(&panels, panels.len().min(3))
}

/// Dynamic against quasi-static COR: an overview against speed (e solid,
/// sqrt(e_paper) dashed, one colour per sweep, thresholds marked), then one panel
/// per sweep against the depth of the first approach -h_min with all four CORs.
pub fn comparison_figure(all: &[SweepSeries], log: bool, thresholds: &[f64]) -> Result<String> {
    let mut overview = Vec::new();
    for (k, s) in all.iter().enumerate() {
        overview.push(Series {
            colour: Some(k),
            ..series(format!("{} e", s.name), &s.velocity, &s.e, Style::Line)
        });
        overview.push(Series {
            colour: Some(k),
            ..series(
                format!("{} sqrt(e_paper)", s.name),
                &s.velocity,
                &s.sqrt_paper(),
                Style::Dashed,
            )
        });
    }
    let mut panels = vec![Panel {
        title: "Dynamic e (solid) and quasi-static sqrt(e_paper) (dashed)".into(),
        x_label: "impact speed v_in [m/s]".into(),
        y_label: "COR [-]".into(),
        series: overview,
        log_x: log,
        log_y: false,
        markers: thresholds.iter().map(|v| (*v, String::new())).collect(),
    }];
    for s in all {
        let depth: Vec<f64> = s.h_min.iter().map(|h| -h).collect();
        panels.push(Panel {
            title: format!("{}: against the first approach", s.name),
            x_label: "-h_min = -d_min / sigma [-]".into(),
            y_label: "COR [-]".into(),
            series: cor_series(s, &depth),
            log_x: true,
            log_y: false,
            markers: vec![],
        });
    }
    render_svg(&panels, 3)
}

/// The four panels of the paper's Figs. 3-6 (W_d*, W_l*, W_r*, e_paper against h).
pub fn curves_figure(curves: &[(String, Vec<Works>)]) -> Result<String> {
    type Pick = fn(&Works) -> f64;
    let panel = |title: &str, y_label: &str, pick: Pick| Panel {
        title: title.into(),
        x_label: "mean separation h = d / sigma [-]".into(),
        y_label: y_label.into(),
        series: curves
            .iter()
            .map(|(name, w)| Series {
                label: name.clone(),
                points: w.iter().map(|w| (w.h, pick(w))).collect(),
                style: Style::Line,
                colour: None,
            })
            .collect(),
        log_x: false,
        log_y: false,
        markers: vec![],
    };
    let panels = [
        panel(
            "Fig. 3: deformation work W_d*",
            "W_d* = W_d / (A_n K sigma) [-]",
            |w| w.wd,
        ),
        panel(
            "Fig. 4: loss of work W_l*",
            "W_l* = W_l / (A_n K sigma) [-]",
            |w| w.wl,
        ),
        panel(
            "Fig. 5: restoration work W_r*",
            "W_r* = W_r / (A_n K sigma) [-]",
            |w| w.wr,
        ),
        panel(
            "Fig. 6: coefficient of restitution e_paper",
            "e_paper = W_r*/W_d* [-]",
            |w| w.e,
        ),
    ];
    render_svg(&panels, 2)
}

/// One of the paper's qualitative claims, checked on reproduced curves.
#[derive(Debug, Clone, PartialEq)]
pub struct Claim {
    pub claim: &'static str,
    pub holds: bool,
    pub detail: String,
}

/// Checks the claims of MODEL.md section 6 on curves sampled on an ascending h grid.
pub fn claims(curves: &[(String, Vec<Works>)]) -> Vec<Claim> {
    let mut out = Vec::new();
    let all = |f: &dyn Fn(&[Works]) -> bool| curves.iter().all(|(_, w)| f(w));
    let argmin = |w: &[Works], pick: fn(&Works) -> f64| -> Works {
        *w.iter()
            .min_by(|a, b| pick(a).total_cmp(&pick(b)))
            .expect("non-empty curve")
    };
    let argmax = |w: &[Works], pick: fn(&Works) -> f64| -> Works {
        *w.iter()
            .max_by(|a, b| pick(a).total_cmp(&pick(b)))
            .expect("non-empty curve")
    };
    let below: fn(&[Works]) -> Vec<Works> = |w| w.iter().copied().filter(|x| x.h <= 0.0).collect();
    out.push(Claim {
        claim: "W_d grows as h falls below 0",
        holds: all(&|w| below(w).windows(2).all(|p| p[1].wd < p[0].wd)),
        detail: "W_d* decreases monotonically with h on h <= 0 for every surface".into(),
    });
    let spread = |w: &[Works]| {
        let above: Vec<f64> = w.iter().filter(|x| x.h >= 0.5).map(|x| x.wd).collect();
        let (lo, hi) = above
            .iter()
            .fold((f64::MAX, 0.0_f64), |(a, b), &x| (a.min(x), b.max(x)));
        hi / lo
    };
    let worst = curves.iter().map(|(_, w)| spread(w)).fold(1.0, f64::max);
    out.push(Claim {
        claim: "W_d levels off above h = 0",
        holds: worst < 1.2,
        detail: format!("over h >= 0.5, max/min of W_d* is at most {worst:.3} (a shallow dip near h = 1, a broad maximum near h = 2.3)"),
    });
    out.push(Claim {
        claim: "W_l grows as h falls",
        holds: all(&|w| w.windows(2).all(|p| p[1].wl < p[0].wl)),
        detail: "W_l* = 2 pi A0 B0 I_1(h) is strictly decreasing in h".into(),
    });
    let wr_max: Vec<String> = curves
        .iter()
        .map(|(n, w)| {
            format!(
                "{n} {:.2}",
                argmax(
                    &w.iter().copied().filter(|x| x.h >= 0.0).collect::<Vec<_>>(),
                    |x| x.wr
                )
                .h
            )
        })
        .collect();
    let wr_min: Vec<String> = curves
        .iter()
        .map(|(n, w)| format!("{n} {:.2}", argmin(w, |x| x.wr).h))
        .collect();
    out.push(Claim {
        claim: "W_r has its maximum at h = 0.5",
        holds: curves.iter().all(|(_, w)| {
            let m = argmax(
                &w.iter().copied().filter(|x| x.h >= 0.0).collect::<Vec<_>>(),
                |x| x.wr,
            );
            (m.h - 0.5).abs() <= 0.25
        }),
        detail: format!(
            "the maximum of W_r* over h >= 0 is at h = {}",
            wr_max.join(", ")
        ),
    });
    out.push(Claim {
        claim: "W_r falls to almost zero near h = -1",
        holds: curves.iter().all(|(_, w)| {
            let m = argmin(w, |x| x.wr);
            (m.h + 1.0).abs() <= 0.5 && m.wr < 0.1 * argmax(w, |x| x.wr).wr
        }),
        detail: format!(
            "W_r* has a minimum (not a zero) at h = {}, and rises again below it",
            wr_min.join(", ")
        ),
    });
    let e_min: Vec<String> = curves
        .iter()
        .map(|(n, w)| {
            let m = argmin(w, |x| x.e);
            format!("{n} {:.3} at h = {:.2}", m.e, m.h)
        })
        .collect();
    out.push(Claim {
        claim: "e falls from 1 toward almost 0 as h falls to about -1",
        holds: curves.iter().all(|(_, w)| {
            let m = argmin(w, |x| x.e);
            (m.h + 1.0).abs() <= 0.5 && m.e < 0.05
        }),
        detail: format!(
            "minimum of e_paper: {}; e rises again for lower h",
            e_min.join("; ")
        ),
    });
    out
}
