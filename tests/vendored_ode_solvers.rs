//! The vendored ode_solvers (vendor/ode_solvers) gives the same bits
//! as the crates.io ode_solvers 0.6.2 it patches.
//!
//! `tests/data/ode_solvers_golden.txt` was written by this test built against
//! the UNPATCHED crates.io ode_solvers 0.6.2 (the `[patch.crates-io]` line of
//! Cargo.toml removed). With the patch in place every line must come out the
//! same, byte for byte: each f64 is written as its bit pattern (and, for
//! reading, its shortest decimal), each counter as an integer. A patched
//! stepper that moved any result by one ulp, took one more step or made one
//! more evaluation fails here.
//!
//! Two parts:
//! - impacts through gwimpact (the only way the program uses the crate:
//!   `Vector2`, sparse output, `from_param`): three surfaces, speeds 1e-3 to
//!   10 m/s, Dop853 and Dopri5 at several tolerances (and Rk4), the sphere
//!   (elastic, Thornton, Kogut-Etsion), the Kogut-Etsion GW law, damping,
//!   preload; e, h_min, h_final, reversals, n_eval, n_steps, n_rejected;
//! - the crate's public API directly, on what gwimpact does not use: dense
//!   output (the interpolation coefficients), `new` (initial step guess,
//!   stiffness detection every 1000 steps), `DVector`, a backward run (negative
//!   step), a stiff problem that ends in an error, signed zeros in the state (a
//!   probe that a stepper skipping the zero coefficients' terms fails); hashes of
//!   every output point.
//!
//! To regenerate (only with the unpatched crate; see vendor/README.md):
//!
//! ```text
//! # remove the [patch.crates-io] section of Cargo.toml, then
//! ODE_SOLVERS_GOLDEN=update cargo test --release --test vendored_ode_solvers
//! # and put the section back
//! ```

use gwimpact::model::Asperity;
use gwimpact::{
    Contact, Method, Scene, SceneSpec, SolverSettings, Surface, Terms, builtin_surfaces, impact,
};
use ode_solvers::{DVector, Dop853, Dopri5, OutputType, System, Vector3, Vector4};
use std::fmt::Write;
use std::path::PathBuf;

fn golden_path() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data/ode_solvers_golden.txt")
}

/// An f64 as its bits and its shortest decimal.
fn b(x: f64) -> String {
    format!("{:016x}({x:e})", x.to_bits())
}

fn rough() -> Surface {
    Surface {
        name: "rough".into(),
        sigma: 5e-9,
        ..builtin_surfaces()[0].clone()
    }
}

fn solvers() -> Vec<SolverSettings> {
    let adaptive = |method, rtol: f64, atol: f64| SolverSettings {
        method,
        rtol,
        atol,
        ..SolverSettings::default()
    };
    vec![
        SolverSettings::default(), // Dop853 1e-12 / 1e-14
        adaptive(Method::Dop853, 1e-10, 1e-12),
        adaptive(Method::Dop853, 1e-8, 1e-10),
        adaptive(Method::Dop853, 1e-6, 1e-8),
        adaptive(Method::Dopri5, 1e-10, 1e-12),
        adaptive(Method::Dopri5, 1e-7, 1e-9),
    ]
}

