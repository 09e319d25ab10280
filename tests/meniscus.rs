//! The lubricant meniscus (docs/MODEL.md, the lubricant meniscus): its hold and
//! its work against independent quadratures of the summits' forces, one
//! summit's pull-off, gamma_L = 0 against the law without it, the energy
//! balance, the ODE against the exact solution, no energy created.
//!
//! Tolerances: the GW unload tables interpolate the closed forms to ~1e-13 of
//! the force scale (tests/force_table.rs), the quadratures below (Gauss-Legendre
//! on panels of 0.1 sigma over 14 sigma of the Gaussian) are exact to ~1e-15,
//! hence 1e-11 of the hold's coefficient; the ODE holds e to the default
//! accuracy 1e-9 (tests/simulate.rs), so an energy balance of a rebound holds
//! to ~2e-9 of the impact energy, and a threshold to its bracket (1e-9 relative).

use gwimpact::model::Branch;
use gwimpact::model::meniscus::Meniscus;
use gwimpact::numerics::quadrature::{composite, gl8};
use gwimpact::{
    Contact, Impact, Outcome, Scene, SceneSpec, Surface, builtin_surfaces, exact, impact,
};
use std::f64::consts::PI;

fn wet(surface: &Surface, adhesion: bool, contact: Contact) -> Scene {
    let spec = SceneSpec {
        meniscus: Some(Meniscus::default()),
        adhesion,
        contact,
        ..SceneSpec::default()
    };
    Scene::new(surface, &spec).unwrap()
}

fn phi(s: f64) -> f64 {
    (-0.5 * s * s).exp() / (2.0 * PI).sqrt()
}

/// The meniscus hold of the GW ensemble at h [N], summed over the summits:
/// N phi(s) ds summits at height s, each wetted one (s > h - t_m0) holding
/// with 2 pi R gamma_L (1 + cos theta) (no GW integral used).
fn hold_by_quadrature(s: &Surface, m: &Meniscus, area: f64, h: f64) -> f64 {
    let t_m0 = m.mobile_fraction * s.t / s.sigma;
    let one = 2.0 * PI * s.r * m.tension * (1.0 + m.angle.to_radians().cos());
    let lo = h - t_m0;
    let wetted = composite(gl8(), lo, lo.max(-7.0) + 14.0, |_| 0.1, phi);
    s.eta * area * one * wetted
}

#[test]
fn the_gw_hold_is_the_sum_over_the_wetted_summits() {
    let m = Meniscus::default();
    for s in builtin_surfaces() {
        let scene = wet(&s, false, Contact::Gw);
        let law = scene.law();
        let fs = scene.force_scale();
        let coef = 2.0 * PI * 2.0 * s.eta * s.r * m.tension / s.k;
        for k in -40..=40 {
            let h = k as f64 * 0.25;
            let p =
                (law.force(h, 0.0, Branch::Load, h) - law.force(h, 0.0, Branch::Unload, h)) * fs;
            let want = hold_by_quadrature(&s, &m, SceneSpec::default().area, h);
            assert!(
                (p - want).abs() <= 1e-11 * coef * fs,
                "{} h = {h}: {p} vs {want}",
                s.name
            );
        }
    }
}

#[test]
fn the_meniscus_work_is_the_hold_integrated_out_to_the_start_gap() {
    let m = Meniscus::default();
    let area = SceneSpec::default().area;
    for s in builtin_surfaces() {
        let scene = wet(&s, true, Contact::Gw);
        let h0 = scene.dimless().h0;
        for v in [0.1, 0.5, 1.0] {
            let r = impact(&scene, v, None).unwrap();
            let w = r.meniscus_work.unwrap();
            // integral_{d_min}^{d0} P_m dd, P_m summed over the summits
            let want = s.sigma
                * composite(
                    gl8(),
                    r.h_min,
                    h0,
                    |_| 0.05,
                    |h| hold_by_quadrature(&s, &m, area, h),
                );
            assert!(
                (w - want).abs() <= 1e-10 * want,
                "{} {v} m/s: {w} vs {want}",
                s.name
            );
        }
    }
}

