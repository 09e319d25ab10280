//! The speed targets, on the default scene (smooth HDI, 0.05 m/s, defaults):
//! one force evaluation (<= 30 ns), one impact at the default tolerance with
//! |e - e_exact| <= 1e-8 (<= 100 us, table build excluded), one exact-solution
//! impact, the table builds (every piece, and the pieces one impact visits), and a 1000-velocity sweep including the table build.
//! The accuracy-matched targets, at `SolverSettings::for_accuracy(1e-8)` (checked against the exact
//! solution before timing): one impact at 0.05 m/s (<= 30 us), the 5-reversal
//! sticking case near v_c at 0.03 m/s (<= 120 us), one impact at 5 m/s (<= 60 us),
//! and the first against ode_solvers used leanly on the same force (<= 1.3x).
//!
//! The elastic-plastic laws: a yielding impact against the elastic one of the same scene.
//! Viscoelastic summits: an impact against the elastic one of the same scene
//! (target: at most 3x), on the GW ensemble (A = 1e-9 s, the main job's) and the
//! sphere (x = 0.5), with and without adhesion.
//!
//! The lubricant meniscus: an impact with `--meniscus` against the elastic one
//! of the same scene at 0.1 m/s (both rebound on one bounce), by each engine
//! (target: at most 1.2x; its hold is folded into the unload tables).
//!
//! A fit of 2 parameters to 20 speeds (docs/fit.md's example: gamma and eps,
//! intermediate surface) by each engine, in a warm process: the Psi
//! convolutions of the eps values it visits are cached between iterations
//! (`model::gw::tables`), as for repeated fits from Python; a CLI fit pays
//! them once (docs/fit.md gives those timings).
//!
//! The air bearing (group `bearing`, 1500 um^2 pad): a run that flies after
//! 3 contacts (500 kHz, 0.05 m/s); a run certified at the start (300 kHz,
//! 0.5 mm/s: too small a disturbance to reach the zone; target: less than one
//! impact today, timed beside it in the same group); and the free flight's
//! accepted steps per bearing period at `--accuracy 1e-8` (target <= 20),
//! printed from a contact-free run's n_steps (1 mm/s, no adhesion, 100
//! periods, the horizon rule). A large swing (500 kHz, 0.5 m/s, 13
//! contacts) and one impact of the same pad today, whose ratio per contact
//! is the contact's cost (target 1.3x): read it off the `contact_cost`
//! example, which times the same runs (benches/scenes/contact_cost.rs)
//! interleaved, and a contact-free flight of the same scene (1 mm/s, 100
//! periods) for the free flight's cost (docs/performance.md, "The air
//! bearing's sweep and contacts").
//!
//! The exact engine's bearing run at zeta_b = 0, per contact (target: under
//! 10 us), beside the ODE's same run.
//!
//! Touchdown and takeoff: one evaluation for a new scene (tables included)
//! and once its tables exist, and a 50 x 50 grid of the hysteresis.
//!
//! Run: `cargo bench --bench speed` (medians are criterion's "time" middle value).

#[path = "scenes/exact_bearing.rs"]
mod scenes;

#[path = "scenes/contact_cost.rs"]
mod contact_cost;

use criterion::{BatchSize, Criterion, criterion_group, criterion_main};
use gwimpact::model::gw::tables::TABLE_LAYOUT;
use gwimpact::model::{Asperity, Branch, Energy, Meniscus};
use gwimpact::studies::Quiet;
use gwimpact::{
    Contact, Scene, SceneSpec, SolverSettings, Surface, builtin_surfaces, exact, impact, sweep,
    velocities,
};
use std::hint::black_box;
use std::sync::Arc;
use std::time::Duration;

/// The default impact speed [m/s].
const V: f64 = 0.05;

fn scene() -> Scene {
    Scene::new(&builtin_surfaces()[0], &SceneSpec::default()).unwrap()
}