/// One line per impact: the scene's label, the speed, and what came out.
fn impacts(out: &mut String) {
    let surfaces = builtin_surfaces();
    let speeds = [1e-3, 3e-3, 0.01, 0.03, 0.05, 0.2, 1.0, 3.0, 10.0];
    let mut scenes: Vec<(String, Surface, SceneSpec, Vec<f64>)> = Vec::new();
    for s in &surfaces {
        for solver in solvers() {
            let spec = SceneSpec {
                solver,
                ..SceneSpec::default()
            };
            scenes.push(("gw elastic".into(), s.clone(), spec, speeds.to_vec()));
        }
    }
    let smooth = &surfaces[0];
    let rk4 = SolverSettings {
        method: Method::Rk4,
        step: 0.05,
        ..SolverSettings::default()
    };
    scenes.push((
        "gw elastic".into(),
        smooth.clone(),
        SceneSpec {
            solver: rk4,
            ..SceneSpec::default()
        },
        vec![0.01, 0.05, 1.0],
    ));
    let sphere_speeds = vec![1e-3, 0.01, 0.1, 0.3, 1.0, 3.0];
    for (asperity, adhesion) in [
        (Asperity::Elastic, true),
        (Asperity::Thornton, true),
        (Asperity::Thornton, false),
        (Asperity::KogutEtsion, true),
    ] {
        for solver in [solvers()[0], solvers()[2], solvers()[5]] {
            let spec = SceneSpec {
                contact: Contact::Sphere,
                asperity,
                adhesion,
                solver,
                ..SceneSpec::default()
            };
            let label = format!("sphere {asperity} adhesion={adhesion}");
            scenes.push((label, smooth.clone(), spec, sphere_speeds.clone()));
        }
    }
    for solver in [solvers()[0], solvers()[2], solvers()[5]] {
        let spec = SceneSpec {
            asperity: Asperity::KogutEtsion,
            start_gap: 4e-8,
            solver,
            ..SceneSpec::default()
        };
        let speeds = vec![1e-3, 0.01, 0.1, 1.0, 3.0, 10.0];
        scenes.push(("gw kogut-etsion".into(), rough(), spec, speeds));
    }
    for (label, terms) in [
        (
            "gw damping=1",
            Terms {
                damping: Some(1.0),
                preload: None,
                viscoelastic: None,
            },
        ),
        (
            "gw preload=0.05",
            Terms {
                damping: None,
                preload: Some(0.05),
                viscoelastic: None,
            },
        ),
    ] {
        for solver in [solvers()[0], solvers()[2], solvers()[5]] {
            let spec = SceneSpec {
                terms,
                solver,
                ..SceneSpec::default()
            };
            let speeds = vec![3e-3, 0.03, 0.3, 3.0];
            scenes.push((label.into(), smooth.clone(), spec, speeds));
        }
    }
    for (label, surface, spec, speeds) in scenes {
        let sv = spec.solver;
        let head = format!(
            "{} {label} {} rtol={:e} atol={:e} step={:e}",
            surface.name, sv.method, sv.rtol, sv.atol, sv.step
        );
        let scene = match Scene::new(&surface, &spec) {
            Ok(s) => s,
            Err(e) => {
                writeln!(out, "{head} | scene error: {e}").unwrap();
                continue;
            }
        };
        for v in speeds {
            match impact(&scene, v, None) {
                Ok(r) => writeln!(
                    out,
                    "{head} v={v:e} | {} e={} h_min={} h_final={} reversals={} n_eval={} n_steps={} n_rejected={}",
                    r.outcome,
                    b(r.e),
                    b(r.h_min),
                    b(r.h_final),
                    r.reversals,
                    r.stats.n_eval,
                    r.stats.n_steps,
                    r.stats.n_rejected
                ),
                Err(e) => writeln!(out, "{head} v={v:e} | error: {e}"),
            }
            .unwrap();
        }
    }
}

/// FNV-1a over the bits of every output point.
struct Hash(u64);

impl Hash {
    fn new() -> Hash {
        Hash(0xcbf29ce484222325)
    }
    fn add(&mut self, x: f64) {
        for byte in x.to_bits().to_le_bytes() {
            self.0 ^= u64::from(byte);
            self.0 = self.0.wrapping_mul(0x100000001b3);
        }
    }
}

fn summary<'a>(
    xs: &[f64],
    ys: impl Iterator<Item = &'a [f64]>,
    result: Result<ode_solvers::dop_shared::Stats, ode_solvers::dop_shared::IntegrationError>,
) -> String {
    let mut h = Hash::new();
    let mut last = Vec::new();
    for x in xs {
        h.add(*x);
    }
    for y in ys {
        for c in y {
            h.add(*c);
        }
        last = y.to_vec();
    }
    let result = match result {
        Ok(s) => format!(
            "ok n_eval={} accepted={} rejected={}",
            s.num_eval, s.accepted_steps, s.rejected_steps
        ),
        Err(e) => format!("error: {e}"),
    };
    let last: Vec<String> = last.into_iter().map(b).collect();
    format!(
        "{result} points={} hash={:016x} last_x={} last_y=[{}]",
        xs.len(),
        h.0,
        xs.last().map_or("none".into(), |x| b(*x)),
        last.join(",")
    )
}

struct Lorenz;

impl System<f64, Vector3<f64>> for Lorenz {
    fn system(&self, _t: f64, y: &Vector3<f64>, dy: &mut Vector3<f64>) {
        dy[0] = 10.0 * (y[1] - y[0]);
        dy[1] = y[0] * (28.0 - y[2]) - y[1];
        dy[2] = y[0] * y[1] - 8.0 / 3.0 * y[2];
    }
}

impl System<f64, DVector<f64>> for Lorenz {
    fn system(&self, _t: f64, y: &DVector<f64>, dy: &mut DVector<f64>) {
        dy[0] = 10.0 * (y[1] - y[0]);
        dy[1] = y[0] * (28.0 - y[2]) - y[1];
        dy[2] = y[0] * y[1] - 8.0 / 3.0 * y[2];
    }
}

/// Van der Pol at mu = 1000 (stiff: DOP853's stiffness test fires), with two
/// components that stay exactly zero (probes of signed zeros in the stage sums).
struct VanDerPol;

impl System<f64, Vector4<f64>> for VanDerPol {
    fn system(&self, _t: f64, y: &Vector4<f64>, dy: &mut Vector4<f64>) {
        dy[0] = y[1];
        dy[1] = 1000.0 * (1.0 - y[0] * y[0]) * y[1] - y[0];
        dy[2] = 0.0 * y[2];
        dy[3] = 0.0;
    }
}

