//! The paper's law: Hertz summits with the generalized adhesion and the
//! pull-off hold, for the GW ensemble and the single sphere, in units of F_s
//! (force) and F_s sigma (energy): F_s = A_n K for the GW ensemble, K sqrt(R)
//! sigma^1.5 for the sphere (see `dynamics::scene`).
//!
//! Rough surface (GW ensemble, docs/MODEL.md section 3), positive = repulsive:
//! ```text
//! f_load(h)   = A0 R0^-1/2 I_1.5(h) - (8/3) pi A0 B0 G(h)
//! P(h)        = 2 pi A0 B0 I_0(h)                  (pull-off of all contacting asperities)
//! f_unload(h) = f_load(h) - P(h)
//! E_load(h)   = integral_h^inf f_load = A0 R0^-1/2 I_2.5(h)/2.5 - (8/3) pi A0 B0 Psi(h)
//! E_unload(h) = E_load(h) - 2 pi A0 B0 I_1(h)
//! ```
//! With the lubricant meniscus (docs/MODEL.md section 13, [`crate::model::meniscus`])
//! the unloading branch also holds with P_m(h) = coef I_0(h - t_m0), and E_unload
//! loses coef I_1(h - t_m0): the unload tables are built with it (they exist
//! then even without adhesion), so the force costs what it costs without it.
//! Smooth sphere of radius R (validation, docs/MODEL.md section 3), delta = -h sigma:
//! ```text
//! F_load = K sqrt(R) delta^1.5 - (8/3) pi R gamma g(|h|),   pull-off 2 pi R gamma while delta > 0
//! ```
//! and the meniscus's hold 2 pi R gamma_L (1 + cos theta) on unloading while h < t_m0.
//! Work done on the slider from a to b is E(a) - E(b).
//!
//! The GW force is read from Chebyshev tables on [-40, 40] and, deep in
//! contact, on [-1000, -40] (per surface, each piece built on first use,
//! [`crate::model::gw::tables`]); beyond them the asymptotic series of
//! [`crate::model::gw::integrals`] are evaluated directly. The potential is
//! [`super::Energy`]. The law has no history and no rate: the exact engine
//! uses its potentials.

use super::law::{Branch, Contact, ExactMethod, Law, LawScales};
use crate::model::coefficients::Coefficients;
use crate::model::gw::integrals as gw;
use crate::model::gw::tables::{self as gw_tables, LoadUnload};
use crate::model::summit::Adhesion;
use crate::numerics::chebyshev::ChebyshevTable;
use crate::numerics::quadrature::{composite, gl8};

/// The paper's law of one scene.
#[derive(Debug, Clone)]
pub struct Elastic {
    /// the geometry the law belongs to
    pub contact: Contact,
    /// its dimensionless coefficients
    pub coef: Coefficients,
    /// GW only: f_load and f_unload tables (f_unload absent without adhesion and meniscus).
    tables: Option<LoadUnload>,
    /// GW only: the same deep in contact ([`gw_tables::FAR_LAYOUT`]).
    far: Option<LoadUnload>,
}

impl Elastic {
    /// The law (for GW with its tables, whose pieces are built as they are used).
    pub fn new(contact: Contact, coef: Coefficients) -> Elastic {
        let tables = (contact == Contact::Gw).then(|| gw_tables::force(&coef));
        let far = (contact == Contact::Gw).then(|| gw_tables::force_far(&coef));
        Elastic {
            contact,
            coef,
            tables,
            far,
        }
    }

    /// f_load(h).
    #[inline]
    pub fn load(&self, h: f64) -> f64 {
        match &self.tables {
            Some((t, _)) if t.covers(h) => t.eval(h),
            _ => self.outside_tables(h, Branch::Load),
        }
    }

    /// f_unload(h) = f_load(h) - P(h).
    #[inline]
    pub fn unload(&self, h: f64) -> f64 {
        match &self.tables {
            Some((t, None)) if t.covers(h) => t.eval(h),
            Some((_, Some(t))) if t.covers(h) => t.eval(h),
            _ => self.outside_tables(h, Branch::Unload),
        }
    }

    /// The force beyond the main tables: from the far tables deep in
    /// contact, else from the closed forms.
    fn outside_tables(&self, h: f64, branch: Branch) -> f64 {
        match branch_table(&self.far, branch) {
            Some(t) if t.covers(h) => t.eval(h),
            _ => match branch {
                Branch::Load => self.load_direct(h),
                Branch::Unload => self.load_direct(h) - self.hold_direct(h),
            },
        }
    }

