//! The residual figure of a calibration: each measurement's position error before (the nominal
//! arm) and after (the calibrated arm), on a logarithmic scale in millimetres; outliers ringed,
//! held-out measurements drawn hollow.

use plotters::coord::Shift;
use plotters::prelude::*;

use super::{FONT, ImageFormat, PlotError, encode_png, ensure_font};

/// Figure width \[px\].
const W: u32 = 900;
/// Figure height \[px\].
const H: u32 = 420;

fn err<E: std::fmt::Debug>(e: E) -> PlotError {
    PlotError::Draw(format!("{e:?}"))
}

/// One measurement's errors \[m\] and flags.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ResidualPoint {
    /// Position error with the nominal arm \[m\].
    pub before: f64,
    /// Position error with the calibrated arm \[m\].
    pub after: f64,
    /// Kept out of the fit.
    pub held_out: bool,
    /// Flagged as an outlier.
    pub outlier: bool,
}

/// The figure of `points` (in measurement order) titled `title`.
pub fn residuals(points: &[ResidualPoint], title: &str, format: ImageFormat) -> Result<Vec<u8>, PlotError> {
    ensure_font()?;
    match format {
        ImageFormat::Svg => {
            let mut s = String::new();
            {
                let root = SVGBackend::with_string(&mut s, (W, H)).into_drawing_area();
                draw(&root, points, title)?;
                root.present().map_err(err)?;
            }
            Ok(s.into_bytes())
        }
        ImageFormat::Png => {
            let mut buf = vec![0u8; (W as usize) * (H as usize) * 3];
            {
                let root = BitMapBackend::with_buffer(&mut buf, (W, H)).into_drawing_area();
                draw(&root, points, title)?;
                root.present().map_err(err)?;
            }
            encode_png(&buf, W, H, png::ColorType::Rgb)
        }
    }
}

fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    points: &[ResidualPoint],
    title: &str,
) -> Result<(), PlotError>
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE).map_err(err)?;
    let mm = |v: f64| (v * 1e3).max(1e-4);
    let all = points.iter().flat_map(|p| [mm(p.before), mm(p.after)]);
    let (lo, hi) = all.fold((f64::INFINITY, 0.0f64), |(a, b), v| (a.min(v), b.max(v)));
    // Headroom above the points for the legend.
    let (lo, hi) = if lo.is_finite() { (lo / 2.0, hi * 12.0) } else { (1e-3, 10.0) };
    let n = points.len().max(1) as f64;
    let mut chart = ChartBuilder::on(root)
        .margin(12)
        .caption(title, (FONT, 20))
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(-0.5..n - 0.5, (lo..hi).log_scale())
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc("measurement")
        .x_label_formatter(&|x| format!("{x:.0}"))
        .y_desc("position error [mm]")
        .label_style((FONT, 14))
        .axis_desc_style((FONT, 15))
        .disable_x_mesh()
        .draw()
        .map_err(err)?;
    let grey = RGBColor(150, 150, 150);
    let blue = RGBColor(31, 119, 180);
    let red = RGBColor(214, 39, 40);
    let at = |i: usize, v: f64| (i as f64, mm(v));
    chart
        .draw_series(points.iter().enumerate().map(|(i, p)| Circle::new(at(i, p.before), 3, grey.filled())))
        .map_err(err)?
        .label("nominal arm")
        .legend(move |(x, y)| Circle::new((x, y), 4, grey.filled()));
    chart
        .draw_series(
            points
                .iter()
                .enumerate()
                .filter(|(_, p)| !p.held_out)
                .map(|(i, p)| Circle::new(at(i, p.after), 3, blue.filled())),
        )
        .map_err(err)?
        .label("calibrated arm")
        .legend(move |(x, y)| Circle::new((x, y), 4, blue.filled()));
    if points.iter().any(|p| p.held_out) {
        chart
            .draw_series(
                points
                    .iter()
                    .enumerate()
                    .filter(|(_, p)| p.held_out)
                    .map(|(i, p)| Circle::new(at(i, p.after), 4, blue.stroke_width(2))),
            )
            .map_err(err)?
            .label("calibrated, held out")
            .legend(move |(x, y)| Circle::new((x, y), 4, blue.stroke_width(2)));
    }
    if points.iter().any(|p| p.outlier) {
        chart
            .draw_series(
                points
                    .iter()
                    .enumerate()
                    .filter(|(_, p)| p.outlier)
                    .map(|(i, p)| Circle::new(at(i, p.after), 8, red.stroke_width(2))),
            )
            .map_err(err)?
            .label("outlier")
            .legend(move |(x, y)| Circle::new((x, y), 6, red.stroke_width(2)));
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font((FONT, 14))
        .draw()
        .map_err(err)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_figure_draws_as_svg_and_png() {
        let points: Vec<ResidualPoint> = (0..40)
            .map(|i| ResidualPoint {
                before: 1e-3 + i as f64 * 1e-4,
                after: 5e-5,
                held_out: i % 5 == 0,
                outlier: i == 7,
            })
            .collect();
        let svg = String::from_utf8(residuals(&points, "residuals", ImageFormat::Svg).unwrap()).unwrap();
        roxmltree::Document::parse(&svg).expect("well-formed SVG");
        assert!(svg.contains("calibrated arm") && svg.contains("outlier"));
        let png = residuals(&points, "residuals", ImageFormat::Png).unwrap();
        assert_eq!(&png[1..4], b"PNG");
    }
}
