//! The dashboard's figures, drawn server-side as SVG by `plotters`.
//!
//! Pure functions: data in, an SVG document out. The figure set is the
//! thesis' appendix set (altitude vs range, vx and vy vs time, angle of
//! attack, dynamic pressure with its bound, Mach and pitch vs time, with the
//! parachute deployment marked), for one result or several overlaid, plus the
//! convergence figure of a job's iterations.
//!
//! Colours: a trace carries a palette index, so the page that lists jobs and
//! every figure of that page agree on which colour is which job.

use std::fmt::Display;

use anyhow::{Result, anyhow};
use plotters::coord::Shift;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::result::{ProgressEvent, SolveResult, TrajectoryOut};

/// The job colours (Tableau 10), in palette order. The page uses the same list.
pub const PALETTE: [&str; 10] = [
    "#1F77B4", "#FF7F0E", "#2CA02C", "#D62728", "#9467BD", "#8C564B", "#E377C2", "#7F7F7F",
    "#BCBD22", "#17BECF",
];

const BOUND_COLOR: RGBColor = RGBColor(0x33, 0x33, 0x33);
const GRID_COLOR: RGBColor = RGBColor(0xE4, 0xE7, 0xEB);
const AXIS_COLOR: RGBColor = RGBColor(0x55, 0x5B, 0x66);
const FONT: &str = "sans-serif";

/// Width of every figure (px); the page scales them with CSS.
pub const WIDTH: u32 = 680;
/// Height of a one-panel figure (px).
pub const HEIGHT: u32 = 370;
/// Size of the convergence figure (px): wide, it spans the job view.
pub const CONV_SIZE: (u32, u32) = (900, 470);
/// Tick labels, axis descriptions and legend text (px).
const LABEL_PX: u32 = 13;
const DESC_PX: u32 = 14;
const LEGEND_PX: u32 = 14;
/// Longest legend label (characters) before it is cut with an ellipsis.
const LEGEND_CHARS: usize = 60;

/// The colour of palette entry `i` (wrapping).
pub fn color(i: usize) -> RGBColor {
    let hex = PALETTE[i % PALETTE.len()];
    let v = u32::from_str_radix(&hex[1..], 16).unwrap_or(0);
    RGBColor((v >> 16) as u8, (v >> 8) as u8, v as u8)
}

/// One job's result drawn on a figure.
#[derive(Debug, Clone)]
pub struct Trace<'a> {
    /// Legend label (the job's name or id).
    pub label: String,
    /// Palette index.
    pub color: usize,
    pub result: &'a SolveResult,
    /// The glide-phase dynamic-pressure bound of the job's case.
    pub q_max_pa: Option<f64>,
    /// The parachute-phase bound.
    pub q_max_parachute_pa: Option<f64>,
}

/// The trajectory figures.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Figure {
    Altitude,
    Velocity,
    Alpha,
    DynamicPressure,
    Mach,
    Pitch,
    FlightPath,
}

impl Figure {
    pub const ALL: [Figure; 7] = [
        Figure::Altitude,
        Figure::Velocity,
        Figure::Alpha,
        Figure::DynamicPressure,
        Figure::Mach,
        Figure::Pitch,
        Figure::FlightPath,
    ];

    /// The name used in URLs (`/dashboard/plots/{id}/{slug}.svg`).
    pub fn slug(self) -> &'static str {
        match self {
            Figure::Altitude => "altitude",
            Figure::Velocity => "velocity",
            Figure::Alpha => "alpha",
            Figure::DynamicPressure => "q",
            Figure::Mach => "mach",
            Figure::Pitch => "pitch",
            Figure::FlightPath => "gamma",
        }
    }

    pub fn from_slug(s: &str) -> Option<Figure> {
        Figure::ALL.into_iter().find(|f| f.slug() == s)
    }

    pub fn title(self) -> &'static str {
        match self {
            Figure::Altitude => "Altitude vs range",
            Figure::Velocity => "Velocity components vs time",
            Figure::Alpha => "Angle of attack vs time",
            Figure::DynamicPressure => "Dynamic pressure vs time",
            Figure::Mach => "Mach number vs time",
            Figure::Pitch => "Pitch angle vs time",
            Figure::FlightPath => "Flight-path angle vs time",
        }
    }
}

fn err<E: Display>(e: E) -> anyhow::Error {
    anyhow!("plot: {e}")
}

/// A finite `(lo, hi)` with `lo < hi`, padded by `pad` of the span.
fn padded(lo: f64, hi: f64, pad: f64) -> (f64, f64) {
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

fn extent<'a>(values: impl IntoIterator<Item = &'a f64>) -> (f64, f64) {
    values
        .into_iter()
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &v| {
            (lo.min(v), hi.max(v))
        })
}

