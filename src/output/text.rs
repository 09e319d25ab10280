//! Tables for the terminal (`--format table`, the default of the commands
//! that print results).

use crate::dynamics::scene::{DEFAULT_AREA, DEFAULT_MASS, DEFAULT_START_GAP};
use crate::dynamics::{Impact, Run, Scene};
use crate::model::validity::{AREA_LIMIT, count};
use crate::model::{Contact, Surface, Works, YieldCheck};
use crate::studies::Threshold;
use crate::studies::transitions::Transitions;
use std::fmt::Write as _;

/// A number for tables: 6 significant digits.
pub fn sig(v: f64) -> String {
    if v == 0.0 || (1e-3..1e5).contains(&v.abs()) {
        format!("{:.6}", v)
            .trim_end_matches('0')
            .trim_end_matches('.')
            .to_string()
    } else {
        format!("{v:.5e}")
    }
}

fn default_note(value: f64, default: f64) -> &'static str {
    if value == default { "   (default)" } else { "" }
}

/// A bearing run's lines below the impact table (docs/MODEL.md section 14).
pub fn flight_lines(f: &crate::dynamics::Flight) -> String {
    let sci = |x: f64| {
        if x.is_finite() {
            format!("{x:.6e}")
        } else {
            "-".to_string()
        }
    };
    let b = &f.balance;
    [
        format!("contacts           {}", f.contacts),
        format!("e_1                {}", sci(f.e_1)),
        format!("last contact       {} s", sci(f.last_contact_time)),
        format!("certain at         {} s", sci(f.certain_time)),
        format!("settled spacing    {} m", sci(f.settle_spacing)),
        format!(
            "energy at the end  {} J kinetic, {} J potential (U(d) - U(d_f))",
            sci(b.kinetic),
            sci(b.potential_change)
        ),
        format!(
            "losses             {} J pull-off, {} J plastic (in the zone), {} J outside it (the tail)",
            sci(b.pull_off),
            sci(b.plastic),
            sci(b.tail)
        ),
        format!(
            "                   {} J bearing damping, {} J damper, {} J viscous summits",
            sci(b.bearing_damping),
            sci(b.damper),
            sci(b.viscous)
        ),
        format!(
            "energy balance     {} J residual (m v_in^2/2 - kinetic - potential - losses)",
            sci(f.balance_residual)
        ),
    ]
    .join("\n")
        + "\n"
}

/// One impact as a table of name / value lines, with the exact solution when given.
pub fn impact_table(scene: &Scene, r: &Impact, exact: Option<&Run>) -> String {
    let mut lines = scene_lines(scene, r.velocity);
    lines.extend(result_lines(
        r,
        scene.spec().mass,
        scene.bearing().is_some(),
    ));
    let mut text = lines.join("\n") + "\n";
    if let Some(x) = exact {
        let _ = writeln!(
            text,
            "exact          {} e = {:.10} h_min = {:.8} reversals {}   (|e - e_exact| = {:.2e})",
            x.outcome,
            x.e,
            x.h_min,
            x.reversals,
            (r.e - x.e).abs()
        );
    }
    text
}

/// What the impact was: surface, speed and scales, the scene's inputs.
fn scene_lines(scene: &Scene, velocity: f64) -> Vec<String> {
    let spec = scene.spec();
    let d = scene.dimless();
    vec![
        format!("surface        {}", scene.surface().name),
        format!(
            "velocity       {} m/s   (V_in = {} v_s, v_s = {} m/s, t_s = {} s)",
            sig(velocity),
            sig(velocity / scene.velocity_scale()),
            sig(scene.velocity_scale()),
            sig(scene.time_scale())
        ),
        format!(
            "mass           {} kg{}",
            sig(spec.mass),
            default_note(spec.mass, DEFAULT_MASS)
        ),
        match spec.contact {
            Contact::Gw => format!(
                "area           {} m^2{}",
                sig(spec.area),
                default_note(spec.area, DEFAULT_AREA)
            ),
            Contact::Sphere => format!(
                "sphere         radius R = {} m (the surface's summit radius)",
                sig(scene.surface().r)
            ),
        },
        format!(
            "start gap      {} m = {} sigma{}",
            sig(spec.start_gap),
            sig(d.h0),
            default_note(spec.start_gap, DEFAULT_START_GAP)
        ),
        format!(
            "contact        {}, asperity law {}, adhesion {}",
            spec.contact,
            spec.asperity,
            if spec.adhesion { "on" } else { "off" }
        ),
        format!(
            "terms          damping {}, preload {}, viscoelastic {}",
            spec.terms
                .damping
                .map_or("none".into(), |c| format!("{} N s/m", sig(c))),
            spec.terms
                .preload
                .map_or("none".into(), |p| format!("{} N", sig(p))),
            spec.terms
                .viscoelastic
                .map_or("none".into(), |a| format!("A = {} s", sig(a)))
        ),
        format!(
            "solver         {} rtol {} atol {}",
            spec.solver.method,
            sig(spec.solver.rtol),
            sig(spec.solver.atol)
        ),
    ]
}

