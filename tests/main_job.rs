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
