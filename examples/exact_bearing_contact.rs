//! The exact engine's bearing runs at zeta_b = 0, timed per contact in an
//! in-process loop (docs/performance.md, "The exact engine's bearing
//! runs"): section 14's 1500 um^2 pad on the smooth HDI, a linear 1 MHz
//! bearing at 0.2 m/s without adhesion (500 contacts) and 500 kHz at 0.05
//! m/s with adhesion (10 contacts, stuck), the runs of `cargo bench
//! --bench speed -- bearing_exact` (one list for both:
//! benches/scenes/exact_bearing.rs).
//!
//! ```text
//! cargo run --release --example exact_bearing_contact [REPETITIONS [NAME FILTER]]
//! ```
//! prints each run's outcome, contacts and evaluations, and the median and
//! least time per contact over the repetitions (five times as many without
//! adhesion, whose runs are short per contact).

#[path = "../benches/scenes/exact_bearing.rs"]
mod scenes;

use gwimpact::exact;
use std::time::Instant;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let reps: usize = args.get(1).map_or(20, |s| s.parse().expect("REPETITIONS"));
    for (name, frequency, adhesion, v) in scenes::RUNS {
        if args.get(2).is_some_and(|w| !name.contains(w.as_str())) {
            continue;
        }
        let n_rep = if adhesion { reps } else { 5 * reps };
        let s = scenes::scene(frequency, adhesion);
        // the first run builds the tables it visits
        let run = exact(&s, v).unwrap();
        let n = run.contacts.len();
        let evals = run.timing.unwrap().stats.n_eval;
        let mut per_contact: Vec<f64> = (0..n_rep.max(1))
            .map(|_| {
                let t = Instant::now();
                std::hint::black_box(exact(&s, v).unwrap());
                t.elapsed().as_secs_f64() / n as f64 * 1e6
            })
            .collect();
        per_contact.sort_by(f64::total_cmp);
        println!(
            "{name}: {:?}, {n} contacts, {evals} evaluations ({} per contact), per contact median {:.2} us, least {:.2} us",
            run.outcome,
            evals / n as u64,
            per_contact[per_contact.len() / 2],
            per_contact[0]
        );
    }
}
