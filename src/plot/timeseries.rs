//! Plots of joint time series (the seed paper's proposed "time against position, velocity and
//! acceleration" figures), as SVG or PNG.
//!
//! The figure is a grid: one row per joint, one column per quantity (position, velocity,
//! acceleration or torque…), each panel the joint's curve against time. Each vertical axis is
//! scaled to the motion it shows, so a small motion is not flattened by the joint's whole range:
//! a limit near the motion is brought into view and drawn as a dashed red line, a limit far from
//! it is named in the panel ("limits ±1.7 off scale"). Curves with more points than a panel can
//! show are thinned to every n-th sample (the last one is always kept). Text is the crate's
//! embedded font (see [`super`]).
//!
//! Nothing here is specific to trajectories: [`Figure`] takes any columns of joint vectors, so
//! the simulator's plots use it too.

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::{FONT, ImageFormat, PlotError, encode_png, ensure_font};
use crate::model::{JointVector, N_JOINTS};

/// The colour of caps (limits chosen by the request or the server, not the robot's).
const CAP_COLOUR: RGBColor = RGBColor(225, 120, 0);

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
    /// Whether these limits are caps chosen by the request or the server's defaults (such as the
    /// planner's 4 rad/s² acceleration cap) rather than the robot's own (URDF) limits. URDF
    /// limits are dashed red lines; caps are dotted orange lines, and the panels say "cap".
    pub cap: bool,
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

const PANEL_W: u32 = 400;
const PANEL_H: u32 = 165;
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
            let axis = axis_range(points.iter().map(|p| p.1), lo, hi);
            let (ymin, ymax) = (axis.min, axis.max);
            let mut chart = ChartBuilder::on(area)
                .margin(6)
                .caption(
                    match (col.cap, [lo, hi]) {
                        (true, [Some(a), Some(b)]) if (a + b).abs() <= 1e-12 * a.abs() => {
                            format!(
                                "{} {} (cap ±{} {})",
                                self.joint_names[j],
                                col.name,
                                limit_label(b.abs()),
                                col.unit
                            )
                        }
                        _ => format!("{} {}", self.joint_names[j], col.name),
                    },
                    (FONT, 15),
                )
                .x_label_area_size(if j + 1 == N_JOINTS { 38 } else { 24 })
                .y_label_area_size(60)
                .build_cartesian_2d(t0..t1, ymin..ymax)
                .map_err(err)?;
            chart
                .configure_mesh()
                .x_labels(6)
                .y_labels(5)
                .x_desc(if j + 1 == N_JOINTS { "t [s]" } else { "" })
                .y_desc(col.unit)
                .label_style((FONT, 12))
                .axis_desc_style((FONT, 12))
                .y_label_formatter(&|y| axis_tick(*y, ymax - ymin))
                .light_line_style(RGBColor(235, 235, 235))
                .draw()
                .map_err(err)?;
            if !axis.off_scale.is_empty() {
                let word = if col.cap { "cap" } else { "limit" };
                let text = match axis.off_scale.as_slice() {
                    [a, b] if (a + b).abs() <= 1e-12 * a.abs() => {
                        format!("{word}s ±{} off scale", limit_label(b.abs()))
                    }
                    [a, b] => format!("{word}s {}, {} off scale", limit_label(*a), limit_label(*b)),
                    [a, ..] => format!("{word} {} off scale", limit_label(*a)),
                    [] => String::new(),
                };
                let style = TextStyle::from((FONT, 11).into_font())
                    .color(if col.cap { &CAP_COLOUR } else { &RGBColor(190, 0, 0) })
                    .pos(Pos::new(HPos::Right, VPos::Top));
                chart.draw_series(std::iter::once(Text::new(text, (t1, ymax), style))).map_err(err)?;
            }
            chart
                .draw_series(LineSeries::new(points, ShapeStyle::from(&BLUE).stroke_width(2)))
                .map_err(err)?;
            // Limits over the curve, so that a joint held on its limit (a clamped torque) shows it.
            let (dash, gap, colour) = if col.cap { (2, 4, CAP_COLOUR) } else { (6, 4, RED) };
            for limit in &axis.shown {
                chart
                    .draw_series(DashedLineSeries::new(
                        [(t0, *limit), (t1, *limit)],
                        dash,
                        gap,
                        ShapeStyle::from(&colour).stroke_width(if col.cap { 2 } else { 1 }),
                    ))
                    .map_err(err)?;
            }
        }
        Ok(())
    }
}

fn err<E: std::fmt::Debug>(e: E) -> PlotError {
    PlotError::Draw(format!("{e:?}"))
}

/// A panel's vertical axis: its range, and which limits are drawn in it and which are off it.
#[derive(Clone, Debug, PartialEq)]
struct AxisRange {
    min: f64,
    max: f64,
    /// Limits drawn as lines.
    shown: Vec<f64>,
    /// Limits far outside the motion, named in the panel instead.
    off_scale: Vec<f64>,
}

