//! The SVG-drawing core every server-drawn figure shares: the palette, the
//! sizes, axis ranges and tick labels, the legend strip above the plot, the
//! dashboard's chart style, and the blank figure with a message.

use std::fmt::Display;

use anyhow::{Result, anyhow};
use plotters::coord::Shift;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// The job colours (Tableau 10), in palette order. The page uses the same list.
pub const PALETTE: [&str; 10] = [
    "#1F77B4", "#FF7F0E", "#2CA02C", "#D62728", "#9467BD", "#8C564B", "#E377C2", "#7F7F7F",
    "#BCBD22", "#17BECF",
];

pub(super) const BOUND_COLOR: RGBColor = RGBColor(0x33, 0x33, 0x33);
pub(super) const GRID_COLOR: RGBColor = RGBColor(0xE4, 0xE7, 0xEB);
pub(super) const AXIS_COLOR: RGBColor = RGBColor(0x55, 0x5B, 0x66);
pub(super) const FONT: &str = "sans-serif";
/// The opacity of a shaded flight phase (the powered phase) behind the data.
pub(super) const SHADE_ALPHA: f64 = 0.12;

/// Width of every figure (px); the page scales them with CSS.
pub const WIDTH: u32 = 680;
/// Height of a one-panel figure (px).
pub const HEIGHT: u32 = 370;
/// Size of the convergence figure (px): wide, it spans the job view.
pub const CONV_SIZE: (u32, u32) = (900, 470);
/// Tick labels, axis descriptions and legend text (px).
pub(super) const LABEL_PX: u32 = 13;
pub(super) const DESC_PX: u32 = 14;
const LEGEND_PX: u32 = 14;
/// Longest legend label (characters) before it is cut with an ellipsis.
const LEGEND_CHARS: usize = 60;

/// The colour of palette entry `i` (wrapping).
pub fn color(i: usize) -> RGBColor {
    let hex = PALETTE[i % PALETTE.len()];
    let v = u32::from_str_radix(&hex[1..], 16).unwrap_or(0);
    RGBColor((v >> 16) as u8, (v >> 8) as u8, v as u8)
}

pub(super) fn err<E: Display>(e: E) -> anyhow::Error {
    anyhow!("plot: {e}")
}

/// A finite `(lo, hi)` with `lo < hi`, padded by `pad` of the span.
pub(super) fn padded(lo: f64, hi: f64, pad: f64) -> (f64, f64) {
    if !lo.is_finite() || !hi.is_finite() || lo > hi {
        return (0.0, 1.0);
    }
    let span = hi - lo;
    if span <= f64::EPSILON * hi.abs().max(1.0) {
        let d = (hi.abs() * 0.05).max(1.0);
        return (lo - d, hi + d);
    }
    (lo - pad * span, hi + pad * span)
}

pub(super) fn extent<'a>(values: impl IntoIterator<Item = &'a f64>) -> (f64, f64) {
    values
        .into_iter()
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &v| {
            (lo.min(v), hi.max(v))
        })
}

/// A tick-label formatter with as many decimals as the range needs.
pub(super) fn tick_format(lo: f64, hi: f64) -> impl Fn(&f64) -> String {
    let step = ((hi - lo).abs() / 6.0).max(1e-12);
    let decimals = (-step.log10().floor()).clamp(0.0, 6.0) as usize;
    move |v: &f64| {
        let v = if v.abs() < 1e-12 { 0.0 } else { *v };
        format!("{v:.decimals$}")
    }
}

pub(super) fn log_tick_format(v: &f64) -> String {
    if *v <= 0.0 {
        return String::new();
    }
    let e = v.log10();
    if (e - e.round()).abs() < 1e-6 {
        format!("1e{}", e.round() as i32)
    } else {
        format!("{v:.1e}")
    }
}

pub(super) fn line_style(c: RGBColor, width: u32) -> ShapeStyle {
    ShapeStyle {
        color: c.to_rgba(),
        filled: false,
        stroke_width: width,
    }
}

/// Finite `(x, y)` pairs of two columns.
pub(super) fn points(xs: &[f64], ys: &[f64]) -> Vec<(f64, f64)> {
    xs.iter()
        .zip(ys)
        .filter(|(x, y)| x.is_finite() && y.is_finite())
        .map(|(&x, &y)| (x, y))
        .collect()
}

