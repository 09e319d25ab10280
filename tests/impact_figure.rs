//! The figure of one impact (`output::impact_figure`): a rebound, a stuck run, a sphere
//! and a long (decimated) trace give SVG documents with the panels, the legend and the
//! events that apply, and nothing that does not.
//!
//! Rendering was checked by hand (`rsvg-convert -w 900`); these tests check content.

use gwimpact::dynamics::TracePoint;
use gwimpact::output::impact_figure::{MAX_DRAWN, impact_figure};
use gwimpact::output::plot::Layout;
use gwimpact::{
    Contact, Impact, Method, Scene, SceneSpec, SolverSettings, builtin_surfaces, impact,
};

const PANELS: [&str; 4] = [
    "force against gap",
    "gap against time",
    "speed against time",
    "force against time",
];

/// The smooth surface's scene with `spec`, one impact at `v` with its trace, and its figure.
fn figure(spec: &SceneSpec, v: f64) -> (Impact, Vec<TracePoint>, String) {
    let smooth = &builtin_surfaces()[0];
    let scene = Scene::new(smooth, spec).unwrap();
    let mut trace = Vec::new();
    let r = impact(&scene, v, Some(&mut trace)).unwrap();
    let svg = impact_figure(&scene, &r, &trace, &Layout::screen()).unwrap();
    (r, trace, svg)
}

/// A document whose elements open and close in pairs, with every number finite.
fn assert_well_formed(svg: &str) {
    assert!(svg.starts_with("<svg "), "{}", &svg[..80]);
    assert!(svg.trim_end().ends_with("</svg>"));
    for (open, close) in [("<svg", "</svg>"), ("<g ", "</g>"), ("<text", "</text>")] {
        assert_eq!(
            svg.matches(open).count(),
            svg.matches(close).count(),
            "{open}"
        );
    }
    assert!(!svg.contains("NaN"), "NaN in the SVG");
}

fn assert_contains(svg: &str, texts: &[&str]) {
    for t in texts {
        assert!(svg.contains(t), "missing {t:?}");
    }
}

/// Event dots: one per event in each of the four panels, plus one per kind in the legend.
fn dots(svg: &str) -> usize {
    svg.matches("<circle").count()
}

#[test]
fn a_rebound_shows_the_loop_its_events_and_the_gw_numbers() {
    let (r, trace, svg) = figure(&SceneSpec::default(), 0.05);
    assert_eq!(r.outcome.to_string(), "rebound");
    assert_well_formed(&svg);
    assert_contains(&svg, &PANELS);
    let headline = format!("smooth: impact at 0.05 m/s, rebound, e = {:.4}", r.e);
    assert_contains(
        &svg,
        &[
            &headline,
            "law: f_load, f_unload = f_load - P",
            "approaching, on f_load",
            "separating, on f_unload",
            "start",
            "reversal (v = 0)",
            "rebound (back at d0)",
            "e_paper = ",
            "h_min = ",
            "summit",
            "mean separation d [nm]",
            "time t [ns]",
            "interface force F [N]",
        ],
    );
    let events = trace
        .iter()
        .filter(|p| p.kind.to_string() != "step")
        .count();
    assert_eq!(events, 3);
    assert_eq!(dots(&svg), 4 * events + 3);
}

#[test]
fn a_stuck_run_ends_at_rest_after_its_reversals() {
    let (r, trace, svg) = figure(&SceneSpec::default(), 0.02);
    assert_eq!(r.outcome.to_string(), "stuck");
    assert_well_formed(&svg);
    assert_contains(&svg, &PANELS);
    assert_contains(
        &svg,
        &[
            "smooth: impact at 0.02 m/s, stuck, e = 0 (no rebound)",
            "reversals (v = 0)",
            "stuck (at rest)",
            &format!("{} reversals", r.reversals),
        ],
    );
    assert!(!svg.contains("back at d0"));
    let events = trace
        .iter()
        .filter(|p| p.kind.to_string() != "step")
        .count();
    assert_eq!(dots(&svg), 4 * events + 3);
}

#[test]
fn a_sphere_says_only_what_applies_to_a_sphere() {
    let spec = SceneSpec {
        contact: Contact::Sphere,
        ..SceneSpec::default()
    };
    let (r, _, svg) = figure(&spec, 0.05);
    assert_eq!(r.outcome.to_string(), "rebound");
    assert_well_formed(&svg);
    assert_contains(&svg, &PANELS);
    assert_contains(
        &svg,
        &[
            "sphere contact, R = 7.561 um",
            "contact edges (d = 0)",
            "gap d [nm]",
            "2 pi R gamma",
            "time t [us]",
            "interface force F [mN]",
        ],
    );
    for absent in ["e_paper", "summit", "sigma ("] {
        assert!(!svg.contains(absent), "{absent} in the sphere's figure");
    }
}

