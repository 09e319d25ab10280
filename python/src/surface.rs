//! `gwimpact.Surface`: one combined head-disk surface (a row of the surfaces
//! CSV, the paper's Table 1), SI units, and its dimensionless groups.
//!
//! ```text
//! A0 = eta R sigma      B0 = gamma / (K sigma)      R0 = R / sigma
//! eps0 = eps / sigma    t0 = t / sigma
//! ```

use crate::columns::Columns;
use crate::errors::to_py;
use gwimpact::Surface;
use gwimpact::output::rows::SurfaceRow;
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// A combined head-disk surface (GW summits), SI units; the same columns as
/// the surfaces CSV (`gwimpact surfaces --format csv`).
///
/// name   the name it is shown (and selected) by
/// eta    summit density [1/m^2]
/// R      summit radius [m]
/// sigma  standard deviation of summit heights [m]
/// gamma  surface energy [N/m] (J/m^2); 0 turns adhesion off
/// K      Hertz constant K = (4/3) E* [Pa]
/// Y      yield strength [Pa] (the yield check and the elastic-plastic laws)
/// eps    Lennard-Jones equilibrium spacing [m]
/// t      lubricant thickness [m] (reported only)
/// nu     Poisson's ratio (default 0.3)
///
/// Derived (read-only): A0 = eta R sigma, B0 = gamma / (K sigma), R0 = R / sigma,
/// eps0 = eps / sigma, t0 = t / sigma. Values are checked as the surfaces CSV
/// is (ValueError with the CLI's message).
#[pyclass(frozen, eq, module = "gwimpact", name = "Surface")]
#[derive(Clone, PartialEq)]
pub struct PySurface {
    pub inner: Surface,
}

#[allow(non_snake_case)]
#[pymethods]
impl PySurface {
    #[new]
    #[pyo3(signature = (name, *, eta, R, sigma, gamma, K, Y, eps, t = 0.0, nu = 0.3))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        name: String,
        eta: f64,
        R: f64,
        sigma: f64,
        gamma: f64,
        K: f64,
        Y: f64,
        eps: f64,
        t: f64,
        nu: f64,
    ) -> PyResult<Self> {
        let inner = Surface {
            name,
            eta,
            r: R,
            sigma,
            gamma,
            k: K,
            y: Y,
            eps,
            t,
            nu,
        };
        inner.validate().map_err(to_py)?;
        Ok(PySurface { inner })
    }

    /// The name.
    #[getter]
    fn name(&self) -> &str {
        &self.inner.name
    }
    /// Summit density eta [1/m^2].
    #[getter]
    fn eta(&self) -> f64 {
        self.inner.eta
    }
    /// Summit radius R [m].
    #[getter]
    fn R(&self) -> f64 {
        self.inner.r
    }
    /// Standard deviation of summit heights sigma [m].
    #[getter]
    fn sigma(&self) -> f64 {
        self.inner.sigma
    }
    /// Surface energy gamma [N/m].
    #[getter]
    fn gamma(&self) -> f64 {
        self.inner.gamma
    }
    /// Hertz constant K = (4/3) E* [Pa].
    #[getter]
    fn K(&self) -> f64 {
        self.inner.k
    }
    /// Yield strength Y [Pa].
    #[getter]
    fn Y(&self) -> f64 {
        self.inner.y
    }
    /// Lennard-Jones equilibrium spacing eps [m].
    #[getter]
    fn eps(&self) -> f64 {
        self.inner.eps
    }
    /// Lubricant thickness t [m].
    #[getter]
    fn t(&self) -> f64 {
        self.inner.t
    }
    /// Poisson's ratio nu (the CEB hardness factor, the elastic-plastic laws).
    #[getter]
    fn nu(&self) -> f64 {
        self.inner.nu
    }
    /// A0 = eta R sigma (dimensionless).
    #[getter]
    fn A0(&self) -> f64 {
        self.inner.groups().a0
    }
    /// B0 = gamma / (K sigma) (dimensionless).
    #[getter]
    fn B0(&self) -> f64 {
        self.inner.groups().b0
    }
    /// R0 = R / sigma (dimensionless).
    #[getter]
    fn R0(&self) -> f64 {
        self.inner.groups().r0
    }
    /// eps0 = eps / sigma (dimensionless).
    #[getter]
    fn eps0(&self) -> f64 {
        self.inner.groups().eps0
    }
    /// t0 = t / sigma (dimensionless).
    #[getter]
    fn t0(&self) -> f64 {
        self.inner.groups().t0
    }

    /// The row of `gwimpact surfaces --format csv`: {column: value}, raw
    /// inputs then groups.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        Columns::of(&[SurfaceRow::new(&self.inner)])?.to_row(py, 0)
    }

    /// A copy with some raw inputs changed, checked again.
    ///
    /// name, eta, R, sigma, gamma, K, Y, eps, t, nu
    ///                the constructor's keywords (the class's docstring gives
    ///                their meaning and SI unit); those left out are kept
    #[pyo3(signature = (**changes))]
    fn replace(&self, changes: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let mut s = self.inner.clone();
        for (k, v) in changes.into_iter().flat_map(|d| d.iter()) {
            let key: String = k.extract()?;
            if key == "name" {
                s.name = v.extract()?;
                continue;
            }
            let field = match key.as_str() {
                "eta" => &mut s.eta,
                "R" => &mut s.r,
                "sigma" => &mut s.sigma,
                "gamma" => &mut s.gamma,
                "K" => &mut s.k,
                "Y" => &mut s.y,
                "eps" => &mut s.eps,
                "t" => &mut s.t,
                "nu" => &mut s.nu,
                _ => {
                    return Err(PyTypeError::new_err(format!(
                        "replace() got an unexpected keyword argument '{key}'"
                    )));
                }
            };
            *field = v.extract()?;
        }
        s.validate().map_err(to_py)?;
        Ok(PySurface { inner: s })
    }

    fn __repr__(&self) -> String {
        let s = &self.inner;
        format!(
            "Surface({:?}, eta={:?}, R={:?}, sigma={:?}, gamma={:?}, K={:?}, Y={:?}, eps={:?}, t={:?}, nu={:?})",
            s.name, s.eta, s.r, s.sigma, s.gamma, s.k, s.y, s.eps, s.t, s.nu
        )
    }
}
