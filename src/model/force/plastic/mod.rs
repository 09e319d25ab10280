//! The force law with elastic-plastic asperities ([`crate::model::summit::plastic`]):
//! the force also depends on the deepest approach so far, h_m (docs/MODEL.md
//! section 11).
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
//! and nothing plastic is evaluated. Elsewhere C is read from the scene's
//! table ([`table`]), or computed by quadrature ([`correction`]) where the
//! table does not reach. Each stroke has a potential (the history changes only
//! at reversals): the exact engine marches it.

pub mod correction;
pub mod table;

pub use correction::YIELD_TAIL;

use super::elastic::Elastic;
use super::law::{Branch, Contact, ExactMethod, Law, LawScales};
use crate::model::summit::Adhesion;
use crate::model::summit::Plastic;
use crate::numerics::quadrature::{composite, gl20, graded};
use correction::tail_height;
use std::sync::Arc;
use table::CorrectionTable;

/// The elastic-plastic law of one scene: the elastic law, the yielding summit
/// and (GW) the table of the correction.
#[derive(Debug, Clone)]
pub struct PlasticLaw {
    elastic: Arc<Elastic>,
    summit: Plastic,
    /// GW only: the table of the correction C(h_m, u)
    correction: Option<Arc<CorrectionTable>>,
}

impl PlasticLaw {
    /// The law of `summit`s on top of the `elastic` law of the same scene.
    pub fn new(elastic: Arc<Elastic>, summit: Plastic) -> PlasticLaw {
        let correction =
            (elastic.contact == Contact::Gw).then(|| CorrectionTable::shared(summit, elastic.coef));
        PlasticLaw {
            elastic,
            summit,
            correction,
        }
    }

    /// The yielding summit.
    pub fn summit(&self) -> &Plastic {
        &self.summit
    }

    /// The table of the GW correction, if the law has one.
    pub(crate) fn correction_table(&self) -> Option<&CorrectionTable> {
        self.correction.as_deref()
    }

    /// The force on `branch` at `h` after the deepest approach `h_m`
    /// (`f64::INFINITY` before any contact).
    #[inline]
    pub fn force_at(&self, h: f64, branch: Branch, h_m: f64) -> f64 {
        let p = &self.summit;
        match self.elastic.contact {
            Contact::Sphere => self.sphere_force(p, h, branch, h_m),
            Contact::Gw => self.elastic.force(h, branch) + self.gw_correction(p, h, branch, h_m),
        }
    }

    /// Where the sphere's contact ends on unloading after the deepest approach
    /// `h_m`: h = -d_r (0 before any yield).
    pub fn contact_edge(&self, h_m: f64) -> f64 {
        if h_m < 0.0 {
            -self.summit.residual(-h_m)
        } else {
            0.0
        }
    }

