//! The exact solutions as the stroke engine of the walk both engines share
//! (`dynamics::stroke_walk`): from the start gap with the impact's kinetic
//! energy on the loading branch, stroke after stroke, the stick rule at each
//! root of the kinetic energy (docs/MODEL.md section 6), and the stays in
//! the contact zone it passes through.

use crate::dynamics::run::Losses;
use crate::dynamics::run::{Run, StopRule, TraceKind};
use crate::dynamics::scene::Dimless;
use crate::dynamics::stroke_walk::zone_edge;
use crate::dynamics::stroke_walk::{
    self, Ask, Crossing, FirstBounce, Rules, StrokeDone, StrokeEngine, walk_strokes,
};
use crate::error::Result;
use crate::model::{Branch, Contact};
use crate::numerics::hermite::Sample;

/// How a stroke ends.
pub(super) enum End {
    /// KE = 0 at this h (a reversal or the stick point)
    Root(f64),
    /// reached h0 moving out, with this KE
    Reached(f64),
}

/// One exact solution's strokes, as the walk asks for them. A stroke runs
/// on `branch` from h with kinetic energy ke, the history h_m (the deepest
/// root so far, infinite before the first) fixed along it.
pub(super) trait Strokes {
    /// Where the stroke ends (`stop`: h0, on an outward stroke).
    fn end(&self, branch: Branch, h: f64, ke: f64, h_m: f64, stop: Option<f64>) -> End;

    /// The kinetic energy at `to` on the stroke, `to` between its start and
    /// its end (the same potential or work as [`Strokes::end`]).
    fn ke_at(&self, branch: Branch, h: f64, ke: f64, h_m: f64, to: f64) -> f64;

    /// The interface force at rest at h (the law's alone: the scene's linear
    /// potential p h is the walk's).
    fn force(&self, h: f64, branch: Branch, h_m: f64) -> f64;
}

/// The walk both exact solutions share: from h0 with KE_in on the loading
/// branch, stroke after stroke, to a rebound at h0 ([`StopRule::AtStart`]:
/// the exact solution has no time, so only the reversal limit captures it).
/// At each root the stick rule takes the forces at rest (f_load - p,
/// f_unload - p), p the slope of the scene's linear potential.
///
/// The stays in the contact zone (h below [`zone_edge`]) are those of the ODE
/// ([`Stay`](crate::dynamics::Stay)): the speeds at the zone's edge are
/// sqrt(2 KE) there, from the stroke's own potential; h_min is the deepest
/// root inside, its peak force the law's on loading there with the history
/// after it, as the ODE's. The exact solution has no time: tau_in, tau_out
/// and contact_time are NaN. Its losses are zero (the exact engine refuses
/// rate-dependent terms and laws).
pub(super) fn walk(
    strokes: &impl Strokes,
    scene: &Dimless,
    (contact, p): (Contact, f64),
    v_in: f64,
    max_reversals: u32,
) -> Result<Run> {
    let rules = Rules {
        h0: scene.h0,
        v_in,
        stop: StopRule::AtStart,
        max_reversals,
        zone_edge: zone_edge(contact),
        // (no flight certificate under AtStart)
        margin: 0.0,
    };
    let mut engine = Exact {
        strokes,
        p,
        h0: scene.h0,
        edge: rules.zone_edge,
    };
    walk_strokes(&mut engine, state(scene.h0, -v_in), &rules)
}

/// A state of the exact solution at h with speed v: no time (tau NaN), no
/// acceleration carried.
fn state(h: f64, v: f64) -> Sample {
    Sample {
        tau: f64::NAN,
        h,
        v,
        a: f64::NAN,
    }
}

/// An exact solution's strokes as the walk's stroke engine, with the
/// linear potential p h of the scene's terms.
struct Exact<'a, S> {
    strokes: &'a S,
    p: f64,
    h0: f64,
    /// the contact zone's edge
    edge: f64,
}

impl<S: Strokes> StrokeEngine for Exact<'_, S> {
    /// The stroke from h with KE = V^2 / 2 (the impact's at h0, 0 at a root)
    /// to its root or to h0, and the zone's edge crossed on the way: in on
    /// loading, out on unloading.
    fn stroke(
        &mut self,
        (branch, h_m): (Branch, f64),
        from: &Sample,
        ask: Ask,
    ) -> Result<StrokeDone> {
        let (h, ke) = (from.h, 0.5 * from.v * from.v);
        let (end, h_end) = match self.strokes.end(branch, h, ke, h_m, ask.h_stop) {
            End::Root(hr) => (stroke_walk::End::Reversal(state(hr, 0.0)), hr),
            End::Reached(ke_out) => {
                let at_start = state(self.h0, (2.0 * ke_out).sqrt());
                (stroke_walk::End::ReachedStart(at_start), self.h0)
            }
        };
        let edge = self.edge;
        let inward = branch == Branch::Load;
        let crossing =
            if (inward && h >= edge && h_end < edge) || (!inward && h < edge && h_end >= edge) {
                // KE >= 0 before the stroke's root; summed apart from the stroke's
                // own search, it may round below zero when the root grazes the edge
                let ke_edge = self.strokes.ke_at(branch, h, ke, h_m, edge).max(0.0);
                let speed = (2.0 * ke_edge).sqrt();
                Some(if inward {
                    Crossing::In(state(edge, -speed))
                } else {
                    Crossing::Out(state(edge, speed))
                })
            } else {
                None
            };
        Ok(StrokeDone {
            end,
            crossing,
            contact_time: None,
            losses: Losses::default(),
        })
    }

    fn at_rest(&self, h: f64, h_m: f64) -> (f64, f64) {
        let f_load = self.strokes.force(h, Branch::Load, h_m);
        let f_unload = self.strokes.force(h, Branch::Unload, h_m);
        (f_load - self.p, f_unload - self.p)
    }

    /// The stroke's kinetic energy gain from `from` to `to` on `branch` (the
    /// preload's work included).
    fn climb(&self, branch: Branch, from: f64, to: f64, h_m: f64) -> f64 {
        self.strokes.ke_at(branch, from, 0.0, h_m, to)
    }

    fn interface_at_rest(&self, h: f64, h_m: f64) -> f64 {
        self.strokes.force(h, Branch::Load, h_m)
    }

    fn timed(&self) -> bool {
        false
    }

    /// No trace: the exact solution has no steps.
    fn mark(&mut self, _s: &Sample, _branch: Branch, _h_m: f64, _kind: TraceKind) {}

    /// No timing and no losses (`None`).
    fn complete(&mut self, _run: &mut Run, _end: &Sample, _first: &FirstBounce) {}
}