fn force(c: &mut Criterion) {
    let s = scene();
    let law = s.elastic();
    // 1024 separations across the range an impact visits, cycled.
    let hs: Vec<f64> = (0..1024).map(|k| -8.0 + 34.0 * k as f64 / 1024.0).collect();
    let mut k = 0;
    c.bench_function("force/f_load (one evaluation)", |b| {
        b.iter(|| {
            k = (k + 1) & 1023;
            black_box(law.load(black_box(hs[k])))
        })
    });
    c.bench_function("force/f_unload (one evaluation)", |b| {
        b.iter(|| {
            k = (k + 1) & 1023;
            black_box(law.unload(black_box(hs[k])))
        })
    });
    c.bench_function("force/f_load deep in contact (h = -120)", |b| {
        b.iter(|| black_box(law.load(black_box(-120.0))))
    });
}

/// Evaluates `f` once in each piece of the GW tables, so that every piece is built.
fn touch_every_piece(mut f: impl FnMut(f64)) {
    let (lo, hi) = (TABLE_LAYOUT.lo, TABLE_LAYOUT.hi);
    let w = (hi - lo) / TABLE_LAYOUT.pieces as f64;
    for i in 0..TABLE_LAYOUT.pieces {
        f(lo + (i as f64 + 0.5) * w);
    }
}

fn tables(c: &mut Criterion) {
    let surface = &builtin_surfaces()[0];
    let spec = SceneSpec::default();
    // The universal I_n node values are stored, and the eps0-dependent
    // convolutions are cached per process (computed here, by this scene), so
    // the builds below time the coefficients from cached node values.
    let s = Scene::new(surface, &spec).unwrap();
    touch_every_piece(|h| {
        black_box((s.elastic().unload(h), s.energy().eval(h, Branch::Unload)));
    });
    let law = Arc::new(s.elastic().clone());
    // Pieces are built on first use: these build all 2 x 160 of one surface.
    c.bench_function("build/force tables (one surface, every piece)", |b| {
        b.iter(|| {
            let s = Scene::new(black_box(surface), &spec).unwrap();
            touch_every_piece(|h| {
                black_box((s.elastic().load(h), s.elastic().unload(h)));
            });
        })
    });
    c.bench_function("build/energy tables (one surface, every piece)", |b| {
        b.iter(|| {
            let e = Energy::new(law.clone());
            touch_every_piece(|h| {
                black_box((e.eval(h, Branch::Load), e.eval(h, Branch::Unload)));
            });
        })
    });
    // What one simulate call pays: the pieces between h0 and h_min.
    c.bench_function(
        "build/the force pieces one impact visits, and the impact (smooth, 0.05 m/s)",
        |b| {
            b.iter(|| {
                let s = Scene::new(black_box(surface), &spec).unwrap();
                black_box(impact(&s, V, None).unwrap())
            })
        },
    );
}

fn impacts(c: &mut Criterion) {
    let s = scene();
    let err = (impact(&s, V, None).unwrap().e - exact(&s, V).unwrap().e).abs();
    assert!(
        err <= 1e-8,
        "default tolerance must give |e - e_exact| <= 1e-8, got {err:e}"
    );
    eprintln!("default scene: |e - e_exact| = {err:.3e}");
    c.bench_function("impact/simulate (ODE + e_energy + e_paper + yield)", |b| {
        b.iter(|| black_box(impact(&s, black_box(V), None).unwrap()))
    });
    c.bench_function("impact/exact energy solution", |b| {
        b.iter(|| black_box(exact(&s, black_box(V)).unwrap()))
    });
    // deep in contact: h_min = -220 at 5 m/s, -15000 at 1000 m/s (the fastest accepted)
    for v in [5.0, 1000.0] {
        c.bench_function(&format!("impact/exact energy solution {v} m/s"), |b| {
            b.iter(|| black_box(exact(&s, black_box(v)).unwrap()))
        });
    }
    c.bench_function("impact/simulate stuck case (0.03 m/s, 4 reversals)", |b| {
        b.iter(|| black_box(impact(&s, black_box(0.03), None).unwrap()))
    });
}

