//! Pictures drawn with plotters, offline and in pure Rust: SVG text, and PNG from an RGB buffer
//! rasterised by plotters' bitmap backend with ab_glyph text and encoded by the `png` crate.
//!
//! Text uses DejaVu Sans compiled into the binary (`DejaVuSans.ttf`, Bitstream Vera licence, see
//! `DejaVuSans.LICENSE`), registered as the `sans-serif` family.
//!
//! - [`workspace`]: the reachable-workspace figure (three density projections).
//! - [`calibration`]: a calibration's residuals per measurement, before and after.
//! - [`timeseries`]: joint time series in a joints × quantities grid with limits (trajectories,
//!   simulations).

pub mod calibration;
pub mod timeseries;
pub mod workspace;

use std::sync::OnceLock;

/// The embedded DejaVu Sans font.
static DEJAVU_SANS: &[u8] = include_bytes!("DejaVuSans.ttf");

/// The font family every figure uses.
pub(crate) const FONT: &str = "sans-serif";

/// An image format a figure can be drawn in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ImageFormat {
    /// Scalable vector graphics (`image/svg+xml`).
    Svg,
    /// Portable network graphics, 8-bit RGB (`image/png`).
    Png,
}

impl ImageFormat {
    /// The media type of the format.
    pub fn media_type(self) -> &'static str {
        match self {
            ImageFormat::Svg => "image/svg+xml",
            ImageFormat::Png => "image/png",
        }
    }
}

/// Why a picture could not be drawn.
#[derive(Debug, thiserror::Error)]
pub enum PlotError {
    /// The drawing backend failed.
    #[error("drawing failed: {0}")]
    Draw(String),
    /// The PNG encoder failed.
    #[error("PNG encoding failed: {0}")]
    Encode(String),
    /// The requested size is outside what a figure supports.
    #[error("image size {0}×{1} px is outside the supported range")]
    Size(u32, u32),
}

/// Registers the embedded font once; later calls are free.
pub(crate) fn ensure_font() -> Result<(), PlotError> {
    static REGISTERED: OnceLock<bool> = OnceLock::new();
    let ok = *REGISTERED.get_or_init(|| {
        plotters::style::register_font(FONT, plotters::style::FontStyle::Normal, DEJAVU_SANS).is_ok()
    });
    if ok { Ok(()) } else { Err(PlotError::Draw("the embedded font could not be loaded".into())) }
}

/// Encodes an 8-bit buffer of `width × height` pixels (RGB or RGBA) as PNG.
pub(crate) fn encode_png(
    pixels: &[u8],
    width: u32,
    height: u32,
    colour: png::ColorType,
) -> Result<Vec<u8>, PlotError> {
    let mut out = Vec::new();
    {
        let mut encoder = png::Encoder::new(&mut out, width, height);
        encoder.set_color(colour);
        encoder.set_depth(png::BitDepth::Eight);
        encoder.set_compression(png::Compression::Fast);
        let mut writer = encoder.write_header().map_err(|e| PlotError::Encode(e.to_string()))?;
        writer.write_image_data(pixels).map_err(|e| PlotError::Encode(e.to_string()))?;
        writer.finish().map_err(|e| PlotError::Encode(e.to_string()))?;
    }
    Ok(out)
}
