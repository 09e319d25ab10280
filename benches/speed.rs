//! Speed targets of issue 5, on the default scene (smooth HDI, 0.05 m/s, defaults):
//! one force evaluation (<= 30 ns), one impact at the default tolerance with
//! |e - e_exact| <= 1e-8 (<= 100 us, table build excluded), one exact-solution
//! impact, the table builds, and a 1000-velocity sweep including the table build.
//!
//! Run: `cargo bench --bench speed` (medians are criterion's "time" middle value).

use criterion::{BatchSize, Criterion, criterion_group, criterion_main};
use gwimpact::exact;
use gwimpact::impact::simulate;
use gwimpact::scene::{Scene, SceneSpec};
use gwimpact::simulate::Simulator;
use gwimpact::surface::builtin_surfaces;
use gwimpact::sweep::{sweep, velocities};
use std::hint::black_box;
use std::sync::atomic::AtomicBool;
use std::time::Duration;

fn scene() -> Scene {
    Scene::new(&builtin_surfaces()[0], &SceneSpec::default()).unwrap()
}

fn force(c: &mut Criterion) {
    let law = scene().force_law();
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
    c.bench_function("force/f_load past the table (h = -120, series)", |b| {
        b.iter(|| black_box(law.load(black_box(-120.0))))
    });
}

fn tables(c: &mut Criterion) {
    let s = scene();
    let _ = s.force_law(); // universal I_n node values are computed once per process
    let law = s.force_law();
    c.bench_function("build/force tables (one surface)", |b| {
        b.iter(|| black_box(s.force_law()))
    });
    c.bench_function("build/energy tables (one surface)", |b| {
        b.iter(|| black_box(law.energy()))
    });
}

fn impact(c: &mut Criterion) {
    let s = scene();
    let law = s.force_law();
    let energy = law.energy();
    let sim = Simulator {
        law: &law,
        scene: s.dimless(),
        solver: s.solver,
        max_reversals: s.max_reversals,
    };
    let err = (simulate(&s, &law, None).unwrap().e
        - exact::solve(&energy, &s.dimless(), s.max_reversals).e)
        .abs();
    assert!(
        err <= 1e-8,
        "default tolerance must give |e - e_exact| <= 1e-8, got {err:e}"
    );
    eprintln!("default scene: |e - e_exact| = {err:.3e}");
    c.bench_function("impact/ODE run (default tolerance)", |b| {
        b.iter(|| black_box(sim.run(None).unwrap()))
    });
    c.bench_function("impact/simulate (ODE + e_energy + e_paper + yield)", |b| {
        b.iter(|| black_box(simulate(&s, &law, None).unwrap()))
    });
    c.bench_function("impact/exact energy solution", |b| {
        b.iter(|| black_box(exact::solve(&energy, &s.dimless(), s.max_reversals)))
    });
    let stuck = Scene::new(
        &builtin_surfaces()[0],
        &SceneSpec {
            velocity: 0.03,
            ..SceneSpec::default()
        },
    )
    .unwrap();
    c.bench_function("impact/simulate stuck case (0.03 m/s, 4 reversals)", |b| {
        b.iter(|| black_box(simulate(&stuck, &law, None).unwrap()))
    });
}

fn sweep_1000(c: &mut Criterion) {
    let s = scene();
    let spec = SceneSpec::default();
    let vs = velocities(1e-3, 1.0, 1000, true).unwrap();
    let cancel = AtomicBool::new(false);
    let mut group = c.benchmark_group("sweep");
    group
        .sample_size(10)
        .measurement_time(Duration::from_secs(8));
    group.bench_function("1000 velocities incl. table build (all cores)", |b| {
        b.iter_batched(
            || (),
            |_| {
                let law = s.force_law();
                black_box(sweep(&s.surface, &spec, &law, &vs, &|| {}, &cancel).unwrap())
            },
            BatchSize::PerIteration,
        )
    });
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().measurement_time(Duration::from_secs(3)).warm_up_time(Duration::from_secs(1));
    targets = force, tables, impact, sweep_1000
}
criterion_main!(benches);