/// The meniscus against the elastic law, same scene and speed (module documentation).
fn meniscus(c: &mut Criterion) {
    let v = 0.1;
    let elastic = scene();
    let spec = SceneSpec {
        meniscus: Some(Meniscus::default()),
        ..SceneSpec::default()
    };
    let wet = Scene::new(&builtin_surfaces()[0], &spec).unwrap();
    for s in [&elastic, &wet] {
        // warm the tables the impact visits, so neither timing builds them
        impact(s, v, None).unwrap();
        exact(s, v).unwrap();
    }
    let mut group = c.benchmark_group("meniscus");
    for (name, s) in [("elastic", &elastic), ("meniscus", &wet)] {
        group.bench_function(format!("{name} impact 0.1 m/s (ODE)"), |b| {
            b.iter(|| black_box(impact(s, black_box(v), None).unwrap()))
        });
        group.bench_function(format!("{name} impact 0.1 m/s (exact)"), |b| {
            b.iter(|| black_box(exact(s, black_box(v)).unwrap()))
        });
    }
    group.finish();
}

/// One impact at `SolverSettings::for_accuracy(1e-8)`, its error checked first.
fn accuracy_1e8(c: &mut Criterion) {
    let spec = SceneSpec {
        solver: SolverSettings::for_accuracy(1e-8).unwrap(),
        ..SceneSpec::default()
    };
    let s = Scene::new(&builtin_surfaces()[0], &spec).unwrap();
    for (name, v) in [
        ("impact/accuracy 1e-8 (smooth, 0.05 m/s)", V),
        ("impact/stuck near v_c (0.03 m/s)", 0.03),
        ("impact/5 m/s accuracy 1e-8", 5.0),
    ] {
        let (r, x) = (impact(&s, v, None).unwrap(), exact(&s, v).unwrap());
        assert_eq!((r.outcome, r.reversals), (x.outcome, x.reversals), "{name}");
        let err = (r.e - x.e).abs();
        assert!(err <= 1e-8, "{name}: |e - e_exact| = {err:e}");
        eprintln!(
            "{name}: {} reversals, |e - e_exact| = {err:.3e}, {} evaluations",
            r.reversals, r.stats.n_eval
        );
        c.bench_function(name, |b| {
            b.iter(|| black_box(impact(&s, black_box(v), None).unwrap()))
        });
    }
}

/// The same impact as `impact/accuracy 1e-8` with ode_solvers used leanly:
/// the same force (the law's tables), Dop853 as gwimpact runs it
/// ([`gwimpact::dynamics::dop853`]: the same tolerances and controller,
/// stiffness detection off, sparse output),
/// but nothing else: no event location (the approach stops at the step where
/// h' changes sign and the rebound starts from that step's end, the run stops
/// at the step that passes h0), no energy check, no step cap, no contact time.
/// Its e is off by far more than 1e-8; it is the cost floor of the stepping.
struct Lean<'a> {
    law: &'a dyn gwimpact::model::Law,
    branch: Branch,
    preload: f64,
    h0: f64,
}

impl ode_solvers::System<f64, ode_solvers::Vector2<f64>> for Lean<'_> {
    fn system(&self, _t: f64, y: &ode_solvers::Vector2<f64>, dy: &mut ode_solvers::Vector2<f64>) {
        dy[0] = y[1];
        dy[1] = self.law.force(y[0], y[1], self.branch, f64::INFINITY) - self.preload;
    }

    fn solout(
        &mut self,
        _t: f64,
        y: &ode_solvers::Vector2<f64>,
        _dy: &ode_solvers::Vector2<f64>,
    ) -> bool {
        match self.branch {
            Branch::Load => y[1] >= 0.0,
            Branch::Unload => y[0] >= self.h0,
        }
    }
}

/// One lean impact (see [`Lean`]): (V_out / V_in, evaluations).
fn lean_impact(s: &Scene, velocity: f64) -> (f64, u32) {
    let d = s.dimless();
    let (rtol, atol) = (s.spec().solver.rtol, s.spec().solver.atol);
    let v_in = velocity / s.velocity_scale();
    let mut y = ode_solvers::Vector2::new(d.h0, -v_in);
    let (mut t, mut evals) = (0.0, 0);
    for branch in [Branch::Load, Branch::Unload] {
        let lean = Lean {
            law: s.law(),
            branch,
            preload: d.preload,
            h0: d.h0,
        };
        let mut solver = gwimpact::dynamics::dop853(
            lean,
            (t, d.max_time),
            y,
            (rtol, atol),
            (f64::INFINITY, 0.0),
            200_000,
        );
        evals += solver.integrate().unwrap().num_eval;
        t = *solver.x_out().last().unwrap();
        y = *solver.y_out().last().unwrap();
    }
    (y[1] / v_in, evals)
}