/// What the impact gave (the slider's mass `mass` [kg] for the share of the impact energy).
/// A bearing run's (`flight`) leaves out the single impact's CORs, which
/// describe the rebound to d0 (its contacts' e_k are its CORs).
fn result_lines(r: &Impact, mass: f64, flight: bool) -> Vec<String> {
    let mut lines = vec![format!(
        "outcome        {}{}",
        r.outcome,
        r.limit
            .map_or(String::new(), |l| format!(" (by the {l} limit)"))
    )];
    if !flight {
        lines.push(format!("e              {:.10}", r.e));
        lines.push(format!("e_energy       {:.10}", r.e_energy));
    }
    if let Some(ep) = r.e_paper.filter(|_| !flight) {
        lines.push(format!(
            "e_paper        {:.10}   (energy ratio; sqrt = {})",
            ep,
            sig(ep.max(0.0).sqrt())
        ));
    }
    lines.extend([
        format!(
            "h_min          {:.8} sigma   (d_min = {} m)",
            r.h_min,
            sig(r.d_min)
        ),
        format!("reversals      {}", r.reversals),
        format!("h_final        {:.8} sigma", r.h_final),
        format!("contact time   {} s", sig(r.contact_time)),
        format!("peak force     {} N", sig(r.peak_force)),
        yield_line(&r.yield_check),
    ]);
    let c = &r.contact_check;
    if let (Some(a), Some(n), Some(all)) = (c.area_fraction, c.summits_in_contact, c.summits) {
        lines.push(format!(
            "light contact  A_r/A_n = {} at h_min ({}; limit {AREA_LIMIT}); about {} of {} summits in contact ({})",
            sig(a),
            if c.past_area_limit() { "past GW's light contact" } else { "light" },
            count(n),
            count(all),
            if c.too_few_summits() { "not a statistic" } else { "a statistic" }
        ));
    }
    if let Some((pull_off, plastic)) = r.losses {
        lines.push(format!(
            "plastic work   {} J   (first bounce; pull-off work {} J)",
            sig(plastic),
            sig(pull_off)
        ));
    }
    if let Some(w) = r.viscous_work {
        lines.push(format!(
            "viscous work   {} J   (first bounce; {} % of the impact energy)",
            sig(w),
            sig(100.0 * w / (0.5 * mass * r.velocity * r.velocity))
        ));
    }
    if let Some(w) = r.meniscus_work {
        lines.push(format!(
            "meniscus work  {} J   (first bounce, h_min out to the start gap; {} % of the impact energy)",
            sig(w),
            sig(100.0 * w / (0.5 * mass * r.velocity * r.velocity))
        ));
    }
    lines.push(format!("stats          {}", r.stats));
    lines
}

fn yield_line(y: &YieldCheck) -> String {
    match y.contact {
        Contact::Gw => format!(
            "yield          delta_c = {} m; {} % of the contacting summits (about {} summits) past it at h_min",
            sig(y.delta_c),
            sig(100.0 * y.fraction),
            count(y.count)
        ),
        Contact::Sphere => format!(
            "yield          delta_c = {} m; the sphere's largest interference is {} it",
            sig(y.delta_c),
            if y.count > 0.0 { "past" } else { "within" }
        ),
    }
}

/// Thresholds by surface name.
pub fn threshold_table(results: &[(String, Threshold)]) -> String {
    let mut out = format!(
        "{:<14} {:>14} {:>14} {:>14} {:>6}  {}\n",
        "surface", "v_crit[m/s]", "v_lo", "v_hi", "iter", "termination"
    );
    for (n, t) in results {
        let _ = writeln!(
            out,
            "{n:<14} {:>14.8e} {:>14.8e} {:>14.8e} {:>6}  {}",
            t.v_crit, t.v_lo, t.v_hi, t.iterations, t.termination
        );
    }
    out
}

