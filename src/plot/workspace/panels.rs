//! One row of the workspace figure: three panels (top, front, side view) at the figure's common
//! scale, each with its density map, axes and the base and shoulder markers.

use plotters::coord::Shift;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::{Crop, Heat, WorkspaceFigure, density_runs, draw_error, placeholder_colour, shade};
use crate::kinematics::workspace::Projection;
use crate::plot::{FONT, PlotError};

const AXIS_NAMES: [&str; 3] = ["x", "y", "z"];
const PANEL_NAMES: [&str; 3] = ["top view", "front view", "side view"];

/// The geometry every row shares: sizes in pixels, the axes' extents \[m\] and the scale
/// \[px/m\].
#[derive(Clone, Copy)]
pub(super) struct Layout {
    pub(super) margin: u32,
    pub(super) y_label: u32,
    pub(super) x_label: u32,
    pub(super) caption: u32,
    pub(super) heading: u32,
    pub(super) font: f64,
    pub(super) lo: [f64; 3],
    pub(super) hi: [f64; 3],
    pub(super) scale: f64,
}

/// Draws one row of three panels into `area`; `first` is the index of its first panel (for the
/// SVG placeholders). Returns each panel's crop.
#[allow(clippy::too_many_arguments)]
pub(super) fn draw_row<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    area: &DrawingArea<DB, Shift>,
    fig: &WorkspaceFigure,
    projections: &[Projection; 3],
    first: usize,
    max: u32,
    heat: Heat,
    l: &Layout,
) -> Result<[Option<Crop>; 3], PlotError> {
    let (font, scale, lo, hi) = (l.font, l.scale, l.lo, l.hi);
    let (margin, y_label, x_label, caption) = (l.margin, l.y_label, l.x_label, l.caption);
    let span = |a: usize| hi[a] - lo[a];
    let centred =
        |size: f64| TextStyle::from((FONT, size).into_font()).pos(Pos::new(HPos::Center, VPos::Center));
    let mut crops = [None; 3];
    // Every panel keeps the common scale in both directions; the row is centred.
    let panel_w = |p: &Projection| (span(p.axes[0]) * scale).round() as u32 + y_label + 2 * margin;
    let row_w: u32 = projections.iter().map(panel_w).sum();
    let (area_w, _) = area.dim_in_pixel();
    let (_, mut area) = area.split_horizontally(area_w.saturating_sub(row_w) / 2);
    for (i, p) in projections.iter().enumerate() {
        let [u, v] = p.axes;
        let (panel, next) = area.split_horizontally(panel_w(p));
        area = next;
        let (cap_area, plot_area) = panel.split_vertically(caption);
        let (cw, _) = cap_area.dim_in_pixel();
        cap_area
            .draw_text(
                &format!("{} ({}–{})", PANEL_NAMES[i], AXIS_NAMES[u], AXIS_NAMES[v]),
                &centred(font * 1.05),
                (
                    (y_label + margin) as i32 + (cw.saturating_sub(y_label + margin) as i32) / 2,
                    caption as i32 / 2,
                ),
            )
            .map_err(draw_error)?;
        // Widen the vertical range to the panel's height, keeping the common scale.
        let (_, ph) = plot_area.dim_in_pixel();
        let v_room = f64::from(ph.saturating_sub(x_label + 2 * margin).max(1)) / scale;
        let v_mid = 0.5 * (lo[v] + hi[v]);
        let (v0, v1) = (v_mid - 0.5 * v_room.max(span(v)), v_mid + 0.5 * v_room.max(span(v)));
        let mut chart = ChartBuilder::on(&plot_area)
            .margin(margin)
            .x_label_area_size(x_label)
            .y_label_area_size(y_label)
            .build_cartesian_2d(lo[u]..hi[u], v0..v1)
            .map_err(draw_error)?;
        let crop = Crop::new(p, (lo[u], hi[u]), (v0, v1));
        crops[i] = crop;
        if let Some(crop) = crop {
            match heat {
                Heat::Cells => {
                    chart
                        .draw_series(density_runs(p, &crop, max).into_iter().map(|(u0, v0, u1, v1, l)| {
                            Rectangle::new([(u0, v0), (u1, v1)], shade(l).filled())
                        }))
                        .map(|_| ())
                }
                Heat::Placeholder => {
                    let (a, b) = crop.extent(p);
                    chart
                        .draw_series(std::iter::once(Rectangle::new(
                            [a, b],
                            placeholder_colour(first + i).filled(),
                        )))
                        .map(|_| ())
                }
            }
            .map_err(draw_error)?;
        }
        let label_font = (FONT, font * 1.0).into_font();
        chart
            .configure_mesh()
            .light_line_style(TRANSPARENT)
            .bold_line_style(RGBAColor(120, 120, 120, 0.25))
            .x_desc(format!("{} [m]", AXIS_NAMES[u]))
            .y_desc(format!("{} [m]", AXIS_NAMES[v]))
            .axis_desc_style((FONT, font * 1.05))
            .label_style(label_font)
            .set_all_tick_mark_size((font * 0.4).max(3.0) as u32)
            .x_labels(((span(u) * scale) / (font * 4.0)).clamp(2.0, 12.0) as usize)
            .y_labels(((v1 - v0) * scale / (font * 2.5)).clamp(2.0, 12.0) as usize)
            .x_label_formatter(&|x| tick(*x))
            .y_label_formatter(&|y| tick(*y))
            .draw()
            .map_err(draw_error)?;
        draw_markers(root, &mut chart, fig, (u, v), font)?;
    }
    Ok(crops)
}

/// A tick label in metres with one decimal, never `-0.0`.
pub(super) fn tick(v: f64) -> String {
    let s = format!("{v:.1}");
    if s == "-0.0" { "0.0".into() } else { s }
}

/// Marks the base (×, labelled below left) and the shoulder (○, labelled to the right) in a
/// panel of axes `(u, v)`.
fn draw_markers<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    chart: &mut ChartContext<'_, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>,
    fig: &WorkspaceFigure,
    (u, v): (usize, usize),
    font: f64,
) -> Result<(), PlotError> {
    let ws = fig.workspace;
    let marker_font = (FONT, font * 0.9).into_font();
    let r = (font * 0.5) as i32;
    // The base's label goes below left of its cross, the shoulder's to the right of its circle.
    let markers = [
        ((fig.p_frame_base[u], fig.p_frame_base[v]), "base", BLACK, true),
        ((ws.p_frame_shoulder[u], ws.p_frame_shoulder[v]), "shoulder", RGBColor(200, 0, 0), false),
    ];
    for (k, (at, name, colour, left)) in markers.into_iter().enumerate() {
        let (tw, th) =
            root.estimate_text_size(name, &TextStyle::from(marker_font.clone())).map_err(draw_error)?;
        let (dx, dy) = if left { (-(tw as i32) - r - 3, r / 2) } else { (r + 3, -(th as i32) / 2) };
        let label = Rectangle::new(
            [(dx - 2, dy - 1), (dx + tw as i32 + 2, dy + th as i32 + 1)],
            RGBAColor(255, 255, 255, 0.8).filled(),
        );
        let text = Text::new(name, (dx, dy), marker_font.color(&colour));
        let style = colour.stroke_width(((font / 8.0).round() as u32).max(2));
        if k == 0 {
            chart.draw_series(std::iter::once(
                EmptyElement::at(at) + Cross::new((0, 0), r, style) + label + text,
            ))
        } else {
            chart.draw_series(std::iter::once(
                EmptyElement::at(at) + Circle::new((0, 0), r, style) + label + text,
            ))
        }
        .map_err(draw_error)?;
    }
    Ok(())
}
