//! Plots of joint time series (the seed paper's proposed "time against position, velocity and
//! acceleration" figures), as SVG or PNG.
//!
//! The figure is a grid: one row per joint, one column per quantity (position, velocity,
//! acceleration or torque…), each panel the joint's curve against time with its limits drawn as
//! dashed red lines. Curves with more points than a panel can show are thinned to every n-th
//! sample (the last one is always kept). Text is the crate's embedded font (see [`super`]).
//!
//! Nothing here is specific to trajectories: [`Figure`] takes any columns of joint vectors, so
//! the simulator's plots use it too.

use plotters::coord::Shift;
use plotters::prelude::*;

use super::{FONT, ImageFormat, PlotError, encode_png, ensure_font};
use crate::model::{JointVector, N_JOINTS};

/// Most points drawn per curve.
pub const MAX_POINTS_PER_CURVE: usize = 1500;

/// One quantity of every joint over time: a column of the figure.
#[derive(Clone, Debug)]
pub struct Column<'a> {
    /// What it is, for the panel captions (`"position"`).
    pub name: &'a str,
    /// Its unit, for the axis (`"rad"`).
    pub unit: &'a str,
    /// One joint vector per time.
    pub values: &'a [JointVector],
    /// Per joint, the `(lower, upper)` limits to draw (either may be absent).
    pub limits: [(Option<f64>, Option<f64>); N_JOINTS],
}

/// A figure: columns of joint time series sharing one time axis.
#[derive(Clone, Debug)]
pub struct Figure<'a> {
    /// The title above the grid.
    pub title: String,
    /// Joint names for the rows.
    pub joint_names: [&'a str; N_JOINTS],
    /// Times \[s\], one per value of each column.
    pub times: &'a [f64],
    /// The columns.
    pub columns: Vec<Column<'a>>,
}

const PANEL_W: u32 = 380;
const PANEL_H: u32 = 150;
const TITLE_H: u32 = 36;

impl Figure<'_> {
    /// The image size in pixels.
    pub fn size(&self) -> (u32, u32) {
        (PANEL_W * self.columns.len().max(1) as u32, TITLE_H + PANEL_H * N_JOINTS as u32)
    }

    /// The figure as an image of `format`.
    pub fn render(&self, format: ImageFormat) -> Result<Vec<u8>, PlotError> {
        ensure_font()?;
        let (w, h) = self.size();
        match format {
            ImageFormat::Svg => {
                let mut s = String::new();
                {
                    let root = SVGBackend::with_string(&mut s, (w, h)).into_drawing_area();
                    self.draw(&root)?;
                    root.present().map_err(err)?;
                }
                Ok(s.into_bytes())
            }
            ImageFormat::Png => {
                let mut buf = vec![0u8; (w as usize) * (h as usize) * 3];
                {
                    let root = BitMapBackend::with_buffer(&mut buf, (w, h)).into_drawing_area();
                    self.draw(&root)?;
                    root.present().map_err(err)?;
                }
                encode_png(&buf, w, h, png::ColorType::Rgb)
            }
        }
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), PlotError>
    where
        DB::ErrorType: 'static,
    {
        root.fill(&WHITE).map_err(err)?;
        let body = root.titled(&self.title, (FONT, 20)).map_err(err)?;
        let ncols = self.columns.len().max(1);
        let panels = body.split_evenly((N_JOINTS, ncols));
        let n = self.times.len();
        let stride = n.div_ceil(MAX_POINTS_PER_CURVE).max(1);
        let t0 = self.times.first().copied().unwrap_or(0.0);
        let mut t1 = self.times.last().copied().unwrap_or(1.0);
        if t1.is_nan() || t1 <= t0 {
            t1 = t0 + 1.0;
        }
        for (idx, area) in panels.iter().enumerate() {
            let (j, c) = (idx / ncols, idx % ncols);
            let Some(col) = self.columns.get(c) else { continue };
            let pick = |i: usize| i % stride == 0 || i + 1 == n;
            let points: Vec<(f64, f64)> = self
                .times
                .iter()
                .zip(col.values)
                .enumerate()
                .filter(|(i, _)| pick(*i))
                .map(|(_, (t, v))| (*t, v[j]))
                .collect();
            let (lo, hi) = col.limits[j];
            let (ymin, ymax) = y_range(points.iter().map(|p| p.1).chain(lo).chain(hi));
            let mut chart = ChartBuilder::on(area)
                .margin(6)
                .caption(format!("{} {}", self.joint_names[j], col.name), (FONT, 13))
                .x_label_area_size(if j + 1 == N_JOINTS { 34 } else { 22 })
                .y_label_area_size(52)
                .build_cartesian_2d(t0..t1, ymin..ymax)
                .map_err(err)?;
            chart
                .configure_mesh()
                .x_labels(6)
                .y_labels(5)
                .x_desc(if j + 1 == N_JOINTS { "t [s]" } else { "" })
                .y_desc(col.unit)
                .label_style((FONT, 10))
                .axis_desc_style((FONT, 11))
                .light_line_style(RGBColor(235, 235, 235))
                .draw()
                .map_err(err)?;
            for limit in [lo, hi].into_iter().flatten() {
                chart
                    .draw_series(DashedLineSeries::new(
                        [(t0, limit), (t1, limit)],
                        6,
                        4,
                        ShapeStyle::from(&RED).stroke_width(1),
                    ))
                    .map_err(err)?;
            }
            chart
                .draw_series(LineSeries::new(points, ShapeStyle::from(&BLUE).stroke_width(2)))
                .map_err(err)?;
        }
        Ok(())
    }
}

fn err<E: std::fmt::Debug>(e: E) -> PlotError {
    PlotError::Draw(format!("{e:?}"))
}

/// A padded range covering every finite value (a unit range around a constant).
fn y_range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values.filter(|v| v.is_finite()) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !(lo.is_finite() && hi.is_finite()) {
        return (-1.0, 1.0);
    }
    let span = hi - lo;
    let pad = if span > 1e-12 { 0.06 * span } else { 0.5 * lo.abs().max(1e-3) };
    (lo - pad, hi + pad)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn figure<'a>(times: &'a [f64], values: &'a [JointVector]) -> Figure<'a> {
        Figure {
            title: "test".into(),
            joint_names: ["s0", "s1", "e0", "e1", "w0", "w1", "w2"],
            times,
            columns: vec![
                Column { name: "position", unit: "rad", values, limits: [(Some(-1.0), Some(1.0)); N_JOINTS] },
                Column { name: "velocity", unit: "rad/s", values, limits: [(None, None); N_JOINTS] },
            ],
        }
    }

    #[test]
    fn svg_and_png_are_drawn() {
        let times: Vec<f64> = (0..5000).map(|i| i as f64 * 1e-3).collect();
        let values: Vec<JointVector> = times.iter().map(|t| [t.sin(); N_JOINTS]).collect();
        let f = figure(&times, &values);
        let svg = String::from_utf8(f.render(ImageFormat::Svg).unwrap()).unwrap();
        assert!(svg.starts_with("<svg") && svg.contains("e1 velocity"));
        let png = f.render(ImageFormat::Png).unwrap();
        assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
    }

    #[test]
    fn degenerate_series_still_draw() {
        let times = [0.0];
        let values = [[f64::NAN; N_JOINTS]];
        assert!(figure(&times, &values).render(ImageFormat::Png).is_ok());
        assert!(figure(&[], &[]).render(ImageFormat::Svg).is_ok());
    }
}