/// One wetted summit holds with 4 pi R gamma_L at theta = 0: 2.2803e-6 N on
/// the smooth HDI (R = 7.561 um, gamma_L = 0.024 N/m), on the sphere while
/// it touches and while its gap is below the film, not beyond.
#[test]
fn one_summit_holds_with_4_pi_r_gamma_l() {
    let s = &builtin_surfaces()[0];
    let scene = wet(s, false, Contact::Sphere);
    let law = scene.law();
    let t0 = s.t / s.sigma;
    let hold = |h: f64| {
        (law.force(h, 0.0, Branch::Load, h) - law.force(h, 0.0, Branch::Unload, h))
            * scene.force_scale()
    };
    let want = 4.0 * PI * s.r * 0.024;
    assert!((want - 2.2803e-6).abs() < 5e-11, "{want}");
    for h in [-3.0, -0.1, 0.5 * t0, 0.999 * t0] {
        assert!(
            (hold(h) - want).abs() <= 1e-15 * want * 4.0,
            "h = {h}: {}",
            hold(h)
        );
    }
    for h in [t0, 1.001 * t0, 2.0 * t0] {
        assert_eq!(hold(h), 0.0, "h = {h}");
    }
}

/// gamma_L = 0: every number of an impact as without the meniscus, bit for
/// bit, with and without the LJ adhesion, both engines (the stuck case too).
#[test]
fn a_meniscus_of_no_tension_is_no_meniscus() {
    for s in builtin_surfaces() {
        for adhesion in [true, false] {
            let plain = SceneSpec {
                adhesion,
                ..SceneSpec::default()
            };
            let dry = SceneSpec {
                meniscus: Some(Meniscus {
                    tension: 0.0,
                    ..Meniscus::default()
                }),
                ..plain.clone()
            };
            let (a, b) = (
                Scene::new(&s, &plain).unwrap(),
                Scene::new(&s, &dry).unwrap(),
            );
            for v in [0.003, 0.03, 0.2, 1.0] {
                let (x, y) = (impact(&a, v, None).unwrap(), impact(&b, v, None).unwrap());
                assert_eq!(y.meniscus_work, Some(0.0));
                assert_eq!(
                    Impact {
                        meniscus_work: None,
                        ..y
                    },
                    x,
                    "{} {v} m/s adhesion {adhesion}",
                    s.name
                );
                // (Debug: the shortest round-trip text of every number, so equal
                // texts are equal bits, and the NaNs of the stays compare)
                assert_eq!(
                    format!("{:?}", exact(&a, v).unwrap()),
                    format!("{:?}", exact(&b, v).unwrap())
                );
            }
        }
    }
}

/// KE_in - KE_out = gamma's pull-off work + W_m on every single-bounce
/// rebound (no other loss in the elastic law), W_l = 2 pi A0 B0 [I_1(h_min)
/// - I_1(h0)] A_n K sigma by its own quadrature.
#[test]
fn the_energy_balance_holds_on_rebounds() {
    let mass = SceneSpec::default().mass;
    let area = SceneSpec::default().area;
    for s in builtin_surfaces() {
        let scene = wet(&s, true, Contact::Gw);
        let h0 = scene.dimless().h0;
        let i1 = |h: f64| composite(gl8(), h, h.max(-7.0) + 14.0, |_| 0.1, |x| (x - h) * phi(x));
        let one = 2.0 * PI * s.r * s.gamma;
        for v in [0.1, 0.2, 0.5, 1.0] {
            let r = impact(&scene, v, None).unwrap();
            assert_eq!((r.outcome, r.reversals), (Outcome::Rebound, 1));
            let w_l = s.eta * area * one * s.sigma * (i1(r.h_min) - i1(h0));
            let lost = 0.5 * mass * (v * v - r.v_out * r.v_out);
            let w_m = r.meniscus_work.unwrap();
            let ke = 0.5 * mass * v * v;
            assert!(
                (lost - w_l - w_m).abs() <= 2e-9 * ke,
                "{} {v} m/s: lost {lost}, W_l {w_l}, W_m {w_m}",
                s.name
            );
            assert!(w_m > 0.0);
        }
    }
}

