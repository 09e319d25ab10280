//! The runs that price a bearing contact against one impact today, shared
//! by the `speed` bench (group `bearing`) and the `contact_cost` example
//! (which times them interleaved): section 14's 1500 um^2 pad on the
//! smooth HDI at 0.5 m/s, on a linear 500 kHz bearing with zeta_b = 0.05
//! (13 contacts, then it flies) and without the bearing.

use gwimpact::dynamics::{BearingSpec, Run, StopRule, TraceKind, walk};
use gwimpact::{Scene, SceneSpec, builtin_surfaces};

/// The impact speed of the swing and of the impact \[m/s\].
pub const V: f64 = 0.5;

/// The pad with `bearing` and the rest of `spec`.
pub fn pad_with(bearing: Option<BearingSpec>, spec: SceneSpec) -> Scene {
    let spec = SceneSpec {
        area: 1.5e-9,
        bearing,
        ..spec
    };
    Scene::new(&builtin_surfaces()[0], &spec).unwrap()
}

/// The large swing: the pad on the 500 kHz bearing (its horizon, when
/// given, in s).
pub fn swing(horizon: Option<f64>) -> Scene {
    pad_with(
        Some(BearingSpec::linear(5e5, 0.05)),
        SceneSpec {
            horizon,
            ..SceneSpec::default()
        },
    )
}

/// One impact today: the pad without a bearing.
pub fn pad() -> Scene {
    pad_with(None, SceneSpec::default())
}

/// The swing's work, from a traced run: its contacts, its accepted steps
/// inside them (tau_in to tau_out) and in all, its evaluations, and the
/// time [s] at which its first contact ends.
pub struct Split {
    pub contacts: usize,
    pub steps_in_contact: u64,
    pub steps: u64,
    pub evaluations: u64,
    pub first_exit: f64,
}

/// The [`Split`] of the swing at [`V`] (untraced counts; the trace only
/// tells which steps fall inside the contacts).
pub fn split(swing: &Scene) -> Split {
    let mut trace = Vec::new();
    let traced: Run = walk(swing, V, StopRule::Flight, Some(&mut trace)).unwrap();
    let steps_in_contact = trace
        .iter()
        .filter(|p| p.kind == TraceKind::Step)
        .filter(|p| {
            traced
                .contacts
                .iter()
                .any(|c| p.sample.tau > c.tau_in && p.sample.tau <= c.tau_out)
        })
        .count() as u64;
    let stats = walk(swing, V, StopRule::Flight, None)
        .unwrap()
        .timing
        .unwrap()
        .stats;
    Split {
        contacts: traced.contacts.len(),
        steps_in_contact,
        steps: stats.n_steps,
        evaluations: stats.n_eval,
        first_exit: traced.contacts[0].tau_out * swing.time_scale(),
    }
}
