//! Figure files in the format their extension names: SVG as drawn, PNG and PDF
//! converted from that SVG.
//!
//! ```text
//! .svg   the SVG document as plotters draws it, byte for byte
//! .png   rendered by resvg at 300 dpi of the figure's size, the SVG's px taken as
//!        CSS px (96 per inch): 300/96 = 3.125 pixels per px, so an 860 x 660 figure
//!        (8.96 x 6.88 in) is 2688 x 2063 pixels; the file's pHYs says 300 dpi
//! .pdf   svg2pdf, vector, one page of the same size (1 px = 0.75 pt: 645 x 495 pt),
//!        the text as text in the font's subset, embedded
//! ```
//! The figures name the generic family `sans-serif`; PNG and PDF take it from
//! the system's fonts (fontconfig, read by fontdb; nothing is downloaded), the
//! first of [`SANS_SERIF`] installed. Without any of them a PNG or PDF is
//! refused before any work: the text is half of a figure, a fallback face is a
//! guess, and an embedded face would add some 700 kB to every binary for
//! machines that can still write the SVG, which needs no font at all.

use crate::error::{Error, Result};
use resvg::tiny_skia;
use resvg::usvg;
use std::path::Path;
use std::sync::{Arc, OnceLock};

/// The file formats of a figure.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FigureFormat {
    /// the drawn SVG
    Svg,
    /// a raster image at [`PNG_DPI`]
    Png,
    /// a vector PDF page
    Pdf,
}

/// Resolution of a PNG figure [dots per inch of the figure's size].
pub const PNG_DPI: f32 = 300.0;

/// CSS pixels per inch: the physical size of the SVG's px.
const CSS_PX_PER_INCH: f32 = 96.0;

/// Faces taken for `sans-serif`, in order of preference: DejaVu Sans (on these
/// machines, in Debian's fonts-dejavu-core), then the usual sans faces of other systems.
pub const SANS_SERIF: [&str; 6] = [
    "DejaVu Sans",
    "Liberation Sans",
    "Noto Sans",
    "Arial",
    "Helvetica",
    "FreeSans",
];

impl FigureFormat {
    /// The extension of a file in this format.
    pub fn extension(self) -> &'static str {
        match self {
            FigureFormat::Svg => "svg",
            FigureFormat::Png => "png",
            FigureFormat::Pdf => "pdf",
        }
    }

    /// The format `path`'s extension names (case ignored); anything but .svg,
    /// .png or .pdf is refused.
    pub fn of(path: &Path) -> Result<FigureFormat> {
        let ext = path
            .extension()
            .map(|e| e.to_string_lossy().to_ascii_lowercase());
        match ext.as_deref() {
            Some("svg") => Ok(FigureFormat::Svg),
            Some("png") => Ok(FigureFormat::Png),
            Some("pdf") => Ok(FigureFormat::Pdf),
            _ => Err(Error::OutputPath {
                path: path.to_path_buf(),
                reason: "a figure is written as .svg, .png or .pdf: the extension names the format"
                    .into(),
            }),
        }
    }

    /// The format of `path`, checked before any work: for PNG and PDF, that a
    /// sans-serif font is installed.
    pub fn check(path: &Path) -> Result<FigureFormat> {
        let format = FigureFormat::of(path)?;
        if format != FigureFormat::Svg {
            fonts().map_err(|e| match e {
                Error::Render { message } => Error::OutputPath {
                    path: path.to_path_buf(),
                    reason: message,
                },
                other => other,
            })?;
        }
        Ok(format)
    }
}

/// The system's fonts with `sans-serif` set to the first of [`SANS_SERIF`]
/// found, loaded once; an error when none is installed.
fn fonts() -> Result<Arc<usvg::fontdb::Database>> {
    static FONTS: OnceLock<Option<Arc<usvg::fontdb::Database>>> = OnceLock::new();
    FONTS
        .get_or_init(|| {
            let mut db = usvg::fontdb::Database::new();
            db.load_system_fonts();
            with_sans_serif(db).map(Arc::new)
        })
        .clone()
        .ok_or_else(|| Error::Render {
            message: format!(
                "no sans-serif font for a PNG or PDF figure (none of {} is installed; Debian: apt-get install fonts-dejavu-core); an .svg figure needs none",
                SANS_SERIF.join(", ")
            ),
        })
}

/// `db` with `sans-serif` set to the first of [`SANS_SERIF`] it holds; None
/// when it holds none of them.
fn with_sans_serif(mut db: usvg::fontdb::Database) -> Option<usvg::fontdb::Database> {
    let installed = |name: &str| {
        db.faces()
            .any(|f| f.families.iter().any(|(family, _)| family == name))
    };
    let name = SANS_SERIF.into_iter().find(|n| installed(n))?;
    db.set_sans_serif_family(name);
    Some(db)
}

/// The bytes of the figure `svg` in `format`.
pub fn figure_bytes(format: FigureFormat, svg: &str) -> Result<Vec<u8>> {
    match format {
        FigureFormat::Svg => Ok(svg.as_bytes().to_vec()),
        FigureFormat::Png => png_bytes(&tree(svg)?),
        FigureFormat::Pdf => pdf_bytes(&tree(svg)?),
    }
}

/// The SVG parsed, its text laid out in the system's fonts.
fn tree(svg: &str) -> Result<usvg::Tree> {
    let options = usvg::Options {
        fontdb: fonts()?,
        ..usvg::Options::default()
    };
    usvg::Tree::from_str(svg, &options).map_err(|e| Error::Render {
        message: format!("the SVG does not parse: {e}"),
    })
}