fn lean(c: &mut Criterion) {
    let spec = SceneSpec {
        solver: SolverSettings::for_accuracy(1e-8).unwrap(),
        ..SceneSpec::default()
    };
    let s = Scene::new(&builtin_surfaces()[0], &spec).unwrap();
    let (e, evals) = lean_impact(&s, V);
    let x = exact(&s, V).unwrap();
    eprintln!(
        "lean ode_solvers impact: e = {e:.9} (exact {:.9}), {evals} evaluations",
        x.e
    );
    c.bench_function(
        "impact/ode_solvers used leanly (accuracy 1e-8 tolerances)",
        |b| b.iter(|| black_box(lean_impact(&s, black_box(V)))),
    );
}

/// A yielding impact against the elastic one of the same scene
/// (the rough surface: sigma = 5 nm, the rest smooth; start gap 40 nm),
/// and Thornton's sphere against the elastic sphere.
fn plastic(c: &mut Criterion) {
    let rough = Surface {
        name: "rough".into(),
        sigma: 5e-9,
        ..builtin_surfaces()[0].clone()
    };
    for (law, v) in [
        (Asperity::Elastic, 1.0),
        (Asperity::KogutEtsion, 1.0),
        (Asperity::Elastic, 3.0),
        (Asperity::KogutEtsion, 3.0),
    ] {
        let spec = SceneSpec {
            asperity: law,
            start_gap: 4e-8,
            ..SceneSpec::default()
        };
        let s = Scene::new(&rough, &spec).unwrap();
        let _ = impact(&s, v, None).unwrap(); // tables built before timing
        c.bench_function(&format!("plastic/gw rough {law} {v} m/s"), |b| {
            b.iter(|| black_box(impact(&s, black_box(v), None).unwrap()))
        });
        if v == 1.0 {
            // the first impact of a scene: every table piece it visits is built
            let mut group = c.benchmark_group("plastic");
            group.sample_size(10);
            group.bench_function(format!("gw rough {law} {v} m/s incl. table build"), |b| {
                b.iter_batched(
                    || Scene::new(&rough, &spec).unwrap(),
                    |s| black_box(impact(&s, black_box(v), None).unwrap()),
                    BatchSize::PerIteration,
                )
            });
            group.finish();
        }
    }
    for law in [Asperity::Elastic, Asperity::Thornton] {
        let spec = SceneSpec {
            asperity: law,
            contact: Contact::Sphere,
            ..SceneSpec::default()
        };
        let s = Scene::new(&builtin_surfaces()[0], &spec).unwrap();
        c.bench_function(&format!("plastic/sphere {law} 0.3 m/s"), |b| {
            b.iter(|| black_box(impact(&s, black_box(0.3), None).unwrap()))
        });
    }
}

fn viscoelastic(c: &mut Criterion) {
    use gwimpact::dynamics::Terms;
    let smooth = &builtin_surfaces()[0];
    let sphere_a = gwimpact::studies::validation::a_for_x(smooth, 1.6e-6, 0.3, 0.5);
    for (contact, adhesion, a, v) in [
        (Contact::Gw, true, 1e-9, 0.3),
        (Contact::Gw, true, 1e-9, 3.0),
        (Contact::Gw, false, 1e-9, 0.3),
        (Contact::Sphere, false, sphere_a, 0.3),
    ] {
        for viscoelastic in [None, Some(a)] {
            let spec = SceneSpec {
                contact,
                adhesion,
                terms: Terms {
                    viscoelastic,
                    ..Terms::default()
                },
                ..SceneSpec::default()
            };
            let s = Scene::new(smooth, &spec).unwrap();
            let _ = impact(&s, v, None).unwrap(); // tables built before timing
            let law = if viscoelastic.is_some() {
                "viscoelastic"
            } else {
                "elastic"
            };
            let adh = if adhesion { "adhesion" } else { "no adhesion" };
            c.bench_function(
                &format!("viscoelastic/{contact} {adh} {v} m/s {law}"),
                |b| b.iter(|| black_box(impact(&s, black_box(v), None).unwrap())),
            );
        }
    }
}

