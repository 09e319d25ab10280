//! `summary.md` of the main job: thresholds, CORs at quoted speeds, dynamic
//! against quasi-static COR, the paper's claims, failed scenes.

use crate::dynamics::SceneSpec;
use crate::dynamics::scene::{DEFAULT_MAX_TIME, DEFAULT_MAX_TIME_TS};
use crate::error::show;
use crate::model::validity::{AREA_LIMIT, MIN_SUMMITS, MIN_SUMMITS_IN_CONTACT};
use crate::model::{ModelLimit, Tally};
use crate::studies::Claim;
use crate::studies::main_job::{JobReport, tally};
use crate::studies::map::{MapAxis, MapValues, Quantity};
use std::fmt::Write as _;

/// The summary of `report`; `seconds` is the job's wall time.
pub fn summary(report: &JobReport, seconds: f64) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "# gwimpact main job\n\nScenes: `{}`, {} run, {} failed, {seconds:.2} s wall.\n",
        report.label,
        report.scenes.len(),
        report.failed.len()
    );
    scenes(&mut s, report);
    validity(&mut s, report);
    thresholds(&mut s, report);
    quoted(&mut s, report);
    comparison(&mut s, report);
    claims(&mut s, report);
    map(&mut s, report);
    plastic(&mut s, report);
    viscoelastic(&mut s, report);
    meniscus(&mut s, report);
    touchdown(&mut s, report);
    bearing(&mut s, report);
    if !report.failed.is_empty() {
        let _ = writeln!(s, "\n## Failed scenes\n");
        for f in &report.failed {
            let _ = writeln!(s, "- {}: {}", f.name, f.message);
        }
    }
    let _ = writeln!(
        s,
        "\nFiles: `curves.csv`, `curves.svg` (Figs. 3-6), `sweep_<scene>.csv`, `cor_vs_velocity.svg`, `comparison.svg`, `thresholds.csv`{}.",
        [
            (report.map.is_some(), ", `map.csv`, `map.svg`"),
            (report.plastic.is_some(), ", `plastic.csv`, `plastic.svg`"),
            (
                report.viscoelastic.is_some(),
                ", `viscoelastic.csv`, `viscoelastic.svg`",
            ),
            (
                report.meniscus.is_some(),
                ", `meniscus_with.csv`, `meniscus_without.csv`, `meniscus.svg`",
            ),
            (
                !report.touchdown.is_empty(),
                ", `touchdown.csv`, `touchdown_curves.csv`, `touchdown.svg`",
            ),
            (
                report.touchdown.iter().any(|c| c.ramp.is_some()),
                ", `touchdown_ramp.csv`, `touchdown_ramp.svg`",
            ),
            (
                report.bearing.is_some(),
                ", `bearing_scan.csv`, `bearing_transitions.csv`, `bearing.svg`",
            ),
        ]
        .iter()
        .filter(|x| x.0)
        .map(|x| x.1)
        .collect::<String>()
    );
    s
}

fn scenes(s: &mut String, report: &JobReport) {
    let d = SceneSpec::default();
    let _ = writeln!(
        s,
        "## Scenes\n\nDefaults (assumptions, not from the paper): mass {} kg, area {} m^2, start gap {} m, GW contact with adhesion, no damping or preload, {} at rtol {} and atol {}, time limit {} s or {} time scales t_s (the longer), {} reversals.\n",
        show(d.mass),
        show(d.area),
        show(d.start_gap),
        d.solver.method,
        show(d.solver.rtol),
        show(d.solver.atol),
        show(DEFAULT_MAX_TIME),
        show(DEFAULT_MAX_TIME_TS),
        d.max_reversals
    );
    let _ = writeln!(
        s,
        "| scene | surface | sweep [m/s] | differs from the defaults |\n|---|---|---|---|"
    );
    for r in &report.scenes {
        let diff = r.row.spec.differences();
        let _ = writeln!(
            s,
            "| {} | {} | {} to {}, {} points{} | {} |",
            r.row.name,
            r.row.surface,
            show(r.row.v_min),
            show(r.row.v_max),
            r.row.points,
            if r.row.log { ", geometric" } else { "" },
            if diff.is_empty() {
                "nothing".into()
            } else {
                diff.join(", ")
            }
        );
    }
    let _ = writeln!(s);
}

