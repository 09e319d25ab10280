//! What a bearing contact costs beside one impact today, timed in-process
//! with the runs interleaved round by round, so that a shared machine's
//! drift falls on both alike (criterion times one benchmark after the
//! other): docs/performance.md, "The air bearing's sweep and contacts".
//! The runs are those of `cargo bench --bench speed -- "^bearing/"`
//! (benches/scenes/contact_cost.rs): the 1500 um^2 pad on the smooth HDI at
//! 0.5 m/s on a linear 500 kHz bearing (zeta_b = 0.05), and without it.
//!
//! ```text
//! cargo run --release --example contact_cost [ROUNDS]
//! ```
//! Each round times the whole swing once, the swing stopped by its horizon
//! just after its first contact once, and ten impacts today. Printed: the
//! swing's steps and evaluations per contact beside the impact's, the
//! median of each time, and the medians of the rounds' ratios:
//! - all in: the swing's time over its contacts, every flight step charged
//!   to the contacts (an upper bound), over the impact's;
//! - first contact: the approach from d_f and the first contact, over the
//!   impact's approach from d0 = d_f, contact and rebound to d0.

#[path = "../benches/scenes/contact_cost.rs"]
mod scenes;

use gwimpact::dynamics::{StopRule, walk};
use gwimpact::impact;
use std::hint::black_box;
use std::time::Instant;

/// The median of `x` (sorted in place).
fn median(x: &mut [f64]) -> f64 {
    x.sort_by(f64::total_cmp);
    x[x.len() / 2]
}

/// Seconds `f` takes, averaged over `n` calls.
fn time(n: usize, mut f: impl FnMut()) -> f64 {
    let t = Instant::now();
    for _ in 0..n {
        f();
    }
    t.elapsed().as_secs_f64() / n as f64
}

fn main() {
    let rounds: usize = std::env::args()
        .nth(1)
        .map_or(30, |s| s.parse().expect("ROUNDS"));
    let (swing, pad) = (scenes::swing(None), scenes::pad());
    let split = scenes::split(&swing);
    let n = split.contacts;
    // the horizon a millionth of the first exit time past it: one contact
    let first = scenes::swing(Some(split.first_exit * (1.0 + 1e-6)));
    let one = walk(&first, scenes::V, StopRule::Flight, None).unwrap();
    assert_eq!(one.contacts.len(), 1, "the first-contact run");
    let today = impact(&pad, scenes::V, None).unwrap();
    let today_stats = today.stats;
    let one_stats = one.timing.unwrap().stats;
    println!(
        "swing: {n} contacts, {} accepted steps ({} inside the contacts, {:.1} a contact), {} evaluations ({:.0} a contact, flight included)",
        split.steps,
        split.steps_in_contact,
        split.steps_in_contact as f64 / n as f64,
        split.evaluations,
        split.evaluations as f64 / n as f64
    );
    println!(
        "first contact: {} steps, {} evaluations; one impact today: {} steps, {} evaluations",
        one_stats.n_steps, one_stats.n_eval, today_stats.n_steps, today_stats.n_eval
    );
    let (mut t_swing, mut t_first, mut t_impact) = (Vec::new(), Vec::new(), Vec::new());
    let (mut all_in, mut first_ratio) = (Vec::new(), Vec::new());
    for _ in 0..rounds {
        let s = time(1, || {
            black_box(walk(&swing, black_box(scenes::V), StopRule::Flight, None).unwrap());
        });
        let f = time(1, || {
            black_box(walk(&first, black_box(scenes::V), StopRule::Flight, None).unwrap());
        });
        let i = time(10, || {
            black_box(impact(&pad, black_box(scenes::V), None).unwrap());
        });
        all_in.push(s / n as f64 / i);
        first_ratio.push(f / i);
        t_swing.push(s);
        t_first.push(f);
        t_impact.push(i);
    }
    println!(
        "medians over {rounds} rounds: swing {:.3} ms ({:.1} us a contact), first contact {:.1} us, impact {:.1} us",
        median(&mut t_swing) * 1e3,
        t_swing[rounds / 2] / n as f64 * 1e6,
        median(&mut t_first) * 1e6,
        median(&mut t_impact) * 1e6
    );
    println!(
        "ratios to the impact (medians of the rounds'): all in {:.3}, first contact {:.3}",
        median(&mut all_in),
        median(&mut first_ratio)
    );
}
