//! The paper's quasi-static work integrals and its coefficient of restitution
//! (its Figs. 3 to 6), kept with the paper's own bookkeeping (docs/MODEL.md section 5).
//!
//! All in units of A_n K sigma; Delta = compression / sigma, weight phi(h + Delta):
//! ```text
//! W_d1*(h) = integral_0^inf [0.4 A0 R0^-1/2 Delta^2.5 + (8/3) pi A0 B0 Gam(Delta)] phi(h + Delta) dDelta
//!          = 0.4 A0 R0^-1/2 I_2.5(h) + (8/3) pi A0 B0 integral_0^inf Gam(u) phi(h + u) du
//! W_d2*(h) = -(8/3) pi A0 B0 integral_-inf^0 g(-Delta) Delta phi(h + Delta) dDelta
//!          = (8/3) pi A0 B0 integral_0^inf u g(u) phi(h - u) du          (force times gap, as printed)
//! W_d* = W_d1* + W_d2*,   W_l* = 2 pi A0 B0 I_1(h),   W_r* = W_d* - W_l*
//! e_paper(h) = W_r* / W_d*                                               (an energy ratio)
//! ```
//! The paper adds the adhesion energy to the strain energy in W_d1; the
//! dynamics (`force`) subtracts it. Both are kept: this module is the paper's.
//!
//! An impact needs e_paper at one h (its h_min). [`PaperTable`] interpolates
//! e_paper(h) by Chebyshev pieces on [`PAPER_LAYOUT`] (the force tables' pieces,
//! width 0.5 and degree 13, continued down to h = -440), each piece built from
//! the quadrature of [`works`] at its 14 nodes the first time an impact lands
//! in it. e_paper is analytic in h (I_n and both moments are Gaussian
//! convolutions) and of order 1 (0.03 to 1), so the pieces reach rounding:
//! within 1e-12 of the quadrature relative (tests/quasi_static.rs).

use super::coefficients::Coefficients;
use super::force::{Branch, Contact, Elastic, Law, law_of};
use super::gw::tables::TABLE_LAYOUT;
use super::gw::{self, phi};
use super::summit::{Adhesion, Asperity};
use super::surface::{Groups, Surface};
use crate::error::{Error, Param, Result};
use crate::numerics::chebyshev::{ChebyshevTable, Layout};
use crate::numerics::quadrature::{composite, gl20};
use std::f64::consts::PI;
use std::sync::Arc;

/// The paper's energies at one mean separation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Works {
    /// mean separation h = d / sigma
    pub h: f64,
    /// W_d1*: strain energy plus the paper's LJ term of the contacting summits
    pub wd1: f64,
    /// W_d2*: the LJ term of the free summits (force times gap)
    pub wd2: f64,
    /// W_d* = W_d1* + W_d2*
    pub wd: f64,
    /// W_l* = 2 pi A0 B0 I_1(h), the pull-off loss
    pub wl: f64,
    /// W_r* = W_d* - W_l*
    pub wr: f64,
    /// e_paper = W_r* / W_d* (an energy ratio)
    pub e: f64,
    /// W_p*: the plastic work of loading to h and unloading with
    /// elastic-plastic asperities ([`plastic_work`]); `None` for the paper's elastic law
    pub wp: Option<f64>,
}

/// integral_0^inf Gam(u) phi(h + u) du.
pub fn gam_moment(adh: &Adhesion, h: f64) -> f64 {
    window_integral(adh, (-h).max(0.0), |u| adh.gam(u) * phi(h + u))
}

/// integral_0^inf u g(u) phi(h - u) du.
pub fn gap_moment(adh: &Adhesion, h: f64) -> f64 {
    window_integral(adh, h.max(0.0), |u| u * adh.g(u) * phi(h - u))
}

/// Quadrature over the Gaussian window [max(0, peak - 10), peak + 10] around the
/// peak of the weight, graded towards the pole of g at u = -eps0.
fn window_integral(adh: &Adhesion, peak: f64, f: impl Fn(f64) -> f64) -> f64 {
    let eps0 = adh.eps0;
    composite(
        gl20(),
        (peak - 10.0).max(0.0),
        peak + 10.0,
        |u| (0.5 * (eps0 + u)).min(0.5),
        f,
    )
}

/// W_d1*, W_d2*, W_d*, W_l*, W_r* and e_paper at h.
pub fn works(g: &Groups, h: f64) -> Works {
    let adh = Adhesion { eps0: g.eps0 };
    let c = 8.0 / 3.0 * PI * g.a0 * g.b0;
    let strain = 0.4 * g.a0 / g.r0.sqrt() * gw::i_n(2.5, h);
    let (adh1, adh2) = if g.b0 > 0.0 {
        (c * gam_moment(&adh, h), c * gap_moment(&adh, h))
    } else {
        (0.0, 0.0)
    };
    let wd1 = strain + adh1;
    let wd2 = adh2;
    let wd = wd1 + wd2;
    let wl = 2.0 * PI * g.a0 * g.b0 * gw::i_n(1.0, h);
    let wr = wd - wl;
    Works {
        h,
        wd1,
        wd2,
        wd,
        wl,
        wr,
        e: wr / wd,
        wp: None,
    }
}