/// The sweep speeds past one limit: "32 of 200, 1.02 to 3 m/s", or "none".
fn past(t: &Tally, limit: ModelLimit) -> String {
    match t.speeds(limit) {
        None => "none".into(),
        Some((lo, hi)) => format!(
            "{} of {}, {} to {} m/s",
            t.count(limit),
            t.total,
            show_speed(lo),
            show_speed(hi)
        ),
    }
}

/// A speed [m/s] to 4 significant digits.
fn show_speed(v: f64) -> String {
    show(format!("{v:.3e}").parse().unwrap_or(v))
}

/// Where `limits` put one result: "inside the model's limits" or "past yield, A_r/A_n > 10 %".
fn where_it_lies(limits: &[ModelLimit]) -> String {
    if limits.is_empty() {
        "inside the model's limits".into()
    } else {
        let names: Vec<String> = limits.iter().map(|l| l.label()).collect();
        format!("past its limits: {}", names.join(", "))
    }
}

fn validity(s: &mut String, report: &JobReport) {
    let _ = writeln!(
        s,
        "## Where the model holds

Each sweep impact is checked at its deepest approach h_min (docs/MODEL.md, where the model holds): **yield**, at least one summit expected past the CEB yield interference with the elastic law (columns `yield_fraction`, `yield_count` >= 1; an elastic-plastic law models yield instead); **light contact**, the real contact area A_r/A_n = pi A0 I_1(h_min) above {:.0} % of the nominal, where GW's independent summits no longer hold (column `area_fraction`); **a statistic**, fewer than {} summits in contact (or {} on the area; column `summits_in_contact`). Results at these speeds are computed as for any other, but lie outside the model; the figures shade them.
",
        100.0 * AREA_LIMIT,
        MIN_SUMMITS_IN_CONTACT,
        MIN_SUMMITS
    );
    let _ = writeln!(
        s,
        "| scene | past yield | {} | {} |\n|---|---|---|---|",
        ModelLimit::Area.label(),
        ModelLimit::Summits.label()
    );
    for r in &report.scenes {
        let t = r.tally();
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} |",
            r.row.name,
            past(&t, ModelLimit::Yield),
            past(&t, ModelLimit::Area),
            past(&t, ModelLimit::Summits)
        );
    }
    let _ = writeln!(s);
}

fn thresholds(s: &mut String, report: &JobReport) {
    let _ = writeln!(
        s,
        "## Sticking thresholds\n\nThe impact speed below which the slider does not come back (stuck or captured).\n"
    );
    let _ = writeln!(
        s,
        "| scene | surface | v_c (ODE) [m/s] | v_c (exact energy solution) [m/s] | status | the impact at v_c |\n|---|---|---|---|---|---|"
    );
    for r in &report.scenes {
        let _ = writeln!(
            s,
            "| {} | {} | {:.6e} | {} | {} | {} |",
            r.row.name,
            r.row.surface,
            r.ode.v_crit,
            r.exact
                .as_ref()
                .map_or_else(|| no_exact(&r.row.spec), |t| format!("{:.6e}", t.v_crit)),
            r.ode.termination,
            r.at_threshold
                .as_ref()
                .map_or("no v_c".into(), |i| where_it_lies(&i.limits()))
        );
    }
}

/// Why a scene has no exact threshold: its rate-dependent terms, named.
fn no_exact(spec: &SceneSpec) -> String {
    let terms: Vec<&str> = [
        (spec.terms.damping, "damping"),
        (spec.terms.viscoelastic, "viscoelastic summits"),
    ]
    .into_iter()
    .filter(|(v, _)| v.is_some_and(|v| v != 0.0))
    .map(|(_, name)| name)
    .collect();
    if terms.is_empty() {
        return "n/a".into();
    }
    format!("n/a ({}: rate-dependent)", terms.join(" and "))
}

fn quoted(s: &mut String, report: &JobReport) {
    let _ = writeln!(
        s,
        "\n## COR at selected speeds\n\n| scene | v_in [m/s] | outcome | e | e_energy | sqrt(e_paper) | h_min | reversals |\n|---|---|---|---|---|---|---|---|"
    );
    for r in &report.scenes {
        for q in &r.quoted {
            let _ = writeln!(
                s,
                "| {} | {} | {} | {:.6} | {:.6} | {} | {:.4} | {} |",
                r.row.name,
                q.velocity,
                q.outcome,
                q.e,
                q.e_energy,
                q.e_paper
                    .map_or("n/a".into(), |p| format!("{:.6}", p.max(0.0).sqrt())),
                q.h_min,
                q.reversals
            );
        }
    }
}

