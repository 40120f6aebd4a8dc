//! The reachable-workspace figure, after the seed paper's Figure 4: the sampled end-effector
//! positions projected onto the top (x–y), front (y–z) and side (x–z) planes of the chosen frame,
//! each bin shaded by its sample count on a log scale shared by the three panels (a numbered colour
//! bar shows it), all three panels at the same scale in metres, with the robot base origin (×)
//! and the shoulder (○) marked and keyed by the same markers.
//!
//! A workspace sampled with a filter (`collision_free`) is drawn in two rows on one scale and one
//! shading: above, the free-space workspace of every sample drawn (collision ignored); below, the
//! samples kept, so what the body and the world take away is seen between the two.

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

mod panels;

use super::{FONT, ImageFormat, PlotError, encode_png, ensure_font};
use crate::kinematics::workspace::{Projection, Workspace};
use panels::{Layout, draw_row};

/// Smallest and largest figure sizes \[px\].
pub const MIN_SIZE: (u32, u32) = (400, 200);
/// Largest figure size \[px\].
pub const MAX_SIZE: (u32, u32) = (4000, 3000);
/// Default figure size \[px\] (SVG: the layout's size).
pub const DEFAULT_SIZE: (u32, u32) = (1500, 600);
/// Default size of a PNG figure \[px\]: the SVG layout at twice the resolution (text and lines
/// scale with the height), sharp enough for print at the width of a page.
pub const DEFAULT_PNG_SIZE: (u32, u32) = (2 * DEFAULT_SIZE.0, 2 * DEFAULT_SIZE.1);
/// Default size \[px\] of a two-row figure (a filtered workspace beside its free-space one).
pub const DEFAULT_TWO_ROW_SIZE: (u32, u32) = (1500, 1050);
/// Default size \[px\] of a two-row PNG figure.
pub const DEFAULT_TWO_ROW_PNG_SIZE: (u32, u32) = (2 * DEFAULT_TWO_ROW_SIZE.0, 2 * DEFAULT_TWO_ROW_SIZE.1);

/// Shades of the density scale.
const LEVELS: usize = 48;

/// What the figure shows. Positions are in the frame named by `frame` \[m\].
#[derive(Clone, Copy, Debug)]
pub struct WorkspaceFigure<'a> {
    /// The sampled workspace; it must carry its projections. With
    /// [`Workspace::rejected_projections`] the figure has two rows (see the module docs).
    pub workspace: &'a Workspace,
    /// `"left"` or `"right"`.
    pub arm: &'a str,
    /// The frame's API name (`"base"`, `"arm_mount"`, `"shoulder"`).
    pub frame: &'a str,
    /// The robot base frame's origin in that frame \[m\].
    pub p_frame_base: [f64; 3],
}

impl WorkspaceFigure<'_> {
    /// True when the figure has two rows: the free-space workspace above the kept one.
    pub fn two_rows(&self) -> bool {
        self.workspace.rejected_projections.is_some()
    }

    /// The default size \[px\] of the figure in `format`.
    pub fn default_size(&self, format: ImageFormat) -> (u32, u32) {
        match (self.two_rows(), format) {
            (false, ImageFormat::Svg) => DEFAULT_SIZE,
            (false, ImageFormat::Png) => DEFAULT_PNG_SIZE,
            (true, ImageFormat::Svg) => DEFAULT_TWO_ROW_SIZE,
            (true, ImageFormat::Png) => DEFAULT_TWO_ROW_PNG_SIZE,
        }
    }
}

/// One row of panels: its heading (none in a one-row figure) and its three projections.
struct Row {
    heading: Option<String>,
    projections: [Projection; 3],
}

/// The rows of the figure: the kept samples alone, or the free-space workspace (kept + rejected,
/// bin by bin) above the kept one.
fn rows(ws: &Workspace) -> Result<Vec<Row>, PlotError> {
    let kept = ws.projections.as_ref().ok_or_else(no_projections)?;
    let Some(rejected) = ws.rejected_projections.as_ref() else {
        return Ok(vec![Row { heading: None, projections: kept.clone() }]);
    };
    let mut all = kept.clone();
    for (a, r) in all.iter_mut().zip(rejected) {
        for (c, d) in a.counts.iter_mut().zip(&r.counts) {
            *c = c.saturating_add(*d);
        }
    }
    let drawn = thousands(ws.samples);
    let kept_n = thousands(ws.samples - ws.rejected);
    Ok(vec![
        Row {
            heading: Some(format!("free space: all {drawn} samples, collision ignored")),
            projections: all,
        },
        Row {
            heading: Some(format!(
                "collision-free: {kept_n} samples kept, {} in collision left out",
                thousands(ws.rejected)
            )),
            projections: kept.clone(),
        },
    ])
}

