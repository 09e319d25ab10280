//! `--plot F.png` and `--plot F.pdf`: the figure drawn as SVG, converted. A PNG
//! is a complete, decodable image at 300 dpi of the SVG's size (96 px per
//! inch: 3.125 pixels per SVG px) that says so in its pHYs chunk, with ink on
//! it; a PDF is one page of the SVG's size in points (0.75 pt per px) whose
//! cross-reference table points at its objects and which embeds its font. The
//! SVG is the one the same command writes with `--plot F.svg`.

mod common;
use common::*;
use std::path::Path;
use std::time::Duration;

/// Writes the curves figure (the quickest command with a figure) to `name` in `dir`.
fn curves_figure(dir: &Path, name: &str) -> Vec<u8> {
    let out = run_in(
        dir,
        &[
            "curves",
            "--surface",
            "all",
            "--out",
            "c.csv",
            "--plot",
            name,
        ]
        .map(String::from),
        Duration::from_secs(60),
    );
    assert_eq!(out.code, Some(0), "{}", out.stderr);
    std::fs::read(dir.join(name)).unwrap()
}

/// The width and height attributes of the SVG's root element, in px.
fn svg_size(svg: &str) -> (f64, f64) {
    let attr = |name: &str| -> f64 {
        let at = svg.find(&format!(" {name}=\"")).unwrap() + name.len() + 3;
        svg[at..at + svg[at..].find('"').unwrap()].parse().unwrap()
    };
    (attr("width"), attr("height"))
}

#[test]
fn a_png_figure_is_the_svg_at_300_dpi() {
    let tmp = tempfile::tempdir().unwrap();
    let svg = String::from_utf8(curves_figure(tmp.path(), "c.svg")).unwrap();
    let (w, h) = svg_size(&svg);
    let png = curves_figure(tmp.path(), "c.png");
    let mut reader = png::Decoder::new(png.as_slice()).read_info().unwrap();
    let info = reader.info();
    let scale = 300.0 / 96.0;
    assert_eq!(
        (info.width, info.height),
        ((w * scale).round() as u32, (h * scale).round() as u32)
    );
    // 300 dpi = 11811 pixels per metre (300 / 0.0254, rounded)
    let dims = info.pixel_dims.expect("a pHYs chunk");
    assert_eq!(
        (dims.xppu, dims.yppu, dims.unit),
        (11811, 11811, png::Unit::Meter)
    );
    let mut pixels = vec![0; reader.output_buffer_size()];
    let frame = reader.next_frame(&mut pixels).unwrap();
    let rgba = &pixels[..frame.buffer_size()];
    assert_eq!(frame.color_type, png::ColorType::Rgba);
    // the white page, with dark text and axes and the coloured curves on it
    let count = |f: &dyn Fn(&[u8]) -> bool| rgba.chunks(4).filter(|p| f(p)).count();
    let total = rgba.len() / 4;
    let white = count(&|p| p == [255, 255, 255, 255]);
    let dark = count(&|p| p[0] < 80 && p[1] < 80 && p[2] < 80);
    // the smooth surface's curves are plotters' first colour, a blue
    let blue = count(&|p| p[2] > 150 && p[0] < 100);
    assert!(white > total / 2, "{white} of {total} white");
    assert!(
        dark > total / 500,
        "{dark} of {total} dark: no text or axes"
    );
    assert!(blue > total / 2000, "{blue} of {total} blue: no curve");
}

#[test]
fn a_pdf_figure_is_one_page_of_the_svgs_size_with_its_font() {
    let tmp = tempfile::tempdir().unwrap();
    let svg = String::from_utf8(curves_figure(tmp.path(), "c.svg")).unwrap();
    let (w, h) = svg_size(&svg);
    let pdf = curves_figure(tmp.path(), "c.pdf");
    // the bytes as text, each non-ASCII byte (in the streams) one '?', so that
    // an index into the text is an offset into the file
    let text: String = pdf
        .iter()
        .map(|&b| if b.is_ascii() { b as char } else { '?' })
        .collect();
    assert!(text.starts_with("%PDF-1."), "{}", &text[..20]);
    assert!(text.trim_end().ends_with("%%EOF"));
    assert_eq!(text.matches("/Type /Page\n").count(), 1, "one page");
    let media_box = format!("/MediaBox [0 0 {} {}]", 0.75 * w, 0.75 * h);
    assert!(text.contains(&media_box), "no {media_box}");
    assert!(text.contains("/FontFile2"), "the font is embedded");
    // the cross-reference table: at startxref, "xref", then one entry per
    // object, each at the byte where "N 0 obj" starts
    let start: usize = text[text.rfind("startxref").unwrap() + 9..]
        .split_whitespace()
        .next()
        .unwrap()
        .parse()
        .unwrap();
    let mut lines = text[start..].lines();
    assert_eq!(lines.next(), Some("xref"));
    let count: usize = lines
        .next()
        .unwrap()
        .split_whitespace()
        .nth(1)
        .unwrap()
        .parse()
        .unwrap();
    assert!(count > 10, "{count} objects");
    lines.next(); // object 0, the head of the free list
    for n in 1..count {
        let offset: usize = lines.next().unwrap()[..10].parse().unwrap();
        let object = format!("{n} 0 obj");
        assert_eq!(&text[offset..offset + object.len()], object, "object {n}");
    }
}

#[test]
fn an_unknown_figure_extension_is_refused_before_any_work() {
    let tmp = tempfile::tempdir().unwrap();
    let out = run_in(
        tmp.path(),
        &[
            "sweep",
            "--surface",
            "smooth",
            "--v-min",
            "0.01",
            "--v-max",
            "1",
            "--points",
            "100000",
            "--out",
            "s.csv",
            "--plot",
            "s.PNG.gif",
        ]
        .map(String::from),
        Duration::from_secs(5),
    );
    assert_eq!(out.code, Some(2), "{}", out.stderr);
    assert_eq!(
        out.stderr.trim(),
        "error: s.PNG.gif: a figure is written as .svg, .png or .pdf: the extension names the format"
    );
    assert!(!tmp.path().join("s.csv").exists(), "no output started");
}