    /// The force on `branch`.
    #[inline]
    pub fn force(&self, h: f64, branch: Branch) -> f64 {
        match branch {
            Branch::Load => self.load(h),
            Branch::Unload => self.unload(h),
        }
    }

    /// df/dh on `branch`: the derivative of the main table's polynomial
    /// where it covers h (GW), else a central difference of
    /// [`Elastic::force`] over 1e-5 (the far tables and the closed forms,
    /// where f is analytic on the scale |h|).
    pub fn slope(&self, h: f64, branch: Branch) -> f64 {
        match branch_table(&self.tables, branch) {
            Some(t) if t.covers(h) => t.eval_with_derivative(h).1,
            _ => {
                let d = 1e-5 * h.abs().max(1.0);
                (self.force(h + d, branch) - self.force(h - d, branch)) / (2.0 * d)
            }
        }
    }

    /// integral_a^b f(h, branch) dh (a <= b): exact on the tables' polynomial
    /// pieces (main and far); below them (h < -1000) Gauss-Legendre (8
    /// points, panels graded as |h|/8); above them (`Elastic::tail_work`)
    /// the closed antiderivative; the closed antiderivative for the sphere.
    pub fn work(&self, a: f64, b: f64, branch: Branch) -> f64 {
        let (Some(table), Some(far)) = (
            branch_table(&self.tables, branch),
            branch_table(&self.far, branch),
        ) else {
            let e = |h| match branch {
                Branch::Load => self.energy_load_direct(h),
                Branch::Unload => self.energy_load_direct(h) - self.hold_work_direct(h),
            };
            return e(a) - e(b);
        };
        let exact = |t: &ChebyshevTable| {
            let (lo, hi) = t.range();
            t.integral(a.max(lo), b.min(hi))
        };
        let (lo, hi) = (far.range().0, table.range().1);
        let outside = |x: f64, y: f64| {
            if y <= x {
                return 0.0;
            }
            composite(
                gl8(),
                x,
                y,
                |h| (h.abs() / 8.0).max(0.5),
                |h| self.force(h, branch),
            )
        };
        let tail = |x: f64| {
            if b <= x {
                0.0
            } else if x >= gw::ASYMPTOTIC_H {
                self.tail_work(x, b, branch)
            } else {
                outside(x, b)
            }
        };
        outside(a, b.min(lo)) + exact(far) + exact(table) + tail(a.max(hi))
    }

    /// GW: integral_a^b f(h, branch) dh for [`gw::ASYMPTOTIC_H`] <= a <= b,
    /// where I_n, G and Psi are their series: E(a) - E(b) with
    /// ```text
    /// E_load(a) - E_load(b) = hertz (I_2.5(a) - I_2.5(b)) / 2.5 - adhesion (Psi(a) - Psi(b))
    /// E_unload = E_load - pull_off I_1(h) - integral_h^inf P_m
    /// ```
    /// (d/dh I_(n+1) = -(n + 1) I_n: integral_h^inf I_1.5 = I_2.5 / 2.5, and
    /// integral_h^inf I_0 = I_1). I_2.5 and I_1 are 0 here (phi underflows,
    /// [`gw::i_n`]); Psi(a) - Psi(b) is [`gw::psi_drop`], a few ulp of itself
    /// for any b - a. The meniscus's hold coef I_0(h - t_m0), where it is
    /// felt at all (I_0(a - t_m0) > 0), keeps the quadrature: its closed
    /// form coef (I_1(a - t_m0) - I_1(b - t_m0)) cancels, in I_1 itself
    /// ([`gw::i1_closed`]) and between the two ends when b - a is small.
    fn tail_work(&self, a: f64, b: f64, branch: Branch) -> f64 {
        let c = &self.coef;
        let hertz = c.hertz * (gw::i_n(2.5, a) - gw::i_n(2.5, b)) / 2.5;
        let adhesion = c
            .kernel
            .map_or(0.0, |adh| c.adhesion * gw::psi_drop(&adh, a, b));
        let load = hertz - adhesion;
        match branch {
            Branch::Load => load,
            Branch::Unload => {
                let pull_off = self.pull_off_work_direct(a) - self.pull_off_work_direct(b);
                load - pull_off - self.meniscus_tail_work(a, b)
            }
        }
    }

    /// integral_a^b P_m above the tables: 0 where I_0(a - t_m0) has
    /// underflowed (P_m decreases), else Gauss-Legendre as for the force
    /// (8 points, panels |h|/8).
    fn meniscus_tail_work(&self, a: f64, b: f64) -> f64 {
        match self.coef.meniscus {
            Some(m) if gw::i0_closed(a - m.reach) > 0.0 => composite(
                gl8(),
                a,
                b,
                |h| (h.abs() / 8.0).max(0.5),
                |h| self.meniscus_direct(h),
            ),
            _ => 0.0,
        }
    }