fn sweep_1000(c: &mut Criterion) {
    let surface = &builtin_surfaces()[0];
    let spec = SceneSpec::default();
    let vs = velocities(1e-3, 1.0, 1000, true).unwrap();
    let mut group = c.benchmark_group("sweep");
    group
        .sample_size(10)
        .measurement_time(Duration::from_secs(8));
    group.bench_function("1000 velocities incl. table build (all cores)", |b| {
        b.iter_batched(
            || (),
            |_| {
                let s = Scene::new(surface, &spec).unwrap();
                black_box(sweep(&s, &vs, &Quiet).unwrap())
            },
            BatchSize::PerIteration,
        )
    });
    group.finish();
}

fn fit_by_engine(c: &mut Criterion) {
    use gwimpact::Engine;
    use gwimpact::studies::fit::{FitData, FitParam, FitSpec, fit};
    use gwimpact::studies::threshold::{DEFAULT_REL_TOL, DEFAULT_V_HI, DEFAULT_V_LO};
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/fit_example.csv");
    let data = FitData::parse(path, &std::fs::read_to_string(path).unwrap()).unwrap();
    let surfaces = builtin_surfaces();
    let surface = surfaces.iter().find(|s| s.name == "intermediate").unwrap();
    let params = ["gamma=0.01:1:log", "eps=1e-10:1e-9:log"]
        .map(|p| FitParam::parse(p).unwrap())
        .to_vec();
    let mut group = c.benchmark_group("fit");
    group
        .sample_size(10)
        .measurement_time(Duration::from_secs(10));
    for engine in [Engine::Ode, Engine::Exact] {
        let spec = FitSpec {
            surface: surface.clone(),
            scene: SceneSpec::default(),
            params: params.clone(),
            data: data.clone(),
            engine,
            v_lo: DEFAULT_V_LO,
            v_hi: DEFAULT_V_HI,
            rel_tol: DEFAULT_REL_TOL,
            surfaces_file: None,
        };
        spec.check().unwrap();
        group.bench_function(
            format!("2 parameters, 20 speeds, {engine} (all cores)"),
            |b| b.iter(|| black_box(fit(&spec, &Quiet).unwrap())),
        );
    }
    group.finish();
}

