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
pub struct Solver {
    /// the integrator
    pub method: Method,
    /// relative tolerance (adaptive methods)
    pub rtol: f64,
    /// absolute tolerance, dimensionless (h and V)
    pub atol: f64,
    /// fixed step in units of t_s (rk4 only)
    pub step: f64,
}

impl Default for Solver {
    /// Dop853 at rtol = 1e-12, atol = 1e-14: the cheapest setting that keeps
    /// |e - e_exact| below 1e-9 over a 3 x 3000-speed scan (README, work-precision).
    fn default() -> Self {
        Solver {
            method: Method::Dop853,
            rtol: 1e-12,
            atol: 1e-14,
            step: 0.05,
        }
    }
}

impl Solver {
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