fn ranges(r: &[(f64, f64)]) -> String {
    if r.is_empty() {
        return "none".into();
    }
    r.iter()
        .map(|(a, b)| format!("{a:.4}-{b:.4}"))
        .collect::<Vec<_>>()
        .join(", ")
}

fn comparison(s: &mut String, report: &JobReport) {
    let _ = writeln!(s, "\n## Dynamic against quasi-static COR\n");
    let _ = writeln!(
        s,
        "- `e` is the velocity ratio of the ODE, `e_energy` = sqrt(W_r/W_d) the energy ratio of the same force law at the simulated h_min, `sqrt(e_paper)` the paper's energy ratio (its bookkeeping adds the adhesion energy to the stored work)."
    );
    let _ = writeln!(
        s,
        "- Below v_c the slider does not come back: e = 0 by definition, and W_r < 0 so e_energy = 0 too; the paper's curve still gives a positive e_paper there (no quasi-static curve shows sticking or capture)."
    );
    let _ = writeln!(
        s,
        "- With damping, e < e_energy: the energy ratio at h_min does not see the damper's loss.\n"
    );
    let _ = writeln!(
        s,
        "| scene | speeds where e and e_energy differ by > 1e-6 | speeds where e and sqrt(e_paper) differ by > 0.05 |\n|---|---|---|"
    );
    for r in &report.scenes {
        let _ = writeln!(
            s,
            "| {} | {} | {} |",
            r.row.name,
            ranges(&r.series.energy_disagreement(1e-6)),
            ranges(&r.series.paper_disagreement(0.05))
        );
    }
}

fn claims(s: &mut String, report: &JobReport) {
    if report.curves.is_empty() {
        return;
    }
    let _ = writeln!(
        s,
        "\n## The paper's claims, checked on the reproduced curves (h in [-3, 3])\n\n{}",
        claims_table(&report.claims)
    );
}

/// The claims as a markdown table; docs/results.md's table is this text (a test
/// checks it against the built-in surfaces' curves).
pub fn claims_table(claims: &[Claim]) -> String {
    let mut s = String::from("| claim | holds | what the curves show |\n|---|---|---|\n");
    for c in claims {
        let _ = writeln!(s, "| {} | {} | {} |", c.claim, c.verdict, c.detail);
    }
    s
}

fn map(s: &mut String, report: &JobReport) {
    let Some(m) = &report.map else {
        return;
    };
    let values = m.values();
    let _ = writeln!(
        s,
        "\n## Sticking map\n\n{} x {} map around scene '{}' (`map.csv`, `map.svg`; its first line is the `gwimpact map` command that makes it, its second the base surface's values). {}",
        values.x.n,
        values.y.n,
        m.scene,
        map_trends(&values)
    );
}

fn axis_value(a: &MapAxis, v: f64) -> String {
    match a.param.unit() {
        "" => format!("{} = {}", a.param.name(), show(v)),
        unit => format!("{} = {} {unit}", a.param.name(), show(v)),
    }
}

/// How the map's quantity follows one axis, e.g. "rises with gamma like
/// gamma^0.77 at sigma = 1e-10 m, to gamma^1.23 at sigma = 1e-9 m": the
/// least-squares power laws of the first and last lines across the other axis.
fn trend(map: &MapValues, along_x: bool) -> String {
    let (along, other) = if along_x {
        (&map.x, &map.y)
    } else {
        (&map.y, &map.x)
    };
    let name = along.param.name();
    let laws = map.power_law(along_x);
    let (Some(first), Some(last)) = (laws.first(), laws.last()) else {
        return format!("has too few values along {name} for a trend");
    };
    let verb = if laws.iter().all(|l| l.1 > 0.0) {
        "rises"
    } else if laws.iter().all(|l| l.1 < 0.0) {
        "falls"
    } else {
        "varies"
    };
    let law = |(w, p): (f64, f64)| format!("{name}^{p:.2} at {}", axis_value(other, w));
    let mut t = format!("{verb} with {name} like {}", law(*first));
    if laws.len() > 1 {
        t.push_str(&format!(", to {}", law(*last)));
    }
    t
}