/// The u and v extents \[m\] of a projection's non-empty bins, `None` when all are empty.
fn occupied_extent(p: &Projection) -> Option<[(f64, f64); 2]> {
    let (mut iu, mut iv) = ((usize::MAX, 0), (usize::MAX, 0));
    for (i, _) in p.counts.iter().enumerate().filter(|(_, c)| **c > 0) {
        let (u, v) = (i % p.n, i / p.n);
        iu = (iu.0.min(u), iu.1.max(u + 1));
        iv = (iv.0.min(v), iv.1.max(v + 1));
    }
    let at = |origin: f64, i: usize| origin + i as f64 * p.bin;
    (iu.0 != usize::MAX).then(|| {
        [(at(p.origin[0], iu.0), at(p.origin[0], iu.1)), (at(p.origin[1], iv.0), at(p.origin[1], iv.1))]
    })
}

/// Draws the figure as an SVG document or a PNG image of `width × height` pixels.
pub fn render(
    fig: &WorkspaceFigure,
    format: ImageFormat,
    width: u32,
    height: u32,
) -> Result<Vec<u8>, PlotError> {
    match format {
        ImageFormat::Svg => render_svg(fig, width, height).map(String::into_bytes),
        ImageFormat::Png => render_png(fig, width, height),
    }
}

fn check_size(width: u32, height: u32) -> Result<(), PlotError> {
    if (MIN_SIZE.0..=MAX_SIZE.0).contains(&width) && (MIN_SIZE.1..=MAX_SIZE.1).contains(&height) {
        Ok(())
    } else {
        Err(PlotError::Size(width, height))
    }
}

/// The figure as an SVG document.
pub fn render_svg(fig: &WorkspaceFigure, width: u32, height: u32) -> Result<String, PlotError> {
    check_size(width, height)?;
    ensure_font()?;
    let rows = rows(fig.workspace)?;
    let mut svg = String::new();
    let crops;
    {
        let root = SVGBackend::with_string(&mut svg, (width, height)).into_drawing_area();
        crops = draw(&root, fig, &rows, Heat::Placeholder)?;
        root.present().map_err(draw_error)?;
    }
    // Each panel's density map goes in as one embedded PNG image where its placeholder is.
    let max = max_count(rows.iter().flat_map(|r| &r.projections));
    let panels = rows.iter().flat_map(|r| &r.projections);
    for (i, (crop, p)) in crops.iter().zip(panels).enumerate() {
        let Some(crop) = crop else { continue };
        let (w, h, rgba) = heat_image(p, crop, max);
        let png = encode_png(&rgba, w, h, png::ColorType::Rgba)?;
        svg = replace_placeholder(&svg, placeholder_colour(i), &base64(&png))?;
    }
    Ok(svg)
}

/// A panel's density map as an RGBA image, one pixel per bin, top row = highest `v`, empty bins
/// transparent: `(width, height, pixels)`.
fn heat_image(p: &Projection, c: &Crop, max: u32) -> (u32, u32, Vec<u8>) {
    let levels = bin_levels(p, max);
    let (w, h) = (c.iu.1 - c.iu.0, c.iv.1 - c.iv.0);
    let mut rgba = Vec::with_capacity(w * h * 4);
    for iv in (c.iv.0..c.iv.1).rev() {
        for iu in c.iu.0..c.iu.1 {
            let l = levels[iv * p.n + iu];
            if l == 0 {
                rgba.extend_from_slice(&[255, 255, 255, 0]);
            } else {
                let RGBColor(r, g, b) = shade(l);
                rgba.extend_from_slice(&[r, g, b, 255]);
            }
        }
    }
    (w as u32, h as u32, rgba)
}

/// The unique fill colour of panel `i`'s placeholder rectangle.
fn placeholder_colour(i: usize) -> RGBColor {
    RGBColor(0xFE, 0x01, 0xA0 + i as u8)
}

/// Replaces the `<rect .../>` filled with `colour` by an `<image>` of the same geometry showing
/// the base64 PNG.
fn replace_placeholder(svg: &str, colour: RGBColor, png_base64: &str) -> Result<String, PlotError> {
    let missing = || PlotError::Draw("density placeholder not found".into());
    let RGBColor(r, g, b) = colour;
    let needle = format!("fill=\"#{r:02X}{g:02X}{b:02X}\"");
    let at = svg.find(&needle).ok_or_else(missing)?;
    let start = svg[..at].rfind("<rect").ok_or_else(missing)?;
    let end = at + svg[at..].find("/>").ok_or_else(missing)? + 2;
    let tag = &svg[start..end];
    let attr = |name: &str| -> Result<&str, PlotError> {
        let key = format!(" {name}=\"");
        let i = tag.find(&key).ok_or_else(missing)? + key.len();
        Ok(&tag[i..i + tag[i..].find('"').ok_or_else(missing)?])
    };
    let image = format!(
        "<image x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" preserveAspectRatio=\"none\" \
         style=\"image-rendering:pixelated\" href=\"data:image/png;base64,{png_base64}\"/>",
        attr("x")?,
        attr("y")?,
        attr("width")?,
        attr("height")?
    );
    Ok(format!("{}{}{}", &svg[..start], image, &svg[end..]))
}

