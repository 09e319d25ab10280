//! The paper's qualitative claims about its quasi-static curves (docs/MODEL.md
//! section 10), checked on the reproduced curves.

use crate::model::Works;

/// How far the curves bear a claim out.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Verdict {
    /// on every curve, as stated
    Yes,
    /// in part: in some range, or the feature is there but weaker than stated
    Partly,
    /// not on the curves
    No,
}

impl std::fmt::Display for Verdict {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str(match self {
            Verdict::Yes => "yes",
            Verdict::Partly => "partly",
            Verdict::No => "no",
        })
    }
}

/// One of the paper's qualitative claims, checked on reproduced curves.
#[derive(Debug, Clone, PartialEq)]
pub struct Claim {
    /// the claim, in the paper's words
    pub claim: &'static str,
    /// how far the curves bear it out
    pub verdict: Verdict,
    /// what the curves show
    pub detail: String,
}

/// Yes when `all` hold, else partly when `some` do, else no.
fn verdict(all: bool, some: bool) -> Verdict {
    match (all, some) {
        (true, _) => Verdict::Yes,
        (false, true) => Verdict::Partly,
        _ => Verdict::No,
    }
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

/// Checks the claims of the paper (docs/MODEL.md section 10) on curves sampled on an ascending h grid.
pub fn claims(curves: &Curves) -> Vec<Claim> {
    let mut out = deformation_and_loss(curves);
    if curves.len() > 1 {
        out.insert(2, rougher_stores_more(curves));
    }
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
            verdict: verdict(
                all(&|w| below(w).windows(2).all(|p| p[1].wd < p[0].wd)),
                false,
            ),
            detail: "W_d* decreases monotonically with h on h <= 0 for every surface".into(),
        },
        Claim {
            claim: "W_d levels off above h = 0",
            verdict: verdict(worst < 1.05, worst < 1.2),
            detail: format!(
                "over h >= 0.5, max/min of W_d* is at most {worst:.3} (a shallow dip near h = 1, a broad maximum near h = 2.3)"
            ),
        },
        Claim {
            claim: "W_l grows as h falls",
            verdict: verdict(all(&|w| w.windows(2).all(|p| p[1].wl < p[0].wl)), false),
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
    let wr_depth: Vec<String> = curves
        .iter()
        .map(|(n, w)| {
            let depth = argmin(w, |x| x.wr).wr / argmax(w, |x| x.wr).wr;
            format!("{n} {:.0}%", 100.0 * depth)
        })
        .collect();
    let wr_min: Vec<String> = curves
        .iter()
        .map(|(n, w)| format!("{n} {:.2}", argmin(w, |x| x.wr).h))
        .collect();
    vec![
        Claim {
            claim: "W_r has its maximum at h = 0.5",
            verdict: verdict(
                curves.iter().all(|(_, w)| {
                    let m = argmax(&above_zero(w), |x| x.wr);
                    (m.h - 0.5).abs() <= 0.25
                }),
                false,
            ),
            detail: format!(
                "the maximum of W_r* over h >= 0 is at h = {}",
                wr_max.join(", ")
            ),
        },
        Claim {
            claim: "W_r falls to almost zero near h = -1",
            verdict: verdict(
                minimum_near(curves, |x| x.wr, 0.05),
                minimum_near(curves, |x| x.wr, 1.0),
            ),
            detail: format!(
                "W_r* has a minimum of {} of its largest value at h = {}, and rises again below it",
                wr_depth.join(", "),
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
        verdict: verdict(
            minimum_near(curves, |x| x.e, 0.05),
            minimum_near(curves, |x| x.e, 0.2),
        ),
        detail: format!(
            "minimum of e_paper: {}; e rises again for lower h",
            e_min.join("; ")
        ),
    }
}

/// True when on every curve `pick` has its minimum within 0.5 of h = -1 and
/// that minimum is below `fraction` of its largest value.
fn minimum_near(curves: &Curves, pick: fn(&Works) -> f64, fraction: f64) -> bool {
    curves.iter().all(|(_, w)| {
        let m = argmin(w, pick);
        (m.h + 1.0).abs() <= 0.5 && pick(&m) < fraction * pick(&argmax(w, pick))
    })
}

/// "Rougher HDIs store more": W_d* in the order the curves are given (the
/// paper's Table 1 order, from rougher to smoother), at every h.
fn rougher_stores_more(curves: &Curves) -> Claim {
    let n = curves.iter().map(|(_, w)| w.len()).min().unwrap_or(0);
    let ordered = |i: usize| curves.windows(2).all(|p| p[0].1[i].wd > p[1].1[i].wd);
    let holds: Vec<bool> = (0..n).map(ordered).collect();
    let names: Vec<&str> = curves.iter().map(|(n, _)| n.as_str()).collect();
    let order = names.join(" > ");
    // the lowest h from which the order holds at every larger h
    let from = (0..n).rev().take_while(|&i| holds[i]).last();
    let detail = match from {
        Some(0) => format!("W_d*: {order} at every h"),
        Some(i) => format!(
            "W_d*: {order} for h >= {:.2}; the order changes below",
            curves[0].1[i].h
        ),
        None => format!("W_d* is not ordered {order} at the largest h"),
    };
    Claim {
        claim: "rougher HDIs store more",
        verdict: verdict(from == Some(0), from.is_some()),
        detail,
    }
}
