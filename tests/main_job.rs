//! The main job from the library: the built-in scenes in, a report out, with
//! no files and no command line.

use gwimpact::input::{BUILTIN_SCENES, builtin_surfaces, parse_scenes};
use gwimpact::studies::Quiet;
use gwimpact::studies::main_job::{Job, QUOTED_SPEEDS};
use gwimpact::studies::threshold::Termination;
use gwimpact::{Error, Outcome, sweep, velocities};

fn builtin_job() -> Job {
    Job {
        label: "built-in".into(),
        scenes: parse_scenes("built-in", BUILTIN_SCENES).unwrap(),
        surfaces: builtin_surfaces(),
        rel_tol: 1e-6,
        map: None,
        plastic: false,
        surfaces_file: None,
    }
}

#[test]
fn the_builtin_job_runs_every_scene_and_its_thresholds_agree() {
    let job = builtin_job();
    let report = job.run(&Quiet).unwrap();
    assert!(report.failed.is_empty(), "{:?}", report.failed);
    assert_eq!(report.scenes.len(), job.scenes.len());
    for (r, row) in report.scenes.iter().zip(&job.scenes) {
        assert_eq!(r.row.name, row.name);
        assert_eq!(r.sweep.len(), row.points);
        assert_eq!(r.quoted.len(), QUOTED_SPEEDS.len());
        assert_eq!(r.ode.termination, Termination::Converged, "{}", row.name);
        // The bracket is as narrow as asked, and rebound lies above it.
        assert!((r.ode.v_hi - r.ode.v_lo) / r.ode.v_hi <= job.rel_tol);
        // damping and viscoelastic summits are rate-dependent: no exact threshold
        let damped = row.spec.terms.damping.is_some() || row.spec.terms.viscoelastic.is_some();
        match &r.exact {
            // The exact solution's threshold lies in the ODE's final bracket
            // (widened by one bracket width: both are bisections to rel_tol).
            Some(x) => {
                let w = r.ode.v_hi - r.ode.v_lo;
                assert!(
                    x.v_crit > r.ode.v_lo - w && x.v_crit < r.ode.v_hi + w,
                    "{}: exact {} outside ODE bracket [{}, {}]",
                    row.name,
                    x.v_crit,
                    r.ode.v_lo,
                    r.ode.v_hi
                );
                assert!(!damped);
            }
            None => assert!(
                damped,
                "{}: a scene without rate-dependent terms has an exact threshold",
                row.name
            ),
        }
        // The sweep's outcomes agree with the threshold: no rebound below v_lo, rebound above v_hi.
        for i in &r.sweep {
            if i.velocity < r.ode.v_lo {
                assert_ne!(
                    i.outcome,
                    Outcome::Rebound,
                    "{} at {}",
                    row.name,
                    i.velocity
                );
            }
            if i.velocity > r.ode.v_hi {
                assert_eq!(
                    i.outcome,
                    Outcome::Rebound,
                    "{} at {}",
                    row.name,
                    i.velocity
                );
            }
        }
    }
    let used: Vec<&str> = report.curves.iter().map(|(n, _)| n.as_str()).collect();
    assert_eq!(used, ["smooth", "intermediate", "supersmooth"]);
    assert_eq!(report.claims.len(), 7);
}

#[test]
fn the_report_holds_the_same_impacts_as_a_direct_sweep() {
    let job = builtin_job();
    let report = job.run(&Quiet).unwrap();
    let r = &report.scenes[0];
    let vs = velocities(r.row.v_min, r.row.v_max, r.row.points, r.row.log).unwrap();
    assert_eq!(sweep(&r.scene, &vs, &Quiet).unwrap(), r.sweep);
}

#[test]
fn a_bad_scene_is_refused_before_any_work_with_its_line() {
    let mut job = builtin_job();
    job.scenes[2].spec.mass = -1.0;
    let line = job.scenes[2].line;
    let err = job.run(&Quiet).unwrap_err();
    assert!(
        matches!(err, Error::Csv { line: l, .. } if l == line),
        "{err}"
    );
    let text = err.render(gwimpact::error::Naming::Flags);
    assert!(text.contains("mass = -1"), "{text}");
}