/// Standard base64 with padding (RFC 4648 §4).
fn base64(bytes: &[u8]) -> String {
    const ALPHABET: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut out = String::with_capacity(bytes.len().div_ceil(3) * 4);
    for chunk in bytes.chunks(3) {
        let n = chunk.iter().enumerate().fold(0u32, |n, (i, &b)| n | u32::from(b) << (16 - 8 * i));
        for i in 0..4 {
            if i <= chunk.len() {
                out.push(ALPHABET[(n >> (18 - 6 * i) & 63) as usize] as char);
            } else {
                out.push('=');
            }
        }
    }
    out
}

/// The figure as a PNG image (8-bit RGB).
pub fn render_png(fig: &WorkspaceFigure, width: u32, height: u32) -> Result<Vec<u8>, PlotError> {
    check_size(width, height)?;
    ensure_font()?;
    let rows = rows(fig.workspace)?;
    let mut rgb = vec![0u8; width as usize * height as usize * 3];
    {
        let root = BitMapBackend::with_buffer(&mut rgb, (width, height)).into_drawing_area();
        draw(&root, fig, &rows, Heat::Cells)?;
        root.present().map_err(draw_error)?;
    }
    encode_png(&rgb, width, height, png::ColorType::Rgb)
}

fn draw_error<E: std::fmt::Display>(e: E) -> PlotError {
    PlotError::Draw(e.to_string())
}

/// Reversed viridis: pale yellow for the sparsest bins, dark violet for the densest.
fn shade(level: usize) -> RGBColor {
    const STOPS: [(u8, u8, u8); 5] =
        [(253, 231, 37), (94, 201, 98), (33, 145, 140), (59, 82, 139), (68, 1, 84)];
    let t = level as f64 / LEVELS as f64 * (STOPS.len() - 1) as f64;
    let i = (t.floor() as usize).min(STOPS.len() - 2);
    let f = t - i as f64;
    let mix = |a: u8, b: u8| (a as f64 + (b as f64 - a as f64) * f).round() as u8;
    let (a, b) = (STOPS[i], STOPS[i + 1]);
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// The largest sample count of any bin of the figure's projections: the top of the common scale.
fn max_count<'a>(projections: impl IntoIterator<Item = &'a Projection>) -> u32 {
    projections.into_iter().flat_map(|p| p.counts.iter().copied()).max().unwrap_or(0)
}

/// Where a count sits on the colour scale, 0 (one sample) … 1 (`max`): `ln(1+c) / ln(1+max)`.
fn scale_position(count: u32, max: u32) -> f64 {
    let log_max = (1.0 + f64::from(max)).ln().max(f64::MIN_POSITIVE);
    ((1.0 + f64::from(count)).ln() / log_max).min(1.0)
}

/// The shade level of every bin on the scale shared by the three panels (top = `max`): 0 for an
/// empty bin, else `1 + round(ln(1+c)/ln(1+max) · (LEVELS−1))`.
fn bin_levels(p: &Projection, max: u32) -> Vec<usize> {
    p.counts.iter().map(|&c| if c == 0 { 0 } else { level_of(c, max) }).collect()
}

/// The shade level of a bin holding `count` ≥ 1 samples on the scale topped by `max`.
fn level_of(count: u32, max: u32) -> usize {
    1 + (scale_position(count, max) * (LEVELS - 1) as f64).round() as usize
}

/// The numbered ticks of the colour bar, which runs from one sample (left end) to `max` (right
/// end): `(position 0…1 along it, count)` for 1, 10, 100, … below `max`, and `max` itself; a
/// power of ten too close to `max` to be read beside it is left out.
fn colour_bar_ticks(max: u32) -> Vec<(f64, u32)> {
    let max = max.max(1);
    let p1 = scale_position(1, max);
    let along = |c: u32| if max > 1 { (scale_position(c, max) - p1) / (1.0 - p1) } else { 1.0 };
    let mut ticks = Vec::new();
    let mut c = 1u32;
    while c < max {
        ticks.push((along(c), c));
        c = match c.checked_mul(10) {
            Some(next) => next,
            None => break,
        };
    }
    while ticks.len() > 1 && ticks.last().is_some_and(|(x, _)| 1.0 - x < 0.12) {
        ticks.pop();
    }
    ticks.push((1.0, max));
    ticks
}

