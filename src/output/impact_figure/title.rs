//! The figure's headline and detail lines.

use super::trace::{quantity, significant};
use crate::dynamics::{Impact, Limit, Outcome, Scene};
use crate::error::{Error, Result};
use crate::model::validity::{AREA_LIMIT, count};
use crate::model::{Asperity, Branch, Contact};

/// Longest line of the title's second part, in characters.
pub(super) const DETAIL_WIDTH: usize = 120;

/// A character's mean advance over the font size, (bold, regular): the
/// figures' sans-serif (DejaVu Sans) advances lower case and digits by about
/// 0.55 em (bold 0.62); these leave a margin, so a line estimated to fit
/// does.
const CHAR_EM: (f64, f64) = (0.68, 0.6);

/// The title's parts, to be joined with ", " into lines: the headline's
/// (surface and speed, outcome, e) and the details that apply.
pub(super) fn title(scene: &Scene, impact: &Impact) -> (Vec<String>, Vec<String>) {
    let spec = scene.spec();
    let outcome = match (impact.outcome, impact.limit) {
        (Outcome::Captured, Some(Limit::Reversals)) => {
            format!("captured at the limit of {} reversals", spec.max_reversals)
        }
        (Outcome::Captured, Some(Limit::Time)) => {
            format!("captured at the time limit {}", quantity(impact.time, "s"))
        }
        (outcome, _) => outcome.to_string(),
    };
    let e = match impact.outcome {
        Outcome::Rebound => format!("{:.4}", impact.e),
        _ => "0 (no rebound)".into(),
    };
    let headline = vec![
        format!(
            "{}: impact at {} m/s",
            scene.surface().name,
            significant(impact.velocity)
        ),
        outcome,
        format!("e = {e}"),
    ];
    (headline, details(scene, impact))
}

/// The numbers of one impact that apply to its scene, in reading order.
pub(super) fn details(scene: &Scene, impact: &Impact) -> Vec<String> {
    let (spec, surface) = (scene.spec(), scene.surface());
    let nm = |d: f64| significant(d * 1e9);
    let mut parts = vec![match spec.contact {
        Contact::Gw => "GW contact".to_string(),
        Contact::Sphere => format!("sphere contact, R = {} um", significant(surface.r * 1e6)),
    }];
    if spec.asperity != Asperity::Elastic {
        parts.push(format!("{} asperities", spec.asperity));
    }
    if !spec.adhesion {
        parts.push("no adhesion".into());
    }
    if let Some(c) = spec.terms.damping {
        parts.push(format!("damping {} N s/m", significant(c)));
    }
    if let Some(p) = spec.terms.preload {
        parts.push(format!("preload {} (not in F)", quantity(p, "N")));
    }
    if let Some(a) = spec.terms.viscoelastic {
        parts.push(format!("viscoelastic A = {}", quantity(a, "s")));
    }
    parts.push(format!("e_energy = {:.4}", impact.e_energy));
    if let Some(p) = impact.e_paper {
        parts.push(format!("e_paper = {p:.4} (sqrt {:.4})", p.sqrt()));
    }
    parts.push(match spec.contact {
        Contact::Gw => format!(
            "h_min = {} sigma (d_min = {} nm)",
            significant(impact.h_min),
            nm(impact.d_min)
        ),
        Contact::Sphere => format!("d_min = {} nm", nm(impact.d_min)),
    });
    let n = impact.reversals;
    parts.push(format!("{n} reversal{}", if n == 1 { "" } else { "s" }));
    parts.push(format!("peak force {}", quantity(impact.peak_force, "N")));
    let law = scene.law();
    if law.scales().pull_off {
        let h = impact.h_min;
        let p = (law.force(h, 0.0, Branch::Load, h) - law.force(h, 0.0, Branch::Unload, h))
            * scene.force_scale();
        let name = match (spec.contact, spec.meniscus.is_some(), spec.adhesion) {
            (Contact::Gw, false, _) => "P(h_min)",
            (Contact::Gw, true, true) => "P(h_min) + P_m(h_min)",
            (Contact::Gw, true, false) => "P_m(h_min)",
            (Contact::Sphere, false, _) => "2 pi R gamma",
            (Contact::Sphere, true, true) => "2 pi R (gamma + gamma_L (1 + cos theta))",
            (Contact::Sphere, true, false) => "2 pi R gamma_L (1 + cos theta)",
        };
        parts.push(format!("loop height {name} = {}", quantity(p, "N")));
    }
    parts.push(format!(
        "contact time {}",
        quantity(impact.contact_time, "s")
    ));
    parts.extend(light_contact(impact));
    let y = &impact.yield_check;
    if let Some((_, plastic)) = impact.losses {
        parts.push(format!(
            "plastic work {} ({:.3}% of the impact energy)",
            quantity(plastic, "J"),
            100.0 * impact.plastic_share(spec.mass).unwrap_or(0.0)
        ));
        return parts;
    }
    parts.push(match spec.contact {
        Contact::Gw if y.is_significant() => format!(
            "{} summits past yield (delta_c = {} nm)",
            significant(y.count),
            nm(y.delta_c)
        ),
        Contact::Gw => "no summit past yield".into(),
        Contact::Sphere if y.is_significant() => {
            format!("sphere past yield (delta_c = {} nm)", nm(y.delta_c))
        }
        Contact::Sphere => format!("sphere within yield (delta_c = {} nm)", nm(y.delta_c)),
    });
    parts
}