/// A blank figure with a centred message (no data yet, no such job, ...).
pub fn message_svg(message: &str, height: u32) -> String {
    message_svg_sized(message, (WIDTH, height))
}

/// A blank figure of the given size with a centred message.
pub fn message_svg_sized(message: &str, (width, height): (u32, u32)) -> String {
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, (width, height)).into_drawing_area();
        let _ = root.fill(&WHITE);
        let style = TextStyle::from((FONT, 16).into_font())
            .color(&AXIS_COLOR)
            .pos(Pos::new(HPos::Center, VPos::Center));
        let _ = root.draw_text(message, &style, ((width / 2) as i32, (height / 2) as i32));
        let _ = root.present();
    }
    buf
}

pub(super) type Area<'a> = DrawingArea<SVGBackend<'a>, Shift>;

/// How a legend entry's sample is drawn.
#[derive(Debug, Clone, Copy)]
pub(super) enum Sample {
    Line,
    Dashed,
    /// Short dashes close together: a second quantity in a job's own colour.
    Dotted,
    Ring,
    /// A filled swatch: a shaded phase (`color` at [`SHADE_ALPHA`]).
    Band,
    /// No sample: a remark (a job a figure leaves out).
    Blank,
}

pub(super) struct LegendItem {
    pub(super) label: String,
    pub(super) color: RGBColor,
    pub(super) sample: Sample,
}

impl LegendItem {
    pub(super) fn new(label: impl Into<String>, color: RGBColor, sample: Sample) -> LegendItem {
        let label: String = label.into();
        let label = if label.chars().count() > LEGEND_CHARS {
            let cut: String = label.chars().take(LEGEND_CHARS - 1).collect();
            format!("{}…", cut.trim_end())
        } else {
            label
        };
        LegendItem {
            label,
            color,
            sample,
        }
    }
}

const LEGEND_ROW: u32 = 22;

/// Dash and gap (px) of a dotted series (`Sample::Dotted`).
pub(super) const DOT_PX: u32 = 2;
pub(super) const DOT_GAP_PX: u32 = 3;

/// A 2-D chart on the SVG backend with linear axes.
pub(super) type Chart<'a, 'b> =
    ChartContext<'b, SVGBackend<'a>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;
/// The same with a log-scale y axis.
pub(super) type LogChart<'a, 'b> = ChartContext<
    'b,
    SVGBackend<'a>,
    Cartesian2d<RangedCoordf64, plotters::coord::combinators::LogCoord<f64>>,
>;

/// Draw a legend strip across the top of `area` (wrapping into rows) and
/// return the area below it. Outside the plot, so it never hides data.
pub(super) fn legend_strip<'a>(area: &Area<'a>, items: &[LegendItem]) -> Result<Area<'a>> {
    if items.is_empty() {
        return Ok(area.clone());
    }
    let font = (FONT, LEGEND_PX)
        .into_font()
        .color(&RGBColor(0x22, 0x26, 0x2E));
    let (w, _) = area.dim_in_pixel();
    let left = 78i32;
    let mut placed: Vec<(i32, i32, &LegendItem)> = Vec::new();
    let (mut x, mut row) = (left, 0i32);
    for it in items {
        // Without font files plotters cannot measure text; a sans-serif
        // glyph averages about 0.55 em.
        let tw = (it.label.chars().count() as f64 * LEGEND_PX as f64 * 0.55).ceil() as i32;
        let item_w = 30 + tw + 22;
        if x + item_w > w as i32 - 10 && x > left {
            x = left;
            row += 1;
        }
        placed.push((x, row, it));
        x += item_w;
    }
    let rows = (row + 1) as u32;
    let (strip, rest) = area.split_vertically(rows * LEGEND_ROW + 8);
    for (x, row, it) in placed {
        let y = 14 + row * LEGEND_ROW as i32;
        match it.sample {
            Sample::Line => strip
                .draw(&PathElement::new(
                    vec![(x, y), (x + 24, y)],
                    line_style(it.color, 3),
                ))
                .map_err(err)?,
            Sample::Dashed => {
                for k in 0..3 {
                    let x0 = x + k * 9;
                    strip
                        .draw(&PathElement::new(
                            vec![(x0, y), (x0 + 6, y)],
                            line_style(it.color, 2),
                        ))
                        .map_err(err)?;
                }
            }
            Sample::Dotted => {
                for k in 0..5 {
                    let x0 = x + k * 5;
                    strip
                        .draw(&PathElement::new(
                            vec![(x0, y), (x0 + DOT_PX as i32, y)],
                            line_style(it.color, 2),
                        ))
                        .map_err(err)?;
                }
            }
            Sample::Ring => strip
                .draw(&Circle::new((x + 12, y), 5, line_style(it.color, 2)))
                .map_err(err)?,
            Sample::Band => strip
                .draw(&Rectangle::new(
                    [(x, y - 6), (x + 24, y + 6)],
                    it.color.mix(2.0 * SHADE_ALPHA).filled(),
                ))
                .map_err(err)?,
            Sample::Blank => {}
        }
        strip
            .draw_text(
                &it.label,
                &font.clone().pos(Pos::new(HPos::Left, VPos::Center)),
                (x + 30, y),
            )
            .map_err(err)?;
    }
    Ok(rest)
}