/// The key under the subtitle: the markers as drawn in the panels (a black × for the base
/// origin, a red ○ for the shoulder), then the colour bar of samples per bin with its numbers.
fn draw_key<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, font: f64, max: u32) -> Result<(), PlotError> {
    let (width, height) = area.dim_in_pixel();
    let text = |size: f64, h: HPos| TextStyle::from((FONT, size).into_font()).pos(Pos::new(h, VPos::Center));
    let label = text(font * 0.95, HPos::Left);
    let r = (font * 0.5) as i32;
    let gap = (font * 1.6) as i32;
    let items = [("base origin", BLACK), ("shoulder (S0)", RGBColor(200, 0, 0))];
    let caption = "samples per bin:";
    let tick_style = text(font * 0.85, HPos::Center);
    let bar_w = (font * 16.0) as i32;
    let mut total = 0;
    for (name, _) in &items {
        total += 2 * r + 6 + area.estimate_text_size(name, &label).map_err(draw_error)?.0 as i32 + gap;
    }
    let caption_w = area.estimate_text_size(caption, &label).map_err(draw_error)?.0 as i32;
    total += caption_w + 8 + bar_w + (font * 1.5) as i32;
    let mut x = (width as i32 - total).max(0) / 2;
    let y_mid = (f64::from(height) * 0.35) as i32;
    for (k, (name, colour)) in items.into_iter().enumerate() {
        let style = colour.stroke_width(((font / 8.0).round() as u32).max(2));
        let at = (x + r, y_mid);
        if k == 0 {
            area.draw(&Cross::new(at, r, style)).map_err(draw_error)?;
        } else {
            area.draw(&Circle::new(at, r, style)).map_err(draw_error)?;
        }
        x += 2 * r + 6;
        area.draw_text(name, &label.color(&colour), (x, y_mid)).map_err(draw_error)?;
        x += area.estimate_text_size(name, &label).map_err(draw_error)?.0 as i32 + gap;
    }
    area.draw_text(caption, &label.color(&RGBColor(60, 60, 60)), (x, y_mid)).map_err(draw_error)?;
    x += caption_w + 8;
    let (y0, y1) = (y_mid - (font * 0.45) as i32, y_mid + (font * 0.45) as i32);
    // The shades from one sample to `max`, one strip per level.
    let first = level_of(1, max.max(1));
    let strips = (LEVELS + 1 - first) as i32;
    for (i, l) in (first..=LEVELS).enumerate() {
        let x0 = x + bar_w * i as i32 / strips;
        let x1 = x + bar_w * (i as i32 + 1) / strips;
        area.draw(&Rectangle::new([(x0, y0), (x1, y1)], shade(l).filled())).map_err(draw_error)?;
    }
    area.draw(&Rectangle::new([(x, y0), (x + bar_w, y1)], RGBColor(90, 90, 90).stroke_width(1)))
        .map_err(draw_error)?;
    let y_tick = y1 + (font * 0.35) as i32;
    let y_text = y_tick + (font * 0.65) as i32;
    for (pos, count) in colour_bar_ticks(max) {
        let xt = x + (pos * f64::from(bar_w)).round() as i32;
        area.draw(&PathElement::new([(xt, y1), (xt, y_tick)], RGBColor(60, 60, 60).stroke_width(1)))
            .map_err(draw_error)?;
        area.draw_text(&thousands(u64::from(count)), &tick_style, (xt, y_text)).map_err(draw_error)?;
    }
    Ok(())
}

/// The bins of a projection that lie wholly inside a panel: `iu.0..iu.1` × `iv.0..iv.1`.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Crop {
    iu: (usize, usize),
    iv: (usize, usize),
}

impl Crop {
    fn new(p: &Projection, u: (f64, f64), v: (f64, f64)) -> Option<Crop> {
        let range = |origin: f64, (lo, hi): (f64, f64)| {
            let first = ((lo - origin) / p.bin).ceil().clamp(0.0, p.n as f64) as usize;
            let last = ((hi - origin) / p.bin).floor().clamp(0.0, p.n as f64) as usize;
            (first, last.max(first))
        };
        let c = Crop { iu: range(p.origin[0], u), iv: range(p.origin[1], v) };
        (c.iu.1 > c.iu.0 && c.iv.1 > c.iv.0).then_some(c)
    }