#[test]
fn a_long_trace_is_decimated_but_keeps_its_events() {
    let fine = SceneSpec {
        solver: SolverSettings {
            method: Method::Rk4,
            step: 0.02,
            ..SolverSettings::default()
        },
        ..SceneSpec::default()
    };
    let (_, long, long_svg) = figure(&fine, 0.05);
    let (_, short, short_svg) = figure(&SceneSpec::default(), 0.05);
    assert!(long.len() > 4 * MAX_DRAWN, "{} rows", long.len());
    assert_well_formed(&long_svg);
    assert_contains(&long_svg, &PANELS);
    // Same events (start, reversal, rebound) in both, every one drawn.
    assert_eq!(dots(&long_svg), dots(&short_svg));
    // Drawn coordinate pairs: a few thousand at most, not four panels of the whole trace.
    let pairs = |svg: &str| svg.matches(',').count();
    assert!(pairs(&long_svg) < 5000, "{} pairs", pairs(&long_svg));
    assert!(pairs(&long_svg) < 2 * pairs(&short_svg) + 1000);
    assert!(long_svg.len() < 200_000, "{} bytes", long_svg.len());
    assert!(short.len() < MAX_DRAWN);
}

#[test]
fn an_empty_trace_draws_the_law_alone() {
    let smooth = &builtin_surfaces()[0];
    let scene = Scene::new(smooth, &SceneSpec::default()).unwrap();
    let r = impact(&scene, 0.05, None).unwrap();
    let svg = impact_figure(&scene, &r, &[], &Layout::screen()).unwrap();
    assert_well_formed(&svg);
    assert_contains(&svg, &PANELS);
    assert_contains(&svg, &["law: f_load, f_unload = f_load - P"]);
    assert_eq!(dots(&svg), 0);
}

/// The columns of pixels of `png` within `band` of its left and right edges
/// that hold ink (a channel darker than 200 of 255): text drawn past the
/// figure's edge is cut there, so its strokes touch the edge.
fn ink_at_edges(png: &[u8], band: u32) -> usize {
    let mut reader = png::Decoder::new(png).read_info().unwrap();
    let mut pixels = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut pixels).unwrap();
    let channels = info.color_type.samples();
    let (w, h) = (info.width as usize, info.height as usize);
    let band = band as usize;
    // (a transparent pixel, as the last row of a height rounded up, is no ink)
    let dark = |x: usize, y: usize| {
        let px = &pixels[(y * w + x) * channels..][..channels];
        let opaque = channels != 4 || px[3] >= 128;
        opaque && px[..3.min(channels)].iter().any(|&c| c < 200)
    };
    (0..h)
        .filter(|&y| (0..band).chain(w - band..w).any(|x| dark(x, y)))
        .count()
}

/// At the single width (89 mm) the title wraps into lines that fit and the
/// first panel's legend names the law and the path only (the events are
/// named in the second panel's): nothing is drawn at the edges of the PNG
/// (the headline and detail lines of 120 characters ran past both at 8 pt),
/// for GW contact and a sphere; the screen figure keeps its single headline.
#[test]
fn a_single_width_figure_keeps_its_text_inside() {
    use gwimpact::output::FigureFormat;
    use gwimpact::output::figure_file::figure_bytes;
    let smooth = &builtin_surfaces()[0];
    let single = Layout::parse("single").unwrap();
    let sphere = SceneSpec {
        contact: Contact::Sphere,
        ..SceneSpec::default()
    };
    for spec in [SceneSpec::default(), sphere] {
        let scene = Scene::new(smooth, &spec).unwrap();
        let mut trace = Vec::new();
        let r = impact(&scene, 0.05, Some(&mut trace)).unwrap();
        let svg = impact_figure(&scene, &r, &trace, &single).unwrap();
        let png = figure_bytes(FigureFormat::Png, &svg).unwrap();
        // 3 px at 300 dpi: 0.25 mm
        assert_eq!(ink_at_edges(&png, 3), 0, "{:?}", spec.contact);
        assert_eq!(svg.matches("font-weight=\"bold\"").count(), 2);
        assert_contains(&svg, &["law: f_load, f_unload\n", "\nstart\n"]);
        let screen = impact_figure(&scene, &r, &trace, &Layout::screen()).unwrap();
        assert_eq!(screen.matches("font-weight=\"bold\"").count(), 1);
    }
}

/// The figure says where the model holds, as the table does: GW's real contact
/// area fraction at h_min against its limit, and the summits in contact when
/// they are too few to be a statistic; the sphere, one summit, has neither.
#[test]
fn the_title_says_where_the_light_contact_holds() {
    let (r, _, svg) = figure(&SceneSpec::default(), 0.05);
    let a = r.contact_check.area_fraction.unwrap();
    assert!(
        a > 0.1,
        "{a}: the default scene at 0.05 m/s is past the limit"
    );
    assert_contains(&svg, &["A_r/A_n = ", "past GW's light contact, limit 0.1"]);
    assert!(!svg.contains("not a statistic"));
    let small = SceneSpec {
        area: 1e-12,
        ..SceneSpec::default()
    };
    let (r, _, svg) = figure(&small, 0.1);
    assert!(r.contact_check.too_few_summits());
    assert_contains(&svg, &["summits in contact (not a statistic)"]);
    // without adhesion a slow impact stays in light contact (A_r/A_n = 0.0037)
    let dry = SceneSpec {
        adhesion: false,
        ..SceneSpec::default()
    };
    let light = figure(&dry, 0.001).2;
    assert_contains(&light, &["at h_min (light contact, limit 0.1)"]);
    let sphere = SceneSpec {
        contact: Contact::Sphere,
        ..SceneSpec::default()
    };
    assert!(!figure(&sphere, 0.05).2.contains("A_r/A_n"));
}
