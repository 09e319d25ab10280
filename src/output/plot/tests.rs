//! Tests of the SVG charts and their axes.
use super::*;
use crate::output::plot::Layout;
use crate::output::plot::axis::{LOG_MAJOR, LOG_MINOR, tick_label};

/// The contents of the SVG `<text>` elements, trimmed.
fn texts(svg: &str) -> Vec<String> {
    svg.split("<text")
        .skip(1)
        .filter_map(|t| {
            let body = &t[t.find('>')? + 1..];
            Some(body[..body.find("</text>")?].trim().to_string())
        })
        .collect()
}

fn series(label: &str, points: Vec<(f64, f64)>, style: Style) -> Series {
    Series {
        label: label.into(),
        points,
        style,
        colour: None,
    }
}

fn curve(f: impl Fn(f64) -> f64) -> Vec<(f64, f64)> {
    (1..=40)
        .map(|i| f64::from(i) * 0.25)
        .map(|x| (x, f(x)))
        .collect()
}

fn panel(title: &str, series: Vec<Series>) -> Panel {
    Panel {
        title: title.into(),
        x_label: "impact velocity".into(),
        y_label: "restitution".into(),
        series,
        ..Panel::default()
    }
}

/// Renders one panel and checks it is an SVG document showing the panel's title.
fn render_one(p: &Panel) -> String {
    let svg = render_svg(std::slice::from_ref(p), 1, &Layout::screen())
        .unwrap_or_else(|e| panic!("panel '{}' failed: {e}", p.title));
    assert!(svg.starts_with("<svg"), "{}", p.title);
    assert!(svg.trim_end().ends_with("</svg>"), "{}", p.title);
    let title = p.title.trim().replace('&', "&amp;").replace('<', "&lt;");
    assert!(texts(&svg).contains(&title), "title '{}' missing", p.title);
    svg
}

