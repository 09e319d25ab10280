//! The force law with elastic-plastic asperities ([`super::plastic`]): the force
//! also depends on the deepest approach so far, h_m (docs/MODEL.md section 11).
//!
//! One asperity of height s (GW) or the sphere (s = 0) at mean separation h,
//! after the deepest separation h_m' = min(h_m, h) (h_m' = h: the virgin curve):
//! ```text
//! d = s - h,  d_m = s - h_m',  (P, d_r) = plastic.force(d, d_m)
//! Hertz  P                      adhesion  -g(|d - d_r|)  (LJ on the gap to the flattened tip)
//! pull-off (unloading only) while d > d_r
//! ```
//! Sphere: f = P - c_a g(|h + d_r|) - c_p [unload, h + d_r < 0], with d = -h.
//! GW: f(h; h_m) = f_elastic(h) + C(h; h_m), where the correction
//! ```text
//! C = integral_{s_y}^inf phi(s) [ c_h (P - (d)_+^1.5) - c_a (g(|d - d_r|) - g(|d|))
//!                                 - c_p ([d > d_r] - [d > 0]) ] ds,     s_y = h_m' + d_y
//! ```
//! runs only over the asperities that have yielded (d_m > d_y). Where their
//! weight I_0(s_y) is below [`YIELD_TAIL`] the elastic tables alone are used
//! and nothing plastic is evaluated. The integral is split where the
//! integrand is not smooth (s_y, the law's kinks [`Plastic::kinks`], s = h, and
//! the end of contact on unloading, d = d_r), and each half piece is mapped
//! by s = end + L t^2 towards its end, which takes the (d - d_r)^1.5 and
//! (d)^1.5 branch points out, then integrated with 20-point Gauss-Legendre.

use super::force::{Branch, Contact, ForceLaw};
use super::gw::{i0_closed, phi};
use super::plastic::Plastic;
use super::quadrature::{composite, gl8, gl20};

/// The weight of yielded asperities below which none is counted.
pub const YIELD_TAIL: f64 = 1e-17;

/// The highest summit height counted [sigma]: phi(10) = 8e-23.
const S_MAX: f64 = 10.0;

impl ForceLaw {
    /// The force on `branch` at `h` after the deepest approach `h_m`
    /// (`f64::INFINITY` before any contact). The elastic law ignores `h_m`.
    #[inline]
    pub fn force_at(&self, h: f64, branch: Branch, h_m: f64) -> f64 {
        match self.plastic() {
            None => self.force(h, branch),
            Some(p) => match self.contact {
                Contact::Sphere => self.sphere_force(p, h, branch, h_m),
                Contact::Gw => self.force(h, branch) + self.gw_correction(p, h, branch, h_m),
            },
        }
    }

    /// Where the sphere's contact ends on unloading after the deepest approach
    /// `h_m`: h = -d_r (0 for the elastic law).
    pub fn contact_edge(&self, h_m: f64) -> f64 {
        match self.plastic() {
            Some(p) if h_m < 0.0 => -p.residual(-h_m),
            _ => 0.0,
        }
    }

    fn sphere_force(&self, p: &Plastic, h: f64, branch: Branch, h_m: f64) -> f64 {
        let (hertz, d_r) = p.force(-h, -h_m.min(h));
        let gap = h + d_r;
        let c = &self.coef;
        let Some(k) = c.kernel else {
            return c.hertz * hertz;
        };
        let pull = if branch == Branch::Unload && gap < 0.0 {
            c.pull_off
        } else {
            0.0
        };
        c.hertz * hertz - c.adhesion * k.g(gap.abs()) - pull
    }