    /// The crop's extent in the panel's data coordinates \[m\]: `((u0, v0), (u1, v1))`.
    fn extent(&self, p: &Projection) -> ((f64, f64), (f64, f64)) {
        let at = |origin: f64, i: usize| origin + i as f64 * p.bin;
        (
            (at(p.origin[0], self.iu.0), at(p.origin[1], self.iv.0)),
            (at(p.origin[0], self.iu.1), at(p.origin[1], self.iv.1)),
        )
    }
}

/// Filled rectangles `(u0, v0, u1, v1, level)` covering the non-empty bins of a crop, one per
/// run of equally shaded bins along a row.
fn density_runs(p: &Projection, c: &Crop, max: u32) -> Vec<(f64, f64, f64, f64, usize)> {
    let levels = bin_levels(p, max);
    let mut out = Vec::new();
    for iv in c.iv.0..c.iv.1 {
        let row = &levels[iv * p.n..(iv + 1) * p.n];
        let mut iu = c.iu.0;
        while iu < c.iu.1 {
            let l = row[iu];
            let start = iu;
            while iu < c.iu.1 && row[iu] == l {
                iu += 1;
            }
            if l > 0 {
                let u0 = p.origin[0] + start as f64 * p.bin;
                let u1 = p.origin[0] + iu as f64 * p.bin;
                let v0 = p.origin[1] + iv as f64 * p.bin;
                out.push((u0, v0, u1, v0 + p.bin, l));
            }
        }
    }
    out
}

/// How the density maps are drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Heat {
    /// As rectangles (for bitmaps).
    Cells,
    /// As one placeholder rectangle per panel, later replaced by an embedded image (for SVG).
    Placeholder,
}

fn no_projections() -> PlotError {
    PlotError::Draw("the workspace has no projections".into())
}

/// The extent \[m\] of every axis, `(lo, hi)`: the samples (the kept ones' box and, in two rows,
/// the free-space row's non-empty bins), the base and the shoulder, 5 cm around.
fn extent(fig: &WorkspaceFigure, rows: &[Row]) -> ([f64; 3], [f64; 3]) {
    let ws = fig.workspace;
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    let mut widen = |a: usize, v: f64| {
        if v.is_finite() {
            lo[a] = lo[a].min(v - 0.05);
            hi[a] = hi[a].max(v + 0.05);
        }
    };
    for a in 0..3 {
        for v in [ws.bbox_min[a], ws.bbox_max[a], fig.p_frame_base[a], ws.p_frame_shoulder[a]] {
            widen(a, v);
        }
    }
    // A filtered workspace's box is that of the kept samples: the free-space row reaches beyond.
    if rows.len() > 1 {
        for p in &rows[0].projections {
            for (k, (e0, e1)) in occupied_extent(p).into_iter().flatten().enumerate() {
                widen(p.axes[k], e0);
                widen(p.axes[k], e1);
            }
        }
    }
    for a in 0..3 {
        if lo[a] >= hi[a] {
            lo[a] = ws.p_frame_shoulder[a] - 1.0;
            hi[a] = ws.p_frame_shoulder[a] + 1.0;
        }
    }
    (lo, hi)
}

/// The figure's title and subtitle; `bin` is the bins' side \[m\].
fn titles(fig: &WorkspaceFigure, rows: &[Row], bin: f64) -> (String, String) {
    let ws = fig.workspace;
    let kept = ws.samples - ws.rejected;
    let title = format!(
        "Baxter {} arm: {} workspace, {} samples{}",
        fig.arm,
        if rows.len() > 1 { "collision-free" } else { "reachable" },
        thousands(if rows.len() > 1 { kept } else { ws.samples }),
        if ws.timed_out {
            format!(
                " ({} drawn of {} asked; time budget reached)",
                thousands(ws.samples),
                thousands(ws.samples_requested)
            )
        } else if rows.len() > 1 {
            format!(" of {} drawn", thousands(ws.samples))
        } else {
            String::new()
        }
    );
    let subtitle = format!(
        "frame \"{}\"; shading: samples per {:.0} mm bin, log scale, one scale for every view",
        fig.frame,
        bin * 1000.0
    );
    (title, subtitle)
}

