//! The integrator settings a scene is run with.

use crate::error::{Error, Param, Result};

/// The time integrator.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Method {
    /// Dormand-Prince 5(4), adaptive.
    Dopri5,
    /// Dormand-Prince 8(5,3), adaptive.
    Dop853,
    /// Classical Runge-Kutta 4, fixed step.
    Rk4,
}

impl std::str::FromStr for Method {
    type Err = Error;
    fn from_str(s: &str) -> Result<Method> {
        match s {
            "dopri5" => Ok(Method::Dopri5),
            "dop853" => Ok(Method::Dop853),
            "rk4" => Ok(Method::Rk4),
            _ => Err(Error::invalid(
                Param::Solver,
                s,
                "must be dopri5, dop853 or rk4",
            )),
        }
    }
}

/// Written by its name (a CSV cell).
impl serde::Serialize for Method {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        s.serialize_str(&self.to_string())
    }
}

impl std::fmt::Display for Method {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str(match self {
            Method::Dopri5 => "dopri5",
            Method::Dop853 => "dop853",
            Method::Rk4 => "rk4",
        })
    }
}

/// Integrator settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolverSettings {
    /// the integrator
    pub method: Method,
    /// relative tolerance (adaptive methods)
    pub rtol: f64,
    /// absolute tolerance, dimensionless (h and V)
    pub atol: f64,
    /// fixed step in units of t_s (rk4 only)
    pub step: f64,
}

impl Default for SolverSettings {
    /// Dop853 at rtol = 1e-12, atol = 1e-14: the cheapest setting that keeps
    /// |e - e_exact| below 1e-9 over a 3 x 3000-speed scan (README, work-precision).
    fn default() -> Self {
        SolverSettings {
            method: Method::Dop853,
            rtol: 1e-12,
            atol: 1e-14,
            step: 0.05,
        }
    }
}

/// The default target accuracy |e - e_exact| of [`SolverSettings::for_accuracy`].
pub const DEFAULT_ACCURACY: f64 = 1e-9;

/// rtol = accuracy / ACCURACY_PER_RTOL for Dop853. Calibration (README,
/// `work-precision --calibrate`): over 3 surfaces x 3000 speeds from 1e-3 to
/// 1 m/s the largest |e - e_energy| was 6.8e-10 at rtol 1e-12, 3.5e-9 at
/// 3e-12 and 3.3e-8 at 1e-10, i.e. at most ~1200 rtol; 1000 keeps the default
/// (1e-9 -> rtol 1e-12, atol 1e-14) and is checked over 3 surfaces x 200
/// speeds from 0.3 to 30 v_c against the exact solution (tests/accuracy.rs).
pub const ACCURACY_PER_RTOL: f64 = 1e3;

/// The most accurate target [`SolverSettings::for_accuracy`] promises. Below it the
/// calibration fails (at 1e-10 the worst error over the calibration speeds is
/// 2.3e-10 on `intermediate`, at 1e-11 1.5e-11): event location and the
/// tables set a floor near 1e-10, which rtol alone does not move. Tighter runs
/// remain possible with `--rtol`/`--atol`, without the promise.
pub const BEST_ACCURACY: f64 = 1e-9;

impl SolverSettings {
    /// Dop853 with the tolerances that keep |e - e_exact| below `accuracy`
    /// (rtol = accuracy / [`ACCURACY_PER_RTOL`], atol = rtol / 100: h and V are
    /// O(0.01) to O(100)).
    pub fn for_accuracy(accuracy: f64) -> Result<SolverSettings> {
        if accuracy.is_finite() && accuracy < BEST_ACCURACY {
            return Err(Error::invalid(
                Param::Accuracy,
                crate::error::show(accuracy),
                "must be >= 1e-9, the best accuracy the calibration guarantees (set --rtol and --atol for tighter runs, without a guarantee)",
            ));
        }
        crate::error::in_range(Param::Accuracy, accuracy, BEST_ACCURACY, 0.1)?;
        let rtol = accuracy / ACCURACY_PER_RTOL;
        Ok(SolverSettings {
            method: Method::Dop853,
            rtol,
            atol: rtol / 100.0,
            ..SolverSettings::default()
        })
    }

    /// Checks the tolerances (and the RK4 step) are usable.
    pub fn check(&self) -> Result<()> {
        for (param, v, lo) in [
            (Param::Rtol, self.rtol, 1e-14),
            (Param::Atol, self.atol, 1e-16),
        ] {
            if !(v >= lo && v < 1.0) {
                return Err(Error::invalid(
                    param,
                    crate::error::show(v),
                    &format!("must be in [{lo:e}, 1)"),
                ));
            }
        }
        if self.method == Method::Rk4 {
            crate::error::in_range(Param::Step, self.step, 1e-5, 10.0)?;
        }
        Ok(())
    }
}