    /// The GW correction C(h; h_m) (module documentation).
    fn gw_correction(&self, p: &Plastic, h: f64, branch: Branch, h_m: f64) -> f64 {
        let hm = h_m.min(h);
        let s_y = (hm + p.d_y).max(-S_MAX);
        if s_y >= S_MAX || i0_closed(s_y) < YIELD_TAIL {
            return 0.0;
        }
        let c = self.coef;
        let fine = c.kernel.map_or(PANEL, |k| 8.0 * k.eps0);
        let unload = branch == Branch::Unload && c.kernel.is_some();
        let integrand = |s: f64| {
            let d = s - h;
            let (hertz, d_r) = p.force(d, s - hm);
            let mut v = c.hertz * (hertz - d.max(0.0).powf(1.5));
            if let Some(k) = c.kernel {
                v -= c.adhesion * (k.g((d - d_r).abs()) - k.g(d.abs()));
            }
            if unload {
                let held = |on: bool| if on { 1.0 } else { 0.0 };
                v -= c.pull_off * (held(d > d_r) - held(d > 0.0));
            }
            phi(s) * v
        };
        let mut cuts = vec![s_y, S_MAX, h];
        cuts.extend(p.kinks().iter().map(|w| hm + w * p.d_y));
        if let Some(s) = contact_end(p, h, hm, s_y) {
            cuts.push(s);
        }
        cuts.retain(|&x| (s_y..=S_MAX).contains(&x));
        cuts.sort_by(f64::total_cmp);
        cuts.dedup();
        cuts.windows(2)
            .map(|w| branch_free(w[0], w[1], fine, &integrand))
            .sum()
    }

    /// integral_a^b f(h, branch; h_m) dh (a <= b); `h_m` = `None` is the virgin
    /// curve (h_m = h at every h). The elastic law: [`ForceLaw::work`].
    pub fn work_at(&self, a: f64, b: f64, branch: Branch, h_m: Option<f64>) -> f64 {
        let Some(p) = self.plastic() else {
            return self.work(a, b, branch);
        };
        let f = |h: f64| self.force_at(h, branch, h_m.unwrap_or(h));
        let mut cuts = vec![a, b, 0.0];
        let deepest = h_m.unwrap_or(a);
        cuts.extend([deepest, deepest + p.d_y]);
        match self.contact {
            Contact::Sphere => {
                cuts.push(self.contact_edge(deepest));
                cuts.extend(p.kinks().iter().map(|w| -w * p.d_y));
            }
            Contact::Gw => {}
        }
        cuts.retain(|&x| (a..=b).contains(&x));
        cuts.sort_by(f64::total_cmp);
        cuts.dedup();
        cuts.windows(2)
            .map(|w| {
                let (x0, x1) = (w[0], w[1]);
                let mid = 0.5 * (x0 + x1);
                // panels graded towards both ends of the piece
                composite(gl8(), x0, mid, |u| 0.5 * (u - x0) + 1e-9, f)
                    + composite(gl8(), mid, x1, |u| 0.5 * (x1 - u).max(1e-9), f)
            })
            .sum()
    }
}

/// The summit height where unloading contact ends at h after h_m: the root
/// of q(s) = (s - h) - d_r(s - h_m) above `s_y` (q rises with s), if any.
fn contact_end(p: &Plastic, h: f64, hm: f64, s_y: f64) -> Option<f64> {
    let q = |s: f64| (s - h) - p.residual(s - hm);
    let (mut a, mut b) = (s_y, S_MAX);
    let (mut qa, mut qb) = (q(a), q(b));
    if qa >= 0.0 || qb <= 0.0 {
        return None;
    }
    // Illinois regula falsi: superlinear, keeps the bracket
    let mut side = 0;
    for _ in 0..100 {
        let s = (a * qb - b * qa) / (qb - qa);
        let qs = q(s);
        if qs == 0.0 || (b - a) <= 1e-15 * (1.0 + s.abs()) {
            return Some(s);
        }
        if qs < 0.0 {
            (a, qa) = (s, qs);
            if side == -1 {
                qb *= 0.5;
            }
            side = -1;
        } else {
            (b, qb) = (s, qs);
            if side == 1 {
                qa *= 0.5;
            }
            side = 1;
        }
    }
    Some(0.5 * (a + b))
}

/// Widest panel of the summit-height integrals [sigma]: phi changes by at
/// most e^-(s+1/2) across one, which 20 Gauss-Legendre points resolve.
const PANEL: f64 = 0.5;