/// `threshold` with the bearing: per surface its transitions along v_in,
/// each with the classes (and contacts) on its sides and the limits of the
/// model passed above it.
pub fn transitions_table(results: &[(String, Transitions)]) -> String {
    let mut out = format!(
        "{:<14} {:>3} {:>14} {:>14} {:>14}  {:<24} {:<24} {}\n",
        "surface",
        "#",
        "v[m/s]",
        "v_lo",
        "v_hi",
        "below (contacts)",
        "above (contacts)",
        "past limits"
    );
    for (n, t) in results {
        for (k, x) in t.list.iter().enumerate() {
            let side = |(r, c): (crate::studies::Regime, usize)| format!("{r} ({c})");
            let limits: Vec<String> = x.limits.iter().map(|l| l.label()).collect();
            let _ = writeln!(
                out,
                "{n:<14} {:>3} {:>14.8e} {:>14.8e} {:>14.8e}  {:<24} {:<24} {}",
                k + 1,
                x.velocity(),
                x.v_lo,
                x.v_hi,
                side(x.below),
                side(x.above),
                if limits.is_empty() {
                    "none".into()
                } else {
                    limits.join(", ")
                }
            );
        }
        if t.list.is_empty() {
            let _ = writeln!(
                out,
                "{n:<14} no change of outcome: {} over the whole bracket",
                t.first.0
            );
        }
    }
    out
}

/// Surfaces with their dimensionless groups.
pub fn surfaces_table(surfaces: &[Surface]) -> String {
    let mut out = format!(
        "{:<14} {:>11} {:>11} {:>11} {:>11} {:>11} {:>9} {:>9} {:>9} {:>5} | {:>10} {:>10} {:>9} {:>7} {:>6}\n",
        "name",
        "eta[1/m2]",
        "R[m]",
        "sigma[m]",
        "gamma[J/m2]",
        "K[Pa]",
        "Y[Pa]",
        "eps[m]",
        "t[m]",
        "nu",
        "A0",
        "B0",
        "R0",
        "eps0",
        "t0"
    );
    for s in surfaces {
        let g = s.groups();
        let _ = writeln!(
            out,
            "{:<14} {:>11.4e} {:>11.4e} {:>11.4e} {:>11} {:>11.4e} {:>9.2e} {:>9.2e} {:>9.2e} {:>5} | {:>10.4e} {:>10.4e} {:>9.0} {:>7.4} {:>6.3}",
            s.name,
            s.eta,
            s.r,
            s.sigma,
            sig(s.gamma),
            s.k,
            s.y,
            s.eps,
            s.t,
            sig(s.nu),
            g.a0,
            g.b0,
            g.r0,
            g.eps0,
            g.t0
        );
    }
    out
}

/// The paper's quasi-static works by surface.
pub fn curves_table(curves: &[(String, Vec<Works>)]) -> String {
    let plastic = curves
        .iter()
        .any(|(_, ws)| ws.iter().any(|w| w.wp.is_some()));
    let mut out = format!(
        "{:<14} {:>8} {:>12} {:>12} {:>12} {:>12} {:>12} {:>10}{}\n",
        "surface",
        "h",
        "W_d1*",
        "W_d2*",
        "W_d*",
        "W_l*",
        "W_r*",
        "e_paper",
        if plastic {
            format!(" {:>12}", "W_p*")
        } else {
            String::new()
        }
    );
    for (name, ws) in curves {
        for w in ws {
            let _ = write!(
                out,
                "{name:<14} {:>8.4} {:>12.5e} {:>12.5e} {:>12.5e} {:>12.5e} {:>12.5e} {:>10.6}",
                w.h, w.wd1, w.wd2, w.wd, w.wl, w.wr, w.e
            );
            if let Some(wp) = w.wp {
                let _ = write!(out, " {wp:>12.5e}");
            }
            out.push('\n');
        }
    }
    out
}