/// The tree as a one-page PDF of the figure's size at 96 px per inch.
fn pdf_bytes(tree: &usvg::Tree) -> Result<Vec<u8>> {
    let page = svg2pdf::PageOptions {
        dpi: CSS_PX_PER_INCH,
    };
    svg2pdf::to_pdf(tree, svg2pdf::ConversionOptions::default(), page).map_err(|e| Error::Render {
        message: format!("PDF conversion failed: {e}"),
    })
}

/// Pixel rows of a PNG drawn at once. The figure is rendered strip by strip
/// into one pixmap this high and each strip streamed to the encoder, so that
/// the image takes width x 256 x 4 bytes (a 3500 px wide figure: 3.6 MB)
/// however high it is, instead of twice its full size (pixmap and straight
/// copy: a 3500 x 7875 px figure took 220 MB).
const STRIP_ROWS: u32 = 256;

/// The tree rendered at [`PNG_DPI`], as an 8-bit RGBA PNG whose pHYs chunk
/// states that resolution, drawn in strips of [`STRIP_ROWS`].
///
/// Each strip is the whole tree drawn shifted up by the strip's first row
/// (a whole number of pixels) and clipped to the strip. Against one
/// full-size drawing the pixels agree but for a few on anti-aliased edges
/// that tiny-skia clips differently (the impact figure, 3500 x 2863 pixels:
/// 6 pixels differ, by 16 of 255 levels).
fn png_bytes(tree: &usvg::Tree) -> Result<Vec<u8>> {
    let scale = PNG_DPI / CSS_PX_PER_INCH;
    let size = tree.size().to_int_size().scale_by(scale);
    let failed = |what: String| Error::Render { message: what };
    let size = size.ok_or_else(|| failed("the figure has no size".into()))?;
    let (width, height) = (size.width(), size.height());
    let strip = STRIP_ROWS.min(height);
    let mut pixmap = tiny_skia::Pixmap::new(width, strip)
        .ok_or_else(|| failed(format!("no {width} x {strip} image")))?;
    let mut bytes = Vec::new();
    let mut encoder = png::Encoder::new(&mut bytes, width, height);
    encoder.set_color(png::ColorType::Rgba);
    encoder.set_depth(png::BitDepth::Eight);
    let per_metre = (f64::from(PNG_DPI) / 0.0254).round() as u32;
    encoder.set_pixel_dims(Some(png::PixelDimensions {
        xppu: per_metre,
        yppu: per_metre,
        unit: png::Unit::Meter,
    }));
    let encoding = |e: png::EncodingError| failed(format!("PNG encoding failed: {e}"));
    let mut writer = encoder.write_header().map_err(encoding)?;
    let mut stream = writer.stream_writer().map_err(encoding)?;
    let mut rgba = Vec::with_capacity(4 * width as usize * strip as usize);
    for top in (0..height).step_by(strip as usize) {
        let rows = strip.min(height - top);
        pixmap.fill(tiny_skia::Color::TRANSPARENT);
        let shift =
            tiny_skia::Transform::from_scale(scale, scale).post_translate(0.0, -(top as f32));
        resvg::render(tree, shift, &mut pixmap.as_mut());
        // tiny-skia keeps premultiplied alpha; PNG stores it straight
        rgba.clear();
        rgba.extend(
            pixmap.pixels()[..(rows * width) as usize]
                .iter()
                .flat_map(|p| {
                    let c = p.demultiply();
                    [c.red(), c.green(), c.blue(), c.alpha()]
                }),
        );
        std::io::Write::write_all(&mut stream, &rgba)
            .map_err(|e| failed(format!("PNG encoding failed: {e}")))?;
    }
    stream.finish().map_err(encoding)?;
    writer.finish().map_err(encoding)?;
    Ok(bytes)
}

/// Writes the figure `svg` to `path` (atomically) in the format its extension names.
pub fn write_figure(path: &Path, svg: &str) -> Result<()> {
    let bytes = figure_bytes(FigureFormat::of(path)?, svg)?;
    super::write_atomic(path, &bytes)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_extension_names_the_format_whatever_its_case() {
        let of = |p: &str| FigureFormat::of(Path::new(p)).ok();
        assert_eq!(of("a/f.svg"), Some(FigureFormat::Svg));
        assert_eq!(of("f.PNG"), Some(FigureFormat::Png));
        assert_eq!(of("f.v2.Pdf"), Some(FigureFormat::Pdf));
        for bad in ["f", "f.svgz", "f.eps", "png", ".png.txt"] {
            assert_eq!(of(bad), None, "{bad}");
        }
    }

    #[test]
    fn sans_serif_is_the_first_preferred_face_installed_and_none_without_one() {
        assert!(with_sans_serif(usvg::fontdb::Database::new()).is_none());
        let dejavu = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
        let mut db = usvg::fontdb::Database::new();
        db.load_font_file(dejavu)
            .expect("DejaVu Sans (Debian's fonts-dejavu-core, on the project's machines)");
        let db = with_sans_serif(db).unwrap();
        let query = usvg::fontdb::Query {
            families: &[usvg::fontdb::Family::SansSerif],
            ..Default::default()
        };
        let face = db.face(db.query(&query).unwrap()).unwrap();
        assert_eq!(face.families[0].0, "DejaVu Sans");
    }

    #[test]
    fn an_svg_figure_is_the_drawn_document_byte_for_byte() {
        let svg = "<svg width=\"4\" height=\"2\" xmlns=\"http://www.w3.org/2000/svg\"/>";
        assert_eq!(
            figure_bytes(FigureFormat::Svg, svg).unwrap(),
            svg.as_bytes()
        );
    }
}