/// The air bearing's runs (module documentation).
fn bearing(c: &mut Criterion) {
    use gwimpact::dynamics::{BearingSpec, StopRule, walk};
    let with = |b: BearingSpec, spec: SceneSpec| {
        let spec = SceneSpec {
            area: 1.5e-9,
            bearing: Some(b),
            ..spec
        };
        Scene::new(&builtin_surfaces()[0], &spec).unwrap()
    };
    // free flight: steps per period of a run with no contact to the horizon
    let periods = 100.0;
    let free = with(
        BearingSpec::linear(1e5, 0.05),
        SceneSpec {
            adhesion: false,
            horizon: Some(periods / 1e5),
            solver: SolverSettings::for_accuracy(1e-8).unwrap(),
            ..SceneSpec::default()
        },
    );
    let run = walk(&free, 1e-3, StopRule::Horizon, None).unwrap();
    assert!(run.contacts.is_empty());
    let steps = run.timing.unwrap().stats.n_steps;
    eprintln!(
        "bearing free flight at --accuracy 1e-8: {steps} accepted steps over {periods} periods = {:.2} a period",
        steps as f64 / periods
    );
    let three = with(BearingSpec::linear(5e5, 0.05), SceneSpec::default());
    let start = with(BearingSpec::linear(3e5, 0.05), SceneSpec::default());
    let today = scene();
    let flies = walk(&three, 0.05, StopRule::Flight, None).unwrap();
    assert_eq!(flies.contacts.len(), 3);
    let at_once = walk(&start, 5e-4, StopRule::Flight, None).unwrap();
    assert_eq!(at_once.timing.unwrap().stats.n_steps, 0);
    impact(&today, V, None).unwrap();
    let mut group = c.benchmark_group("bearing");
    group.bench_function("flies after 3 contacts (500 kHz, 0.05 m/s)", |b| {
        b.iter(|| black_box(walk(&three, black_box(0.05), StopRule::Flight, None).unwrap()))
    });
    group.bench_function("certified at the start (300 kHz, 0.5 mm/s)", |b| {
        b.iter(|| black_box(walk(&start, black_box(5e-4), StopRule::Flight, None).unwrap()))
    });
    group.bench_function("one impact today (default scene, 0.05 m/s)", |b| {
        b.iter(|| black_box(impact(&today, black_box(V), None).unwrap()))
    });
    // a large swing, per contact, beside one impact today of the same pad
    // at the same speed (no bearing): the runs of scenes/contact_cost.rs,
    // which the contact_cost example times interleaved (the ratios to read:
    // criterion times one benchmark after the other)
    let swing = contact_cost::swing(None);
    let pad = contact_cost::pad();
    let split = contact_cost::split(&swing);
    eprintln!(
        "bearing large swing (500 kHz, 0.5 m/s, default accuracy): {} contacts, {} accepted steps ({} inside the contacts), {} evaluations; divide its time by {}",
        split.contacts, split.steps, split.steps_in_contact, split.evaluations, split.contacts
    );
    group.bench_function("large swing (500 kHz, 0.5 m/s)", |b| {
        b.iter(|| {
            black_box(walk(&swing, black_box(contact_cost::V), StopRule::Flight, None).unwrap())
        })
    });
    // the approach from d_f and the first contact: the swing with its
    // horizon a millionth past the first contact's exit
    let first = contact_cost::swing(Some(split.first_exit * (1.0 + 1e-6)));
    group.bench_function("first contact (500 kHz, 0.5 m/s)", |b| {
        b.iter(|| {
            black_box(walk(&first, black_box(contact_cost::V), StopRule::Flight, None).unwrap())
        })
    });
    group.bench_function("one impact today (1500 um^2 pad, 0.5 m/s)", |b| {
        b.iter(|| black_box(impact(&pad, black_box(contact_cost::V), None).unwrap()))
    });
    // the free flight's cost: a contact-free run of the same scene (1 mm/s,
    // 100 periods to the horizon, never near the zone)
    let calm = with(
        BearingSpec::linear(5e5, 0.05),
        SceneSpec {
            horizon: Some(periods / 5e5),
            ..SceneSpec::default()
        },
    );
    let calm_run = walk(&calm, 1e-3, StopRule::Horizon, None).unwrap();
    assert!(calm_run.contacts.is_empty());
    group.bench_function("contact-free flight (500 kHz, 1 mm/s, 100 periods)", |b| {
        b.iter(|| black_box(walk(&calm, black_box(1e-3), StopRule::Horizon, None).unwrap()))
    });
    group.finish();
}

/// The exact engine's bearing run at zeta_b = 0 (docs/MODEL.md section 14),
/// per contact (target: under 10 us), beside the ODE's same run: the runs
/// of `scenes/exact_bearing.rs` (section 14's 1500 um^2 pad on the smooth
/// HDI, a linear 1 MHz bearing, 0.2 m/s without adhesion, 500 contacts to
/// the reversal limit; 500 kHz, 0.05 m/s with adhesion, stuck after 10).
fn bearing_exact(c: &mut Criterion) {
    use gwimpact::dynamics::{StopRule, walk};
    let mut group = c.benchmark_group("bearing_exact");
    group.sample_size(10);
    for (name, frequency, adhesion, v) in scenes::RUNS {
        let s = scenes::scene(frequency, adhesion);
        // warm the tables the run visits
        let x = exact(&s, v).unwrap();
        let ode = walk(&s, v, StopRule::Flight, None).unwrap();
        assert_eq!(
            (x.outcome, x.contacts.len()),
            (ode.outcome, ode.contacts.len())
        );
        let n = x.contacts.len();
        eprintln!(
            "bearing_exact/{name}: {:?}, {n} contacts, {} evaluations ({} per contact); divide the times by {n}",
            x.outcome,
            x.timing.unwrap().stats.n_eval,
            x.timing.unwrap().stats.n_eval / n as u64
        );
        group.bench_function(format!("exact run, {name} ({n} contacts)"), |b| {
            b.iter(|| black_box(exact(&s, black_box(v)).unwrap()))
        });
        group.bench_function(format!("ODE run, {name} ({n} contacts)"), |b| {
            b.iter(|| black_box(walk(&s, black_box(v), StopRule::Flight, None).unwrap()))
        });
    }
    group.finish();
}

