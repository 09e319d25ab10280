//! Sweeps are deterministic: the same rows in the same order whatever the thread count.

use gwimpact::output::rows::ImpactRow;
use gwimpact::studies::Monitor;
use gwimpact::{Scene, SceneSpec, builtin_surfaces, sweep, velocities};
use std::sync::atomic::{AtomicUsize, Ordering};

/// Counts the impacts a sweep reports.
struct Count(AtomicUsize);

impl Monitor for Count {
    fn step(&self) {
        self.0.fetch_add(1, Ordering::Relaxed);
    }
}

/// Asks every sweep to stop.
struct Cancelled;

impl Monitor for Cancelled {
    fn cancelled(&self) -> bool {
        true
    }
}

fn rows_with_threads(threads: usize) -> Vec<ImpactRow> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    pool.install(|| {
        let s = &builtin_surfaces()[2];
        let scene = Scene::new(s, &SceneSpec::default()).unwrap();
        let vs = velocities(0.01, 1.0, 64, true).unwrap();
        let done = Count(AtomicUsize::new(0));
        let rows = sweep(&scene, &vs, &done).unwrap();
        assert_eq!(
            done.0.load(Ordering::Relaxed),
            vs.len(),
            "progress called once per impact"
        );
        rows.iter().map(|r| ImpactRow::new(&scene, r)).collect()
    })
}

#[test]
fn sweep_rows_do_not_depend_on_the_thread_count() {
    let one = rows_with_threads(1);
    let three = rows_with_threads(3);
    assert_eq!(one.len(), 64);
    assert_eq!(one, three, "bitwise identical rows in the same order");
    assert!(one.windows(2).all(|p| p[1].velocity > p[0].velocity));
}

#[test]
fn a_cancelled_sweep_returns_interrupted() {
    let s = &builtin_surfaces()[0];
    let scene = Scene::new(s, &SceneSpec::default()).unwrap();
    let vs = velocities(0.01, 1.0, 16, false).unwrap();
    let r = sweep(&scene, &vs, &Cancelled);
    assert!(matches!(r, Err(gwimpact::error::Error::Interrupted)));
}

#[test]
fn velocity_grids_are_checked() {
    assert_eq!(velocities(0.1, 1.0, 3, true).unwrap().len(), 3);
    assert!((velocities(0.1, 1.0, 3, true).unwrap()[1] - 10f64.powf(-0.5)).abs() < 1e-15);
    for (lo, hi, n) in [
        (0.0, 1.0, 3),
        (1.0, 0.5, 3),
        (0.1, 1.0, 0),
        (0.1, 1.0, 1_000_000_000),
        (f64::NAN, 1.0, 3),
    ] {
        let e = velocities(lo, hi, n, false).unwrap_err().to_string();
        assert!(e.contains('=') && !e.contains('\n'), "{e}");
    }
}

/// A sweep's grid starts and ends at the speeds given, log or linear: the log
/// grid from 30 to 1000 m/s ended at 1000.0000000000001, over the speed limit,
/// so `sweep --v-min 30 --v-max 1000 --log` failed its last point.
#[test]
fn the_grid_ends_at_the_speeds_given() {
    for (lo, hi) in [
        (30.0, 1000.0),
        (0.003, 3.0),
        (1e-3, 1000.0),
        (0.01, 10.0),
        (0.37, 0.91),
    ] {
        for points in [2, 6, 7, 200] {
            for log in [true, false] {
                let v = velocities(lo, hi, points, log).unwrap();
                assert_eq!((v[0], v[points - 1]), (lo, hi), "{lo} {hi} {points} {log}");
                assert!(
                    v.windows(2).all(|w| w[0] < w[1]),
                    "{lo} {hi} {points} {log}"
                );
            }
        }
    }
}