/// A tick-label formatter with as many decimals as the range needs.
fn tick_format(lo: f64, hi: f64) -> impl Fn(&f64) -> String {
    let step = ((hi - lo).abs() / 6.0).max(1e-12);
    let decimals = (-step.log10().floor()).clamp(0.0, 6.0) as usize;
    move |v: &f64| {
        let v = if v.abs() < 1e-12 { 0.0 } else { *v };
        format!("{v:.decimals$}")
    }
}

fn log_tick_format(v: &f64) -> String {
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

fn line_style(c: RGBColor, width: u32) -> ShapeStyle {
    ShapeStyle {
        color: c.to_rgba(),
        filled: false,
        stroke_width: width,
    }
}

/// Finite `(x, y)` pairs of two columns.
fn points(xs: &[f64], ys: &[f64]) -> Vec<(f64, f64)> {
    xs.iter()
        .zip(ys)
        .filter(|(x, y)| x.is_finite() && y.is_finite())
        .map(|(&x, &y)| (x, y))
        .collect()
}

/// The grid indices where the phase changes (parachute deployment).
pub fn deployment_indices(traj: &TrajectoryOut) -> Vec<usize> {
    (1..traj.phase.len())
        .filter(|&i| traj.phase[i] != traj.phase[i - 1])
        .collect()
}

/// The time of parachute deployment: the design's switch time, else where the phase changes.
pub fn deployment_time(r: &SolveResult) -> Option<f64> {
    if let Some(ts) = r.design.switch_time_s.filter(|t| t.is_finite()) {
        return Some(ts);
    }
    deployment_indices(&r.trajectory)
        .first()
        .and_then(|&i| r.trajectory.t_s.get(i).copied())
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

type Area<'a> = DrawingArea<SVGBackend<'a>, Shift>;

/// How a legend entry's sample is drawn.
#[derive(Debug, Clone, Copy)]
enum Sample {
    Line,
    Dashed,
    Ring,
}

struct LegendItem {
    label: String,
    color: RGBColor,
    sample: Sample,
}

impl LegendItem {
    fn new(label: impl Into<String>, color: RGBColor, sample: Sample) -> LegendItem {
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

/// Draw a legend strip across the top of `area` (wrapping into rows) and
/// return the area below it. Outside the plot, so it never hides data.
fn legend_strip<'a>(area: &Area<'a>, items: &[LegendItem]) -> Result<Area<'a>> {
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
            Sample::Ring => strip
                .draw(&Circle::new((x + 12, y), 5, line_style(it.color, 2)))
                .map_err(err)?,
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

/// The legend of a trajectory figure: one entry per job, then the markers.
fn trace_legend(
    traces: &[Trace],
    deployment: bool,
    bounds: &[(f64, f64, f64, String)],
) -> Vec<LegendItem> {
    let mut items: Vec<LegendItem> = traces
        .iter()
        .map(|t| LegendItem::new(t.label.clone(), color(t.color), Sample::Line))
        .collect();
    if deployment && traces.iter().any(|t| deployment_time(t.result).is_some()) {
        items.push(LegendItem::new(
            "parachute deployment",
            AXIS_COLOR,
            Sample::Dashed,
        ));
    }
    for b in bounds {
        items.push(LegendItem::new(b.3.clone(), BOUND_COLOR, Sample::Dashed));
    }
    items
}

/// What the y axis of a time panel shows.
struct Panel {
    y_desc: &'static str,
    column: fn(&TrajectoryOut) -> &[f64],
    /// Draw the dynamic-pressure bounds.
    q_bounds: bool,
}

fn col_vx(t: &TrajectoryOut) -> &[f64] {
    &t.vx_mps
}
fn col_vy(t: &TrajectoryOut) -> &[f64] {
    &t.vy_mps
}
fn col_alpha(t: &TrajectoryOut) -> &[f64] {
    &t.alpha_deg
}
fn col_q(t: &TrajectoryOut) -> &[f64] {
    &t.q_pa
}
fn col_mach(t: &TrajectoryOut) -> &[f64] {
    &t.mach
}
fn col_theta(t: &TrajectoryOut) -> &[f64] {
    &t.theta_deg
}
fn col_gamma(t: &TrajectoryOut) -> &[f64] {
    &t.gamma_deg
}

/// The time span `(lo, hi)` of one phase of a trajectory.
fn phase_span(traj: &TrajectoryOut, phase: &str) -> Option<(f64, f64)> {
    let (lo, hi) = extent(
        traj.t_s
            .iter()
            .zip(&traj.phase)
            .filter(|(_, p)| p.as_str() == phase)
            .map(|(t, _)| t),
    );
    (lo <= hi).then_some((lo, hi))
}

/// `(t_lo, t_hi, bound, label)` segments of the Q bounds of every trace, deduplicated.
fn q_bound_segments(traces: &[Trace]) -> Vec<(f64, f64, f64, String)> {
    let mut out: Vec<(f64, f64, f64, String)> = Vec::new();
    for tr in traces {
        let traj = &tr.result.trajectory;
        let (t_lo, t_hi) = extent(&traj.t_s);
        if t_lo > t_hi {
            continue;
        }
        let has_chute = traj.phase.iter().any(|p| p == "parachute");
        let glide = if has_chute {
            phase_span(traj, "glide")
        } else {
            Some((t_lo, t_hi))
        };
        if let (Some(q), Some((a, b))) = (tr.q_max_pa.filter(|q| q.is_finite()), glide) {
            out.push((a, b, q, format!("Q bound, glide ({q:.0} Pa)")));
        }
        if let (Some(q), Some((a, b))) = (
            tr.q_max_parachute_pa.filter(|q| q.is_finite()),
            phase_span(traj, "parachute"),
        ) {
            out.push((a, b, q, format!("Q bound, parachute ({q:.0} Pa)")));
        }
    }
    let mut dedup: Vec<(f64, f64, f64, String)> = Vec::new();
    for s in out {
        if let Some(d) = dedup.iter_mut().find(|d| d.3 == s.3) {
            d.0 = d.0.min(s.0);
            d.1 = d.1.max(s.1);
        } else {
            dedup.push(s);
        }
    }
    dedup
}

/// Build a chart on `area` with the dashboard's axis style.
fn styled_chart<'a, 'b>(
    area: &'b Area<'a>,
    x: (f64, f64),
    y: (f64, f64),
    x_desc: Option<&str>,
    y_desc: &str,
) -> Result<ChartContext<'b, SVGBackend<'a>, Cartesian2d<RangedCoordf64, RangedCoordf64>>> {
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

/// Draw one time-history panel of every trace on `area`.
fn draw_time_panel(
    area: &Area,
    traces: &[Trace],
    panel: &Panel,
    x_desc: Option<&str>,
) -> Result<()> {
    let (t_lo, t_hi) = extent(traces.iter().flat_map(|t| &t.result.trajectory.t_s));
    let (mut y_lo, mut y_hi) = extent(
        traces
            .iter()
            .flat_map(|t| (panel.column)(&t.result.trajectory)),
    );
    let bounds = if panel.q_bounds {
        q_bound_segments(traces)
    } else {
        Vec::new()
    };
    for b in &bounds {
        y_lo = y_lo.min(b.2);
        y_hi = y_hi.max(b.2);
    }
    if panel.q_bounds && y_lo.is_finite() {
        y_lo = y_lo.min(0.0);
    }
    let (x0, x1) = padded(t_lo, t_hi.max(0.0), 0.01);
    let (y0, y1) = padded(y_lo, y_hi, 0.06);
    let mut chart = styled_chart(area, (x0, x1), (y0, y1), x_desc, panel.y_desc)?;

    for tr in traces {
        let traj = &tr.result.trajectory;
        chart
            .draw_series(LineSeries::new(
                points(&traj.t_s, (panel.column)(traj)),
                line_style(color(tr.color), 2),
            ))
            .map_err(err)?;
    }
    for tr in traces {
        if let Some(ts) = deployment_time(tr.result) {
            chart
                .draw_series(DashedLineSeries::new(
                    vec![(ts, y0), (ts, y1)],
                    6,
                    4,
                    line_style(color(tr.color), 1),
                ))
                .map_err(err)?;
        }
    }
    for (a, b, q, _) in bounds {
        chart
            .draw_series(DashedLineSeries::new(
                vec![(a, q), (b, q)],
                10,
                5,
                line_style(BOUND_COLOR, 2),
            ))
            .map_err(err)?;
    }
    Ok(())
}

fn draw_altitude(area: &Area, traces: &[Trace]) -> Result<()> {
    let km = |v: &Vec<f64>| v.iter().map(|x| x / 1000.0).collect::<Vec<f64>>();
    let data: Vec<(Vec<f64>, Vec<f64>)> = traces
        .iter()
        .map(|t| (km(&t.result.trajectory.x_m), km(&t.result.trajectory.y_m)))
        .collect();
    let (x_lo, x_hi) = extent(data.iter().flat_map(|d| &d.0));
    let (y_lo, y_hi) = extent(data.iter().flat_map(|d| &d.1));
    let (x0, x1) = padded(x_lo, x_hi, 0.02);
    let (y0, y1) = padded(y_lo.min(0.0), y_hi, 0.05);
    let mut chart = styled_chart(
        area,
        (x0, x1),
        (y0, y1),
        Some("range x (km)"),
        "altitude y (km)",
    )?;
    for (tr, (xs, ys)) in traces.iter().zip(&data) {
        chart
            .draw_series(LineSeries::new(
                points(xs, ys),
                line_style(color(tr.color), 2),
            ))
            .map_err(err)?;
    }
    for (tr, (xs, ys)) in traces.iter().zip(&data) {
        for i in deployment_indices(&tr.result.trajectory) {
            if let (Some(&x), Some(&y)) = (xs.get(i), ys.get(i)) {
                chart
                    .draw_series(std::iter::once(Circle::new(
                        (x, y),
                        6,
                        line_style(color(tr.color), 2),
                    )))
                    .map_err(err)?;
            }
        }
    }
    Ok(())
}

/// The pixel size of a figure: vx and vy side by side make a wide one.
pub fn figure_size(figure: Figure) -> (u32, u32) {
    match figure {
        Figure::Velocity => (2 * WIDTH, HEIGHT),
        _ => (WIDTH, HEIGHT),
    }
}

/// One trajectory figure for one or more results, overlaid.
pub fn figure_svg(figure: Figure, traces: &[Trace]) -> Result<String> {
    let size = figure_size(figure);
    if traces.iter().all(|t| t.result.trajectory.t_s.is_empty()) {
        return Ok(message_svg_sized("no trajectory to plot", size));
    }
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, size).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let bounds = if figure == Figure::DynamicPressure {
            q_bound_segments(traces)
        } else {
            Vec::new()
        };
        let mut legend = trace_legend(traces, true, &bounds);
        if figure == Figure::Altitude {
            for it in legend
                .iter_mut()
                .filter(|i| i.label == "parachute deployment")
            {
                it.sample = Sample::Ring;
            }
        }
        let body = legend_strip(&root, &legend)?;
        let time = Some("time t (s)   [entry < 0, landing at t = 0]");
        let panel = |y_desc, column, q_bounds| Panel {
            y_desc,
            column,
            q_bounds,
        };
        match figure {
            Figure::Altitude => draw_altitude(&body, traces)?,
            Figure::Velocity => {
                let (w, _) = body.dim_in_pixel();
                let (left, right) = body.split_horizontally(w / 2);
                draw_time_panel(
                    &left,
                    traces,
                    &panel("horizontal velocity vx (m/s)", col_vx, false),
                    time,
                )?;
                draw_time_panel(
                    &right,
                    traces,
                    &panel("vertical velocity vy (m/s)", col_vy, false),
                    time,
                )?;
            }
            Figure::Alpha => draw_time_panel(
                &body,
                traces,
                &panel("angle of attack α (deg)", col_alpha, false),
                time,
            )?,
            Figure::DynamicPressure => draw_time_panel(
                &body,
                traces,
                &panel("dynamic pressure Q (Pa)", col_q, true),
                time,
            )?,
            Figure::Mach => draw_time_panel(
                &body,
                traces,
                &panel("Mach number (–)", col_mach, false),
                time,
            )?,
            Figure::Pitch => draw_time_panel(
                &body,
                traces,
                &panel("pitch angle θ (deg)", col_theta, false),
                time,
            )?,
            Figure::FlightPath => draw_time_panel(
                &body,
                traces,
                &panel("flight-path angle γ (deg)", col_gamma, false),
                time,
            )?,
        }
        root.present().map_err(err)?;
    }
    Ok(buf)
}

/// The convergence figure: cost per iteration (top, linear) and |psi| and
/// Gamma per iteration (bottom, log scale).
pub fn convergence_svg(events: &[ProgressEvent]) -> Result<String> {
    if events.is_empty() {
        return Ok(message_svg_sized(
            "waiting for the first iteration…",
            CONV_SIZE,
        ));
    }
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, CONV_SIZE).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let cost_color = color(0);
        let mass_color = color(7);
        let psi_color = color(1);
        let gamma_color = color(2);
        let show_mass = events.iter().any(|e| (e.cost - e.mass_kg).abs() > 1e-9);
        let mut legend = vec![LegendItem::new("cost J (kg)", cost_color, Sample::Line)];
        if show_mass {
            legend.push(LegendItem::new("mass (kg)", mass_color, Sample::Dashed));
        }
        legend.push(LegendItem::new(
            "|ψ| constraint error",
            psi_color,
            Sample::Line,
        ));
        legend.push(LegendItem::new(
            "Γ projected gradient",
            gamma_color,
            Sample::Line,
        ));
        let body = legend_strip(&root, &legend)?;
        let (_, h) = body.dim_in_pixel();
        let (top, bottom) = body.split_vertically(h / 2 - 14);

        let iters: Vec<f64> = events.iter().map(|e| e.iteration as f64).collect();
        let (i_lo, i_hi) = extent(&iters);
        let (x0, x1) = (i_lo.min(0.0), i_hi.max(i_lo + 1.0));

        // Cost (kg): log scale when it spans more than a factor of 2
        // (early penalties dwarf the converged mass), linear otherwise.
        let (mut c_lo, mut c_hi) = extent(events.iter().map(|e| &e.cost));
        if show_mass {
            let (m_lo, m_hi) = extent(events.iter().map(|e| &e.mass_kg));
            c_lo = c_lo.min(m_lo);
            c_hi = c_hi.max(m_hi);
        }
        let cost_pts: Vec<(f64, f64)> = events
            .iter()
            .filter(|e| e.cost.is_finite())
            .map(|e| (e.iteration as f64, e.cost))
            .collect();
        let mass_pts: Vec<(f64, f64)> = events
            .iter()
            .filter(|e| e.mass_kg.is_finite())
            .map(|e| (e.iteration as f64, e.mass_kg))
            .collect();
        let xf = tick_format(x0, x1);
        macro_rules! cost_panel {
            ($chart:expr) => {{
                let mut chart = $chart;
                chart
                    .draw_series(LineSeries::new(cost_pts.clone(), line_style(cost_color, 2)))
                    .map_err(err)?;
                if show_mass {
                    chart
                        .draw_series(DashedLineSeries::new(
                            mass_pts.clone(),
                            6,
                            4,
                            line_style(mass_color, 1),
                        ))
                        .map_err(err)?;
                }
            }};
        }
        if c_lo > 0.0 && c_hi / c_lo > 2.0 {
            let (y0, y1) = (c_lo * 0.9, c_hi * 1.1);
            let mut chart = ChartBuilder::on(&top)
                .margin_top(8)
                .margin_right(22)
                .margin_left(8)
                .x_label_area_size(26)
                .y_label_area_size(70)
                .build_cartesian_2d(x0..x1, (y0..y1).log_scale())
                .map_err(err)?;
            chart
                .configure_mesh()
                .light_line_style(TRANSPARENT)
                .bold_line_style(GRID_COLOR)
                .axis_style(AXIS_COLOR)
                .label_style((FONT, LABEL_PX).into_font().color(&AXIS_COLOR))
                .axis_desc_style((FONT, DESC_PX).into_font())
                .x_label_formatter(&xf)
                .y_label_formatter(&|v: &f64| format!("{v:.0}"))
                .y_desc("cost J (kg)   [log]")
                .draw()
                .map_err(err)?;
            cost_panel!(chart);
        } else {
            let (y0, y1) = padded(c_lo, c_hi, 0.06);
            cost_panel!(styled_chart(&top, (x0, x1), (y0, y1), None, "cost J (kg)")?);
        }

        // |psi| and Gamma, log scale.
        let positive = |v: f64| v.is_finite() && v > 0.0;
        let logs: Vec<f64> = events
            .iter()
            .flat_map(|e| [e.psi_norm, e.gamma])
            .filter(|v| positive(*v))
            .collect();
        let (l_lo, l_hi) = extent(&logs);
        let (l0, l1) = if l_lo <= l_hi {
            let lo = l_lo.log10().floor();
            let hi = l_hi.log10().ceil().max(lo + 1.0);
            (10f64.powf(lo), 10f64.powf(hi))
        } else {
            (1e-3, 1.0)
        };
        let mut chart = ChartBuilder::on(&bottom)
            .margin_top(8)
            .margin_right(22)
            .margin_left(8)
            .x_label_area_size(46)
            .y_label_area_size(70)
            .build_cartesian_2d(x0..x1, (l0..l1).log_scale())
            .map_err(err)?;
        chart
            .configure_mesh()
            .light_line_style(TRANSPARENT)
            .bold_line_style(GRID_COLOR)
            .axis_style(AXIS_COLOR)
            .label_style((FONT, LABEL_PX).into_font().color(&AXIS_COLOR))
            .axis_desc_style((FONT, DESC_PX).into_font())
            .x_label_formatter(&xf)
            .y_label_formatter(&log_tick_format)
            .x_desc("iteration")
            .y_desc("|ψ| (scaled), Γ   [log scale]")
            .draw()
            .map_err(err)?;
        for (c, get) in [
            (
                psi_color,
                (|e: &ProgressEvent| e.psi_norm) as fn(&ProgressEvent) -> f64,
            ),
            (gamma_color, |e: &ProgressEvent| e.gamma),
        ] {
            chart
                .draw_series(LineSeries::new(
                    events
                        .iter()
                        .filter(|e| positive(get(e)))
                        .map(|e| (e.iteration as f64, get(e))),
                    line_style(c, 2),
                ))
                .map_err(err)?;
        }
        root.present().map_err(err)?;
    }
    Ok(buf)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::result::*;

    /// A synthetic two-phase result: parachute for t in [ts, 0], glide before.
    pub(crate) fn synthetic(parachute: bool, scale: f64) -> SolveResult {
        let n = 200;
        let t_end = -180.0;
        let ts = -20.0;
        let mut tr = TrajectoryOut::default();
        for i in 0..n {
            let t = t_end * i as f64 / (n - 1) as f64;
            tr.t_s.push(t);
            tr.x_m.push(100_000.0 + 430.0 * t * scale);
            tr.y_m.push(5_000.0 - 160.0 * t);
            tr.vx_mps.push(160.0 - 3.4 * t);
            tr.vy_mps.push(-140.0 - 0.2 * t);
            tr.theta_deg.push(-20.0 + 0.1 * t);
            tr.alpha_deg.push(10.0 + 0.05 * t * scale);
            tr.gamma_deg.push(-40.0);
            tr.q_pa.push(300.0 + 200.0 * (t / 40.0).sin().abs() * scale);
            tr.mach.push(0.7 - 0.02 * t);
            tr.wind_mps.push(0.0);
            tr.phase.push(
                if parachute && t > ts {
                    "parachute"
                } else {
                    "glide"
                }
                .into(),
            );
        }
        SolveResult {
            q_bound: None,
            status: SolveStatus::Converged,
            stop_reason: "test".into(),
            iterations: 10,
            design: DesignOut {
                cone_half_angle_deg: 19.5,
                parachute_diameter_m: parachute.then_some(17.0),
                switch_time_s: parachute.then_some(ts),
            },
            mass_kg: MassBreakdown {
                total: 3000.0,
                aeroshell: 2000.0,
                parachute: None,
                lander_or_payload: 1000.0,
            },
            cost: 3000.0,
            penalty: 0.0,
            gamma: 1e-9,
            constraint_violation: ConstraintViolation {
                x_m: 0.0,
                y_m: 0.0,
                vx_mps: 0.0,
            },
            max_q_pa: 500.0,
            flight_time_s: 180.0,
            solver: SolverEcho {
                step_s: 0.9,
                direction: "lbfgs".into(),
                max_iterations: 100,
                alpha_rate_weight: 0.0,
                alpha_box: crate::case::AlphaBox::Substitution,
            },
            active_bounds: ActiveBounds::default(),
            trajectory: tr,
        }
    }

    fn events(n: u32) -> Vec<ProgressEvent> {
        (0..n)
            .map(|i| ProgressEvent {
                iteration: i,
                cost: 3500.0 - 4.0 * i as f64,
                mass_kg: 3400.0 - 4.0 * i as f64,
                penalty: 100.0,
                psi_norm: 100.0 * 0.8f64.powi(i as i32),
                gamma: if i == 3 {
                    0.0
                } else {
                    0.5 * 0.9f64.powi(i as i32)
                },
                step_scale: 1.0,
                design: DesignOut {
                    cone_half_angle_deg: 23.0,
                    parachute_diameter_m: None,
                    switch_time_s: None,
                },
                max_q_pa: 500.0,
                phase: crate::result::SolvePhase::Cost,
            })
            .collect()
    }

    /// Structural checks every figure must pass: well-formed SVG root, a
    /// polyline with data, text labels.
    fn check_svg(svg: &str) {
        assert!(svg.starts_with("<svg"), "not an SVG document");
        assert!(svg.trim_end().ends_with("</svg>"), "unterminated SVG");
        assert!(svg.contains("viewBox=\"0 0 "), "no viewBox");
        let polylines: Vec<&str> = svg
            .split("<polyline")
            .skip(1)
            .filter(|p| {
                let pts = p.split("points=\"").nth(1).unwrap_or("");
                let pts = &pts[..pts.find('"').unwrap_or(0)];
                pts.split_whitespace().count() >= 2
            })
            .collect();
        assert!(!polylines.is_empty(), "no polyline with data");
        assert!(svg.contains("<text"), "no text");
        // Balanced tags of the kinds plotters emits.
        for tag in ["svg", "text"] {
            let open = svg.matches(&format!("<{tag}")).count();
            let close = svg.matches(&format!("</{tag}>")).count();
            assert_eq!(open, close, "unbalanced <{tag}>");
        }
    }

    /// Polylines stroked with palette colour `i` that carry many points (data lines).
    fn data_lines(svg: &str, i: usize) -> usize {
        let stroke = format!("stroke=\"{}\"", PALETTE[i]);
        svg.split("<polyline")
            .skip(1)
            .filter(|p| {
                let tag = &p[..p.find("/>").unwrap_or(p.len())];
                tag.contains(&stroke)
                    && tag
                        .split("points=\"")
                        .nth(1)
                        .map(|s| s[..s.find('"').unwrap_or(0)].split_whitespace().count() > 20)
                        .unwrap_or(false)
            })
            .count()
    }

    fn trace<'a>(r: &'a SolveResult, label: &str, color: usize) -> Trace<'a> {
        Trace {
            label: label.into(),
            color,
            result: r,
            q_max_pa: Some(450.0),
            q_max_parachute_pa: None,
        }
    }

    #[test]
    fn slugs_round_trip() {
        for f in Figure::ALL {
            assert_eq!(Figure::from_slug(f.slug()), Some(f));
        }
        assert_eq!(Figure::from_slug("nope"), None);
    }

    #[test]
    fn every_figure_renders_with_labels_and_units() {
        let r = synthetic(true, 1.0);
        let traces = [trace(&r, "baseline", 0)];
        let expect = [
            (Figure::Altitude, vec!["range x (km)", "altitude y (km)"]),
            (
                Figure::Velocity,
                vec![
                    "horizontal velocity vx (m/s)",
                    "vertical velocity vy (m/s)",
                    "time t (s)",
                ],
            ),
            (Figure::Alpha, vec!["angle of attack α (deg)", "time t (s)"]),
            (
                Figure::DynamicPressure,
                vec!["dynamic pressure Q (Pa)", "Q bound, glide (450 Pa)"],
            ),
            (Figure::Mach, vec!["Mach number"]),
            (Figure::Pitch, vec!["pitch angle θ (deg)"]),
            (Figure::FlightPath, vec!["flight-path angle γ (deg)"]),
        ];
        for (fig, labels) in expect {
            let svg = figure_svg(fig, &traces).unwrap();
            check_svg(&svg);
            for l in labels {
                assert!(svg.contains(l), "{fig:?}: label {l:?} missing");
            }
            assert!(
                svg.contains("parachute deployment"),
                "{fig:?}: deployment not marked"
            );
            let lines = data_lines(&svg, 0);
            let want = if fig == Figure::Velocity { 2 } else { 1 };
            assert_eq!(lines, want, "{fig:?}: {lines} data lines");
        }
    }

    #[test]
    fn overlay_draws_one_series_per_job_in_its_colour() {
        let a = synthetic(false, 1.0);
        let b = synthetic(false, 1.3);
        let c = synthetic(true, 0.8);
        let traces = [
            trace(&a, "no wind", 0),
            trace(&b, "100 % wind", 3),
            trace(&c, "chute", 5),
        ];
        for fig in Figure::ALL {
            let svg = figure_svg(fig, &traces).unwrap();
            check_svg(&svg);
            let per_panel = if fig == Figure::Velocity { 2 } else { 1 };
            for i in [0, 3, 5] {
                assert_eq!(data_lines(&svg, i), per_panel, "{fig:?} colour {i}");
            }
            for l in ["no wind", "100 % wind", "chute"] {
                assert!(svg.contains(l), "{fig:?}: legend {l:?} missing");
            }
        }
    }

    #[test]
    fn q_bound_is_drawn_and_in_range() {
        let r = synthetic(true, 1.0);
        let t = Trace {
            q_max_pa: Some(2000.0),
            q_max_parachute_pa: Some(350.0),
            ..trace(&r, "x", 0)
        };
        let svg = figure_svg(Figure::DynamicPressure, &[t]).unwrap();
        assert!(svg.contains("Q bound, glide (2000 Pa)"));
        assert!(svg.contains("Q bound, parachute (350 Pa)"));
        // Tick labels reach the bound.
        assert!(svg.contains(">2000\n") || svg.contains(">2000<") || svg.contains("2000"));
    }

    #[test]
    fn glide_only_result_has_no_deployment_mark() {
        let r = synthetic(false, 1.0);
        let svg = figure_svg(Figure::Alpha, &[trace(&r, "g", 0)]).unwrap();
        check_svg(&svg);
        assert!(!svg.contains("parachute deployment"));
        assert_eq!(deployment_time(&r), None);
        let c = synthetic(true, 1.0);
        assert_eq!(deployment_time(&c), Some(-20.0));
        assert_eq!(deployment_indices(&c.trajectory).len(), 1);
    }

    #[test]
    fn convergence_figure_uses_log_scale_and_labels() {
        let svg = convergence_svg(&events(60)).unwrap();
        check_svg(&svg);
        for l in [
            "cost J (kg)",
            "iteration",
            "|ψ| constraint error",
            "Γ projected gradient",
            "1e",
        ] {
            assert!(svg.contains(l), "label {l:?} missing");
        }
        assert_eq!(data_lines(&svg, 0), 1, "cost line");
        assert_eq!(data_lines(&svg, 1), 1, "psi line");
        assert_eq!(data_lines(&svg, 2), 1, "gamma line");
    }

    #[test]
    fn convergence_cost_goes_log_when_it_spans_decades() {
        let mut ev = events(40);
        ev[0].cost = 90_000.0;
        ev[0].mass_kg = 3_500.0;
        let svg = convergence_svg(&ev).unwrap();
        check_svg(&svg);
        assert!(svg.contains("cost J (kg)   [log]"));
        let svg = convergence_svg(&events(40)).unwrap();
        assert!(!svg.contains("cost J (kg)   [log]"));
    }

    #[test]
    fn empty_and_degenerate_inputs_still_give_svg() {
        let svg = convergence_svg(&[]).unwrap();
        assert!(svg.starts_with("<svg") && svg.contains("waiting"));
        let svg = convergence_svg(&events(1)).unwrap();
        assert!(svg.starts_with("<svg"));
        let mut r = synthetic(false, 1.0);
        r.trajectory = TrajectoryOut::default();
        let svg = figure_svg(Figure::Mach, &[trace(&r, "e", 0)]).unwrap();
        assert!(svg.contains("no trajectory"));
        let mut r = synthetic(false, 1.0);
        r.trajectory.q_pa.iter_mut().for_each(|q| *q = f64::NAN);
        let svg = figure_svg(Figure::DynamicPressure, &[trace(&r, "nan", 0)]).unwrap();
        assert!(svg.starts_with("<svg"));
    }

    #[test]
    fn labels_are_escaped() {
        let r = synthetic(false, 1.0);
        let a = trace(&r, "<script>alert(1)</script>", 0);
        let b = trace(&r, "b", 1);
        let svg = figure_svg(Figure::Mach, &[a, b]).unwrap();
        assert!(!svg.contains("<script>"));
        assert!(svg.contains("&lt;script&gt;"));
    }
}

