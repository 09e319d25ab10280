//! Elastic against viscoelastic summits (the main job's comparison): the
//! first scene of the table with viscoelastic summits, swept over [`SPEEDS`]
//! with its constant A and with A = 0, with and without adhesion, beside the
//! paper's quasi-static COR sqrt(e_paper).
//!
//! ```text
//! per case (A or 0, adhesion on or off): e(v), the viscous work at the first bounce
//! peak:  the largest e(v) with adhesion and A: e rises from v_c (adhesion), and
//!        falls at speed (viscous loss) -- a maximum no quasi-static curve has
//! quoted: e at 0.03, 0.1, 1, 5 m/s
//! ```

use super::monitor::Monitor;
use super::sweep::{sweep, velocities};
use crate::dynamics::{Impact, Outcome, Scene, SceneSpec, Terms, impact};
use crate::error::Result;
use crate::model::Surface;

/// The sweep: lowest and highest speed [m/s], points (geometric).
pub const SPEEDS: (f64, f64, usize) = (0.01, 10.0, 61);

/// The speeds quoted in the summary [m/s].
pub const QUOTED: [f64; 4] = [0.03, 0.1, 1.0, 5.0];

/// The peak's speed is located to this relative width (golden-section search).
const PEAK_REL_TOL: f64 = 1e-4;

/// One setting of A and adhesion: its scene, sweep and quoted impacts.
#[derive(Debug, Clone)]
pub struct Case {
    /// the scene (A or elastic summits, adhesion on or off)
    pub scene: Scene,
    /// one impact per speed of [`SPEEDS`]
    pub sweep: Vec<Impact>,
    /// impacts at [`QUOTED`]
    pub quoted: Vec<Impact>,
}

impl Case {
    /// "A = 1e-9 s, adhesion" style label.
    pub fn label(&self) -> String {
        let s = self.scene.spec();
        let a = match s.terms.viscoelastic {
            Some(a) => format!("A = {} s", crate::error::show(a)),
            None => "elastic (A = 0)".into(),
        };
        let adhesion = if s.adhesion {
            "adhesion"
        } else {
            "no adhesion"
        };
        format!("{a}, {adhesion}")
    }
}

/// The maximum of e(v) with adhesion and viscoelastic summits.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Peak {
    /// its speed [m/s]
    pub velocity: f64,
    /// e there
    pub e: f64,
}

/// The comparison.
#[derive(Debug, Clone)]
pub struct Comparison {
    /// the scene's name in the scenes table
    pub name: String,
    /// the dissipative constant A \[s\]
    pub a: f64,
    /// A with adhesion, A = 0 with adhesion, A without, A = 0 without
    pub cases: Vec<Case>,
    /// the maximum of e(v) of the first case (`None` if it sits at an end of the sweep)
    pub peak: Option<Peak>,
}

/// Runs the comparison on `surface` with the inputs `spec` (whose
/// viscoelastic constant is A), sweeping `speeds` (lowest, highest, points;
/// [`SPEEDS`] in the main job); `monitor` sees the sweeps.
pub fn compare(
    name: &str,
    surface: &Surface,
    spec: &SceneSpec,
    speeds: (f64, f64, usize),
    monitor: &dyn Monitor,
) -> Result<Comparison> {
    let a = spec.terms.viscoelastic.unwrap_or(0.0);
    let (lo, hi, n) = speeds;
    let vs = velocities(lo, hi, n, true)?;
    let mut cases = Vec::new();
    for adhesion in [true, false] {
        for viscoelastic in [Some(a), None] {
            let scene = Scene::new(
                surface,
                &SceneSpec {
                    adhesion,
                    terms: Terms {
                        viscoelastic,
                        ..spec.terms
                    },
                    ..spec.clone()
                },
            )?;
            let case = Case {
                scene,
                sweep: Vec::new(),
                quoted: Vec::new(),
            };
            monitor.begin(&format!("{name}: {}", case.label()), vs.len() as u64);
            let swept = sweep(&case.scene, &vs, monitor);
            monitor.end();
            let quoted = QUOTED
                .iter()
                .map(|&v| impact(&case.scene, v, None))
                .collect::<Result<Vec<_>>>()?;
            cases.push(Case {
                sweep: swept?,
                quoted,
                ..case
            });
        }
    }
    let peak = peak(&cases[0])?;
    Ok(Comparison {
        name: name.to_string(),
        a,
        cases,
        peak,
    })
}

/// The maximum of e(v) over the sweep of `case`, refined by golden-section
/// search in log v between the neighbours of the largest sampled e (`None`
/// when the largest is at an end of the sweep: no interior maximum).
fn peak(case: &Case) -> Result<Option<Peak>> {
    let s = &case.sweep;
    let best = (0..s.len())
        .filter(|&i| s[i].outcome == Outcome::Rebound)
        .max_by(|&i, &j| s[i].e.total_cmp(&s[j].e));
    let Some(i) = best.filter(|&i| i > 0 && i + 1 < s.len()) else {
        return Ok(None);
    };
    let e_at = |ln_v: f64| impact(&case.scene, ln_v.exp(), None).map(|r| r.e);
    let (mut a, mut b) = (s[i - 1].velocity.ln(), s[i + 1].velocity.ln());
    let g = (5f64.sqrt() - 1.0) / 2.0;
    let (mut x1, mut x2) = (b - g * (b - a), a + g * (b - a));
    let (mut f1, mut f2) = (e_at(x1)?, e_at(x2)?);
    while b - a > PEAK_REL_TOL {
        if f1 > f2 {
            (b, x2, f2) = (x2, x1, f1);
            x1 = b - g * (b - a);
            f1 = e_at(x1)?;
        } else {
            (a, x1, f1) = (x1, x2, f2);
            x2 = a + g * (b - a);
            f2 = e_at(x2)?;
        }
    }
    let v = (0.5 * (a + b)).exp();
    Ok(Some(Peak {
        velocity: v,
        e: impact(&case.scene, v, None)?.e,
    }))
}