    fn sphere_force(&self, p: &Plastic, h: f64, branch: Branch, h_m: f64) -> f64 {
        let (hertz, d_r) = p.force(-h, -h_m.min(h));
        let gap = h + d_r;
        let c = &self.elastic.coef;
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

    /// The GW correction C(h; h_m): from its table, or by direct quadrature
    /// where the table does not reach ([`table`]).
    fn gw_correction(&self, p: &Plastic, h: f64, branch: Branch, h_m: f64) -> f64 {
        let hm = h_m.min(h);
        if hm + p.d_y >= tail_height() {
            return 0.0;
        }
        let unload = branch == Branch::Unload;
        self.correction_table()
            .and_then(|t| t.eval(hm, h - hm, unload))
            .unwrap_or_else(|| correction::direct(p, &self.elastic.coef, h, hm, unload))
    }

    /// integral_a^b f(h, branch; h_m) dh (a <= b); `h_m` = `None` is the virgin
    /// curve (h_m = h at every h). GW: the elastic work plus that of the
    /// correction, exact on its table.
    pub fn work_at(&self, a: f64, b: f64, branch: Branch, h_m: Option<f64>) -> f64 {
        let p = &self.summit;
        match self.elastic.contact {
            Contact::Gw => {
                self.elastic.work(a, b, branch) + self.correction_work(p, a, b, branch, h_m)
            }
            Contact::Sphere => self.sphere_work(a, b, branch, h_m),
        }
    }

    /// The sphere's work integral_a^b f dh in closed form: [a, b] is cut at
    /// the deepest approach h_m; below it the virgin curve (d = -h), above it
    /// the stroke at d_m = -h_m, whose residual d_r is fixed, so
    /// ```text
    /// Hertz      c_h (W(-a') - W(-b'))      W = virgin_work or stroke_work
    /// adhesion   c_a (T(a' + d_r) - T(b' + d_r))     T = Adhesion::tail
    /// pull-off   c_p |[a', b'] below -d_r|           (unloading only)
    /// ```
    /// On the virgin curve past yield the adhesion's gap h + d_r(-h) moves
    /// with h and has no closed integral: there it is summed by quadrature
    /// ([`Self::virgin_adhesion`]).
    fn sphere_work(&self, a: f64, b: f64, branch: Branch, h_m: Option<f64>) -> f64 {
        let p = &self.summit;
        let c = &self.elastic.coef;
        let deepest = h_m.unwrap_or(f64::INFINITY);
        let m = deepest.clamp(a, b);
        let unload = branch == Branch::Unload;
        let below = |x: f64, y: f64, edge: f64| (y.min(edge) - x).max(0.0);
        // [a, m]: virgin
        let mut hertz = p.virgin_work(-a) - p.virgin_work(-m);
        let (mut adhesion, mut pull) = (0.0, 0.0);
        if let Some(k) = c.kernel {
            // [a, -d_y] past yield, where d_r > 0; above it d_r = 0, gap = h
            let onset = (-p.d_y).clamp(a, m);
            adhesion = self.virgin_adhesion(&k, a, onset) + k.tail(onset) - k.tail(m);
            pull = if unload { below(a, m, 0.0) } else { 0.0 };
        }
        // [m, b]: the stroke at d_m = -deepest
        if m < b {
            let d_m = -deepest;
            hertz += p.stroke_work(-m, d_m) - p.stroke_work(-b, d_m);
            if let Some(k) = c.kernel {
                let r = p.residual(d_m);
                adhesion += k.tail(m + r) - k.tail(b + r);
                if unload {
                    pull += below(m, b, -r);
                }
            }
        }
        c.hertz * hertz - c.adhesion * adhesion - c.pull_off * pull
    }

    /// integral_a^b g(|h + d_r(-h)|) dh on the virgin curve past yield
    /// (b <= -d_y): 20-point Gauss-Legendre panels between the law's kinks
    /// (where d_r is smooth), each no wider than eps0 + |gap|, the distance of
    /// g's pole (u = -eps0) from the gap there, so every panel converges at
    /// the same rate (about 1e-20 relative: rounding, not the rule, is the error).
    fn virgin_adhesion(&self, k: &Adhesion, a: f64, b: f64) -> f64 {
        if b <= a {
            return 0.0;
        }
        let p = &self.summit;
        let gap = |h: f64| (h + p.residual(-h)).abs();
        let mut cuts: Vec<f64> = p.kinks().iter().map(|w| -w * p.d_y).collect();
        cuts.extend([a, b]);
        cuts.retain(|&x| (a..=b).contains(&x));
        cuts.sort_by(f64::total_cmp);
        cuts.dedup();
        cuts.windows(2)
            .map(|w| composite(gl20(), w[0], w[1], |h| k.eps0 + gap(h), |h| k.g(gap(h))))
            .sum()
    }

    /// [`Self::correction_work`] where the table holds [a, b], `None` elsewhere.
    fn correction_work_on_table(
        &self,
        a: f64,
        b: f64,
        branch: Branch,
        h_m: Option<f64>,
    ) -> Option<f64> {
        let table = self.correction_table()?;
        let unload = branch == Branch::Unload;
        let split = h_m.map_or(b, |m| m.clamp(a, b));
        let virgin = table.virgin_integral(a, split, unload)?;
        let stroke = match h_m {
            Some(m) if split < b => table.stroke_integral(m, split - m, b - m, unload)?,
            _ => 0.0,
        };
        Some(virgin + stroke)
    }

    /// integral_a^b C(h; h_m) dh: along the virgin curve below h_m, one
    /// stroke at h_m above it; by quadrature where the table does not reach.
    fn correction_work(
        &self,
        p: &Plastic,
        a: f64,
        b: f64,
        branch: Branch,
        h_m: Option<f64>,
    ) -> f64 {
        let table = self.correction_table();
        let unload = branch == Branch::Unload;
        let split = h_m.map_or(b, |m| m.clamp(a, b));
        let c = |h: f64| self.gw_correction(p, h, branch, h_m.unwrap_or(h));
        let virgin = table
            .and_then(|t| t.virgin_integral(a, split, unload))
            .unwrap_or_else(|| graded(Vec::new(), a, split, c));
        let stroke = match h_m {
            Some(m) if split < b => table
                .and_then(|t| t.stroke_integral(m, split - m, b - m, unload))
                .unwrap_or_else(|| {
                    let breaks = table.map(|t| t.breaks(m)).unwrap_or_default();
                    graded(breaks.iter().map(|u| m + u).collect(), split, b, c)
                }),
            _ => 0.0,
        };
        virgin + stroke
    }
}

impl Law for PlasticLaw {
    fn contact(&self) -> Contact {
        self.elastic.contact
    }