/// Touchdown and takeoff (docs/MODEL.md section 15; targets: under 10 ms
/// for a new scene, tables included, under 100 us once they exist, a 50 x
/// 50 hysteresis grid under 10 s on two cores): the smooth HDI on
/// A_n = 1.5e-9 m^2 with a 5e5 Hz bearing. A new scene's eps differs by
/// 1e-9 relative at every iteration, so its adhesion convolutions (cached
/// per eps0 in a process) are computed afresh: every table piece the
/// search visits is built, quadrature included. The grid is 50 bearing
/// frequencies (2e5 to 8e5 Hz, log) by 50 gammas (0.06 to 0.12 N/m), each
/// point a new scene and its folds, in parallel (rayon), as a map would
/// run it; its gammas share eps0 and so the convolutions, as a map's do.
fn touchdown(c: &mut Criterion) {
    use gwimpact::studies::touchdown::folds;
    use gwimpact::studies::validation::touchdown::{AREA, bearing_scene};
    use rayon::prelude::*;
    let smooth = builtin_surfaces()[0].clone();
    let mut group = c.benchmark_group("touchdown");
    let mut k = 0u64;
    group.bench_function("new scene, tables included", |b| {
        b.iter_batched(
            || {
                k += 1;
                Surface {
                    eps: smooth.eps * (1.0 + 1e-9 * k as f64),
                    ..smooth.clone()
                }
            },
            |s| black_box(folds(&bearing_scene(&s, AREA, 5e5, None).unwrap()).unwrap()),
            BatchSize::SmallInput,
        )
    });
    let scene = bearing_scene(&smooth, AREA, 5e5, None).unwrap();
    folds(&scene).unwrap();
    group.bench_function("tables built", |b| {
        b.iter(|| black_box(folds(black_box(&scene)).unwrap()))
    });
    group.sample_size(10);
    group.bench_function("50 x 50 grid of the hysteresis (f_b, gamma)", |b| {
        b.iter(|| {
            let grid: Vec<(f64, f64)> = (0..2500)
                .map(|i| {
                    let (x, y) = ((i % 50) as f64 / 49.0, (i / 50) as f64 / 49.0);
                    (2e5 * 4f64.powf(x), 0.06 + 0.06 * y)
                })
                .collect();
            let h: Vec<f64> = grid
                .par_iter()
                .map(|&(f_b, gamma)| {
                    let s = Surface {
                        gamma,
                        ..smooth.clone()
                    };
                    folds(&bearing_scene(&s, AREA, f_b, None).unwrap())
                        .map_or(f64::NAN, |f| f.hysteresis())
                })
                .collect();
            black_box(h)
        })
    });
    // the real map: `map --quantity hysteresis` over 50 bearing frequencies
    // (2e5 to 1e6 Hz, log) by 50 gammas, its points as the command computes
    // them (MapSpec::point: the scene, its folds, the row's inputs)
    group.bench_function("50 x 50 hysteresis map (map's points)", |b| {
        use gwimpact::error::Param;
        use gwimpact::studies::map::{MapAxis, MapSpec, Quantity, map};
        let scene = bearing_scene(&smooth, AREA, 5e5, None)
            .unwrap()
            .spec()
            .clone();
        let spec = MapSpec {
            surface: smooth.clone(),
            scene,
            x: MapAxis::parse(Param::XAxis, "bearing_frequency=2e5:1e6:50:log").unwrap(),
            y: MapAxis::parse(Param::YAxis, "gamma=0.06:0.12:50").unwrap(),
            quantity: Quantity::Hysteresis,
            velocity: None,
            v_lo: 1e-3,
            v_hi: 1.0,
            rel_tol: 1e-6,
            engine: gwimpact::Engine::Ode,
            surfaces_file: None,
        };
        b.iter(|| black_box(map(&spec, &Quiet).unwrap()))
    });
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().measurement_time(Duration::from_secs(3)).warm_up_time(Duration::from_secs(1));
    targets = force, tables, impacts, accuracy_1e8, lean, plastic, viscoelastic, meniscus, sweep_1000, fit_by_engine, bearing, bearing_exact, touchdown
}
criterion_main!(benches);