/// Catches a stepper that drops the terms of the zero coefficients (k * (h * 0.0)):
/// y[0] starts at -0.0 and its derivative is a zero whose sign changes between
/// the stage times of the first step (- + - at c_1, c_2, c_3), so that at stage 4
/// the dropped +0.0 term would leave the stage input at -0.0 where the crate has
/// +0.0; y[1]' reads that sign, y[2]' = y[1]. With h = 1 and tolerances so loose
/// that the first step is accepted, such a stepper moves y[2] in its last digits.
struct SignedZero;

impl System<f64, Vector3<f64>> for SignedZero {
    fn system(&self, t: f64, y: &Vector3<f64>, dy: &mut Vector3<f64>) {
        dy[0] = 0.0 * ((t - 0.03) * (t - 0.06) * (t - 0.1));
        dy[1] = if y[0].is_sign_negative() { 1.0 } else { 2.0 };
        dy[2] = y[1];
    }
}

/// Integrates `$solver` and writes one line of the golden file:
/// `label | ` and the run's [`summary`].
macro_rules! record {
    ($out:expr, $solver:expr, $($label:tt)+) => {{
        let mut s = $solver;
        let r = s.integrate();
        let line = summary(s.x_out(), s.y_out().iter().map(|y| y.as_slice()), r);
        writeln!($out, "{} | {line}", format_args!($($label)+)).unwrap();
    }};
}

fn direct(out: &mut String) {
    let y0 = Vector3::new(1.0, 1.0, 1.0);
    for (rtol, atol) in [(1e-10, 1e-12), (1e-6, 1e-8)] {
        record!(
            out,
            Dop853::new(Lorenz, 0.0, 20.0, 0.01, y0, rtol, atol),
            "direct dop853 lorenz dense rtol={rtol:e}"
        );

        record!(
            out,
            Dop853::new(Lorenz, 20.0, 0.0, -0.01, y0, rtol, atol),
            "direct dop853 lorenz dense backward rtol={rtol:e}"
        );

        let yd = DVector::from_vec(vec![1.0, 1.0, 1.0]);
        record!(
            out,
            Dop853::new(Lorenz, 0.0, 20.0, 0.01, yd, rtol, atol),
            "direct dop853 lorenz dvector dense rtol={rtol:e}"
        );

        record!(
            out,
            Dop853::from_param(
                Lorenz,
                0.0,
                20.0,
                0.0,
                y0,
                rtol,
                atol,
                0.9,
                0.0,
                0.333,
                6.0,
                20.0,
                0.0,
                100000,
                u32::MAX,
                OutputType::Sparse,
            ),
            "direct dop853 lorenz sparse rtol={rtol:e}"
        );

        record!(
            out,
            Dopri5::new(Lorenz, 0.0, 20.0, 0.01, y0, rtol, atol),
            "direct dopri5 lorenz dense rtol={rtol:e}"
        );
    }
    for y2 in [0.0, -0.0] {
        record!(
            out,
            Dop853::new(
                VanDerPol,
                0.0,
                3000.0,
                1.0,
                Vector4::new(2.0, 0.0, y2, y2),
                1e-6,
                1e-6,
            ),
            "direct dop853 van-der-pol y2={y2:?}"
        );
    }
    let y0 = Vector3::new(-0.0, 0.0, 0.0);
    record!(
        out,
        Dop853::from_param(
            SignedZero,
            0.0,
            1.0,
            0.0,
            y0,
            10.0,
            10.0,
            0.9,
            0.0,
            0.333,
            6.0,
            1.0,
            1.0,
            100000,
            u32::MAX,
            OutputType::Sparse,
        ),
        "direct dop853 signed-zero probe"
    );
}

fn compute() -> String {
    let mut out = String::from(
        "# Generated with the crates.io ode_solvers 0.6.2, UNPATCHED (the [patch.crates-io]\n\
         # section of Cargo.toml removed), by\n\
         #   ODE_SOLVERS_GOLDEN=update cargo test --release --test vendored_ode_solvers\n\
         # The vendored, patched crate (vendor/ode_solvers) must reproduce every line byte\n\
         # for byte. f64 values are written as bits(shortest decimal).\n",
    );
    impacts(&mut out);
    direct(&mut out);
    out
}

#[test]
fn the_vendored_ode_solvers_gives_the_crates_io_bits() {
    let got = compute();
    let path = golden_path();
    if std::env::var("ODE_SOLVERS_GOLDEN").is_ok_and(|v| v == "update") {
        std::fs::write(&path, &got).unwrap();
        return;
    }
    let want = std::fs::read_to_string(&path)
        .unwrap_or_else(|e| panic!("{}: {e} (see this file's header)", path.display()));
    let moved: Vec<String> = want
        .lines()
        .zip(got.lines())
        .filter(|(w, g)| w != g)
        .map(|(w, g)| format!("want {w}\n got {g}"))
        .collect();
    assert!(
        moved.is_empty() && want.lines().count() == got.lines().count(),
        "{} of {} lines differ from {} (or the line count: {} vs {}):\n{}",
        moved.len(),
        want.lines().count(),
        path.display(),
        want.lines().count(),
        got.lines().count(),
        moved.join("\n")
    );
}