    fn scales(&self) -> LawScales {
        self.elastic.scales()
    }

    #[inline]
    fn force(&self, h: f64, _v: f64, branch: Branch, deepest: f64) -> f64 {
        self.force_at(h, branch, deepest)
    }

    fn work(&self, a: f64, b: f64, branch: Branch, deepest: Option<f64>) -> f64 {
        self.work_at(a, b, branch, deepest)
    }

    /// GW: where the elastic tables and the correction's table hold the
    /// step. The sphere: in closed form (`sphere_work`), by quadrature
    /// for the adhesion on the virgin curve past yield.
    fn step_work(&self, a: f64, b: f64, branch: Branch, deepest: Option<f64>) -> Option<f64> {
        match self.elastic.contact {
            Contact::Sphere => Some(self.sphere_work(a, b, branch, deepest)),
            Contact::Gw => {
                let elastic = self.elastic.step_work(a, b, branch, None)?;
                Some(elastic + self.correction_work_on_table(a, b, branch, deepest)?)
            }
        }
    }

    /// The sphere's contact edge, h = -d_r after yield (the kink of Hertz,
    /// the jump of the pull-off hold).
    fn edge(&self, deepest: f64) -> Option<f64> {
        (self.elastic.contact == Contact::Sphere).then(|| self.contact_edge(deepest))
    }

    /// h = 0, the deepest approach itself; for the ensemble the breaks of the
    /// correction on a stroke (h_m + u_b: where a moving contact edge crosses
    /// a kink of the summit law, [`table`]); for the sphere its contact edge
    /// and the yield kinks w d_y of its summit law.
    fn kinks(&self, deepest: f64) -> Vec<f64> {
        let mut k = vec![0.0];
        if deepest.is_finite() {
            k.push(deepest);
            if let Some(t) = self.correction_table() {
                k.extend(t.breaks(deepest).iter().map(|u| deepest + u));
            }
        }
        if self.elastic.contact == Contact::Sphere {
            if deepest.is_finite() {
                k.push(self.contact_edge(deepest));
            }
            let p = &self.summit;
            k.extend(p.kinks().iter().map(|w| -w * p.d_y));
        }
        k
    }

    fn exact(&self) -> ExactMethod {
        ExactMethod::Strokes
    }

    fn yields(&self) -> bool {
        true
    }