    /// f_load from its definition (quadrature or series for GW; closed form for the sphere).
    pub fn load_direct(&self, h: f64) -> f64 {
        let c = &self.coef;
        let adhesion =
            |big: fn(&Adhesion, f64) -> f64| c.kernel.map_or(0.0, |adh| c.adhesion * big(&adh, h));
        match self.contact {
            Contact::Gw => c.hertz * gw::i_n(1.5, h) - adhesion(gw::big_g),
            Contact::Sphere => c.hertz * (-h).max(0.0).powf(1.5) - adhesion(|a, h| a.g(h.abs())),
        }
    }

    /// P(h) from its definition.
    pub fn pull_off_direct(&self, h: f64) -> f64 {
        if self.coef.kernel.is_none() {
            return 0.0;
        }
        match self.contact {
            Contact::Gw => self.coef.pull_off * gw::i0_closed(h),
            Contact::Sphere if h < 0.0 => self.coef.pull_off,
            Contact::Sphere => 0.0,
        }
    }

    /// The meniscus's hold P_m(h) on unloading (0 without the meniscus):
    /// coef I_0(h - t_m0) over the GW ensemble, coef while h < t_m0 on the sphere.
    #[inline]
    pub fn meniscus_direct(&self, h: f64) -> f64 {
        let Some(m) = self.coef.meniscus else {
            return 0.0;
        };
        match self.contact {
            Contact::Gw => m.coef * gw::i0_closed(h - m.reach),
            Contact::Sphere if h < m.reach => m.coef,
            Contact::Sphere => 0.0,
        }
    }

    /// integral_h^inf P_m: coef I_1(h - t_m0) (GW) or coef max(0, t_m0 - h)
    /// (sphere); 0 without the meniscus. The meniscus work of a bounce from
    /// h_min out to h0 is its value at h_min less its value at h0.
    pub fn meniscus_work_direct(&self, h: f64) -> f64 {
        let Some(m) = self.coef.meniscus else {
            return 0.0;
        };
        match self.contact {
            Contact::Gw => m.coef * gw::i1_closed(h - m.reach),
            Contact::Sphere => m.coef * (m.reach - h).max(0.0),
        }
    }

    /// Everything that holds on unloading: P(h) + P_m(h) (the meniscus's term
    /// is added only when present, so without it this is P(h) bit for bit).
    pub fn hold_direct(&self, h: f64) -> f64 {
        let p = self.pull_off_direct(h);
        if self.coef.meniscus.is_some() {
            p + self.meniscus_direct(h)
        } else {
            p
        }
    }

    /// integral_h^inf of [`Elastic::hold_direct`].
    pub fn hold_work_direct(&self, h: f64) -> f64 {
        let w = self.pull_off_work_direct(h);
        if self.coef.meniscus.is_some() {
            w + self.meniscus_work_direct(h)
        } else {
            w
        }
    }

    /// The largest hold the meniscus can put on the slider (0 without it).
    fn meniscus_bound(&self) -> f64 {
        self.coef.meniscus.map_or(0.0, |m| m.coef)
    }

    /// E_load(h) = integral_h^inf f_load, from its closed form (quadrature for GW).
    pub fn energy_load_direct(&self, h: f64) -> f64 {
        let c = &self.coef;
        match self.contact {
            Contact::Gw => {
                c.hertz * gw::i_n(2.5, h) / 2.5
                    - c.kernel.map_or(0.0, |a| c.adhesion * gw::psi(&a, h))
            }
            Contact::Sphere => {
                c.hertz * (-h).max(0.0).powf(2.5) / 2.5
                    - c.kernel.map_or(0.0, |a| c.adhesion * a.tail(h))
            }
        }
    }

    /// integral_h^inf P = 2 pi A0 B0 I_1(h) (GW) or pull-off * max(0, -h) (sphere).
    pub fn pull_off_work_direct(&self, h: f64) -> f64 {
        if self.coef.kernel.is_none() {
            return 0.0;
        }
        match self.contact {
            Contact::Gw => self.coef.pull_off * gw::i_n(1.0, h),
            Contact::Sphere => self.coef.pull_off * (-h).max(0.0),
        }
    }