/// The upper end of the quasi-static plastic work integral \[sigma\]: past it the
/// flattened tips' shifted LJ attraction is all that differs (see [`plastic_work`]).
pub const PLASTIC_TOP: f64 = 40.0;

/// The GW force law of `surface` with `asperity` (its adhesion on when gamma > 0),
/// for [`plastic_work`]; Thornton's law is the single sphere's and is refused.
pub fn plastic_law(surface: &Surface, asperity: Asperity) -> Result<Arc<dyn Law>> {
    if asperity == Asperity::Thornton {
        return Err(Error::invalid(
            Param::Asperity,
            asperity,
            "is the single sphere's law; the curves are the GW ensemble's: use kogut-etsion",
        ));
    }
    let g = surface.groups();
    let elastic = Elastic::new(Contact::Gw, Coefficients::gw(g.a0, g.r0, g.b0, g.eps0));
    Ok(law_of(asperity, None, surface, Arc::new(elastic)))
}

/// W_p*(h) in units of A_n K sigma: the plastic work of a quasi-static load to
/// mean separation h and back (the first bounce's plastic work of docs/MODEL.md
/// section 11 with h_min = h, from h to [`PLASTIC_TOP`]):
/// integral_h^top [f(h', load; h') - f(h', load; h)] dh'. 0 for the elastic law.
pub fn plastic_work(law: &dyn Law, h: f64) -> f64 {
    if h >= PLASTIC_TOP {
        return 0.0;
    }
    law.work(h, PLASTIC_TOP, Branch::Load, None) - law.work(h, PLASTIC_TOP, Branch::Load, Some(h))
}

/// The pieces of [`PaperTable`]: those of [`TABLE_LAYOUT`] on [-40, 40], and as many
/// again of the same width below it down to h = -440 (h_min of a 10 m/s impact
/// is about -380 on the smooth HDI).
pub const PAPER_LAYOUT: Layout = Layout {
    lo: TABLE_LAYOUT.lo - 800.0 * (TABLE_LAYOUT.hi - TABLE_LAYOUT.lo) / TABLE_LAYOUT.pieces as f64,
    pieces: TABLE_LAYOUT.pieces + 800,
    ..TABLE_LAYOUT
};

/// e_paper(h) of one surface, from Chebyshev pieces built on first use (see the
/// module text); outside [`PAPER_LAYOUT`] from [`works`] directly.
pub struct PaperTable {
    groups: Groups,
    table: ChebyshevTable,
}

impl std::fmt::Debug for PaperTable {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.debug_struct("PaperTable")
            .field("groups", &self.groups)
            .finish()
    }
}

impl PaperTable {
    /// An empty table for the surface groups `groups` (nothing is computed yet:
    /// each piece is built from [`works`] at its nodes on first use).
    pub fn new(groups: Groups) -> PaperTable {
        let table = ChebyshevTable::new(PAPER_LAYOUT, move |i| {
            PAPER_LAYOUT
                .piece_nodes(i)
                .iter()
                .map(|&h| works(&groups, h).e)
                .collect()
        });
        PaperTable { groups, table }
    }

    /// e_paper at h (as `works(groups, h).e`, to rounding inside the grid).
    pub fn e(&self, h: f64) -> f64 {
        if !(PAPER_LAYOUT.lo..PAPER_LAYOUT.hi).contains(&h) {
            return works(&self.groups, h).e;
        }
        self.table.eval(h)
    }
}

/// The largest |h| a curve is computed at: far outside the Gaussian summit
/// heights, and a compression of 1000 sigma is already past any shallow-cap
/// asperity.
pub const MAX_H: f64 = 1000.0;

/// Checks that the mean separation `h` (named `param`) is within +-[`MAX_H`].
pub fn check_h(param: Param, h: f64) -> Result<f64> {
    crate::error::in_range(param, h, -MAX_H, MAX_H)
}

/// `points` mean separations from `h_min` to `h_max` (ascending).
pub fn separations(h_min: f64, h_max: f64, points: usize) -> Result<Vec<f64>> {
    for (param, v) in [(Param::HMin, h_min), (Param::HMax, h_max)] {
        if !v.is_finite() {
            return Err(Error::invalid(param, v, "must be a finite number"));
        }
    }
    if h_max <= h_min {
        return Err(Error::invalid(
            Param::HMax,
            h_max,
            &format!("must be > h-min = {h_min} (empty or inverted range)"),
        ));
    }
    if points < 2 {
        return Err(Error::invalid(Param::Points, points, "must be >= 2"));
    }
    if points > 1_000_000 {
        return Err(Error::invalid(Param::Points, points, "at most 1000000"));
    }
    let n = (points - 1) as f64;
    Ok((0..points)
        .map(|i| h_min + (h_max - h_min) * i as f64 / n)
        .collect())
}
