//! `touchdown --ramp R` (docs/MODEL.md section 15): the energy balance
//! closes from the output row alone, the dynamic touchdown and takeoff
//! converge to the folds as the rate falls, and bad input is refused in one
//! line (exit 2) before any work.

mod common;
use common::*;
use gwimpact::dynamics::{BearingSpec, Scene, SceneSpec};
use gwimpact::input::builtin_surfaces;
use gwimpact::studies::touchdown::folds;
use gwimpact::studies::touchdown::ramp::{Protocol, RampSpec, run};

fn scene(name: &str) -> Scene {
    let s = builtin_surfaces()
        .into_iter()
        .find(|s| s.name == name)
        .unwrap();
    let spec = SceneSpec {
        area: 1.5e-9,
        bearing: Some(BearingSpec::linear(5e5, 0.05)),
        ..SceneSpec::default()
    };
    Scene::new(&s, &spec).unwrap()
}

/// `touchdown --ramp 1e-4` on the smooth HDI with a 5e5 Hz bearing on
/// A_n = 1.5e-9 m^2 (the scene of [`scene`] and of `td`'s refusals).
const RAMP: [&str; 9] = [
    "touchdown",
    "--surface",
    "smooth",
    "--area",
    "1.5e-9",
    "--bearing-frequency",
    "5e5",
    "--ramp",
    "1e-4",
];

fn number(row: &std::collections::HashMap<String, String>, k: &str) -> f64 {
    row[k]
        .parse()
        .unwrap_or_else(|_| panic!("{k} = {:?}", row[k]))
}

/// The balance from the CSV alone, for a linear bearing with and without a
/// damper and preload, and a stiffening one: W_ramp = KE + dU + losses, to
/// 1e-9 of the losses (the integrator's rtol 1e-12 over about 1e4 steps;
/// measured 1e-12), and the row's own residual is that difference.
#[test]
fn the_energy_balance_closes_from_the_output_row() {
    let dir = tempfile::tempdir().unwrap();
    let scenes: [&[&str]; 3] = [
        &[],
        &["--damping", "1e-3", "--preload", "2e-3"],
        &["--bearing-load", "0.1", "--bearing-exponent", "2"],
    ];
    for extra in scenes {
        let out = dir.path().join("r.csv");
        let mut args = RAMP.to_vec();
        args.extend_from_slice(&["--out", out.to_str().unwrap()]);
        args.extend_from_slice(extra);
        ok_in(dir.path(), &args);
        let mut rd = csv::Reader::from_path(&out).unwrap();
        let headers = rd.headers().unwrap().clone();
        let rec = rd.records().next().unwrap().unwrap();
        let row: std::collections::HashMap<String, String> = headers
            .iter()
            .zip(rec.iter())
            .map(|(h, v)| (h.to_string(), v.to_string()))
            .collect();
        let losses = number(&row, "interface_loss")
            + number(&row, "bearing_damping_loss")
            + number(&row, "damper_loss");
        let explained = number(&row, "kinetic_final") + number(&row, "potential_change") + losses;
        let residual = number(&row, "ramp_work") - explained;
        assert!(
            losses > 0.0 && number(&row, "interface_loss") > 0.0,
            "{extra:?}"
        );
        assert!(
            residual.abs() < 1e-9 * losses,
            "{extra:?}: residual {residual:e} of losses {losses:e}"
        );
        let stated = number(&row, "balance_residual");
        assert!((stated - residual).abs() < 1e-12 * losses, "{extra:?}");
        if extra.contains(&"--damping") {
            assert!(number(&row, "damper_loss") > 0.0);
        }
        assert!(number(&row, "contacts") >= 1.0);
    }
}