    /// The ensemble's correction table ends at [`table::FLOOR`]: past it the
    /// force is summed directly, but the works would be quadratures of a
    /// function that changes on the scale 1 over thousands of sigma.
    fn reach(&self) -> f64 {
        match self.elastic.contact {
            Contact::Gw => table::FLOOR,
            Contact::Sphere => f64::NEG_INFINITY,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::gw::{i0_closed, phi};
    use crate::model::summit::Asperity;
    use crate::model::{Coefficients, Surface};
    use crate::numerics::quadrature::GaussLegendre;

    /// A rough surface (sigma = 5 nm, the rest as the smooth HDI of Table 1)
    /// whose summits yield at everyday speeds.
    fn rough() -> Surface {
        Surface {
            name: "rough".into(),
            sigma: 5e-9,
            ..crate::model::summit::plastic::tests::smooth()
        }
    }

    /// The 5 nm surface (eps0 = 0.08), one rougher still (sigma = 50 nm, eps0
    /// = 0.008: the LJ kernel is narrow against the panels) and one at 20 nm
    /// with a softer yield (Y = 1 GPa).
    fn rougher_surfaces() -> [Surface; 3] {
        let base = rough();
        [
            base.clone(),
            Surface {
                sigma: 5e-8,
                ..base.clone()
            },
            Surface {
                sigma: 2e-8,
                y: 1e9,
                ..base
            },
        ]
    }

    /// The GW law of `surface` with `asperity` (a yielding one), its adhesion
    /// on or off, with the coefficients a scene gives it.
    fn law_of(surface: &Surface, asperity: Asperity, adhesion: bool) -> PlasticLaw {
        let g = surface.groups();
        let b0 = if adhesion { g.b0 } else { 0.0 };
        let elastic = Elastic::new(Contact::Gw, Coefficients::gw(g.a0, g.r0, b0, g.eps0));
        PlasticLaw::new(Arc::new(elastic), Plastic::new(asperity, surface).unwrap())
    }

    fn law(asperity: Asperity) -> PlasticLaw {
        law_of(&rough(), asperity, true)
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
    fn brute(l: &PlasticLaw, h: f64, branch: Branch, h_m: f64, tol: f64) -> f64 {
        let p = l.summit();
        let c = l.elastic.coef;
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
        let surfaces = rougher_surfaces();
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
            let l = law_of(s, Asperity::KogutEtsion, true);
            let scale = l.elastic.coef.hertz.max(l.elastic.coef.adhesion);
            for (h, h_m) in points {
                for branch in [Branch::Load, Branch::Unload] {
                    let got = l.force_at(h, branch, h_m) - l.elastic.force(h, branch);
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

    /// The table against direct quadrature of the correction's definition,
    /// over the range impacts visit: h_m from -6 to where nothing yields and
    /// two deep rows (-15.3, -40.7), u from 0 to 30 on a grid offset from the
    /// pieces and beside each of the row's breaks; on the three surfaces of
    /// the test above and on softer (Y = 1e8 and 3e7 Pa) and rougher (sigma =
    /// 1 um) ones, each with and without adhesion. The table promises 1e-10 of
    /// the force scale; its interpolants converge like 5.8^-15 (every piece at
    /// least its width from a singularity, module `plastic_table`): checked to
    /// 1e-11.
    #[test]
    fn the_correction_table_matches_direct_quadrature() {
        let base = rough();
        let mut surfaces = rougher_surfaces().to_vec();
        surfaces.extend([
            crate::Surface {
                y: 1e8,
                ..base.clone()
            },
            crate::Surface {
                y: 3e7,
                ..base.clone()
            },
            crate::Surface {
                sigma: 1e-6,
                ..base
            },
        ]);
        let mut worst: f64 = 0.0;
        for s in &surfaces {
            for adhesion in [true, false] {
                let l = law_of(s, Asperity::KogutEtsion, adhesion);
                let p = *l.summit();
                let table = l.correction_table().unwrap();
                let scale = l.elastic.coef.hertz.max(l.elastic.coef.adhesion);
                let h_ms = (0..=35)
                    .map(|k| -6.0 + 0.4137 * k as f64)
                    .chain([-15.3, -40.7]);
                for h_m in h_ms {
                    if i0_closed(h_m + p.d_y) < YIELD_TAIL {
                        continue;
                    }
                    let mut us: Vec<f64> = (0..100).map(|k| 0.3 * k as f64 + 0.0137).collect();
                    for q in table.breaks(h_m) {
                        us.extend(
                            [q - 1e-3, q - 1e-7, q + 1e-7, q + 1e-3]
                                .iter()
                                .filter(|&&u| u >= 0.0),
                        );
                    }
                    for &u in &us {
                        for unload in [false, true] {
                            let got = table.eval(h_m, u, unload).expect("inside the table");
                            let want =
                                correction::direct(&p, &l.elastic.coef, h_m + u, h_m, unload);
                            let err = (got - want).abs() / scale;
                            worst = worst.max(err);
                            assert!(
                                err <= 1e-11,
                                "sigma {} Y {} adhesion {adhesion} h_m {h_m} u {u} unload {unload}: {got} vs {want}",
                                s.sigma,
                                s.y
                            );
                        }
                    }
                }
            }
        }
        eprintln!("worst |C_table - C_direct| / force scale = {worst:.2e}");
    }

    /// The table deep in contact, on the built-in surfaces (where the summits
    /// yield only past 99 sigma) and the 5 nm one, with and without adhesion:
    /// rows from the depth of a 5 m/s impact to the table's floor (h_min is
    /// -234, -906, -1083, -7501 and -22675 at 5.3, 27.1, 33.3, 300 and
    /// 1000 m/s on the smooth HDI), each over every u an outward stroke from
    /// it reaches (to the start gap, |h_m| + 40): a grid across the whole
    /// range, one 0.137 sigma fine where the tips' edges cross the row's
    /// summits (u near -h_m and near q(-h_m), where C changes on the scale 1)
    /// and beside every break. Before 2026-12-23 the rows ended at -1000 and
    /// the pieces past u = z_hi were as wide as their distance from 0: at
    /// h_m = -906 the unloading correction at u = 917 was 92 times the
    /// truth. Held to the 1e-11 of the test above, of the force scale or of
    /// |C| where that is larger (deep in contact C reaches 1e4 times the
    /// scale, and the direct sum's rounding is relative to it).
    #[test]
    fn the_correction_table_holds_deep_in_contact() {
        let mut surfaces: Vec<Surface> = crate::builtin_surfaces();
        surfaces.push(rough());
        let mut worst: f64 = 0.0;
        for s in &surfaces {
            for adhesion in [true, false] {
                let l = law_of(s, Asperity::KogutEtsion, adhesion);
                let p = *l.summit();
                let table = l.correction_table().unwrap();
                let scale = l.elastic.coef.hertz.max(l.elastic.coef.adhesion);
                for h_m in [-233.88, -906.38, -1083.16, -7500.56, -22675.12, -32767.4] {
                    let depth = -h_m;
                    let q = |z: f64| z - p.residual(z);
                    let mut us: Vec<f64> = (0..=300)
                        .map(|k| (depth + 40.0) * (k as f64 + 0.37) / 301.0)
                        .collect();
                    for centre in [depth, q(depth)] {
                        us.extend((0..=300).map(|k| centre - 20.0 + 0.137 * k as f64));
                    }
                    for b in table.breaks(h_m) {
                        us.extend([b - 1e-3, b - 1e-7, b + 1e-7, b + 1e-3]);
                    }
                    us.retain(|&u| u >= 0.0);
                    for &u in &us {
                        for unload in [false, true] {
                            let got = table.eval(h_m, u, unload).expect("inside the table");
                            let want =
                                correction::direct(&p, &l.elastic.coef, h_m + u, h_m, unload);
                            let err = (got - want).abs() / scale.max(want.abs());
                            worst = worst.max(err);
                            assert!(
                                err <= 1e-11,
                                "{} adhesion {adhesion} h_m {h_m} u {u} unload {unload}: {got} vs {want}",
                                s.name
                            );
                        }
                    }
                }
            }
        }
        eprintln!("deep rows: worst |C_table - C_direct| / force scale = {worst:.2e}");
    }

    /// The works read exactly from the table (virgin curve, one stroke)
    /// against Gauss-Legendre quadrature of the force itself, cut at the
    /// correction's breaks.
    #[test]
    fn the_works_on_the_table_match_quadrature_of_the_force() {
        let l = law(Asperity::KogutEtsion);
        let breaks = l.correction_table().unwrap().breaks(-2.7);
        let scale = l.elastic.coef.hertz.max(l.elastic.coef.adhesion);
        let (h_m, top) = (-2.7, 8.0);
        let mut worst: f64 = 0.0;
        for (a, b, branch, deepest) in [
            (h_m, top, Branch::Load, None),
            (h_m, top, Branch::Unload, Some(h_m)),
            (h_m, top, Branch::Load, Some(h_m)),
            (-4.0, 1.0, Branch::Unload, Some(h_m)),
        ] {
            let f = |h: f64| l.force_at(h, branch, deepest.unwrap_or(h));
            let cuts = breaks.iter().map(|u| h_m + u).chain([0.0, h_m]).collect();
            let want = graded(cuts, a, b, f);
            let got = l.work_at(a, b, branch, deepest);
            worst = worst.max((got - want).abs() / (scale * (b - a)));
            assert!(
                (got - want).abs() <= 1e-11 * scale * (b - a),
                "{a} {b} {branch}: {got} vs {want}"
            );
        }
        eprintln!("worst |W_table - W_quadrature| / (force scale x range) = {worst:.2e}");
    }

    /// The history: deeper than h_m the force is the virgin curve's, that is
    /// the correction of summits whose deepest interference is the present
    /// one, from its definition by adaptive quadrature ([`brute`] with h_m =
    /// h); and it is continuous where a reload meets it (h = h_m).
    #[test]
    fn the_history_picks_the_curve() {
        let l = law(Asperity::KogutEtsion);
        let scale = l.elastic.coef.hertz.max(l.elastic.coef.adhesion);
        let h_m = -4.0;
        for h in [-4.5, -6.0] {
            for branch in [Branch::Load, Branch::Unload] {
                let got = l.force_at(h, branch, h_m) - l.elastic.force(h, branch);
                let want = brute(&l, h, branch, h, 1e-13 * scale);
                assert!(
                    (got - want).abs() <= 1e-11 * scale,
                    "h {h} {branch}: {got} vs the virgin curve's {want}"
                );
            }
        }
        let at = l.force_at(h_m, Branch::Load, h_m);
        let below = l.force_at(h_m - 1e-9, Branch::Load, h_m);
        let above = l.force_at(h_m + 1e-9, Branch::Load, h_m);
        assert!((below - at).abs() < 1e-6 * at && (above - at).abs() < 1e-6 * at);
    }

    /// The sphere's closed-form step work against adaptive quadrature of its
    /// force, cut at the law's kinks, for both laws with and without
    /// adhesion, on the virgin curve (past yield with adhesion: the
    /// quadrature of `virgin_adhesion`), on strokes and across the deepest
    /// approach.
    #[test]
    fn the_spheres_step_work_is_the_integral_of_its_force() {
        let s = Surface {
            sigma: 0.246e-9,
            ..rough()
        };
        let mut worst: f64 = 0.0;
        for asperity in [Asperity::KogutEtsion, Asperity::Thornton] {
            for adhesion in [true, false] {
                let fs = s.k * s.r.sqrt() * s.sigma.powf(1.5);
                let gamma = if adhesion { s.gamma } else { 0.0 };
                let coef = Coefficients {
                    hertz: 1.0,
                    adhesion: 8.0 / 3.0 * std::f64::consts::PI * s.r * gamma / fs,
                    pull_off: 2.0 * std::f64::consts::PI * s.r * gamma / fs,
                    kernel: adhesion.then_some(crate::model::summit::Adhesion {
                        eps0: s.eps / s.sigma,
                    }),
                    meniscus: None,
                };
                let l = PlasticLaw::new(
                    Arc::new(Elastic::new(Contact::Sphere, coef)),
                    Plastic::new(asperity, &s).unwrap(),
                );
                let d_y = l.summit().d_y;
                // the force scale: Hertz at the deepest interference tried
                let scale = (150.0 * d_y).powf(1.5);
                for (a, b, deepest) in [
                    (-0.5 * d_y, 3.0, None),
                    (-3.0 * d_y, 3.0, None),
                    (-150.0 * d_y, -20.0 * d_y, None),
                    (-1.5 * d_y, -0.5 * d_y, None),
                    (-1.0001 * d_y, -0.9999 * d_y, None),
                    (-1000.0 * d_y, 3.0, None),
                    (-8.0 * d_y, 2.0, Some(-8.0 * d_y)),
                    (-120.0 * d_y, -7.0 * d_y, Some(-120.0 * d_y)),
                    (-0.7 * d_y, 1.0, Some(-0.7 * d_y)),
                    (-9.0 * d_y, 2.0, Some(-5.0 * d_y)),
                    (-0.9 * d_y, 1.0, Some(-0.5 * d_y)),
                    (-7.3 * d_y, -7.1 * d_y, Some(-7.4 * d_y)),
                    (-0.6 * d_y, 2.0, Some(-0.8 * d_y)),
                    (-30.0 * d_y, 1.0, Some(-200.0 * d_y)),
                ] {
                    for branch in [Branch::Load, Branch::Unload] {
                        let got = l.step_work(a, b, branch, deepest);
                        let f = |h: f64| l.force_at(h, branch, deepest.unwrap_or(h));
                        let mut cuts = l.kinks(deepest.unwrap_or(f64::INFINITY));
                        cuts.extend([a, b]);
                        if let Some(m) = deepest {
                            cuts.extend(l.kinks(m));
                        }
                        cuts.retain(|&x| (a..=b).contains(&x));
                        cuts.sort_by(f64::total_cmp);
                        cuts.dedup();
                        let integral = |f: &dyn Fn(f64) -> f64| -> f64 {
                            cuts.windows(2)
                                .map(|w| {
                                    adaptive(&f, w[0], w[1], 1e-15 * scale * (w[1] - w[0]), 30)
                                })
                                .sum()
                        };
                        let want = integral(&f);
                        // relative to integral |f|: the adhesion, small against
                        // the Hertz force deep in contact, is held to it as well
                        let size = integral(&|h| f(h).abs());
                        let got = got.unwrap();
                        let err = (got - want).abs() / size.max(f64::MIN_POSITIVE);
                        worst = worst.max(err);
                        // the closed forms are differences of antiderivatives:
                        // on the 2e-4 d_y step at the onset they cancel to
                        // ~4e-4 of their size, so rounding (1e-16) shows as
                        // up to 7e-13 there (1e-14 on the other steps)
                        assert!(
                            err <= 1e-12,
                            "{asperity} adhesion {adhesion} {a} {b} {branch} {deepest:?}: {got} vs {want}"
                        );
                    }
                }
            }
        }
        eprintln!("worst |W_closed - W_quadrature| / integral |f| = {worst:.2e}");
    }

    /// The adhesion's work on the virgin curve past yield (the one part of the
    /// sphere's step work by quadrature) against adaptive quadrature of its
    /// integrand, relative to its own size, for both laws and from steps
    /// just past the onset (|gap| ~ eps0 and below) to 1000 onsets deep.
    #[test]
    fn the_virgin_adhesion_matches_adaptive_quadrature() {
        for (sigma, eps) in [(0.246e-9, 4e-10), (5e-9, 4e-10), (5e-9, 4e-11)] {
            let s = Surface {
                sigma,
                eps,
                ..rough()
            };
            let k = Adhesion {
                eps0: s.eps / s.sigma,
            };
            for asperity in [Asperity::KogutEtsion, Asperity::Thornton] {
                let l = law_of(&s, asperity, true);
                let p = l.summit();
                let d_y = p.d_y;
                let f = |h: f64| k.g((h + p.residual(-h)).abs());
                for (a, b) in [
                    (-1.001, -1.0),
                    (-1.5, -1.0),
                    (-7.0, -5.0),
                    (-150.0, -1.0),
                    (-1000.0, -100.0),
                ] {
                    let (a, b) = (a * d_y, b * d_y);
                    let mut cuts = vec![a, b, -6.0 * d_y, -110.0 * d_y];
                    cuts.retain(|&x| (a..=b).contains(&x));
                    cuts.sort_by(f64::total_cmp);
                    let want: f64 = cuts
                        .windows(2)
                        .map(|w| adaptive(&f, w[0], w[1], 1e-17 * (w[1] - w[0]), 40))
                        .sum();
                    let got = l.virgin_adhesion(&k, a, b);
                    let err = (got - want).abs() / want;
                    assert!(
                        err <= 1e-13,
                        "{asperity} sigma {sigma} [{a}, {b}]: {got} vs {want}"
                    );
                }
            }
        }
    }

    /// Scenes with the same law and coefficients share one correction table
    /// (a map's points over mass or start gap); another yield strength or
    /// the adhesion switched off gets its own.
    #[test]
    fn scenes_with_the_same_law_share_their_correction_table() {
        let s = rough();
        let (a, b) = (
            law_of(&s, Asperity::KogutEtsion, true),
            law_of(&s, Asperity::KogutEtsion, true),
        );
        let ptr = |l: &PlasticLaw| l.correction.clone().unwrap();
        assert!(Arc::ptr_eq(&ptr(&a), &ptr(&b)));
        let softer = Surface {
            y: 2e9,
            ..s.clone()
        };
        let c = law_of(&softer, Asperity::KogutEtsion, true);
        assert!(!Arc::ptr_eq(&ptr(&a), &ptr(&c)));
        let dry = law_of(&s, Asperity::KogutEtsion, false);
        assert!(!Arc::ptr_eq(&ptr(&a), &ptr(&dry)));
    }
}