/// Draws the figure's `rows` ([`rows`]); returns each panel's crop of its projection, row by row.
fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    fig: &WorkspaceFigure,
    rows: &[Row],
    heat: Heat,
) -> Result<Vec<Option<Crop>>, PlotError> {
    let max = max_count(rows.iter().flat_map(|r| &r.projections));
    let bin = rows[0].projections[0].bin;
    let (width, height) = root.dim_in_pixel();
    let font = (f64::from(height) / (38.0 * rows.len() as f64).min(60.0)).clamp(10.0, 64.0);
    root.fill(&WHITE).map_err(draw_error)?;

    let (lo, hi) = extent(fig, rows);
    let (title, subtitle) = titles(fig, rows, bin);
    let title_h = (font * 2.4) as u32;
    let sub_h = (font * 1.6) as u32;
    let key_h = (font * 3.0) as u32;
    let (title_area, rest) = root.split_vertically(title_h);
    let (sub_area, rest) = rest.split_vertically(sub_h);
    let (key_area, rest) = rest.split_vertically(key_h);
    let centred =
        |size: f64| TextStyle::from((FONT, size).into_font()).pos(Pos::new(HPos::Center, VPos::Center));
    title_area
        .draw_text(&title, &centred(font * 1.35), (width as i32 / 2, title_h as i32 / 2))
        .map_err(draw_error)?;
    let sub_style = centred(font * 0.95).color(&RGBColor(80, 80, 80));
    sub_area.draw_text(&subtitle, &sub_style, (width as i32 / 2, sub_h as i32 / 2)).map_err(draw_error)?;
    draw_key(&key_area, font, max)?;
    // One scale [px/m] for all panels: fit the three horizontal extents side by side and the
    // tallest vertical extent once per row.
    let layout = Layout {
        margin: (font * 0.8) as u32,
        y_label: (font * 4.2) as u32,
        x_label: (font * 3.0) as u32,
        caption: (font * 1.6) as u32,
        heading: if rows.len() > 1 { (font * 1.9) as u32 } else { 0 },
        font,
        lo,
        hi,
        scale: 0.0,
    };
    let (_, rest_h) = rest.dim_in_pixel();
    let n_rows = rows.len() as u32;
    let fixed_w = 3 * (layout.y_label + 2 * layout.margin);
    let fixed_h = n_rows * (layout.x_label + 2 * layout.margin + layout.caption + layout.heading);
    let span = |a: usize| hi[a] - lo[a];
    let axes = rows[0].projections.each_ref().map(|p| p.axes);
    let h_sum: f64 = axes.iter().map(|a| span(a[0])).sum();
    let v_max = axes.iter().map(|a| span(a[1])).fold(0.0, f64::max);
    let scale = (f64::from(width.saturating_sub(fixed_w).max(30)) / h_sum)
        .min(f64::from(rest_h.saturating_sub(fixed_h).max(30)) / (f64::from(n_rows) * v_max));
    let layout = Layout { scale, ..layout };

    let mut crops = Vec::with_capacity(3 * rows.len());
    let mut area = rest;
    for (r, row) in rows.iter().enumerate() {
        let row_h = rest_h / n_rows;
        let (row_area, next) =
            if r + 1 < rows.len() { area.split_vertically(row_h) } else { (area.clone(), area.clone()) };
        area = next;
        let row_area = match &row.heading {
            Some(heading) => {
                let (heading_area, panels) = row_area.split_vertically(layout.heading);
                heading_area
                    .draw_text(
                        heading,
                        &centred(font * 1.15).color(&RGBColor(30, 30, 30)),
                        (width as i32 / 2, layout.heading as i32 / 2),
                    )
                    .map_err(draw_error)?;
                panels
            }
            None => row_area,
        };
        crops.extend(draw_row(root, &row_area, fig, &row.projections, 3 * r, max, heat, &layout)?);
    }
    Ok(crops)
}