/// The trends of a map, from its computed values: "v_c rises with gamma like
/// gamma^p at ..., and falls with sigma like ...", with the range of the
/// values and how many points have one. docs/results.md quotes it for the
/// main job's map (tests/docs.rs checks it).
pub fn map_trends(map: &MapValues) -> String {
    let what = match map.quantity {
        Quantity::VCrit => "v_c",
        Quantity::E => "e",
        Quantity::Contacts => "the number of contacts",
        Quantity::E1 => "e_1",
        Quantity::Outcome => "the number of contacts (the outcome's map)",
        Quantity::Touchdown => "d_TD",
        Quantity::Takeoff => "d_TO",
        Quantity::Hysteresis => "the hysteresis d_TO - d_TD",
    };
    let values: Vec<f64> = map
        .values
        .iter()
        .copied()
        .filter(|v| v.is_finite())
        .collect();
    let lo = values.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let span = match (values.is_empty(), map.quantity) {
        (true, _) => "no point has a value".to_string(),
        (false, Quantity::VCrit) => format!("it spans {lo:.3e} to {hi:.3e} m/s"),
        (false, q) if q.of_the_folds() => format!("it spans {lo:.3e} to {hi:.3e} m"),
        (false, _) => format!("it spans {lo:.4} to {hi:.4}"),
    };
    format!(
        "From the computed map (least-squares slopes in log-log), {what} {}, and {}; {span} ({} of {} points with a value).",
        trend(map, false),
        trend(map, true),
        values.len(),
        map.values.len()
    )
}

fn plastic(s: &mut String, report: &JobReport) {
    let Some(c) = &report.plastic else {
        return;
    };
    let _ = writeln!(
        s,
        "\n## Elastic against elastic-plastic asperities\n\n{} ({} with sigma = {} m), start gap {} m: the paper's elastic law against Kogut-Etsion loading with Hertzian unloading about the residual interference (`plastic.csv`, `plastic.svg`). Plastic work: the first bounce's loss that is not pull-off work.\n",
        c.surface.name,
        c.base,
        show(c.surface.sigma),
        show(crate::studies::plastic_comparison::ROUGH_START_GAP)
    );
    let _ = write!(s, "{}", quoted_table(c));
}

fn viscoelastic(s: &mut String, report: &JobReport) {
    let Some(c) = &report.viscoelastic else {
        return;
    };
    let t = tally(&c.cases[0].sweep);
    let peak = c.peak.map_or(
        "e(v) has no interior maximum over the sweep".to_string(),
        |p| {
            format!(
                "With adhesion e(v) rises from the sticking threshold, peaks at e = {:.6} at {:.4} m/s and falls beyond it, where the viscous loss grows faster than the pull-off loss shrinks: a maximum that no quasi-static COR has (the paper's rises towards 1). The peak lies {} (on the sweep's grid: {})",
                p.e,
                p.velocity,
                where_it_lies(&t.covering(p.velocity)),
                ModelLimit::ALL
                    .iter()
                    .map(|&l| format!("{} {}", l.label(), past(&t, l)))
                    .collect::<Vec<_>>()
                    .join("; ")
            )
        },
    );
    let _ = writeln!(
        s,
        "
## Viscoelastic summits

Scene `{}` (A = {} s, illustrative) against the same scene with elastic summits (A = 0), with and without adhesion (`viscoelastic.csv`, `viscoelastic.svg`). {peak}. Viscous work: the first bounce's loss to the summits' internal friction.
",
        c.name,
        show(c.a)
    );
    let _ = write!(s, "{}", viscoelastic_table(c));
}

