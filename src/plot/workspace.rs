//! The reachable-workspace figure, after the seed paper's Figure 4: the sampled end-effector
//! positions projected onto the top (x–y), front (y–z) and side (x–z) planes of the chosen frame,
//! each bin shaded by its sample count on a log scale, all three panels at the same scale in
//! metres, with the robot base origin (cross) and the shoulder (circle) marked.

use plotters::coord::Shift;
use plotters::prelude::*;

use super::{FONT, ImageFormat, PlotError, encode_png, ensure_font};
use crate::kinematics::workspace::{Projection, Workspace};

/// Smallest and largest figure sizes \[px\].
pub const MIN_SIZE: (u32, u32) = (400, 200);
/// Largest figure size \[px\].
pub const MAX_SIZE: (u32, u32) = (4000, 3000);
/// Default figure size \[px\].
pub const DEFAULT_SIZE: (u32, u32) = (1500, 600);

/// Shades of the density scale.
const LEVELS: usize = 48;

/// What the figure shows. Positions are in the frame named by `frame` \[m\].
#[derive(Clone, Copy, Debug)]
pub struct WorkspaceFigure<'a> {
    /// The sampled workspace; it must carry its projections.
    pub workspace: &'a Workspace,
    /// `"left"` or `"right"`.
    pub arm: &'a str,
    /// The frame's API name (`"base"`, `"arm_mount"`, `"shoulder"`).
    pub frame: &'a str,
    /// The robot base frame's origin in that frame \[m\].
    pub p_frame_base: [f64; 3],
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
    let mut svg = String::new();
    let crops;
    {
        let root = SVGBackend::with_string(&mut svg, (width, height)).into_drawing_area();
        crops = draw(&root, fig, Heat::Placeholder)?;
        root.present().map_err(draw_error)?;
    }
    // Each panel's density map goes in as one embedded PNG image where its placeholder is.
    let projections = fig.workspace.projections.as_ref().ok_or_else(no_projections)?;
    for (i, crop) in crops.iter().enumerate() {
        let Some(crop) = crop else { continue };
        let (w, h, rgba) = heat_image(&projections[i], crop);
        let png = encode_png(&rgba, w, h, png::ColorType::Rgba)?;
        svg = replace_placeholder(&svg, placeholder_colour(i), &base64(&png))?;
    }
    Ok(svg)
}