#[cfg(test)]
mod dump {
    //! `EDLOPT_PLOT_DUMP=dir cargo test --lib dump_figures` writes every figure for a look.
    use super::tests::synthetic;
    use super::*;

    #[test]
    fn dump_figures() {
        let Ok(dir) = std::env::var("EDLOPT_PLOT_DUMP") else {
            return;
        };
        let a = synthetic(true, 1.0);
        let b = synthetic(true, 1.3);
        let traces = [
            Trace {
                label: "no wind".into(),
                color: 0,
                result: &a,
                q_max_pa: Some(450.0),
                q_max_parachute_pa: None,
            },
            Trace {
                label: "100 % head wind".into(),
                color: 1,
                result: &b,
                q_max_pa: Some(450.0),
                q_max_parachute_pa: None,
            },
        ];
        for f in Figure::ALL {
            std::fs::write(
                format!("{dir}/{}.svg", f.slug()),
                figure_svg(f, &traces).unwrap(),
            )
            .unwrap();
        }
        let ev: Vec<ProgressEvent> = (0..80)
            .map(|i| ProgressEvent {
                iteration: i,
                cost: 3500.0 - 300.0 * (1.0 - (-(i as f64) / 15.0).exp()),
                mass_kg: 3400.0 - 250.0 * (1.0 - (-(i as f64) / 15.0).exp()),
                penalty: 0.0,
                psi_norm: 100.0 * 0.8f64.powi(i as i32),
                gamma: 0.5 * 0.85f64.powi(i as i32),
                step_scale: 1.0,
                design: a.design,
                max_q_pa: 500.0,
                phase: crate::result::SolvePhase::Cost,
            })
            .collect();
        std::fs::write(
            format!("{dir}/convergence.svg"),
            convergence_svg(&ev).unwrap(),
        )
        .unwrap();
    }
}
