//! Sweeps are deterministic: the same rows in the same order whatever the thread count.

use gwimpact::report::ImpactRow;
use gwimpact::scene::{Scene, SceneSpec};
use gwimpact::surface::builtin_surfaces;
use gwimpact::sweep::{sweep, velocities};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

fn rows_with_threads(threads: usize) -> Vec<ImpactRow> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    pool.install(|| {
        let s = &builtin_surfaces()[2];
        let spec = SceneSpec::default();
        let law = Scene::new(s, &spec).unwrap().force_law();
        let vs = velocities(0.01, 1.0, 64, true).unwrap();
        let done = AtomicUsize::new(0);
        let rows = sweep(
            s,
            &spec,
            &law,
            &vs,
            &|| {
                done.fetch_add(1, Ordering::Relaxed);
            },
            &AtomicBool::new(false),
        )
        .unwrap();
        assert_eq!(
            done.load(Ordering::Relaxed),
            vs.len(),
            "progress called once per impact"
        );
        rows.iter()
            .map(|(scene, r)| ImpactRow::new(scene, r))
            .collect()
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
    let spec = SceneSpec::default();
    let law = Scene::new(s, &spec).unwrap().force_law();
    let vs = velocities(0.01, 1.0, 16, false).unwrap();
    let r = sweep(s, &spec, &law, &vs, &|| {}, &AtomicBool::new(true));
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