/// GW's light-contact check at h_min (docs/MODEL.md, where the model
/// holds): the real contact area fraction against its limit, and the
/// summits in contact when too few to be a statistic (none for the sphere).
pub(super) fn light_contact(impact: &Impact) -> Vec<String> {
    let c = &impact.contact_check;
    let (Some(a), Some(n)) = (c.area_fraction, c.summits_in_contact) else {
        return Vec::new();
    };
    let mut parts = vec![format!(
        "A_r/A_n = {} at h_min ({}, limit {AREA_LIMIT})",
        significant(a),
        if c.past_area_limit() {
            "past GW's light contact"
        } else {
            "light contact"
        }
    )];
    if c.too_few_summits() {
        parts.push(format!(
            "about {} summits in contact (not a statistic)",
            count(n)
        ));
    }
    parts
}

/// Joins `parts` with ", " into lines of at most `width` characters (a longer part stands alone).
pub(super) fn wrap(parts: &[String], width: usize) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    for part in parts {
        match lines.last_mut() {
            Some(last) if last.len() + 2 + part.len() <= width => {
                last.push_str(", ");
                last.push_str(part);
            }
            _ => lines.push(part.clone()),
        }
    }
    lines
}

/// Height of the headline and of each further title line, in pixels.
pub(super) const TITLE_LINES: (u32, u32) = (30, 20);

/// `svg` (a document of [`render_svg`]) nested below its title: the
/// `headline` parts (bold, at `sizes.0`) and the `details` (at `sizes.1`),
/// each joined into lines that fit the width ([`CHAR_EM`]; the details at
/// most [`DETAIL_WIDTH`] characters).
pub(super) fn with_title(
    svg: &str,
    headline: &[String],
    details: &[String],
    sizes: (f64, f64),
) -> Result<String> {
    let size = |name: &str| -> Option<u32> {
        let open = &svg[svg.find("<svg")?..];
        let open = &open[..open.find('>')?];
        let start = open.find(&format!(" {name}=\""))? + name.len() + 3;
        open[start..].split('"').next()?.parse().ok()
    };
    let (Some(width), Some(height)) = (size("width"), size("height")) else {
        return Err(Error::Render {
            message: "the panel grid has no SVG width and height".into(),
        });
    };
    let fit = |size: f64, em: f64| (f64::from(width) / (em * size)) as usize;
    let mut lines = wrap(headline, fit(sizes.0, CHAR_EM.0));
    let bold = lines.len().max(1);
    lines.extend(wrap(details, fit(sizes.1, CHAR_EM.1).min(DETAIL_WIDTH)));
    let top = TITLE_LINES.0 + TITLE_LINES.1 * lines.len().saturating_sub(1) as u32 + 6;
    let total = height + top;
    let mut out = format!(
        "<svg width=\"{width}\" height=\"{total}\" viewBox=\"0 0 {width} {total}\" xmlns=\"http://www.w3.org/2000/svg\">\n\
         <rect x=\"0\" y=\"0\" width=\"{width}\" height=\"{total}\" fill=\"#FFFFFF\" stroke=\"none\"/>\n"
    );
    for (k, text) in lines.iter().enumerate() {
        // the headline's lines 20 px apart from 22, the details' 4 px lower
        let (y, size, weight) = if k < bold {
            (22 + TITLE_LINES.1 * k as u32, sizes.0, "bold")
        } else {
            (
                TITLE_LINES.0 + TITLE_LINES.1 * k as u32 - 4,
                sizes.1,
                "normal",
            )
        };
        out.push_str(&format!(
            "<text x=\"{}\" y=\"{y}\" text-anchor=\"middle\" font-family=\"sans-serif\" font-size=\"{size}\" font-weight=\"{weight}\" fill=\"#000000\">{}</text>\n",
            width / 2,
            escape(text)
        ));
    }
    out.push_str(&format!("<g transform=\"translate(0,{top})\">\n"));
    out.push_str(svg.trim_end());
    out.push_str("\n</g>\n</svg>\n");
    Ok(out)
}

/// Text escaped for an SVG element's content.
pub(super) fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}
