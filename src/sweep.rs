//! Velocity sweeps: many impacts of one scene at different speeds, in parallel.
//!
//! Rows come back in input order whatever the thread count (rayon's indexed
//! `collect` keeps order and each impact is a pure function of its scene), so a
//! sweep is deterministic. A shared `cancel` flag stops remaining work (Ctrl-C).

use crate::error::{Error, Result};
use crate::force::ForceLaw;
use crate::impact::{Impact, simulate};
use crate::scene::{Scene, SceneSpec};
use crate::surface::Surface;
use rayon::prelude::*;
use std::sync::atomic::{AtomicBool, Ordering};

/// The largest sweep accepted (a bigger one is refused, not attempted).
pub const MAX_POINTS: usize = 1_000_000;

/// The fastest impact accepted [m/s]: far past the model's elastic range (a few
/// m/s), and where the integrator still resolves the stroke.
pub const MAX_VELOCITY: f64 = 1e3;

/// Checks an impact speed: finite, > 0 and at most [`MAX_VELOCITY`].
pub fn check_speed(name: &str, v: f64) -> Result<f64> {
    crate::error::positive(name, v)?;
    if v > MAX_VELOCITY {
        return Err(Error::invalid(
            name,
            crate::error::show(v),
            &format!("at most {MAX_VELOCITY} m/s (an impact speed of the head on the disk)"),
        ));
    }
    Ok(v)
}

/// `points` speeds from `v_min` to `v_max`, evenly spaced or (log) geometric.
pub fn velocities(v_min: f64, v_max: f64, points: usize, log: bool) -> Result<Vec<f64>> {
    check_speed("v-min", v_min)?;
    check_speed("v-max", v_max)?;
    if points == 0 {
        return Err(Error::invalid("points", 0, "must be >= 1"));
    }
    if points > MAX_POINTS {
        return Err(Error::invalid(
            "points",
            points,
            &format!("at most {MAX_POINTS} per sweep (split the range)"),
        ));
    }
    if v_max < v_min {
        return Err(Error::invalid(
            "v-max",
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
            if log {
                v_min * (v_max / v_min).powf(t)
            } else {
                v_min + (v_max - v_min) * t
            }
        })
        .collect())
}

/// Simulates `surface` at every speed in `velocities` with the settings of `spec`.
/// `progress` is called once per finished impact; `cancel` stops the sweep early
/// (the result is then `Err(Interrupted)`).
pub fn sweep(
    surface: &Surface,
    spec: &SceneSpec,
    law: &ForceLaw,
    velocities: &[f64],
    progress: &(dyn Fn() + Sync),
    cancel: &AtomicBool,
) -> Result<Vec<(Scene, Impact)>> {
    velocities
        .par_iter()
        .map(|&v| {
            if cancel.load(Ordering::Relaxed) {
                return Err(Error::Interrupted);
            }
            let scene = Scene::new(surface, &spec.with_velocity(v))?;
            let impact = simulate(&scene, law, None)?;
            progress();
            Ok((scene, impact))
        })
        .collect()
}