/// The touchdown table (`touchdown`, the main job): the flying heights and
/// spacings in nm, the forces in mN, and where the model holds at the
/// three points of the path (docs/MODEL.md sections 8 and 15).
pub fn touchdown_table(rows: &[(crate::output::rows::TouchdownRow, [bool; 3])]) -> String {
    let mut out = format!(
        "{:<14} {:>11} {:>11} {:>11} {:>8} {:>11} {:>11} {:>11} {:>11} {:>11} {:>11}\n",
        "surface",
        "d_TD[nm]",
        "d_TO[nm]",
        "hyst[nm]",
        "takeoff",
        "d*_TD[nm]",
        "d*_land",
        "d*_TO",
        "F_TD[mN]",
        "F_land",
        "F_TO"
    );
    let nm = |x: f64| sig(x * 1e9);
    let mn = |x: f64| sig(x * 1e3);
    for (r, _) in rows {
        let _ = writeln!(
            out,
            "{:<14} {:>11} {:>11} {:>11} {:>8} {:>11} {:>11} {:>11} {:>11} {:>11} {:>11}",
            r.surface,
            nm(r.touchdown),
            nm(r.takeoff),
            nm(r.hysteresis),
            r.takeoff_kind,
            nm(r.touchdown_spacing),
            nm(r.landing_spacing),
            nm(r.takeoff_spacing),
            mn(r.touchdown_force),
            mn(r.landing_force),
            mn(r.takeoff_force),
        );
    }
    for (r, past) in rows {
        let at = |what: &str, (area, summits, yielded): (f64, f64, f64), past: bool| {
            format!(
                "{what} A_r/A_n {:.3} %, {} summits, {:.2} % past yield{}",
                100.0 * area,
                count(summits),
                100.0 * yielded,
                if past {
                    " (PAST THE MODEL'S LIMITS)"
                } else {
                    ""
                }
            )
        };
        let _ = writeln!(
            out,
            "{}: {}; {}; {}",
            r.surface,
            at(
                "at touchdown",
                (
                    r.touchdown_area_fraction,
                    r.touchdown_summits,
                    r.touchdown_yield_fraction
                ),
                past[0]
            ),
            at(
                "landing",
                (
                    r.landing_area_fraction,
                    r.landing_summits,
                    r.landing_yield_fraction
                ),
                past[1]
            ),
            at(
                "takeoff",
                (
                    r.takeoff_area_fraction,
                    r.takeoff_summits,
                    r.takeoff_yield_fraction
                ),
                past[2]
            ),
        );
    }
    out
}

/// The ramps of `touchdown --ramp` (docs/MODEL.md section 15): per surface
/// and rate, the dynamic touchdown and takeoff beside the folds, their
/// differences as a share of the hysteresis, the contacts, the balance's
/// residual over the losses, and where the model holds at the deepest point.
pub fn ramp_table(rows: &[crate::output::rows::RampRow]) -> String {
    let mut out = format!(
        "{:<14} {:>10} {:>11} {:>11} {:>11} {:>11} {:>10} {:>8} {:>10} {:>10}\n",
        "surface",
        "R[m/s]",
        "d_TD[nm]",
        "dyn_TD",
        "d_TO[nm]",
        "dyn_TO",
        "diff/hyst",
        "contacts",
        "residual",
        "A_r/A_n"
    );
    let nm = |x: Option<f64>| x.map_or("none".to_string(), |x| sig(x * 1e9));
    for r in rows {
        let losses = r.interface_loss + r.bearing_damping_loss + r.damper_loss;
        let _ = writeln!(
            out,
            "{:<14} {:>10} {:>11} {:>11} {:>11} {:>11} {:>10} {:>8} {:>10} {:>10}",
            r.surface,
            format!("{:.3e}", r.ramp),
            nm(Some(r.touchdown)),
            nm(r.dynamic_touchdown),
            nm(Some(r.takeoff)),
            nm(r.dynamic_takeoff),
            r.relative_difference
                .map_or("-".to_string(), |x| format!("{:.3} %", 100.0 * x)),
            r.contacts,
            format!("{:.1e}", r.balance_residual / losses),
            format!("{:.2} %", 100.0 * r.min_area_fraction),
        );
    }
    let _ = writeln!(
        out,
        "(dyn_TD, dyn_TO: d_f at the first entry into and the last exit from the contact zone; diff/hyst: the larger |dyn - fold| over d_TO - d_TD; residual: of the energy balance, over the losses; A_r/A_n at the deepest point, light contact to {:.0} %{})",
        100.0 * AREA_LIMIT,
        if rows.iter().any(|r| r.min_area_fraction > AREA_LIMIT) {
            ": PAST THE MODEL'S LIMITS where above"
        } else {
            ""
        }
    );
    out
}
