//! The exact engine's bearing runs at zeta_b = 0 that both the `speed`
//! bench (group `bearing_exact`) and the `exact_bearing_contact` example
//! time: one list, so that the two measure the same runs. Section 14's
//! 1500 um^2 pad on the smooth HDI on a linear bearing.

use gwimpact::dynamics::BearingSpec;
use gwimpact::{Scene, SceneSpec, builtin_surfaces};

/// (name, bearing frequency \[Hz\], adhesion, impact speed \[m/s\]): 500
/// contacts to the reversal limit without adhesion, stuck after 10 with it.
pub const RUNS: [(&str, f64, bool, f64); 2] = [
    ("1 MHz, no adhesion, 0.2 m/s", 1e6, false, 0.2),
    ("500 kHz, 0.05 m/s", 5e5, true, 0.05),
];

/// The pad on a linear bearing at `frequency` \[Hz\], zeta_b = 0.
pub fn scene(frequency: f64, adhesion: bool) -> Scene {
    let spec = SceneSpec {
        area: 1.5e-9,
        adhesion,
        bearing: Some(BearingSpec::linear(frequency, 0.0)),
        ..SceneSpec::default()
    };
    Scene::new(&builtin_surfaces()[0], &spec).unwrap()
}