/// `1234567` as `"1,234,567"`.
fn thousands(n: u64) -> String {
    let digits = n.to_string();
    let mut out = String::new();
    for (i, ch) in digits.chars().enumerate() {
        if i > 0 && (digits.len() - i) % 3 == 0 {
            out.push(',');
        }
        out.push(ch);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::panels::tick;
    use super::*;
    use crate::kinematics::workspace::{PositionChain, WorkspaceSpec, sample_workspace};
    use crate::model::{Frame, KinematicModel, Robot};

    fn figure_workspace(samples: u64) -> Workspace {
        let robot = Robot::embedded();
        let arm = &robot.left;
        let spec = WorkspaceSpec {
            chain: PositionChain::new(arm.chain(KinematicModel::Urdf), None, &arm.x_base_frame(Frame::Base)),
            lower: std::array::from_fn(|k| arm.limits[k].lower),
            upper: std::array::from_fn(|k| arm.limits[k].upper),
            samples,
            seed: 3,
            resolution: 0.05,
            projections: true,
            deadline: None,
        };
        sample_workspace(&spec).unwrap()
    }

    #[test]
    fn thousands_separators() {
        assert_eq!(thousands(0), "0");
        assert_eq!(thousands(999), "999");
        assert_eq!(thousands(1000), "1,000");
        assert_eq!(thousands(1_000_000), "1,000,000");
    }

    #[test]
    fn shades_run_from_pale_to_dark() {
        assert_eq!(shade(0), RGBColor(253, 231, 37));
        assert_eq!(shade(LEVELS), RGBColor(68, 1, 84));
    }

    #[test]
    fn svg_is_xml_of_the_asked_size_with_title_markers_and_three_images() {
        let ws = figure_workspace(20_000);
        let fig = WorkspaceFigure { workspace: &ws, arm: "left", frame: "base", p_frame_base: [0.0; 3] };
        let svg = render_svg(&fig, 900, 400).unwrap();
        let doc = roxmltree::Document::parse(&svg).expect("the SVG is well-formed XML");
        let root = doc.root_element();
        assert_eq!(root.tag_name().name(), "svg");
        assert_eq!(root.attribute("width"), Some("900"));
        assert_eq!(root.attribute("height"), Some("400"));
        let texts: Vec<String> = doc
            .descendants()
            .filter(|n| n.has_tag_name("text"))
            .filter_map(|n| n.text())
            .map(|t| t.trim().to_string())
            .collect();
        assert!(
            texts.iter().any(|t| t == "Baxter left arm: reachable workspace, 20,000 samples"),
            "{texts:?}"
        );
        for want in [
            "base",
            "shoulder",
            "x [m]",
            "y [m]",
            "z [m]",
            "top view (x–y)",
            "front view (y–z)",
            "side view (x–z)",
        ] {
            assert!(texts.iter().any(|t| t == want), "{want} missing");
        }
        let images: Vec<_> = doc.descendants().filter(|n| n.has_tag_name("image")).collect();
        assert_eq!(images.len(), 3);
        for img in images {
            let href = img.attribute("href").unwrap();
            assert!(href.starts_with("data:image/png;base64,iVBORw0KGgo"));
        }
        assert!(!svg.contains("#FE01A"), "a placeholder was left behind");
    }

    #[test]
    fn png_decodes_to_the_asked_size() {
        let ws = figure_workspace(20_000);
        let fig = WorkspaceFigure {
            workspace: &ws,
            arm: "right",
            frame: "shoulder",
            p_frame_base: [0.1, 0.2, 0.3],
        };
        let png_bytes = render_png(&fig, 900, 400).unwrap();
        let decoder = png::Decoder::new(std::io::Cursor::new(png_bytes));
        let mut reader = decoder.read_info().expect("a PNG header");
        let mut pixels = vec![0; reader.output_buffer_size().unwrap()];
        let info = reader.next_frame(&mut pixels).expect("PNG data");
        assert_eq!((info.width, info.height), (900, 400));
        assert_eq!(info.color_type, png::ColorType::Rgb);
        // Not blank: white background, black text, shaded density.
        let px = |i: usize| [pixels[3 * i], pixels[3 * i + 1], pixels[3 * i + 2]];
        let n = 900 * 400;
        assert!((0..n).any(|i| px(i) == [255, 255, 255]));
        assert!((0..n).any(|i| u16::from(px(i)[2]) > u16::from(px(i)[0]) + 40)); // bluish density
        assert!(matches!(render_png(&fig, 10, 10), Err(PlotError::Size(10, 10))));
        assert!(matches!(render_svg(&fig, 5000, 400), Err(PlotError::Size(5000, 400))));
    }

    #[test]
    fn base64_matches_rfc_4648_vectors() {
        for (input, want) in [
            ("", ""),
            ("f", "Zg=="),
            ("fo", "Zm8="),
            ("foo", "Zm9v"),
            ("foob", "Zm9vYg=="),
            ("fooba", "Zm9vYmE="),
            ("foobar", "Zm9vYmFy"),
        ] {
            assert_eq!(base64(input.as_bytes()), want);
        }
    }

    #[test]
    fn ticks_never_read_minus_zero() {
        assert_eq!(tick(-0.01), "0.0");
        assert_eq!(tick(-0.06), "-0.1");
        assert_eq!(tick(1.25), "1.2");
    }

    #[test]
    fn density_runs_cover_every_sampled_bin_once() {
        let ws = figure_workspace(5_000);
        for p in ws.projections.as_ref().unwrap() {
            let all = Crop { iu: (0, p.n), iv: (0, p.n) };
            let covered: f64 = density_runs(p, &all, max_count(ws.projections.as_ref().unwrap()))
                .iter()
                .map(|r| ((r.2 - r.0) / p.bin).round())
                .sum();
            let nonempty = p.counts.iter().filter(|&&c| c > 0).count();
            assert_eq!(covered as usize, nonempty);
        }
    }

    #[test]
    fn colour_bar_ticks_are_decades_then_the_maximum() {
        let ticks = colour_bar_ticks(5_000);
        let counts: Vec<u32> = ticks.iter().map(|t| t.1).collect();
        assert_eq!(counts, vec![1, 10, 100, 1_000, 5_000]);
        let counts: Vec<u32> = colour_bar_ticks(1_500).iter().map(|t| t.1).collect();
        assert_eq!(counts, vec![1, 10, 100, 1_500], "1000 sits too close to 1500 to be read");
        assert!(ticks.windows(2).all(|w| w[0].0 < w[1].0));
        assert_eq!(ticks.last().unwrap().0, 1.0);
        let counts: Vec<u32> = colour_bar_ticks(10).iter().map(|t| t.1).collect();
        assert_eq!(counts, vec![1, 10]);
        assert_eq!(ticks[0].0, 0.0, "the bar starts at one sample");
        let p = |c: f64| (1.0 + c).ln() / 5001f64.ln();
        assert!((ticks[1].0 - (p(10.0) - p(1.0)) / (1.0 - p(1.0))).abs() < 1e-12);
        assert_eq!(colour_bar_ticks(1), vec![(1.0, 1)]);
        assert_eq!(colour_bar_ticks(0).iter().map(|t| t.1).collect::<Vec<_>>(), vec![1]);
    }

    #[test]
    fn one_shade_scale_for_the_three_panels() {
        let projection =
            |counts: Vec<u32>| Projection { axes: [0, 1], origin: [0.0; 2], bin: 0.1, n: 2, counts };
        let dense = projection(vec![1, 100, 0, 0]);
        let sparse = projection(vec![1, 10, 0, 0]);
        let max = max_count(&[dense.clone(), sparse.clone()]);
        assert_eq!(max, 100);
        assert_eq!(
            bin_levels(&dense, max),
            vec![1 + (2f64.ln() / 101f64.ln() * 47.0).round() as usize, LEVELS, 0, 0]
        );
        // The sparse panel's densest bin is not drawn as dark as the dense panel's: 10 samples
        // get the shade of 10 samples wherever they are.
        assert_eq!(bin_levels(&sparse, max)[1], 1 + (11f64.ln() / 101f64.ln() * 47.0).round() as usize);
        assert_eq!(bin_levels(&sparse, max)[0], bin_levels(&dense, max)[0]);
    }

    /// The key names the markers as they are drawn (× base origin, ○ shoulder), the colour bar
    /// carries numbers (samples per bin, up to the densest bin), and tick labels are large.
    #[test]
    fn key_has_numbers_and_matching_markers_and_ticks_are_readable() {
        let ws = figure_workspace(20_000);
        let fig = WorkspaceFigure { workspace: &ws, arm: "left", frame: "base", p_frame_base: [0.0; 3] };
        let svg = render_svg(&fig, DEFAULT_SIZE.0, DEFAULT_SIZE.1).unwrap();
        let doc = roxmltree::Document::parse(&svg).unwrap();
        let texts: Vec<(String, f64)> = doc
            .descendants()
            .filter(|n| n.has_tag_name("text"))
            .filter_map(|n| {
                let size = n.attribute("font-size").and_then(|v| v.trim_end_matches("px").parse().ok())?;
                Some((n.text()?.trim().to_string(), size))
            })
            .collect();
        let has = |t: &str| texts.iter().any(|(x, _)| x == t);
        for want in ["base origin", "shoulder (S0)", "samples per bin:"] {
            assert!(has(want), "{want:?} missing from {texts:?}");
        }
        let max = max_count(ws.projections.as_ref().unwrap());
        let ticks = colour_bar_ticks(max);
        assert!(ticks.len() >= 2 && ticks[0].1 == 1 && ticks.last().unwrap().1 == max, "{ticks:?}");
        for (_, count) in ticks {
            assert!(has(&thousands(u64::from(count))), "{count} is not on the colour bar");
        }
        assert!(!texts.iter().any(|(t, _)| t.contains("+ base")), "the legend says + for a × marker");
        // Tick labels (one decimal, metres) a third larger than they were (9.8 px in the SVG).
        let tick_sizes: Vec<f64> = texts
            .iter()
            .filter(|(t, _)| t.len() <= 5 && t.contains('.') && t.parse::<f64>().is_ok())
            .map(|t| t.1)
            .collect();
        assert!(tick_sizes.len() > 10, "{texts:?}");
        assert!(tick_sizes.iter().all(|&s| s >= 12.5), "tick label sizes {tick_sizes:?}");
        assert_eq!(DEFAULT_PNG_SIZE, (3000, 1200));
    }
}