/// The vertical axis of one panel: scaled to the motion (every finite value, padded 6 %), so a
/// small motion fills the panel. A limit within half the motion's span of it is brought into view
/// and drawn; a limit farther away is named in the panel ("limit 2.5 off scale") instead of
/// flattening the curve. A motion smaller than 2 % of the limits' span (or a constant) is shown
/// on that 2 % (at least 1e-3), centred on it.
fn axis_range(values: impl Iterator<Item = f64>, lower: Option<f64>, upper: Option<f64>) -> AxisRange {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values.filter(|v| v.is_finite()) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    let limits: Vec<f64> = [lower, upper].into_iter().flatten().filter(|l| l.is_finite()).collect();
    if !(lo.is_finite() && hi.is_finite()) {
        // Nothing to plot: show the limits, if any, else a unit range.
        let (a, b) = match limits.as_slice() {
            [a, b] if b > a => (*a, *b),
            _ => (-1.0, 1.0),
        };
        let pad = 0.06 * (b - a);
        return AxisRange { min: a - pad, max: b + pad, shown: limits, off_scale: Vec::new() };
    }
    let limit_span = match limits.as_slice() {
        [a, b] => (b - a).abs(),
        _ => 0.0,
    };
    let min_span = (0.02 * limit_span).max(1e-3).max(1e-9 * lo.abs().max(hi.abs()));
    if hi - lo < min_span {
        let mid = 0.5 * (lo + hi);
        (lo, hi) = (mid - 0.5 * min_span, mid + 0.5 * min_span);
    }
    let reach = 0.5 * (hi - lo);
    let (mut shown, mut off_scale) = (Vec::new(), Vec::new());
    for l in limits {
        if l >= lo - reach && l <= hi + reach {
            shown.push(l);
        } else {
            off_scale.push(l);
        }
    }
    for &l in &shown {
        lo = lo.min(l);
        hi = hi.max(l);
    }
    let pad = 0.06 * (hi - lo);
    AxisRange { min: lo - pad, max: hi + pad, shown, off_scale }
}

/// A tick label with the decimals an axis of `span` needs (its ticks are at least a tenth of the
/// span apart), never `-0`.
fn axis_tick(v: f64, span: f64) -> String {
    let decimals =
        if span > 0.0 && span.is_finite() { (-(span / 10.0).log10()).ceil().clamp(0.0, 9.0) } else { 2.0 };
    let s = format!("{v:.*}", decimals as usize);
    if s.trim_start_matches('-').chars().all(|c| c == '0' || c == '.') {
        s.trim_start_matches('-').to_string()
    } else {
        s
    }
}

/// A limit's value to three significant digits, without trailing zeros (`-0.05`, `2.62`, `50`).
fn limit_label(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    let decimals = (2.0 - v.abs().log10().floor()).clamp(0.0, 9.0) as usize;
    let s = format!("{v:.decimals$}");
    if s.contains('.') { s.trim_end_matches('0').trim_end_matches('.').to_string() } else { s }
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
                Column {
                    name: "position",
                    unit: "rad",
                    values,
                    limits: [(Some(-1.0), Some(1.0)); N_JOINTS],
                    cap: false,
                },
                Column {
                    name: "velocity",
                    unit: "rad/s",
                    values,
                    limits: [(None, None); N_JOINTS],
                    cap: false,
                },
                Column {
                    name: "acceleration",
                    unit: "rad/s²",
                    values,
                    limits: [(Some(-0.06), Some(0.06)); N_JOINTS],
                    cap: true,
                },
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

    #[test]
    fn axes_are_scaled_to_the_motion_and_far_limits_are_named() {
        // 0.1 rad of motion inside ±1.7 rad limits fills the panel; the limits are named.
        let a = axis_range([0.2, 0.25, 0.3].into_iter(), Some(-1.7), Some(1.7));
        assert!(a.max - a.min < 0.15 && a.min < 0.2 && a.max > 0.3, "{a:?}");
        assert_eq!(a.off_scale, vec![-1.7, 1.7]);
        assert!(a.shown.is_empty());
        // A motion that comes near a limit shows it.
        let a = axis_range([1.0, 1.5].into_iter(), Some(-1.7), Some(1.7));
        assert_eq!(a.shown, vec![1.7]);
        assert_eq!(a.off_scale, vec![-1.7]);
        assert!(a.max > 1.7 && a.min < 1.0);
        // A joint that does not move gets 2 % of its range, not a magnified noise.
        let a = axis_range([0.5, 0.5].into_iter(), Some(-1.0), Some(1.0));
        assert!((a.max - a.min - 0.04 * 1.06).abs() < 1e-3 * 0.04 + 0.04 * 0.12, "{a:?}");
        // Nothing finite: the limits.
        let a = axis_range([f64::NAN].into_iter(), Some(-1.0), Some(1.0));
        assert_eq!(a.shown, vec![-1.0, 1.0]);
        assert_eq!(axis_tick(-0.0001, 0.5), "0.00");
        assert_eq!(axis_tick(1.05, 0.21), "1.05");
        assert_eq!(axis_tick(4.0, 8.8), "4.0");
        assert_eq!(limit_label(1.70167993878), "1.7");
        assert_eq!(limit_label(-0.05), "-0.05");
        assert_eq!(limit_label(2.618), "2.62");
        assert_eq!(limit_label(50.0), "50");
    }

    #[test]
    fn a_small_motion_names_its_off_scale_limits_in_the_svg() {
        let times: Vec<f64> = (0..100).map(|i| i as f64 * 0.01).collect();
        let values: Vec<JointVector> = times.iter().map(|t| [0.05 * t; N_JOINTS]).collect();
        let svg = String::from_utf8(figure(&times, &values).render(ImageFormat::Svg).unwrap()).unwrap();
        assert!(svg.contains("limits ±1 off scale"), "no off-scale note");
        // The acceleration column's limits are a cap: named so, in the cap's colour, dotted.
        assert!(svg.contains("e1 acceleration (cap ±0.06 rad/s²)"), "no cap caption");
        assert!(svg.contains("#E17800"), "the cap is not drawn in its own colour");
    }
}