    /// A depth below which the force beats a constant force p towards the disk
    /// on both branches:
    /// f(h) - p > 0 for every h <= the returned edge (< 0). For h < 0,
    /// I_1.5(h) >= (-h)^1.5 (Jensen: x -> max(x, 0)^1.5 is convex and
    /// E[s - h] = -h; the sphere's Hertz term is (-h)^1.5 itself), 0 <= g <= 3/4
    /// (g = x^2 - x^8/4 with x in (0, 1]) so 0 <= G <= 3/4, and the pull-off
    /// is at most `pull_off` (I_0 <= 1), the meniscus's at most its coefficient.
    /// Hence, with f_load >= f_unload,
    /// ```text
    /// f(h) - p >= hertz (-h)^1.5 - B,   B = (3/4) adhesion + pull_off + meniscus + p,
    /// ```
    /// positive for -h > (B / hertz)^(2/3) (1e-9 beyond it covers the bound's rounding).
    pub fn repulsive_below(&self, p: f64) -> f64 {
        let c = &self.coef;
        let adhesive = c.kernel.map_or(0.0, |_| 0.75 * c.adhesion + c.pull_off);
        let b = (adhesive + self.meniscus_bound() + p).max(0.0);
        -(b / c.hertz).powf(2.0 / 3.0) * (1.0 + 1e-9) - f64::MIN_POSITIVE
    }

    /// A bound on |f(h) - p| for every h >= `lo`, on both branches: the
    /// Hertz term is largest at `lo` (I_1.5 falls with h; for GW
    /// I_1.5(lo) = E[(s - lo)_+^1.5] <= E[(s - lo)^2]^(3/4) = (1 + lo^2)^(3/4),
    /// Lyapunov's inequality; the sphere's is max(-lo, 0)^1.5 itself), and what
    /// pulls is at most (3/4) adhesion + pull_off (+ the meniscus's hold), as in
    /// [`Elastic::repulsive_below`]; 1e-9 of it covers its own rounding.
    pub fn force_bound(&self, lo: f64, p: f64) -> f64 {
        let c = &self.coef;
        let hertz = match self.contact {
            Contact::Gw => (1.0 + lo * lo).powf(0.75),
            Contact::Sphere => (-lo).max(0.0).powf(1.5),
        };
        let pulls = c.kernel.map_or(0.0, |_| 0.75 * c.adhesion + c.pull_off);
        (c.hertz * hertz + pulls + self.meniscus_bound() + p.abs()) * (1.0 + 1e-9)
    }

    /// The sphere out of contact (h >= 0): there f - p = -adhesion g(h) - p
    /// (no Hertz term, no pull-off hold) on both branches. Some(strict) when
    /// f - p <= 0 for every h >= 0 (p >= 0): strictly (`true`) when the
    /// constant force presses (p > 0) or the adhesion pulls (g > 0 for every finite
    /// h), else f - p = 0 there. None for GW (its Hertz term never vanishes),
    /// and for the sphere with the meniscus but neither of those (its hold
    /// pulls on unloading up to t_m0 and nothing pulls beyond: neither strict
    /// nor flat, so the path is marched).
    pub fn attractive_above_0(&self, p: f64) -> Option<bool> {
        let c = &self.coef;
        let pulls = c.kernel.is_some() && c.adhesion > 0.0;
        let strict = p > 0.0 || pulls;
        if c.meniscus.is_some() && !strict {
            return None;
        }
        (self.contact == Contact::Sphere && p >= 0.0).then_some(strict)
    }

    /// True when the unloading branch differs from the loading one.
    pub fn has_pull_off(&self) -> bool {
        self.coef.has_pull_off()
    }
}

impl Law for Elastic {
    fn contact(&self) -> Contact {
        self.contact
    }

    fn scales(&self) -> LawScales {
        let c = &self.coef;
        LawScales {
            attraction: c.adhesion.max(c.pull_off).max(self.meniscus_bound()),
            repulsion: c.hertz,
            well: c.kernel.map_or(0.0, |k| 2.0 * k.gam_inf() * c.adhesion),
            pull_off: c.has_pull_off(),
        }
    }

    #[inline]
    fn force(&self, h: f64, _v: f64, branch: Branch, _deepest: f64) -> f64 {
        Elastic::force(self, h, branch)
    }

    fn work(&self, a: f64, b: f64, branch: Branch, _deepest: Option<f64>) -> f64 {
        Elastic::work(self, a, b, branch)
    }