#[test]
fn title_axis_labels_and_legend_are_svg_text() {
    let p = panel(
        "Coefficient of restitution",
        vec![
            series("model", curve(|x| 1.0 / (1.0 + x)), Style::Line),
            series("quasi-static", curve(|x| 0.9 / (1.0 + x)), Style::Dashed),
            series("measured", curve(|x| 0.8 / (1.0 + x)), Style::Points),
            series("exact", curve(|x| 0.7 / (1.0 + x)), Style::LinePoints),
        ],
    );
    let svg = render_one(&p);
    let texts = texts(&svg);
    assert!(svg.matches("<text").count() > 10);
    for label in [
        "impact velocity",
        "restitution",
        "model",
        "quasi-static",
        "measured",
        "exact",
    ] {
        assert!(texts.iter().any(|t| t == label), "'{label}' missing");
    }
    assert!(svg.contains(r#"font-family="sans-serif""#));
    assert!(!svg.contains("<image"), "text must not be rasterised");
}

#[test]
fn text_is_escaped() {
    let svg = render_one(&panel("a < b & c", vec![]));
    assert!(svg.contains("a &lt; b &amp; c"));
}

#[test]
fn colours_follow_the_series_index_in_every_panel() {
    let first = panel("one", vec![series("a", curve(|x| x), Style::Line)]);
    let second = panel(
        "two",
        vec![
            series("b", curve(|x| -x), Style::Line),
            series("c", curve(|x| x * x), Style::Line),
        ],
    );
    let svg = render_svg(&[first, second], 2, &Layout::screen()).unwrap();
    // "two" occurs only as the second title, which starts the second panel
    let (left, right) = svg.split_once("two").unwrap();
    let first_colour = r##"stroke="#1F77B4""##;
    assert!(left.contains(first_colour));
    assert!(right.contains(first_colour));
    assert!(!left.contains(r##"stroke="#FF7F0E""##));
    assert!(right.contains(r##"stroke="#FF7F0E""##));
}

#[test]
fn grid_has_columns_and_rows() {
    let panels = vec![panel("p", vec![]); 3];
    let svg = render_svg(&panels, 2, &Layout::screen()).unwrap();
    assert!(svg.starts_with(r#"<svg width="1120" height="840""#));
    assert_eq!(texts(&svg).iter().filter(|t| *t == "p").count(), 3);

    let svg = render_svg(&panels[..1], 4, &Layout::screen()).unwrap();
    assert!(svg.starts_with(r#"<svg width="560" height="420""#));

    let svg = render_svg(&[], 3, &Layout::screen()).unwrap();
    assert!(svg.starts_with(r#"<svg width="560" height="420""#));
}

#[test]
fn zero_columns_is_an_input_error() {
    let err = render_svg(&[Panel::default()], 0, &Layout::screen()).unwrap_err();
    assert!(matches!(err, Error::InvalidParameter { .. }), "{err}");
}

#[test]
fn log_axes_get_decade_ticks_and_skip_non_positive_values() {
    let mut p = panel(
        "log-log",
        vec![series(
            "power law",
            vec![
                (1e-3, 1e-20),
                (0.0, 1.0),
                (1e-1, -1.0),
                (1.0, 1e-19),
                (1e2, 1e-18),
            ],
            Style::LinePoints,
        )],
    );
    p.log_x = true;
    p.log_y = true;
    p.markers = vec![(0.5, "threshold".into()), (-1.0, "hidden".into())];
    let svg = render_one(&p);
    let texts = texts(&svg);
    // One format per axis: the x axis spans 1e-3 to 100, moderate magnitudes,
    // so its labels are decimals; the y axis's 1e-20 to 1e-18 are exponents.
    for tick in [
        "0.001",
        "0.01",
        "1",
        "100",
        "10⁻²⁰",
        "10⁻¹⁹",
        "10⁻¹⁸",
        "threshold",
    ] {
        assert!(
            texts.iter().any(|t| t == tick),
            "'{tick}' missing in {texts:?}"
        );
    }
    assert!(!texts.iter().any(|t| t == "hidden"));
    assert!(
        !texts
            .iter()
            .any(|t| t == "10⁻³" || t == "10²" || t.starts_with("0.0000")),
        "{texts:?}"
    );
    // the line is broken at the two unusable points: two runs, plus the legend line
    assert_eq!(
        svg.matches(r##"stroke="#1F77B4" stroke-width="2""##)
            .count(),
        3
    );
}

#[test]
fn tiny_linear_values_get_readable_ticks() {
    let p = panel(
        "nanometres",
        vec![series("gap", curve(|x| x * 1e-9), Style::Line)],
    );
    let texts = texts(&render_one(&p));
    for tick in ["2×10⁻⁹", "4×10⁻⁹", "10⁻⁸"] {
        assert!(
            texts.iter().any(|t| t == tick),
            "'{tick}' missing in {texts:?}"
        );
    }
    assert!(!texts.iter().any(|t| t == "0.0"), "{texts:?}");
}

#[test]
fn degenerate_inputs_render_a_frame() {
    let nan = f64::NAN;
    let inf = f64::INFINITY;
    let mut panels = vec![
        Panel::default(),
        panel("no series", vec![]),
        panel("empty series", vec![series("none", vec![], Style::Line)]),
        panel(
            "non-finite only",
            vec![series(
                "bad",
                vec![(nan, 1.0), (1.0, inf), (-inf, nan)],
                Style::Dashed,
            )],
        ),
        panel(
            "single point",
            vec![series("one", vec![(2.0, 3.0)], Style::LinePoints)],
        ),
        panel(
            "all equal",
            vec![series("flat", vec![(5.0, 7.0); 4], Style::Line)],
        ),
        panel(
            "all zero",
            vec![series("zero", vec![(0.0, 0.0); 3], Style::Points)],
        ),
        panel(
            "huge",
            vec![series(
                "big",
                vec![(-f64::MAX, f64::MAX), (f64::MAX, -f64::MAX)],
                Style::Line,
            )],
        ),
        panel(
            "subnormal",
            vec![series(
                "tiny",
                vec![(5e-324, 5e-324), (1e-320, 0.0)],
                Style::Line,
            )],
        ),
        panel("unlabelled", vec![series("", curve(|x| x), Style::Line)]),
        Panel {
            notes: Vec::new(),
            markers: vec![
                (nan, "nan".into()),
                (inf, "inf".into()),
                (1.0, String::new()),
            ],
            ..panel("markers only", vec![])
        },
    ];
    let log_cases: Vec<Panel> = panels
        .iter()
        .map(|p| Panel {
            title: format!("{} (log)", p.title),
            log_x: true,
            log_y: true,
            ..p.clone()
        })
        .chain([Panel {
            log_y: true,
            ..panel(
                "non-positive on log",
                vec![series("neg", vec![(1.0, -1.0), (2.0, 0.0)], Style::Line)],
            )
        }])
        .collect();
    panels.extend(log_cases);

    for p in panels.iter().filter(|p| !p.title.is_empty()) {
        let svg = render_one(p);
        assert!(svg.contains("<line"), "no frame for '{}'", p.title);
    }
    let all = render_svg(&panels, 4, &Layout::screen()).unwrap();
    assert!(all.matches("<text").count() >= panels.len());
}

#[test]
fn lines_break_at_unusable_points() {
    let points = [
        (0.0, 1.0),
        (1.0, f64::NAN),
        (2.0, 2.0),
        (3.0, 0.0),
        (4.0, 4.0),
    ];
    assert_eq!(
        runs(&points, false, false),
        vec![vec![(0.0, 1.0)], vec![(2.0, 2.0), (3.0, 0.0), (4.0, 4.0)]]
    );
    assert_eq!(
        runs(&points, false, true),
        vec![vec![(0.0, 1.0)], vec![(2.0, 2.0)], vec![(4.0, 4.0)]]
    );
    assert!(runs(&[], true, true).is_empty());
}

#[test]
fn axes_fit_the_data() {
    let x = Axis::fit([1.0, 3.0].into_iter(), false);
    assert!(x.lo < 1.0 && x.lo > 0.8 && x.hi > 3.0 && x.hi < 3.2);
    let single = Axis::fit([5.0].into_iter(), false);
    assert!(single.lo < 5.0 && single.hi > 5.0);
    assert_eq!(Axis::fit([0.0].into_iter(), false).range(), -1.0..1.0);
    let empty = Axis::fit(std::iter::empty(), false);
    assert!(empty.lo < 0.0 && empty.hi > 1.0);

    let log = Axis::fit([0.02, 0.0, -3.0, f64::NAN, 300.0].into_iter(), true).range();
    assert!(log.start < 0.02 && log.start > 0.01 && log.end > 300.0 && log.end < 600.0);
    let single = Axis::fit([10.0].into_iter(), true);
    assert!(single.lo < 1.0 && single.hi > 1.0 && (single.hi - single.lo - 1.0).abs() < 1e-12);
    let empty = Axis::fit(std::iter::empty(), true).range();
    assert!(empty.start < 1.0 && empty.start > 0.5 && empty.end > 10.0 && empty.end < 20.0);
    let narrow = Axis {
        lo: 2.1f64.log10(),
        hi: 2.2f64.log10(),
        log: true,
    };
    assert!(narrow.log_ticks(3, &LOG_MAJOR).is_empty());
    let widened = Axis::fit([2.1, 2.2].into_iter(), true);
    assert!(widened.log_ticks(10, &LOG_MAJOR).len() >= 3);

    let huge = Axis::fit([-f64::MAX, f64::MAX].into_iter(), false);
    assert!((huge.hi - huge.lo).is_finite());
}

#[test]
fn ticks_are_round_and_bounded() {
    let axis = Axis {
        lo: -0.05,
        hi: 1.05,
        log: false,
    };
    let ticks = axis.linear_ticks(7, false);
    let expected = [0.0, 0.2, 0.4, 0.6, 0.8, 1.0];
    assert_eq!(ticks.len(), expected.len(), "{ticks:?}");
    assert!(
        ticks
            .iter()
            .zip(expected)
            .all(|(t, e)| (t - e).abs() < 1e-12),
        "{ticks:?}"
    );
    assert!(axis.linear_ticks(7, true).len() > 20);
    assert!(axis.linear_ticks(0, false).is_empty());

    let log = Axis {
        lo: -1.0,
        hi: 1.0,
        log: true,
    };
    assert_eq!(
        log.log_ticks(7, &LOG_MAJOR),
        vec![0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0]
    );
    assert_eq!(log.log_ticks(19, &LOG_MINOR).len(), 19);
    assert_eq!(log.log_ticks(2, &LOG_MAJOR), vec![0.1, 10.0]);
    let wide = Axis {
        lo: -300.0,
        hi: 300.0,
        log: true,
    };
    let ticks = wide.log_ticks(7, &LOG_MAJOR);
    assert!(!ticks.is_empty() && ticks.len() <= 7, "{ticks:?}");
}

#[test]
fn tick_labels_are_short() {
    let cases = [
        (0.0, "0"),
        (0.30000000000000004, "0.3"),
        (-0.002, "-0.002"),
        (1000.1, "1000.1"),
        (12345.0, "12345"),
        (123_456.0, "1.23456×10⁵"),
        (2.5e6, "2.5×10⁶"),
        (1e-9, "10⁻⁹"),
        (-1e12, "-10¹²"),
        (-4.2e-20, "-4.2×10⁻²⁰"),
    ];
    for (v, label) in cases {
        assert_eq!(tick_label(v), label, "{v}");
    }
}

#[test]
fn axis_labels_are_decimal_where_the_range_allows() {
    use plotters::coord::ranged1d::ValueFormatter;
    let labels = |lo: f64, hi: f64, log: bool| {
        let a = Axis::fit([lo, hi].into_iter(), log);
        let ticks = if log {
            a.log_ticks(7, &LOG_MAJOR)
        } else {
            a.linear_ticks(10, false)
        };
        ticks.iter().map(|t| a.format_ext(t)).collect::<Vec<_>>()
    };
    // a sweep from 1 mm/s: its padded end is below 1e-3, its ticks are not
    assert_eq!(labels(1e-3, 1.0, true), ["0.001", "0.01", "0.1", "1"]);
    assert_eq!(labels(2e-4, 1e-2, true)[0], "0.0002");
    assert_eq!(labels(0.02, 3e4, true).last().unwrap(), "10000");
    // the paper's W_l* axis (Fig. 4): 4 decimals
    assert_eq!(
        labels(0.0, 1.55e-3, false),
        [
            "0", "0.0002", "0.0004", "0.0006", "0.0008", "0.001", "0.0012", "0.0014", "0.0016"
        ]
    );
    assert_eq!(labels(0.95, 1.0, false)[..2], ["0.95", "0.96"]);
    // beyond: exponent form on the whole axis
    assert_eq!(
        labels(1e-10, 1e-9, true),
        ["10⁻¹⁰", "2×10⁻¹⁰", "5×10⁻¹⁰", "10⁻⁹"]
    );
    assert_eq!(labels(1e-6, 1.0, true)[..3], ["10⁻⁶", "10⁻⁵", "10⁻⁴"]);
    assert_eq!(labels(0.0, 5e-4, false)[1..3], ["10⁻⁴", "2×10⁻⁴"]);
    assert_eq!(labels(0.0, 2e5, false)[1], "5×10⁴");
}

#[test]
fn labels_that_would_overlap_are_left_out_and_the_first_is_kept() {
    let mut p = panel("notes", vec![series("s", curve(|x| x), Style::Points)]);
    p.notes = vec![
        (5.0, 5.0, "first".into()),
        (5.01, 5.01, "on top of it".into()),
        (9.0, 1.0, "elsewhere".into()),
    ];
    let svg = render_svg(&[p], 1, &Layout::screen()).unwrap();
    let t = texts(&svg);
    assert!(
        t.contains(&"first".to_string()) && t.contains(&"elsewhere".to_string()),
        "{t:?}"
    );
    assert!(!t.contains(&"on top of it".to_string()), "{t:?}");
}

#[test]
fn the_legend_avoids_the_corners_a_line_crosses_not_only_its_points() {
    // three points in each left corner, and a line up the right edge whose
    // two end points alone would leave the right corners looking emptiest
    let dots = vec![
        (0.2, 0.2),
        (0.4, 0.4),
        (0.3, 0.1),
        (0.2, 9.8),
        (0.4, 9.6),
        (0.3, 9.9),
    ];
    let edge = vec![(9.9, 0.1), (9.9, 9.9)];
    let corner = |style| {
        let p = panel(
            "legend",
            vec![
                series("dots", dots.clone(), Style::Points),
                series("edge", edge.clone(), style),
            ],
        );
        let all = || p.series.iter().flat_map(|s| s.points.iter().copied());
        let (x, y) = (
            Axis::fit(all().map(|q| q.0), false),
            Axis::fit(all().map(|q| q.1), false),
        );
        let screen = Layout::screen();
        emptiest_corner(&p, &x, &y, plot_px((560, 420), &screen), &screen)
    };
    assert!(matches!(
        corner(Style::Line),
        SeriesLabelPosition::UpperLeft
    ));
    assert!(matches!(
        corner(Style::Points),
        SeriesLabelPosition::UpperRight
    ));
}