fn meniscus(s: &mut String, report: &JobReport) {
    let Some(c) = &report.meniscus else {
        return;
    };
    let m = &c.meniscus;
    let names: Vec<&str> = c.surfaces.iter().map(|k| k.name.as_str()).collect();
    let _ = writeln!(
        s,
        "
## The lubricant meniscus

Each surface with a film, with and without the lubricant meniscus (docs/MODEL.md, the lubricant meniscus: on separation every summit within the mobile film t_m = phi_m t holds with 2 pi R gamma_L (1 + cos theta), nothing on approach; gamma_L = {} N/m, theta = {} deg, phi_m = {}, assumptions), on the scenes {} (`meniscus_with.csv`, `meniscus_without.csv`, `meniscus.svg`). W_m/W_l at h_min = 0 is the meniscus's work against gamma's pull-off work on a bounce from the mean summit plane, (1 + cos theta) gamma_L I_1(-t_m0) / (gamma I_1(0)). {}
",
        show(m.tension),
        show(m.angle),
        show(m.mobile_fraction),
        names.iter().map(|n| format!("`{n}`")).collect::<Vec<_>>().join(", "),
        meniscus_sentence(c)
    );
    let quoted: Vec<String> = crate::studies::meniscus_comparison::QUOTED
        .iter()
        .map(|v| show(*v))
        .collect();
    let _ = writeln!(
        s,
        "| surface | t [nm] | t0 = t / sigma | W_m/W_l at h_min = 0 | v_c without [m/s] (ODE; exact) | v_c with [m/s] (ODE; exact) | change | e without -> with at {} m/s | v_c with lies |\n|---|---|---|---|---|---|---|---|---|",
        quoted.join(", ")
    );
    let v_c = |case: &crate::studies::meniscus_comparison::Case| {
        let exact = case
            .exact
            .as_ref()
            .map_or("no exact solution".to_string(), |t| show_speed(t.v_crit));
        format!("{}; {exact}", show_speed(case.ode.v_crit))
    };
    for k in &c.surfaces {
        let sf = k.surface();
        let e: Vec<String> = k
            .without
            .quoted
            .iter()
            .zip(&k.with.quoted)
            .map(|(a, b)| format!("{:.4} -> {:.4}", a.e, b.e))
            .collect();
        let t = tally(&k.with.sweep);
        let _ = writeln!(
            s,
            "| {} | {} | {:.3} | {} | {} | {} | {:+.1} % | {} | {} |",
            sf.name,
            show(sf.t * 1e9),
            sf.t / sf.sigma,
            k.ratio_at_0()
                .map_or("no LJ adhesion".into(), |r| format!("{r:.2}")),
            v_c(&k.without),
            v_c(&k.with),
            100.0 * k.v_c_change(),
            e.join("; "),
            where_it_lies(&t.covering(k.with.ode.v_crit))
        );
    }
    let _ = writeln!(s);
}

/// What the meniscus changes, from the numbers: which surface's v_c moves
/// most, and whether that surface also has the thickest film against its
/// roughness (t0) and the largest W_m/W_l.
fn meniscus_sentence(c: &crate::studies::meniscus_comparison::Comparison) -> String {
    let Some(most) = c.moves_most() else {
        return "No threshold converged, so no change of v_c is quoted.".into();
    };
    let change = |k: &crate::studies::meniscus_comparison::SurfaceCase| {
        format!("{} {:+.0} %", k.surface().name, 100.0 * k.v_c_change())
    };
    let t0 =
        |k: &crate::studies::meniscus_comparison::SurfaceCase| k.surface().t / k.surface().sigma;
    let all_up = c.surfaces.iter().all(|k| k.v_c_change() > 0.0);
    let mut out = format!(
        "The meniscus {} v_c ({}), most on {}",
        if all_up { "raises" } else { "changes" },
        c.surfaces.iter().map(change).collect::<Vec<_>>().join(", "),
        most.surface().name
    );
    let thickest = c.surfaces.iter().all(|k| t0(k) <= t0(most));
    let ratio =
        |k: &crate::studies::meniscus_comparison::SurfaceCase| k.ratio_at_0().unwrap_or(f64::NAN);
    let largest = c.surfaces.iter().all(|k| ratio(k) <= ratio(most));
    if thickest && largest {
        out.push_str(&format!(
            ": its film reaches furthest past the summits, t0 = {:.2} sigma, and at h_min = 0 the meniscus takes {:.2} times gamma's pull-off work there ({}). A summit is held from t0 sigma further out than the LJ term reaches, so the thicker the film against the roughness, the more the meniscus holds.",
            t0(most),
            ratio(most),
            c.surfaces
                .iter()
                .filter(|k| !std::ptr::eq(*k, most))
                .map(|k| format!("{:.2} on {} with t0 = {:.2}", ratio(k), k.surface().name, t0(k)))
                .collect::<Vec<_>>()
                .join(", ")
        ));
    } else {
        out.push_str(&format!(
            " (t0 = {:.2} sigma there, W_m/W_l at h_min = 0 = {:.2}): neither the thickest film nor the largest W_m/W_l alone orders the surfaces here.",
            t0(most),
            ratio(most)
        ));
    }
    let about_4: Vec<&str> = c
        .surfaces
        .iter()
        .filter(|k| (3.5..4.5).contains(&ratio(k)))
        .map(|k| k.surface().name.as_str())
        .collect();
    out.push_str(&match about_4.as_slice() {
        [] => " W_m is not about 4 times W_l on any of these surfaces.".to_string(),
        names => format!(
            " W_m is about 4 times W_l only on {} (the others: the table).",
            names.join(" and ")
        ),
    });
    out
}