/// Build a chart on `area` with the dashboard's axis style.
pub(super) fn styled_chart<'a, 'b>(
    area: &'b Area<'a>,
    x: (f64, f64),
    y: (f64, f64),
    x_desc: Option<&str>,
    y_desc: &str,
) -> Result<Chart<'a, 'b>> {
    let mut chart = ChartBuilder::on(area)
        .margin_top(8)
        .margin_right(22)
        .margin_left(8)
        .x_label_area_size(if x_desc.is_some() { 46 } else { 26 })
        .y_label_area_size(70)
        .build_cartesian_2d(x.0..x.1, y.0..y.1)
        .map_err(err)?;
    let xf = tick_format(x.0, x.1);
    let yf = tick_format(y.0, y.1);
    let mut mesh = chart.configure_mesh();
    mesh.light_line_style(TRANSPARENT)
        .bold_line_style(GRID_COLOR)
        .axis_style(AXIS_COLOR)
        .label_style((FONT, LABEL_PX).into_font().color(&AXIS_COLOR))
        .axis_desc_style((FONT, DESC_PX).into_font())
        .x_label_formatter(&xf)
        .y_label_formatter(&yf)
        .y_desc(y_desc)
        .x_labels(10)
        .y_labels(7);
    if let Some(d) = x_desc {
        mesh.x_desc(d);
    }
    mesh.draw().map_err(err)?;
    Ok(chart)
}

/// Decades `(10^lo, 10^hi)` that hold the positive finite `values`, at least
/// one decade; `fallback` when there is none.
pub(super) fn log_range(values: impl IntoIterator<Item = f64>, fallback: (f64, f64)) -> (f64, f64) {
    let positive: Vec<f64> = values
        .into_iter()
        .filter(|v| v.is_finite() && *v > 0.0)
        .collect();
    let (lo, hi) = extent(&positive);
    if lo > hi {
        return fallback;
    }
    let lo = lo.log10().floor();
    let hi = hi.log10().ceil().max(lo + 1.0);
    (10f64.powf(lo), 10f64.powf(hi))
}

/// A chart with a log-scale y axis (`y` from [`log_range`]) in the dashboard's style.
pub(super) fn styled_log_chart<'a, 'b>(
    area: &'b Area<'a>,
    x: (f64, f64),
    y: (f64, f64),
    x_desc: &str,
    y_desc: &str,
) -> Result<LogChart<'a, 'b>> {
    let mut chart = ChartBuilder::on(area)
        .margin_top(8)
        .margin_right(22)
        .margin_left(8)
        .x_label_area_size(46)
        .y_label_area_size(70)
        .build_cartesian_2d(x.0..x.1, (y.0..y.1).log_scale())
        .map_err(err)?;
    let xf = tick_format(x.0, x.1);
    chart
        .configure_mesh()
        .light_line_style(TRANSPARENT)
        .bold_line_style(GRID_COLOR)
        .axis_style(AXIS_COLOR)
        .label_style((FONT, LABEL_PX).into_font().color(&AXIS_COLOR))
        .axis_desc_style((FONT, DESC_PX).into_font())
        .x_label_formatter(&xf)
        .y_label_formatter(&log_tick_format)
        .x_desc(x_desc)
        .y_desc(y_desc)
        .draw()
        .map_err(err)?;
    Ok(chart)
}
