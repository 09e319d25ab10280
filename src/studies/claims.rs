//! The paper's qualitative claims about its quasi-static curves (docs/MODEL.md
//! section 5), checked on the reproduced curves.

use crate::model::Works;

/// One of the paper's qualitative claims, checked on reproduced curves.
#[derive(Debug, Clone, PartialEq)]
pub struct Claim {
    /// the claim, in the paper's words
    pub claim: &'static str,
    /// whether every curve bears it out
    pub holds: bool,
    /// what the curves show
    pub detail: String,
}

/// Named curves W*(h) of several surfaces, each on an ascending h grid.
type Curves = [(String, Vec<Works>)];

fn argmin(w: &[Works], pick: fn(&Works) -> f64) -> Works {
    *w.iter()
        .min_by(|a, b| pick(a).total_cmp(&pick(b)))
        .expect("non-empty curve")
}

fn argmax(w: &[Works], pick: fn(&Works) -> f64) -> Works {
    *w.iter()
        .max_by(|a, b| pick(a).total_cmp(&pick(b)))
        .expect("non-empty curve")
}

/// The points at h >= 0.
fn above_zero(w: &[Works]) -> Vec<Works> {
    w.iter().copied().filter(|x| x.h >= 0.0).collect()
}

/// Checks the claims of the paper (docs/MODEL.md section 5) on curves sampled on an ascending h grid.
pub fn claims(curves: &Curves) -> Vec<Claim> {
    let mut out = deformation_and_loss(curves);
    out.extend(restoration(curves));
    out.push(restitution(curves));
    out
}

/// W_d grows below h = 0 and levels off above; W_l grows as h falls.
fn deformation_and_loss(curves: &Curves) -> Vec<Claim> {
    let all = |f: &dyn Fn(&[Works]) -> bool| curves.iter().all(|(_, w)| f(w));
    let below = |w: &[Works]| -> Vec<Works> { w.iter().copied().filter(|x| x.h <= 0.0).collect() };
    let spread = |w: &[Works]| {
        let above: Vec<f64> = w.iter().filter(|x| x.h >= 0.5).map(|x| x.wd).collect();
        let (lo, hi) = above
            .iter()
            .fold((f64::MAX, 0.0_f64), |(a, b), &x| (a.min(x), b.max(x)));
        hi / lo
    };
    let worst = curves.iter().map(|(_, w)| spread(w)).fold(1.0, f64::max);
    vec![
        Claim {
            claim: "W_d grows as h falls below 0",
            holds: all(&|w| below(w).windows(2).all(|p| p[1].wd < p[0].wd)),
            detail: "W_d* decreases monotonically with h on h <= 0 for every surface".into(),
        },
        Claim {
            claim: "W_d levels off above h = 0",
            holds: worst < 1.2,
            detail: format!(
                "over h >= 0.5, max/min of W_d* is at most {worst:.3} (a shallow dip near h = 1, a broad maximum near h = 2.3)"
            ),
        },
        Claim {
            claim: "W_l grows as h falls",
            holds: all(&|w| w.windows(2).all(|p| p[1].wl < p[0].wl)),
            detail: "W_l* = 2 pi A0 B0 I_1(h) is strictly decreasing in h".into(),
        },
    ]
}

/// W_r peaks at h = 0.5 and falls to almost zero near h = -1.
fn restoration(curves: &Curves) -> Vec<Claim> {
    let wr_max: Vec<String> = curves
        .iter()
        .map(|(n, w)| format!("{n} {:.2}", argmax(&above_zero(w), |x| x.wr).h))
        .collect();
    let wr_min: Vec<String> = curves
        .iter()
        .map(|(n, w)| format!("{n} {:.2}", argmin(w, |x| x.wr).h))
        .collect();
    vec![
        Claim {
            claim: "W_r has its maximum at h = 0.5",
            holds: curves.iter().all(|(_, w)| {
                let m = argmax(&above_zero(w), |x| x.wr);
                (m.h - 0.5).abs() <= 0.25
            }),
            detail: format!(
                "the maximum of W_r* over h >= 0 is at h = {}",
                wr_max.join(", ")
            ),
        },
        Claim {
            claim: "W_r falls to almost zero near h = -1",
            holds: curves.iter().all(|(_, w)| {
                let m = argmin(w, |x| x.wr);
                (m.h + 1.0).abs() <= 0.5 && m.wr < 0.1 * argmax(w, |x| x.wr).wr
            }),
            detail: format!(
                "W_r* has a minimum (not a zero) at h = {}, and rises again below it",
                wr_min.join(", ")
            ),
        },
    ]
}

/// e falls from 1 toward almost 0 as h falls to about -1.
fn restitution(curves: &Curves) -> Claim {
    let e_min: Vec<String> = curves
        .iter()
        .map(|(n, w)| {
            let m = argmin(w, |x| x.e);
            format!("{n} {:.3} at h = {:.2}", m.e, m.h)
        })
        .collect();
    Claim {
        claim: "e falls from 1 toward almost 0 as h falls to about -1",
        holds: curves.iter().all(|(_, w)| {
            let m = argmin(w, |x| x.e);
            (m.h + 1.0).abs() <= 0.5 && m.e < 0.05
        }),
        detail: format!(
            "minimum of e_paper: {}; e rises again for lower h",
            e_min.join("; ")
        ),
    }
}