/// The viscoelastic comparison's quoted impacts as a markdown table.
pub fn viscoelastic_table(c: &crate::studies::viscoelastic_comparison::Comparison) -> String {
    let mut s = String::new();
    let _ = writeln!(
        &mut s,
        "| summits | adhesion | v_in [m/s] | outcome | e | viscous work [J] | share of the impact energy |\n|---|---|---|---|---|---|---|"
    );
    for k in &c.cases {
        let spec = k.scene.spec();
        for i in &k.quoted {
            let (work, share) = i
                .viscous_work
                .map_or(("-".to_string(), "-".to_string()), |w| {
                    let ke = 0.5 * spec.mass * i.velocity * i.velocity;
                    (format!("{w:.4e}"), format!("{:.4}%", 100.0 * w / ke))
                });
            let _ = writeln!(
                &mut s,
                "| {} | {} | {} | {} | {:.6} | {work} | {share} |",
                spec.terms
                    .viscoelastic
                    .map_or("elastic".to_string(), |a| format!("A = {} s", show(a))),
                if spec.adhesion { "yes" } else { "no" },
                i.velocity,
                i.outcome,
                i.e,
            );
        }
    }
    s
}

/// The quoted impacts of the comparison as a markdown table (docs/laws.md's is
/// this text; tests/docs.rs checks it).
pub fn quoted_table(c: &crate::studies::plastic_comparison::Comparison) -> String {
    let mut s = String::new();
    let _ = writeln!(
        &mut s,
        "| law | adhesion | v_in [m/s] | outcome | e | plastic work [J] | share of the impact energy | pull-off work [J] |\n|---|---|---|---|---|---|---|---|"
    );
    for k in &c.cases {
        let spec = k.scene.spec();
        for i in &k.quoted {
            let (pull, plastic) = i
                .losses
                .map_or(("-".to_string(), 0.0), |(l, p)| (format!("{l:.4e}"), p));
            let share = i.plastic_share(spec.mass).unwrap_or(0.0);
            let _ = writeln!(
                &mut s,
                "| {} | {} | {} | {} | {:.6} | {plastic:.4e} | {:.4}% | {pull} |",
                spec.asperity,
                if spec.adhesion { "yes" } else { "no" },
                i.velocity,
                i.outcome,
                i.e,
                100.0 * share
            );
        }
    }
    s
}

/// The touchdown study: the stated bearing and area, the table of d_TD,
/// d_TO and the hysteresis, where the model holds at each point of the path.
fn touchdown(s: &mut String, report: &JobReport) {
    use crate::output::rows::{TouchdownRow, touchdown_limits};
    use crate::studies::touchdown::job::{AREA, FREQUENCY};
    if report.touchdown.is_empty() {
        return;
    }
    let _ = writeln!(
        s,
        "\n## Touchdown and takeoff\n\nThe slider's rest on a linear air bearing as its flying height falls and rises, quasi-static (docs/MODEL.md, touchdown and takeoff): f_b = {} Hz (zeta_b is irrelevant at rest), the default {} kg slider, A_n = {} m^2, no preload; from the force tables, no time stepping (`touchdown.csv`, `touchdown_curves.csv`, `touchdown.svg`). d_TD: the flying equilibrium ends and the slider jumps in; d_TO: raising d_f, the unload branch (every contacting summit holding with its pull-off) ends and it jumps out.\n",
        show(FREQUENCY),
        show(SceneSpec::default().mass),
        show(AREA)
    );
    let _ = writeln!(
        s,
        "| surface | d_TD [nm] | d_TO [nm] | hysteresis [nm] | takeoff | landing d* [nm] | A_r/A_n at landing | summits in contact | past yield | within the model's limits |\n|---|---|---|---|---|---|---|---|---|---|"
    );
    for c in &report.touchdown {
        let r = TouchdownRow::new(&c.scene, &c.folds);
        let past = touchdown_limits(&c.scene, &c.folds);
        let nm = |x: f64| format!("{:.4}", x * 1e9);
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {} | {} | {:.2} % | {} | {:.2} % | {} |",
            r.surface,
            nm(r.touchdown),
            nm(r.takeoff),
            nm(r.hysteresis),
            r.takeoff_kind,
            nm(r.landing_spacing),
            100.0 * r.landing_area_fraction,
            crate::model::validity::count(r.landing_summits),
            100.0 * r.landing_yield_fraction,
            if past.iter().any(|&p| p) {
                "no (see touchdown.csv)"
            } else {
                "yes, at touchdown, landing and takeoff"
            }
        );
    }
    touchdown_ramp(s, report);
}