/// The bearing scene's section and files agree with each other: every
/// transition is a row of the CSV and of the summary's table, each bracket
/// is as narrow as asked, the scan's class at every speed outside the
/// brackets is the one the transitions put there, the three runs of the
/// figure are what they stand for, and v_c without the bearing converged.
#[test]
fn the_bearing_scene_section_and_files_agree_with_the_transitions() {
    use gwimpact::output::job::{FigureFiles, write_job};
    use gwimpact::studies::Regime;
    use gwimpact::studies::bearing_job::{SCAN_POINTS, TRANSITION_TOL, V_HI, V_LO};
    let report = builtin_job().run(&Quiet).unwrap();
    assert!(report.failed.is_empty(), "{:?}", report.failed);
    let b = report
        .bearing
        .as_ref()
        .expect("the built-in surfaces have smooth");
    let dir = tempfile::tempdir().unwrap();
    write_job(&report, dir.path(), 1.0, &FigureFiles::default()).unwrap();
    let read = |f: &str| std::fs::read_to_string(dir.path().join(f)).unwrap();

    // the transitions: as many CSV rows and table rows, brackets as asked
    let list = &b.transitions.list;
    assert!(list.len() >= 3, "{list:?}");
    let csv = read("bearing_transitions.csv");
    assert_eq!(csv.lines().count(), list.len() + 1);
    let summary = read("summary.md");
    let section = &summary[summary.find("## Air bearing scene").expect("the section")..];
    for (k, x) in list.iter().enumerate() {
        assert!(x.v_lo < x.v_hi && (x.v_hi - x.v_lo) / x.v_hi <= TRANSITION_TOL);
        assert!(V_LO <= x.v_lo && x.v_hi <= V_HI);
        assert_ne!(x.below.0, x.above.0);
        let row = format!("| {} | ", k + 1);
        assert!(section.contains(&row), "no table row {row}");
    }
    for pair in list.windows(2) {
        // each transition starts from the class the one before it ends in
        assert!(pair[0].v_hi <= pair[1].v_lo);
        assert_eq!(pair[0].above.0, pair[1].below.0);
    }
    // flies, stuck and several contacts all occur
    let outcomes: Vec<Regime> = b.outcomes().iter().map(|o| o.0).collect();
    assert!(outcomes.contains(&Regime::Flies) && outcomes.contains(&Regime::Stuck));
    assert!(b.contacts_range().1 >= 3);

    // the scan: one row per speed, each speed's class the transitions' there
    assert_eq!(b.scan.len(), SCAN_POINTS);
    assert_eq!(read("bearing_scan.csv").lines().count(), SCAN_POINTS + 1);
    for r in &b.scan {
        let v = r.velocity;
        if list.iter().any(|x| x.v_lo <= v && v <= x.v_hi) {
            continue;
        }
        let expected = list
            .iter()
            .rev()
            .find(|x| x.v_hi < v)
            .map_or(b.transitions.first.0, |x| x.above.0);
        assert_eq!(Regime::of(r), Some(expected), "at {v} m/s");
    }

    // the figure's runs are what they stand for
    let regimes: Vec<_> = b
        .shown
        .iter()
        .map(|s| (s.note, Regime::of(&s.impact), s.contacts.len()))
        .collect();
    assert_eq!(regimes.len(), 3, "{regimes:?}");
    assert_eq!(regimes[0].1, Some(Regime::Flies));
    assert!(regimes[0].2 >= 3, "{regimes:?}");
    assert_eq!(regimes[1].1, Some(Regime::Stuck));
    let most = b.contacts_range().1;
    assert_eq!(regimes[2].2, most, "{regimes:?}");
    let svg = read("bearing.svg");
    for s in &b.shown {
        // each run's legend: its speed, outcome and contacts, then its note
        let n = s.contacts.len();
        let label = format!(
            "{}, {n} contact{}{}",
            s.impact.outcome,
            if n == 1 { "" } else { "s" },
            s.note
        );
        assert!(svg.contains(&label), "{label}");
    }
    assert!(
        svg.contains("force against gap over the"),
        "the loops panel"
    );
    assert!(
        svg.contains("A_r/A_n &gt; 10 %"),
        "the figure says where the model holds"
    );

    // v_c without the bearing converged and is quoted
    assert_eq!(b.without.termination, Termination::Converged);
    assert!(section.contains("v_c = "));
    assert!(section.contains("A_r/A_n > 10 %"));
}