/// As R falls 10-fold at a time, both dynamic values approach their folds
/// (touchdown below d_TD, takeoff above d_TO), the differences falling
/// monotonically, and at 3e-6 m/s both are within 1 % of the hysteresis.
/// The touchdown's difference falls like R^(2/3) (a saddle-node fold's
/// delay): the exponent over 1e-4 to 1e-5 is within 0.1 of 2/3.
#[test]
fn the_dynamic_values_converge_to_the_folds() {
    let sc = scene("smooth");
    let f = folds(&sc).unwrap();
    let hyst = f.hysteresis();
    let mut last = (f64::INFINITY, f64::INFINITY);
    let mut td = Vec::new();
    for rate in [1e-3, 1e-4, 1e-5, 3e-6] {
        let spec = RampSpec {
            rate,
            top: None,
            bottom: None,
        };
        let p = Protocol::new(&sc, &f, &spec).unwrap();
        let r = run(&sc, &f, &p, false).unwrap();
        let down = f.touchdown.flying - r.touchdown.unwrap();
        let up = r.takeoff.unwrap() - f.takeoff.flying;
        assert!(down > 0.0 && up > 0.0, "{rate}: {down} {up}");
        assert!(
            down < last.0 && up < last.1,
            "{rate}: {down} {up} after {last:?}"
        );
        last = (down, up);
        td.push(down);
        assert!(r.balance.residual().abs() < 1e-9 * r.balance.losses());
    }
    assert!(
        last.0 < 0.01 * hyst && last.1 < 0.01 * hyst,
        "{last:?} of {hyst}"
    );
    let exponent = (td[1] / td[2]).log10();
    assert!((exponent - 2.0 / 3.0).abs() < 0.1, "exponent {exponent}");
}

/// A ramp writes its trace (every step, both legs) and its figure (the
/// dynamic values and where the model holds at the deepest point in its legend).
#[test]
fn a_ramp_writes_its_trace_and_figure() {
    let dir = tempfile::tempdir().unwrap();
    let p = |n: &str| dir.path().join(n).to_str().unwrap().to_string();
    let (trace, plot) = (p("t.csv"), p("f.svg"));
    let mut args = RAMP.to_vec();
    args.extend_from_slice(&["--trace", &trace, "--plot", &plot]);
    ok_in(dir.path(), &args);
    let text = std::fs::read_to_string(&trace).unwrap();
    let header = text.lines().next().unwrap();
    assert_eq!(header, "surface,t,flying_height,spacing,speed,force,leg");
    assert!(text.lines().count() > 1000);
    assert!(text.contains(",down") && text.contains(",up"));
    let svg = std::fs::read_to_string(&plot).unwrap();
    assert!(svg.contains("dynamic touchdown 1.741, takeoff 7.418 nm") && svg.contains("ramp up"));
    // where the model holds at the deepest point (past GW's light contact here)
    assert!(svg.contains("deepest: A_r/A_n 20.8 %, PAST LIMITS"));
}

#[test]
fn a_ramp_rejects_bad_input_before_any_work() {
    check_all(vec![
        td(&["--ramp", "0"], &["ramp = 0", "must be > 0"]),
        td(&["--ramp", "-1e-4"], &["ramp = -0.0001", "must be > 0"]),
        td(&["--ramp", "nan"], &["ramp = NaN", "must be > 0"]),
        td(&["--ramp", "inf"], &["ramp = inf", "must be > 0"]),
        // too slow for the budget: the time it would need, the least rate
        td(
            &["--ramp", "1e-7"],
            &[
                "takes 1.530e-1 s",
                "budget of 1e4 bearing periods",
                "at least 7.652e-7 m/s",
            ],
        ),
        td(
            &["--ramp", "1e-4", "--ramp-top", "1e-9"],
            &["ramp-top = 1e-9", "above the touchdown fold"],
        ),
        td(
            &[
                "--ramp",
                "1e-4",
                "--ramp-top",
                "5e-9",
                "--ramp-bottom",
                "6e-9",
            ],
            &["ramp-bottom = 6e-9", "below the ramp's top"],
        ),
        td(
            &["--ramp-top", "1e-8"],
            &["ramp-top = 1e-8", "needs a ramp rate (--ramp)"],
        ),
        td(&["--ramp", "1e-4,1e-5", "--trace", "t.csv"], &["one rate"]),
        td(
            &["--trace", "t.csv"],
            &["trace = t.csv", "needs a ramp rate (--ramp)"],
        ),
        td(
            &["--ramp-bottom", "2e-9"],
            &["ramp-bottom = 2e-9", "needs a ramp rate (--ramp)"],
        ),
        Case {
            args: strings(&["touchdown", "--surface", "smooth", "--ramp", "1e-4"]),
            ..bad(&[], &["bearing-frequency = none", "is required"])
        },
    ]);
}