/// The ODE against the exact solution with the meniscus: e at the default
/// accuracy, both contacts, with and without the LJ adhesion; the threshold
/// to its bracket.
#[test]
fn the_ode_is_the_exact_solution() {
    for s in builtin_surfaces() {
        for (contact, speeds) in [
            (Contact::Gw, [0.06, 0.2, 0.5, 1.0]),
            (Contact::Sphere, [5e-4, 2e-3, 1e-2, 0.1]),
        ] {
            for adhesion in [true, false] {
                let scene = wet(&s, adhesion, contact);
                for v in speeds {
                    let (o, x) = (impact(&scene, v, None).unwrap(), exact(&scene, v).unwrap());
                    assert_eq!(o.outcome, x.outcome, "{} {contact} {v}", s.name);
                    assert!(
                        (o.e - x.e).abs() <= 1e-9,
                        "{} {contact} {v} m/s adhesion {adhesion}: {} vs {}",
                        s.name,
                        o.e,
                        x.e
                    );
                }
            }
        }
        let scene = wet(&s, true, Contact::Gw);
        let find = |exact_engine: bool| {
            gwimpact::studies::threshold::find(1e-3, 1.0, 1e-9, |v| {
                Ok(if exact_engine {
                    exact(&scene, v)?.outcome
                } else {
                    impact(&scene, v, None)?.outcome
                } == Outcome::Rebound)
            })
            .unwrap()
            .v_crit
        };
        let (ode, ex) = (find(false), find(true));
        assert!((ode - ex).abs() <= 2e-9 * ex, "{}: {ode} vs {ex}", s.name);
    }
}

/// The meniscus only takes energy: without the LJ adhesion e <= 1 and W_m >= 0
/// at every speed, by both engines.
#[test]
fn no_energy_is_created() {
    for s in builtin_surfaces() {
        for contact in [Contact::Gw, Contact::Sphere] {
            let scene = wet(&s, false, contact);
            for k in 0..12 {
                let v = 1e-3 * 2f64.powi(k);
                let r = impact(&scene, v, None).unwrap();
                assert!(
                    r.e <= 1.0 && r.meniscus_work.unwrap() >= 0.0,
                    "{} {v}",
                    s.name
                );
                assert!(exact(&scene, v).unwrap().e <= 1.0, "{} {v}", s.name);
            }
        }
    }
}

const BIN: &str = env!("CARGO_BIN_EXE_gwimpact");

fn gwimpact(args: &[&str]) -> std::process::Output {
    std::process::Command::new(BIN).args(args).output().unwrap()
}