/// A panel's density map as an RGBA image, one pixel per bin, top row = highest `v`, empty bins
/// transparent: `(width, height, pixels)`.
fn heat_image(p: &Projection, c: &Crop) -> (u32, u32, Vec<u8>) {
    let levels = bin_levels(p);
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
    let mut rgb = vec![0u8; width as usize * height as usize * 3];
    {
        let root = BitMapBackend::with_buffer(&mut rgb, (width, height)).into_drawing_area();
        draw(&root, fig, Heat::Cells)?;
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

/// The shade level of every bin: 0 for an empty bin, else `1 + round(ln(1+c)/ln(1+max) · (LEVELS−1))`.
fn bin_levels(p: &Projection) -> Vec<usize> {
    let max = p.counts.iter().copied().max().unwrap_or(0);
    let log_max = (1.0 + f64::from(max)).ln().max(f64::MIN_POSITIVE);
    p.counts
        .iter()
        .map(|&c| {
            if c == 0 {
                0
            } else {
                1 + ((1.0 + f64::from(c)).ln() / log_max * (LEVELS - 1) as f64).round() as usize
            }
        })
        .collect()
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
fn density_runs(p: &Projection, c: &Crop) -> Vec<(f64, f64, f64, f64, usize)> {
    let levels = bin_levels(p);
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

const AXIS_NAMES: [&str; 3] = ["x", "y", "z"];
const PANEL_NAMES: [&str; 3] = ["top view", "front view", "side view"];

/// Draws the figure; returns each panel's crop of its projection.
fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    fig: &WorkspaceFigure,
    heat: Heat,
) -> Result<[Option<Crop>; 3], PlotError> {
    let ws = fig.workspace;
    let projections = ws.projections.as_ref().ok_or_else(no_projections)?;
    let mut crops = [None; 3];
    let (width, height) = root.dim_in_pixel();
    let font = (f64::from(height) / 42.0).clamp(10.0, 30.0);
    root.fill(&WHITE).map_err(draw_error)?;

    // Extent of every axis: the samples, the base and the shoulder, 5 cm around.
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for a in 0..3 {
        for v in [ws.bbox_min[a], ws.bbox_max[a], fig.p_frame_base[a], ws.p_frame_shoulder[a]] {
            if v.is_finite() {
                lo[a] = lo[a].min(v - 0.05);
                hi[a] = hi[a].max(v + 0.05);
            }
        }
        if lo[a] >= hi[a] {
            lo[a] = ws.p_frame_shoulder[a] - 1.0;
            hi[a] = ws.p_frame_shoulder[a] + 1.0;
        }
    }

    let title = format!(
        "Baxter {} arm: reachable workspace, {} samples{}",
        fig.arm,
        thousands(ws.samples),
        if ws.timed_out {
            format!(" (of {} asked; time budget reached)", thousands(ws.samples_requested))
        } else {
            String::new()
        }
    );
    let subtitle = format!(
        "frame \"{}\"; shading: samples per {:.0} mm bin, log scale; + base origin, o shoulder (S0)",
        fig.frame,
        projections[0].bin * 1000.0
    );
    let title_h = (font * 2.4) as u32;
    let sub_h = (font * 1.6) as u32;
    let (title_area, rest) = root.split_vertically(title_h);
    let (sub_area, rest) = rest.split_vertically(sub_h);
    let centred = |size: f64| {
        TextStyle::from((FONT, size).into_font()).pos(plotters::style::text_anchor::Pos::new(
            plotters::style::text_anchor::HPos::Center,
            plotters::style::text_anchor::VPos::Center,
        ))
    };
    title_area
        .draw_text(&title, &centred(font * 1.35), (width as i32 / 2, title_h as i32 / 2))
        .map_err(draw_error)?;
    let sub_style = centred(font * 0.95).color(&RGBColor(80, 80, 80));
    sub_area.draw_text(&subtitle, &sub_style, (width as i32 / 2, sub_h as i32 / 2)).map_err(draw_error)?;
    // The colour scale, right of the subtitle: "sparse" to "dense".
    let (sub_w, _) = root.estimate_text_size(&subtitle, &sub_style).map_err(draw_error)?;
    let (sparse_w, _) = root.estimate_text_size("sparse ", &sub_style).map_err(draw_error)?;
    let bar_w = (font * 8.0) as i32;
    let bar_x = width as i32 / 2 + sub_w as i32 / 2 + (font * 1.5) as i32 + sparse_w as i32;
    let (bar_y0, bar_y1) = ((sub_h as f64 * 0.25) as i32, (sub_h as f64 * 0.75) as i32);
    if bar_x + bar_w + 2 * sparse_w as i32 <= width as i32 {
        for l in 1..=LEVELS {
            let x0 = bar_x + bar_w * (l as i32 - 1) / LEVELS as i32;
            let x1 = bar_x + bar_w * l as i32 / LEVELS as i32;
            sub_area
                .draw(&Rectangle::new([(x0, bar_y0), (x1, bar_y1)], shade(l).filled()))
                .map_err(draw_error)?;
        }
        let side = |x: i32, text: &str| {
            let style = sub_style.pos(plotters::style::text_anchor::Pos::new(
                if x < bar_x {
                    plotters::style::text_anchor::HPos::Right
                } else {
                    plotters::style::text_anchor::HPos::Left
                },
                plotters::style::text_anchor::VPos::Center,
            ));
            sub_area.draw_text(text, &style, (x, sub_h as i32 / 2))
        };
        side(bar_x - 4, "sparse").map_err(draw_error)?;
        side(bar_x + bar_w + 4, "dense").map_err(draw_error)?;
    }

    // One scale [px/m] for all panels: fit the three horizontal extents side by side and the
    // tallest vertical extent.
    let margin = (font * 0.8) as u32;
    let y_label = (font * 4.2) as u32;
    let x_label = (font * 3.0) as u32;
    let caption = (font * 1.6) as u32;
    let (_, rest_h) = rest.dim_in_pixel();
    let fixed_w = 3 * (y_label + 2 * margin);
    let fixed_h = x_label + 2 * margin + caption;
    let span = |a: usize| hi[a] - lo[a];
    let h_sum: f64 = projections.iter().map(|p| span(p.axes[0])).sum();
    let v_max = projections.iter().map(|p| span(p.axes[1])).fold(0.0, f64::max);
    let scale = (f64::from(width.saturating_sub(fixed_w).max(30)) / h_sum)
        .min(f64::from(rest_h.saturating_sub(fixed_h).max(30)) / v_max);

    let mut area = rest;
    for (i, p) in projections.iter().enumerate() {
        let [u, v] = p.axes;
        let panel_w = (span(u) * scale).round() as u32 + y_label + 2 * margin;
        let (panel, next) =
            if i < 2 { area.split_horizontally(panel_w) } else { (area.clone(), area.clone()) };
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
                        .draw_series(density_runs(p, &crop).into_iter().map(|(u0, v0, u1, v1, l)| {
                            Rectangle::new([(u0, v0), (u1, v1)], shade(l).filled())
                        }))
                        .map(|_| ())
                }
                Heat::Placeholder => {
                    let (a, b) = crop.extent(p);
                    chart
                        .draw_series(std::iter::once(Rectangle::new([a, b], placeholder_colour(i).filled())))
                        .map(|_| ())
                }
            }
            .map_err(draw_error)?;
        }
        let label_font = (FONT, font * 0.85).into_font();
        chart
            .configure_mesh()
            .light_line_style(TRANSPARENT)
            .bold_line_style(RGBAColor(120, 120, 120, 0.25))
            .x_desc(format!("{} [m]", AXIS_NAMES[u]))
            .y_desc(format!("{} [m]", AXIS_NAMES[v]))
            .axis_desc_style((FONT, font * 0.95))
            .label_style(label_font)
            .x_labels(((span(u) * scale) / (font * 4.0)).clamp(2.0, 12.0) as usize)
            .y_labels(((v1 - v0) * scale / (font * 2.5)).clamp(2.0, 12.0) as usize)
            .x_label_formatter(&|x| tick(*x))
            .y_label_formatter(&|y| tick(*y))
            .draw()
            .map_err(draw_error)?;
        let marker_font = (FONT, font * 0.85).into_font();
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
            let style = colour.stroke_width(2);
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
    }
    Ok(crops)
}

/// A tick label in metres with one decimal, never `-0.0`.
fn tick(v: f64) -> String {
    let s = format!("{v:.1}");
    if s == "-0.0" { "0.0".into() } else { s }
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
            let covered: f64 = density_runs(p, &all).iter().map(|r| ((r.2 - r.0) / p.bin).round()).sum();
            let nonempty = p.counts.iter().filter(|&&c| c > 0).count();
            assert_eq!(covered as usize, nonempty);
        }
    }
}
