//! Velocity sweeps: many impacts of one scene at different speeds, in parallel.
//!
//! Rows come back in input order whatever the thread count (rayon's indexed
//! `collect` keeps order and each impact is a pure function of its scene and
//! speed), so a sweep is deterministic. The monitor can stop it (Ctrl-C).

use super::monitor::Monitor;
use crate::dynamics::scene::check_speed;
use crate::dynamics::{Engine, Impact, Scene, impact_by};
use crate::error::{Error, Param, Result};
use rayon::prelude::*;

/// The largest sweep accepted (a bigger one is refused, not attempted).
pub const MAX_POINTS: usize = 1_000_000;

/// `points` speeds from `v_min` to `v_max`, evenly spaced or (log) geometric.
pub fn velocities(v_min: f64, v_max: f64, points: usize, log: bool) -> Result<Vec<f64>> {
    check_speed(Param::VMin, v_min)?;
    check_speed(Param::VMax, v_max)?;
    if points == 0 {
        return Err(Error::invalid(Param::Points, 0, "must be >= 1"));
    }
    if points > MAX_POINTS {
        return Err(Error::invalid(
            Param::Points,
            points,
            &format!("at most {MAX_POINTS} per sweep (split the range)"),
        ));
    }
    if v_max < v_min {
        return Err(Error::invalid(
            Param::VMax,
            v_max,
            &format!("must be >= v-min = {v_min}"),
        ));
    }
    if points == 1 {
        return Ok(vec![v_min]);
    }
    let n = (points - 1) as f64;
    Ok((0..points)
        .map(|i| {
            let t = i as f64 / n;
            // the ends as given: v_min (v_max / v_min)^1 can round past
            // v_max (30 to 1000 m/s gave 1000.0000000000001, over the limit)
            if i + 1 == points {
                v_max
            } else if log {
                v_min * (v_max / v_min).powf(t)
            } else {
                v_min + (v_max - v_min) * t
            }
        })
        .collect())
}

/// Speeds computed in parallel at a time by [`sweep_each`]: enough to keep
/// every core busy, few enough that memory stays bounded.
pub const CHUNK: usize = 4096;

/// Simulates `scene` at every speed in `velocities`; `monitor` sees each
/// finished impact and can stop the sweep (the result is then `Err(Interrupted)`).
pub fn sweep(scene: &Scene, velocities: &[f64], monitor: &dyn Monitor) -> Result<Vec<Impact>> {
    sweep_by(scene, velocities, Engine::Ode, monitor)
}

/// As [`sweep`], each impact by `engine`.
pub fn sweep_by(
    scene: &Scene,
    velocities: &[f64],
    engine: Engine,
    monitor: &dyn Monitor,
) -> Result<Vec<Impact>> {
    let mut out = Vec::with_capacity(velocities.len());
    sweep_each(scene, velocities, engine, monitor, |r| {
        out.push(r.clone());
        Ok(())
    })?;
    Ok(out)
}

/// As [`sweep`], by `engine`, handing each impact to `each` in input order
/// instead of keeping them: [`CHUNK`] speeds run in parallel, then are passed on.
pub fn sweep_each(
    scene: &Scene,
    velocities: &[f64],
    engine: Engine,
    monitor: &dyn Monitor,
    mut each: impl FnMut(&Impact) -> Result<()>,
) -> Result<()> {
    if engine == Engine::Exact {
        scene.require_conservative("an exact sweep")?;
    }
    for chunk in velocities.chunks(CHUNK) {
        let impacts: Vec<Impact> = chunk
            .par_iter()
            .map(|&v| {
                if monitor.cancelled() {
                    return Err(Error::Interrupted);
                }
                let r = impact_by(scene, v, engine)?;
                monitor.step();
                Ok(r)
            })
            .collect::<Result<_>>()?;
        for r in &impacts {
            each(r)?;
        }
    }
    Ok(())
}