/// `fit` recovers the gamma_L that made noise-free data (the exact engine's
/// e at 12 speeds with gamma_L = 0.02 N/m), starting from the default 0.024;
/// the fit stops at its own tolerance, well inside 1e-6 relative.
#[test]
fn fit_recovers_the_lubricant_tension() {
    let dir = std::env::temp_dir().join(format!("gwimpact-meniscus-fit-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (sweep, data, fit) = (
        dir.join("sweep.csv"),
        dir.join("data.csv"),
        dir.join("fit.csv"),
    );
    let base = [
        "--surface",
        "intermediate",
        "--meniscus",
        "--engine",
        "exact",
    ];
    let out = gwimpact(
        &[
            &["sweep"][..],
            &base,
            &[
                "--lubricant-tension",
                "0.02",
                "--v-min",
                "0.06",
                "--v-max",
                "0.6",
            ],
            &["--points", "12", "--out", sweep.to_str().unwrap()],
        ]
        .concat(),
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(&sweep).unwrap();
    let mut lines = text.lines();
    let head: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |name: &str| head.iter().position(|h| *h == name).unwrap();
    let (v, e) = (col("velocity"), col("e"));
    let mut csv = String::from("velocity,e,e_err\n");
    for l in lines {
        let cells: Vec<&str> = l.split(',').collect();
        csv.push_str(&format!("{},{},0.002\n", cells[v], cells[e]));
    }
    std::fs::write(&data, csv).unwrap();
    let out = gwimpact(
        &[
            &["fit"][..],
            &base,
            &["--data", data.to_str().unwrap()],
            &["--fit", "lubricant_tension=0.001:0.1:log"],
            &["--out", fit.to_str().unwrap()],
        ]
        .concat(),
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(&fit).unwrap();
    let mut rows = text.lines().filter(|l| !l.starts_with('#'));
    let head: Vec<&str> = rows.next().unwrap().split(',').collect();
    let row: Vec<&str> = rows.next().unwrap().split(',').collect();
    let at = head.iter().position(|h| *h == "estimate").unwrap();
    let estimate: f64 = row[at].parse().unwrap();
    assert!((estimate / 0.02 - 1.0).abs() < 1e-6, "{estimate}");
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Bad input: one line naming the flag and value, exit 2, before any work.
#[test]
fn bad_meniscus_input_is_refused_with_one_line() {
    let mut surfaces = std::env::temp_dir();
    surfaces.push(format!("gwimpact-meniscus-{}.csv", std::process::id()));
    std::fs::write(
        &surfaces,
        "name,eta,R,sigma,gamma,K,Y,eps\nx,17.955e12,7.561e-6,0.246e-9,0.09,148.79e9,2.5e9,4e-10\n",
    )
    .unwrap();
    let s = surfaces.to_str().unwrap();
    for (args, says) in [
        (
            &["--meniscus", "--lubricant-tension", "-1"][..],
            "lubricant-tension = -1",
        ),
        (
            &["--meniscus", "--contact-angle", "90"],
            "contact-angle = 90: must be in [0, 90)",
        ),
        (
            &["--meniscus", "--contact-angle", "-5"],
            "contact-angle = -5",
        ),
        (
            &["--meniscus", "--mobile-fraction", "1.5"],
            "mobile-fraction = 1.5",
        ),
        (&["--lubricant-tension", "0.03"], "switch it on"),
        (
            &["--meniscus", "--asperity", "kogut-etsion"],
            "kogut-etsion summits are not combined",
        ),
        (
            &["--meniscus", "--surfaces", s, "--surface", "x"],
            "has t = 0",
        ),
    ] {
        let base = ["simulate", "--velocity", "0.5"];
        let surface: &[&str] = if args.contains(&"--surfaces") {
            &[]
        } else {
            &["--surface", "smooth"]
        };
        let out = gwimpact(&[&base[..], surface, args].concat());
        let err = String::from_utf8(out.stderr).unwrap();
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
        assert!(err.contains(says), "{args:?}: {err}");
        assert!(out.stdout.is_empty(), "{args:?}");
    }
    std::fs::remove_file(&surfaces).unwrap();
}

/// A map over the lubricant tension against sigma: v_c rises with gamma_L on
/// every row (the meniscus only holds more), the e map's rows carry
/// `meniscus_work`, and the axis without `--meniscus` is refused.
#[test]
fn a_map_over_the_lubricant_tension_works() {
    let dir = std::env::temp_dir().join(format!("gwimpact-meniscus-map-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (vc, e) = (dir.join("vc.csv"), dir.join("e.csv"));
    let axes = [
        "--x",
        "lubricant_tension=0:0.03:3",
        "--y",
        "sigma=2e-10:3e-10:2",
    ];
    let out = gwimpact(
        &[
            &["map", "--surface", "smooth", "--meniscus"][..],
            &axes,
            &["--out", vc.to_str().unwrap()],
        ]
        .concat(),
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(&vc).unwrap();
    let mut rows = text.lines().filter(|l| !l.starts_with('#'));
    let head: Vec<&str> = rows.next().unwrap().split(',').collect();
    let at = head.iter().position(|h| *h == "v_crit").unwrap();
    let v: Vec<f64> = rows
        .map(|l| l.split(',').nth(at).unwrap().parse().unwrap())
        .collect();
    assert_eq!(v.len(), 6);
    for row in v.chunks(3) {
        assert!(row[0] < row[1] && row[1] < row[2], "{row:?}");
    }
    // the file's own command line (its first line) makes the same map again:
    // it must say --meniscus, or the constants it names are refused
    let again = dir.join("again.csv");
    let line = text
        .lines()
        .next()
        .unwrap()
        .strip_prefix("# gwimpact ")
        .unwrap();
    let mut args: Vec<&str> = line.split_whitespace().collect();
    args.extend(["--out", again.to_str().unwrap()]);
    let out = gwimpact(&args);
    assert!(
        out.status.success(),
        "{line}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let rows = |t: &str| -> Vec<String> {
        let data = t.lines().filter(|l| !l.starts_with('#'));
        data.map(str::to_owned).collect()
    };
    let again = std::fs::read_to_string(&again).unwrap();
    assert_eq!(rows(&text), rows(&again));
    let out = gwimpact(
        &[
            &[
                "map",
                "--surface",
                "smooth",
                "--meniscus",
                "--quantity",
                "e",
                "--velocity",
                "0.2",
            ][..],
            &axes,
            &["--out", e.to_str().unwrap()],
        ]
        .concat(),
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(&e).unwrap();
    let head = text.lines().find(|l| !l.starts_with('#')).unwrap();
    assert!(head.split(',').any(|c| c == "meniscus_work"), "{head}");
    let out = gwimpact(
        &[
            &["map", "--surface", "smooth", "--out", e.to_str().unwrap()][..],
            &axes,
        ]
        .concat(),
    );
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("meniscus"));
    std::fs::remove_dir_all(&dir).unwrap();
}