    /// The work where a table holds at least one end of the step (the part
    /// of a step beyond h = 40, where the force is the adhesion tail, is a
    /// short quadrature); the sphere's closed form everywhere.
    fn step_work(&self, a: f64, b: f64, branch: Branch, _deepest: Option<f64>) -> Option<f64> {
        let on_tables = match (
            branch_table(&self.tables, branch),
            branch_table(&self.far, branch),
        ) {
            (Some(table), Some(far)) => a <= table.range().1 && a >= far.range().0,
            _ => self.contact == Contact::Sphere,
        };
        on_tables.then(|| Elastic::work(self, a, b, branch))
    }

    /// The sphere's contact edge h = 0, where its force has a kink (Hertz)
    /// and a jump (the pull-off hold).
    fn edge(&self, _deepest: f64) -> Option<f64> {
        (self.contact == Contact::Sphere).then_some(0.0)
    }

    /// On the sphere's unloading branch with the meniscus, the next of its
    /// two jumps ahead of `h` (moving out): the contact edge 0, then the
    /// film's edge t_m0; elsewhere [`Law::edge`].
    fn edge_ahead(&self, branch: Branch, h: f64, deepest: f64) -> Option<f64> {
        match (self.contact, branch, self.coef.meniscus) {
            (Contact::Sphere, Branch::Unload, Some(m)) if h >= 0.0 && m.reach > 0.0 => {
                Some(m.reach)
            }
            _ => Law::edge(self, deepest),
        }
    }

    fn kinks(&self, _deepest: f64) -> Vec<f64> {
        match (self.contact, self.coef.meniscus) {
            (Contact::Sphere, Some(m)) if m.reach > 0.0 => vec![0.0, m.reach],
            (Contact::Sphere, _) => vec![0.0],
            (Contact::Gw, _) => Vec::new(),
        }
    }

    fn exact(&self) -> ExactMethod {
        ExactMethod::ElasticPotentials
    }
}

/// The table of `branch` in a load/unload pair (the load table serves both
/// without adhesion).
pub(crate) fn branch_table(tables: &Option<LoadUnload>, branch: Branch) -> Option<&ChebyshevTable> {
    let (load, unload) = tables.as_ref()?;
    Some(match (branch, unload) {
        (Branch::Unload, Some(u)) => u,
        _ => load,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::meniscus::Hold;

    /// The quadrature `Elastic::work` used above the tables before the closed
    /// form: 8-point Gauss-Legendre of the force on panels |h|/8.
    fn quadrature(e: &Elastic, a: f64, b: f64, branch: Branch) -> f64 {
        composite(
            gl8(),
            a,
            b,
            |h| (h.abs() / 8.0).max(0.5),
            |h| e.force(h, branch),
        )
    }

    /// Above the tables the closed form is the quadrature it replaces, on
    /// both branches, with and without adhesion and meniscus (its reach
    /// short, and long enough that I_0(h - t_m0) is felt above h = 40), for
    /// gaps from 1e-4 to 10^3 sigma. The quadrature's own error on these
    /// smooth panels (G ~ h^-2, 8 points on |h|/8) is far below rounding, so
    /// the floor is the rounding of its sum over up to ~60 panels of 8
    /// nodes (a few 1e-16; 7e-16 measured), psi_drop's own being a few
    /// ulp: 1e-14 is asserted.
    #[test]
    fn tail_work_is_the_quadrature() {
        let smooth = Coefficients::gw(0.05, 0.02, 1e-4, 1.626);
        let bare = Coefficients::gw(0.05, 0.02, 0.0, 1.626);
        let wet = |coef: Coefficients, reach: f64| Coefficients {
            meniscus: Some(Hold { coef: 0.3, reach }),
            ..coef
        };
        let laws = [
            smooth,
            wet(smooth, 3.0),
            wet(smooth, 35.0),
            wet(bare, 35.0),
            bare,
        ];
        let mut worst: f64 = 0.0;
        for coef in laws {
            let e = Elastic::new(Contact::Gw, coef);
            for a in [40.0, 40.5, 43.0, 55.0, 120.0, 400.0, 900.0] {
                for gap in [1e-4, 0.1, 3.0, 50.0, 500.0, 1e3] {
                    let b = a + gap;
                    for branch in [Branch::Load, Branch::Unload] {
                        let (closed, quad) = (e.work(a, b, branch), quadrature(&e, a, b, branch));
                        if quad == 0.0 {
                            assert_eq!(closed, 0.0, "a = {a}, b = {b}, {branch:?}");
                            continue;
                        }
                        let err = (closed / quad - 1.0).abs();
                        worst = worst.max(err);
                        assert!(
                            err < 1e-14,
                            "a = {a}, b = {b}, {branch:?}: {closed} vs {quad}"
                        );
                    }
                }
            }
        }
        eprintln!("tail work: worst relative difference {worst:e}");
    }
}