/// The touchdown study's ramp: the protocol, the dynamic values against the
/// folds, the contacts, the balance, where the model holds at the deepest point.
fn touchdown_ramp(s: &mut String, report: &JobReport) {
    use crate::output::rows::RampRow;
    use crate::studies::touchdown::job::RAMP_RATE;
    let Some((c, run)) = report
        .touchdown
        .iter()
        .find_map(|c| c.ramp.as_ref().map(|r| (c, r)))
    else {
        return;
    };
    let r = RampRow::new(&c.scene, &c.folds, run, RAMP_RATE);
    let nm = |x: Option<f64>| x.map_or("none".to_string(), |x| format!("{:.4} nm", x * 1e9));
    let losses = r.interface_loss + r.bearing_damping_loss + r.damper_loss;
    let past =
        crate::studies::touchdown::Holds::at(c.scene.surface(), c.scene.spec().area, run.h_min)
            .past();
    let _ = writeln!(
        s,
        "\nOne slow ramp of the {} surface on the same bearing (zeta_b = {}; `touchdown_ramp.csv`, `touchdown_ramp.svg`): d_f lowered at R = {} m/s from {} (d_TO + 0.2 hysteresis) to {} (d_TD - 0.2 hysteresis) and raised back, the slider's motion integrated from rest at its flying equilibrium. Dynamic touchdown (d_f at the first entry into the contact zone) {} against the fold's {}; dynamic takeoff (d_f at the last exit) {} against {}; the larger difference is {:.2} % of the hysteresis; {} contact(s). The energy balance (the base's work on the slider against the losses) closes to {:.1e} of the losses. At the deepest point A_r/A_n = {:.1} %{}. {} integrator steps.",
        c.scene.surface().name,
        c.scene.spec().bearing.map_or(f64::NAN, |b| b.damping_ratio),
        show(RAMP_RATE),
        nm(Some(r.ramp_top)),
        nm(Some(r.ramp_bottom)),
        nm(r.dynamic_touchdown),
        nm(Some(r.touchdown)),
        nm(r.dynamic_takeoff),
        nm(Some(r.takeoff)),
        100.0 * r.relative_difference.unwrap_or(f64::NAN),
        r.contacts,
        r.balance_residual.abs() / losses,
        100.0 * r.min_area_fraction,
        if past {
            " (PAST THE MODEL'S LIMITS: GW's light contact ends at 10 %)"
        } else {
            ""
        },
        r.steps,
    );
}

