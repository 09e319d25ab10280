//! The rows of the tables that are the model's, not an impact's: the paper's
//! curves and the surfaces.

use crate::model::{Surface, Works};
use crate::output::csv::Sci;
use serde::Serialize;

/// One row of `curves.csv`: the paper's quasi-static works at one h.
#[derive(Debug, Clone, Serialize)]
pub struct CurvesRow {
    /// surface name
    pub surface: String,
    /// mean separation h \[sigma\]
    pub h: Sci,
    /// W_d1*, the paper's stored work's first part [A_n K sigma]
    pub wd1: Sci,
    /// W_d2*, its second part [A_n K sigma]
    pub wd2: Sci,
    /// W_d* = W_d1* + W_d2*, the work stored on loading [A_n K sigma]
    pub wd: Sci,
    /// W_l* = 2 pi A0 B0 I_1(h), the pull-off loss [A_n K sigma]
    pub wl: Sci,
    /// W_r*, the work returned on unloading [A_n K sigma]
    pub wr: Sci,
    /// e_paper = W_r* / W_d* \[1\], the paper's COR (an energy ratio)
    pub e: Sci,
    /// W_p*, the plastic work [A_n K sigma] (`curves --asperity` with a yielding law only)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub wp: Option<Sci>,
}

/// The rows of named curves, surface after surface.
pub fn curves_rows(curves: &[(String, Vec<Works>)]) -> Vec<CurvesRow> {
    curves
        .iter()
        .flat_map(|(name, ws)| {
            ws.iter().map(move |w| CurvesRow {
                surface: name.clone(),
                h: Sci(w.h),
                wd1: Sci(w.wd1),
                wd2: Sci(w.wd2),
                wd: Sci(w.wd),
                wl: Sci(w.wl),
                wr: Sci(w.wr),
                e: Sci(w.e),
                wp: w.wp.map(Sci),
            })
        })
        .collect()
}

/// One row of `surfaces --format csv`: the inputs and the derived groups.
#[derive(Debug, Clone, Serialize)]
#[allow(non_snake_case)]
pub struct SurfaceRow {
    /// surface name
    pub name: String,
    /// summit density [1/m^2]
    pub eta: Sci,
    /// summit radius \[m\]
    pub R: Sci,
    /// rms summit height \[m\]
    pub sigma: Sci,
    /// surface energy [J/m^2]
    pub gamma: Sci,
    /// composite modulus \[Pa\]
    pub K: Sci,
    /// yield strength \[Pa\]
    pub Y: Sci,
    /// LJ equilibrium spacing \[m\]
    pub eps: Sci,
    /// lubricant thickness \[m\]: listed, not used by the model (an optional
    /// column of the surfaces CSV, 0 when absent)
    pub t: Sci,
    /// Poisson's ratio \[1\] (an optional column of the surfaces CSV, 0.3 when
    /// absent; the CEB yield check and the elastic-plastic laws)
    pub nu: Sci,
    /// A0 = eta R sigma \[1\]
    pub A0: Sci,
    /// B0 = gamma / (K sigma) \[1\]
    pub B0: Sci,
    /// R0 = R / sigma \[1\]
    pub R0: Sci,
    /// eps0 = eps / sigma \[1\]
    pub eps0: Sci,
    /// t0 = t / sigma \[1\]
    pub t0: Sci,
}

impl SurfaceRow {
    /// The row of `s`.
    pub fn new(s: &Surface) -> SurfaceRow {
        let g = s.groups();
        SurfaceRow {
            name: s.name.clone(),
            eta: Sci(s.eta),
            R: Sci(s.r),
            sigma: Sci(s.sigma),
            gamma: Sci(s.gamma),
            K: Sci(s.k),
            Y: Sci(s.y),
            eps: Sci(s.eps),
            t: Sci(s.t),
            nu: Sci(s.nu),
            A0: Sci(g.a0),
            B0: Sci(g.b0),
            R0: Sci(g.r0),
            eps0: Sci(g.eps0),
            t0: Sci(g.t0),
        }
    }
}