/// integral_x0^x1 f, 20-point Gauss-Legendre on panels graded towards both
/// ends: the end panels `fine` wide (8 eps0: the LJ kernel changes on the
/// scale eps0 next to a cut; no grading while that exceeds [`PANEL`]) and
/// mapped by s = end +- L t^2 (removes a (s - end)^k branch point), then
/// doubling up to [`PANEL`]. Against adaptive quadrature: 1.8e-13 of the force
/// scale with the grading, 7.8e-12 without it (sigma = 50 nm, eps0 = 0.008).
fn branch_free(x0: f64, x1: f64, fine: f64, f: &impl Fn(f64) -> f64) -> f64 {
    if x1 <= x0 {
        return 0.0;
    }
    let half = 0.5 * (x1 - x0);
    let end = fine.clamp(1e-3, PANEL).min(half);
    let rule = gl20();
    let mut sum = 0.0;
    for (x, wt) in rule.nodes.iter().zip(&rule.weights) {
        // t on [0, 1] (weight wt / 2), s = end +- w t^2, ds = 2 w t dt
        let t = 0.5 * (x + 1.0);
        sum += end * t * wt * (f(x0 + end * t * t) + f(x1 - end * t * t));
    }
    // graded panels from each end inwards, meeting in the middle
    let (mut lo, mut hi, mut w) = (x0 + end, x1 - end, end);
    while hi - lo > 1e-15 * (1.0 + x1.abs()) {
        w = (2.0 * w).min(PANEL);
        if hi - lo <= 2.0 * w {
            sum += rule.panel(lo, hi, &mut |s| f(s));
            break;
        }
        sum += rule.panel(lo, lo + w, &mut |s| f(s)) + rule.panel(hi - w, hi, &mut |s| f(s));
        (lo, hi) = (lo + w, hi - w);
    }
    sum
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::input::parse_surfaces;
    use crate::model::Asperity;
    use crate::model::quadrature::GaussLegendre;
    use crate::{Scene, SceneSpec};

    /// A rough surface (sigma = 5 nm, the rest as the smooth HDI) whose
    /// summits yield at everyday speeds.
    fn rough() -> crate::Surface {
        let text = "name,eta,R,sigma,gamma,K,Y,eps,t\nrough,17.955e12,7.561e-6,5e-9,0.09,148.79e9,2.5e9,4e-10,8e-10\n";
        parse_surfaces("rough", text).unwrap().remove(0)
    }

    fn law_of(surface: &crate::Surface, asperity: Asperity) -> ForceLaw {
        let spec = SceneSpec {
            asperity,
            start_gap: 8.0 * surface.sigma,
            ..SceneSpec::default()
        };
        Scene::new(surface, &spec).unwrap().law().clone()
    }

    fn law(asperity: Asperity) -> ForceLaw {
        law_of(&rough(), asperity)
    }

    /// integral_a^b f by adaptive bisection: 10- against 20-point Gauss-Legendre
    /// on each interval, split until they agree to `tol` (finds the kinks and
    /// jumps by itself; independent of the breakpoints the law computes).
    fn adaptive(f: &impl Fn(f64) -> f64, a: f64, b: f64, tol: f64, depth: u32) -> f64 {
        let (g10, g20) = (GaussLegendre::new(10), GaussLegendre::new(20));
        let (lo, hi) = (
            g10.panel(a, b, &mut |x| f(x)),
            g20.panel(a, b, &mut |x| f(x)),
        );
        if (lo - hi).abs() <= tol || depth == 0 {
            return hi;
        }
        let m = 0.5 * (a + b);
        adaptive(f, a, m, 0.5 * tol, depth - 1) + adaptive(f, m, b, 0.5 * tol, depth - 1)
    }

    /// The correction from its definition, integrated adaptively over the
    /// yielded summits' heights.
    fn brute(l: &ForceLaw, h: f64, branch: Branch, h_m: f64, tol: f64) -> f64 {
        let p = l.plastic().unwrap();
        let c = l.coef;
        let k = c.kernel.unwrap();
        let hm = h_m.min(h);
        let f = |s: f64| {
            let d = s - h;
            if s - hm <= p.d_y {
                return 0.0;
            }
            let (hz, r) = p.force(d, s - hm);
            let mut v = c.hertz * (hz - d.max(0.0).powf(1.5))
                - c.adhesion * (k.g((d - r).abs()) - k.g(d.abs()));
            if branch == Branch::Unload {
                let on = |b: bool| if b { 1.0 } else { 0.0 };
                v -= c.pull_off * (on(d > r) - on(d > 0.0));
            }
            phi(s) * v
        };
        // An adaptive rule can step over a jump: split at the integrand's jumps,
        // which the definition puts at the yielded summits' lowest height s_y,
        // at the KE fits' w = 6 and 110, and (pull-off) where unloading contact
        // ends, d = d_r, found here by bisection; its kinks it finds itself.
        let s_y = (hm + p.d_y).max(-10.0);
        let mut cuts = vec![s_y, 10.0, hm + 6.0 * p.d_y, hm + 110.0 * p.d_y];
        let q = |s: f64| (s - h) - p.residual(s - hm);
        if q(s_y) < 0.0 && q(10.0) > 0.0 {
            let (mut a, mut b) = (s_y, 10.0);
            for _ in 0..200 {
                let m = 0.5 * (a + b);
                if q(m) < 0.0 { a = m } else { b = m }
            }
            cuts.push(b);
        }
        cuts.retain(|&x| (s_y..=10.0).contains(&x));
        cuts.sort_by(f64::total_cmp);
        cuts.windows(2)
            .map(|w| adaptive(&f, w[0], w[1], tol, 60))
            .sum()
    }

    /// The correction against adaptive quadrature, on the 5 nm surface
    /// (eps0 = 0.08) and on ones rougher still (eps0 down to 0.008, where the LJ
    /// kernel is narrow against the panels) and with a softer yield.
    #[test]
    fn the_gw_correction_matches_brute_force_quadrature() {
        let base = rough();
        let surfaces = [
            base.clone(),
            crate::Surface {
                sigma: 5e-8,
                ..base.clone()
            },
            crate::Surface {
                sigma: 2e-8,
                y: 1e9,
                ..base.clone()
            },
        ];
        let points = [
            (-2.7, -2.7),
            (-1.0, -2.7),
            (-2.0, -2.7),
            (0.5, -2.7),
            (3.0, -7.0),
            (-7.0, -7.0),
            (-5.5, -7.0),
            (-0.5, -0.5),
        ];
        let mut worst: f64 = 0.0;
        for s in &surfaces {
            let l = law_of(s, Asperity::KogutEtsion);
            let scale = l.coef.hertz.max(l.coef.adhesion);
            for (h, h_m) in points {
                for branch in [Branch::Load, Branch::Unload] {
                    let got = l.force_at(h, branch, h_m) - l.force(h, branch);
                    let want = brute(&l, h, branch, h_m, 1e-13 * scale);
                    worst = worst.max((got - want).abs() / scale);
                    assert!(
                        (got - want).abs() <= 1e-10 * scale,
                        "sigma {} h {h} h_m {h_m} {branch}: {got} vs {want}",
                        s.sigma
                    );
                }
            }
        }
        eprintln!("worst |C - C_brute| / force scale = {worst:.2e}");
    }

    /// The history: deeper than h_m the force is the virgin curve's, and it is
    /// continuous where a reload meets it (h = h_m). (That unloading lies below
    /// the virgin curve does not hold for KE just past yield: docs/MODEL.md
    /// section 11.)
    #[test]
    fn the_history_picks_the_curve() {
        let l = law(Asperity::KogutEtsion);
        let h_m = -4.0;
        for h in [-4.5, -6.0] {
            assert_eq!(
                l.force_at(h, Branch::Load, h_m),
                l.force_at(h, Branch::Load, h)
            );
        }
        let at = l.force_at(h_m, Branch::Load, h_m);
        let below = l.force_at(h_m - 1e-9, Branch::Load, h_m);
        let above = l.force_at(h_m + 1e-9, Branch::Load, h_m);
        assert!((below - at).abs() < 1e-6 * at && (above - at).abs() < 1e-6 * at);
    }
}