/// The bearing scene: what it is and why, its outcomes over the scan, the
/// transitions (where the model holds at each) and v_c without the bearing.
fn bearing(s: &mut String, report: &JobReport) {
    use crate::studies::Regime;
    use crate::studies::bearing_job::{SCAN_POINTS, TRANSITION_TOL, V_HI, V_LO};
    let Some(b) = &report.bearing else {
        return;
    };
    let spec = b.scene.spec();
    let Some(bs) = spec.bearing else {
        return;
    };
    let _ = writeln!(
        s,
        "\n## Air bearing scene\n\n{} on a linear air bearing (docs/MODEL.md section 14): f_b = {} Hz, zeta_b = {}, the default {} kg slider flying at d_f = {} nm, A_n = {} m^2 (the touchdown study's), dropped at {} to {} m/s. Chosen because in this range the slider flies after k contacts and sticks at its k-th in alternating bands, k rising with speed, so flying, sticking and runs of several contacts all occur. The scan: {SCAN_POINTS} speeds, geometric (`bearing_scan.csv`: outcome, contacts, e_1 per speed); the transitions bisected to {} relative (`bearing_transitions.csv`); three runs against time in `bearing.svg`.\n",
        b.scene.surface().name,
        show(bs.frequency),
        show(bs.damping_ratio),
        show(spec.mass),
        show(spec.start_gap * 1e9),
        show(spec.area),
        show(V_LO),
        show(V_HI),
        show(TRANSITION_TOL)
    );
    let outcomes: Vec<String> = b
        .outcomes()
        .iter()
        .map(|(g, n)| format!("{g} {n}"))
        .collect();
    let (lo, hi) = b.contacts_range();
    let t = tally(&b.scan);
    let _ = writeln!(
        s,
        "Outcomes over the scan: {} of {}; contacts before the end: {lo} to {hi}. Where the model holds at each speed's first approach: A_r/A_n > {:.0} % (past GW's light contact): {}; < {MIN_SUMMITS_IN_CONTACT:.0} summits in contact: {}; past yield: {} (the summit count is small where the slider turns back before the zone). Most runs with contact are past light contact: their outcomes are this model's, not a measured slider's.\n",
        outcomes.join(", "),
        b.scan.len(),
        100.0 * AREA_LIMIT,
        past(&t, ModelLimit::Area),
        past(&t, ModelLimit::Summits),
        past(&t, ModelLimit::Yield)
    );
    let _ = writeln!(
        s,
        "| # | v [m/s] | bracket [m/s] | below (contacts) | above (contacts) | first contact at v_hi |\n|---|---|---|---|---|---|"
    );
    for (k, x) in b.transitions.list.iter().enumerate() {
        let _ = writeln!(
            s,
            "| {} | {} | {:.6e} to {:.6e} | {} ({}) | {} ({}) | {} |",
            k + 1,
            show_speed(x.velocity()),
            x.v_lo,
            x.v_hi,
            x.below.0,
            x.below.1,
            x.above.0,
            x.above.1,
            where_it_lies(&x.limits)
        );
    }
    let first_stuck = b
        .transitions
        .list
        .iter()
        .find(|x| x.above.0 == Regime::Stuck);
    let first_contact = b
        .transitions
        .list
        .iter()
        .find(|x| x.below.0 == Regime::NoContact);
    let without = match b.without.termination {
        crate::studies::Termination::Converged => format!(
            "without the bearing the same scene (today's definition: the first bounce from the start gap d0) sticks below v_c = {} m/s and rebounds above it",
            show_speed(b.without.v_crit)
        ),
        _ => "without the bearing the same scene's threshold did not converge".into(),
    };
    let with = match (first_contact, first_stuck) {
        (Some(c), Some(x)) => format!(
            "with it the slider does not reach contact below {} m/s (the bearing stops it first), first sticks at {} m/s, and sticks in {} bands in all up to {} m/s (between them it flies after contact), where today's definition says it rebounds",
            show_speed(c.velocity()),
            show_speed(x.velocity()),
            b.transitions
                .list
                .iter()
                .filter(|x| x.above.0 == Regime::Stuck)
                .count(),
            show(V_HI)
        ),
        (None, Some(x)) => format!(
            "with it the slider first sticks at {} m/s",
            show_speed(x.velocity())
        ),
        _ => "with it the slider does not stick in the scan".into(),
    };
    let _ = writeln!(
        s,
        "\nHow the bearing changes v_c: {without}; {with}. A single v_c does not describe the bearing scene."
    );
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::scene::Terms;

    fn with(damping: Option<f64>, viscoelastic: Option<f64>) -> SceneSpec {
        SceneSpec {
            terms: Terms {
                damping,
                preload: None,
                viscoelastic,
            },
            ..SceneSpec::default()
        }
    }

    /// The missing exact threshold names the scene's own rate-dependent terms.
    #[test]
    fn no_exact_threshold_names_the_terms_the_scene_has() {
        assert_eq!(
            no_exact(&with(None, Some(1e-9))),
            "n/a (viscoelastic summits: rate-dependent)"
        );
        assert_eq!(
            no_exact(&with(Some(0.5), None)),
            "n/a (damping: rate-dependent)"
        );
        assert_eq!(
            no_exact(&with(Some(0.5), Some(1e-9))),
            "n/a (damping and viscoelastic summits: rate-dependent)"
        );
        assert_eq!(
            no_exact(&with(Some(0.0), Some(1e-9))),
            no_exact(&with(None, Some(1e-9)))
        );
    }
}
