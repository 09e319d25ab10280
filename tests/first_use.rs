//! The universal GW node values and a scene's potentials are built on first
//! use, from inside rayon tasks when a parallel study is the first to ask.
//! That must not deadlock (it did, with `OnceLock::get_or_init` around a
//! parallel build: a waiting worker could be handed a task asking for the same
//! cell). This file is its own process, so the first use really is here. A
//! watchdog bounds it (it takes ~0.1 s): a deadlock fails the test.

mod common;
use gwimpact::{Scene, SceneSpec, builtin_surfaces, exact};
use rayon::prelude::*;
use std::time::Duration;

#[test]
fn first_use_of_the_tables_from_parallel_tasks_does_not_deadlock() {
    let e = common::within(
        Duration::from_secs(60),
        "first use from rayon tasks",
        || {
            let surfaces = builtin_surfaces();
            (0..16)
                .into_par_iter()
                .map(|k| {
                    let s = &surfaces[k % surfaces.len()];
                    let scene = Scene::new(s, &SceneSpec::default()).unwrap();
                    exact(&scene, 0.05 + 0.01 * k as f64).unwrap().e
                })
                .collect::<Vec<f64>>()
        },
    );
    assert!(e.iter().all(|e| *e > 0.0 && *e < 1.0), "{e:?}");
}
