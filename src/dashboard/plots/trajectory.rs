//! The trajectory figures of one result or several overlaid: the thesis'
//! appendix set (altitude vs range, vx and vy vs time, angle of attack,
//! dynamic pressure with its bounds, Mach, pitch and flight-path angle vs
//! time), the stagnation-point heat rate and the sensed load vs time with
//! their bounds, plus wind and airspeed (drawn in [`super::air`]), with the
//! parachute deployment marked; and the powered phase's throttle, thrust
//! direction and the mass (drawn in [`super::powered`]), the powered phase
//! shaded on every figure that shows it.

use anyhow::Result;
use plotters::prelude::*;

use super::air;
use super::draw::{
    AXIS_COLOR, Area, BOUND_COLOR, Chart, HEIGHT, LegendItem, Sample, WIDTH, color, err, extent,
    legend_strip, line_style, message_svg_sized, padded, points, styled_chart,
};
use super::powered::{self, PoweredPanel};
use crate::result::{SolveResult, TrajectoryOut};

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
    /// The glide-phase heat-rate bound (W/m²) of the job's case.
    pub heat_rate_max_w_m2: Option<f64>,
    /// The parachute-phase heat-rate bound (W/m²).
    pub heat_rate_max_parachute_w_m2: Option<f64>,
    /// The glide-phase sensed-load bound (Earth g) of the job's case.
    pub load_max_g: Option<f64>,
    /// The parachute-phase sensed-load bound (Earth g).
    pub load_max_parachute_g: Option<f64>,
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
    /// Wind along x vs time (with the altitude beside it for one job).
    Wind,
    /// Airspeed |v − w| and ground speed |v| vs time.
    Airspeed,
    /// Sutton–Graves stagnation-point heat rate vs time, with its bounds.
    HeatRate,
    /// Sensed aerodynamic load (Earth g) vs time, with its bounds.
    Load,
    /// Mass vs time over the whole flight (each phase's; the mass state in the powered phase).
    Mass,
    /// Throttle (0 to 1) vs time over the powered phase.
    Throttle,
    /// Thrust direction from the local horizontal (deg) vs time over the powered phase.
    ThrustDirection,
}

impl Figure {
    pub const ALL: [Figure; 14] = [
        Figure::Altitude,
        Figure::Velocity,
        Figure::Alpha,
        Figure::DynamicPressure,
        Figure::Mach,
        Figure::Pitch,
        Figure::FlightPath,
        Figure::Wind,
        Figure::Airspeed,
        Figure::HeatRate,
        Figure::Load,
        Figure::Mass,
        Figure::Throttle,
        Figure::ThrustDirection,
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
            Figure::Wind => "wind",
            Figure::Airspeed => "airspeed",
            Figure::HeatRate => "heat_rate",
            Figure::Load => "load",
            Figure::Mass => "mass",
            Figure::Throttle => "throttle",
            Figure::ThrustDirection => "thrust_direction",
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
            Figure::Wind => "Wind vs time",
            Figure::Airspeed => "Airspeed and ground speed vs time",
            Figure::HeatRate => "Heat rate vs time",
            Figure::Load => "Sensed load vs time",
            Figure::Mass => "Mass vs time",
            Figure::Throttle => "Throttle vs time (powered phase)",
            Figure::ThrustDirection => "Thrust direction vs time (powered phase)",
        }
    }

    /// Whether the figure shows the powered phase only (its x axis spans it).
    pub fn powered_only(self) -> bool {
        matches!(self, Figure::Throttle | Figure::ThrustDirection)
    }
}

/// The grid indices where the phase changes (parachute deployment).
pub fn deployment_indices(traj: &TrajectoryOut) -> Vec<usize> {
    (1..traj.phase.len())
        .filter(|&i| traj.phase[i] != traj.phase[i - 1])
        .collect()
}

/// The grid indices of the parachute deployment: the phase changes from
/// the glide (not the powered phase's ignition, which is shaded).
fn parachute_deployments(traj: &TrajectoryOut) -> Vec<usize> {
    deployment_indices(traj)
        .into_iter()
        .filter(|&i| traj.phase[i] == "glide" || traj.phase[i - 1] == "glide")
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

/// One series of a trajectory.
pub(super) type Column = fn(&TrajectoryOut) -> &[f64];

/// What the y axis of a time panel shows.
struct Panel {
    y_desc: &'static str,
    column: Column,
    /// The case's per-phase bounds drawn on the panel (the y axis then starts at 0).
    bounds: Option<Bound>,
}

/// A path quantity whose case bounds a figure draws, per phase.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Bound {
    DynamicPressure,
    HeatRate,
    Load,
}

impl Bound {
    /// The bound a figure draws, if any.
    fn of_figure(figure: Figure) -> Option<Bound> {
        match figure {
            Figure::DynamicPressure => Some(Bound::DynamicPressure),
            Figure::HeatRate => Some(Bound::HeatRate),
            Figure::Load => Some(Bound::Load),
            _ => None,
        }
    }

    /// The `(glide, parachute)` bounds of a trace's case.
    fn values(self, tr: &Trace) -> (Option<f64>, Option<f64>) {
        match self {
            Bound::DynamicPressure => (tr.q_max_pa, tr.q_max_parachute_pa),
            Bound::HeatRate => (tr.heat_rate_max_w_m2, tr.heat_rate_max_parachute_w_m2),
            Bound::Load => (tr.load_max_g, tr.load_max_parachute_g),
        }
    }

    /// The legend label of a bound of value `v` over `phase`.
    fn label(self, phase: &str, v: f64) -> String {
        match self {
            Bound::DynamicPressure => format!("Q bound, {phase} ({v:.0} Pa)"),
            Bound::HeatRate => format!("heat-rate bound, {phase} ({v:.0} W/m²)"),
            // A load bound is a few g: as given (2.5 g stays 2.5 g).
            Bound::Load => format!("load bound, {phase} ({v} g)"),
        }
    }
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
fn col_heat_rate(t: &TrajectoryOut) -> &[f64] {
    &t.heat_rate_w_m2
}
fn col_load(t: &TrajectoryOut) -> &[f64] {
    &t.load_g
}
fn col_throttle(t: &TrajectoryOut) -> &[f64] {
    &t.throttle
}
fn col_thrust_direction(t: &TrajectoryOut) -> &[f64] {
    &t.thrust_direction_deg
}
fn col_mass(t: &TrajectoryOut) -> &[f64] {
    &t.mass_kg
}

/// For the figures of a quantity results stored before it existed lack (an
/// empty series), or that only the powered phase has: the column, and what
/// to call the quantity when it is missing.
fn optional_column(figure: Figure) -> Option<(Column, &'static str)> {
    match figure {
        Figure::HeatRate => Some((col_heat_rate, "heat rate")),
        Figure::Load => Some((col_load, "sensed load")),
        Figure::Mass => Some((col_mass, "mass")),
        Figure::Throttle => Some((col_throttle, "throttle")),
        Figure::ThrustDirection => Some((col_thrust_direction, "thrust direction")),
        _ => None,
    }
}

/// Why one result has nothing to draw on a figure.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Gap {
    /// A series results stored before edlopt computed it lack.
    NotStored(&'static str),
    /// A figure of the powered phase, for a result that flies none.
    NoPoweredPhase,
}

impl Gap {
    /// What `traj` lacks to be drawn on `figure`, if anything.
    fn of(figure: Figure, traj: &TrajectoryOut) -> Option<Gap> {
        let (column, what) = optional_column(figure)?;
        if figure.powered_only() {
            (!powered::has_powered_data(traj, column)).then_some(Gap::NoPoweredPhase)
        } else {
            (!has_data(column(traj))).then_some(Gap::NotStored(what))
        }
    }

    /// The figure's message when no result has it (`whose`: "this result", ...).
    fn message(self, whose: &str) -> String {
        match self {
            Gap::NotStored(what) => {
                format!("{what} not in {whose} (stored before edlopt computed it)")
            }
            Gap::NoPoweredPhase => {
                format!("no powered phase in {whose} (only glide_parachute_powered flies one)")
            }
        }
    }

    /// The remark after a job's name in the legend of a figure others draw.
    fn remark(self) -> String {
        match self {
            Gap::NotStored(what) => format!("no {what} stored"),
            Gap::NoPoweredPhase => "no powered phase".into(),
        }
    }
}

/// Whether a series has a value to draw.
fn has_data(column: &[f64]) -> bool {
    column.iter().any(|v| v.is_finite())
}

/// The time span `(lo, hi)` of one phase of a trajectory.
pub(super) fn phase_span(traj: &TrajectoryOut, phase: &str) -> Option<(f64, f64)> {
    let (lo, hi) = extent(
        traj.t_s
            .iter()
            .zip(&traj.phase)
            .filter(|(_, p)| p.as_str() == phase)
            .map(|(t, _)| t),
    );
    (lo <= hi).then_some((lo, hi))
}

/// `(t_lo, t_hi, bound, label)` segments of the `kind` bounds of every
/// trace (the glide one over the glide, the parachute one over the
/// parachute phase), deduplicated.
fn bound_segments(traces: &[Trace], kind: Bound) -> Vec<(f64, f64, f64, String)> {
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
        let (on_glide, on_chute) = kind.values(tr);
        if let (Some(v), Some((a, b))) = (on_glide.filter(|v| v.is_finite()), glide) {
            out.push((a, b, v, kind.label("glide", v)));
        }
        if let (Some(v), Some((a, b))) = (
            on_chute.filter(|v| v.is_finite()),
            phase_span(traj, "parachute"),
        ) {
            out.push((a, b, v, kind.label("parachute", v)));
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

/// The x range of a time panel: every trace's flight, to the landing at t = 0.
pub(super) fn time_range(traces: &[Trace]) -> (f64, f64) {
    let (t_lo, t_hi) = extent(traces.iter().flat_map(|t| &t.result.trajectory.t_s));
    padded(t_lo, t_hi.max(0.0), 0.01)
}

/// A dashed vertical line at each trace's parachute deployment, in its colour,
/// across the y range `(y0, y1)`.
pub(super) fn mark_deployments(
    chart: &mut Chart,
    traces: &[Trace],
    (y0, y1): (f64, f64),
) -> Result<()> {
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
    Ok(())
}

/// Draw one time-history panel of every trace on `area`.
fn draw_time_panel(
    area: &Area,
    traces: &[Trace],
    panel: &Panel,
    x_desc: Option<&str>,
) -> Result<()> {
    let (mut y_lo, mut y_hi) = extent(
        traces
            .iter()
            .flat_map(|t| (panel.column)(&t.result.trajectory)),
    );
    let bounds = panel
        .bounds
        .map(|k| bound_segments(traces, k))
        .unwrap_or_default();
    for b in &bounds {
        y_lo = y_lo.min(b.2);
        y_hi = y_hi.max(b.2);
    }
    if panel.bounds.is_some() && y_lo.is_finite() {
        y_lo = y_lo.min(0.0);
    }
    let (y0, y1) = padded(y_lo, y_hi, 0.06);
    let mut chart = styled_chart(area, time_range(traces), (y0, y1), x_desc, panel.y_desc)?;
    powered::shade_powered(&mut chart, traces, (y0, y1))?;
    for tr in traces {
        let traj = &tr.result.trajectory;
        chart
            .draw_series(LineSeries::new(
                points(&traj.t_s, (panel.column)(traj)),
                line_style(color(tr.color), 2),
            ))
            .map_err(err)?;
    }
    mark_deployments(&mut chart, traces, (y0, y1))?;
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
    powered::shade_powered_range(&mut chart, traces, (y0, y1))?;
    for (tr, (xs, ys)) in traces.iter().zip(&data) {
        chart
            .draw_series(LineSeries::new(
                points(xs, ys),
                line_style(color(tr.color), 2),
            ))
            .map_err(err)?;
    }
    for (tr, (xs, ys)) in traces.iter().zip(&data) {
        for i in parachute_deployments(&tr.result.trajectory) {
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

/// `label` cut to at most `n` characters, with an ellipsis where cut (room
/// for a remark after it within the legend's limit).
fn short_label(label: &str, n: usize) -> String {
    if label.chars().count() > n {
        let cut: String = label.chars().take(n - 1).collect();
        format!("{}…", cut.trim_end())
    } else {
        label.to_string()
    }
}

/// The x-axis title of every time panel.
const TIME_DESC: &str = "time t (s)   [entry < 0, landing at t = 0]";
/// The y-axis titles of the heat-rate and load figures.
const HEAT_RATE_DESC: &str = "stagnation heat rate (W/m²)";
const LOAD_DESC: &str = "load (Earth g)";

/// The pixel size of a figure: vx and vy side by side make a wide one.
pub fn figure_size(figure: Figure) -> (u32, u32) {
    match figure {
        Figure::Velocity => (2 * WIDTH, HEIGHT),
        _ => (WIDTH, HEIGHT),
    }
}

/// The throttle and thrust-direction panels (the powered phase only).
const THROTTLE: PoweredPanel = PoweredPanel {
    y_desc: powered::THROTTLE_DESC,
    column: col_throttle,
    y_span: Some((0.0, 1.0)),
};
const THRUST_DIRECTION: PoweredPanel = PoweredPanel {
    y_desc: powered::THRUST_DIRECTION_DESC,
    column: col_thrust_direction,
    y_span: None,
};

/// "this result" or "these results".
fn whose(traces: &[Trace]) -> &'static str {
    if traces.len() == 1 {
        "this result"
    } else {
        "these results"
    }
}

/// One trajectory figure for one or more results, overlaid.
pub fn figure_svg(figure: Figure, traces: &[Trace]) -> Result<String> {
    let size = figure_size(figure);
    if traces.iter().all(|t| t.result.trajectory.t_s.is_empty()) {
        return Ok(message_svg_sized("no trajectory to plot", size));
    }
    let gaps: Vec<Option<Gap>> = traces
        .iter()
        .map(|t| Gap::of(figure, &t.result.trajectory))
        .collect();
    if let Some(Some(gap)) = gaps.first()
        && gaps.iter().all(Option::is_some)
    {
        return Ok(message_svg_sized(&gap.message(whose(traces)), size));
    }
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, size).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let legend = figure_legend(figure, traces, &gaps);
        let body = legend_strip(&root, &legend)?;
        draw_figure(figure, &body, traces)?;
        root.present().map_err(err)?;
    }
    Ok(buf)
}

/// The legend of `figure`: the jobs (an overlaid one without the figure's
/// series says why), the markers and bounds, the figure's own entries.
fn figure_legend(figure: Figure, traces: &[Trace], gaps: &[Option<Gap>]) -> Vec<LegendItem> {
    let bounds = Bound::of_figure(figure)
        .map(|k| bound_segments(traces, k))
        .unwrap_or_default();
    let mut legend = trace_legend(traces, !figure.powered_only(), &bounds);
    for ((item, tr), gap) in legend.iter_mut().zip(traces).zip(gaps) {
        if let Some(gap) = gap {
            *item = LegendItem::new(
                format!("{} ({})", short_label(&tr.label, 36), gap.remark()),
                item.color,
                item.sample,
            );
        }
    }
    if figure == Figure::Altitude {
        for it in legend
            .iter_mut()
            .filter(|i| i.label == "parachute deployment")
        {
            it.sample = Sample::Ring;
        }
    }
    match figure {
        Figure::Wind => legend.extend(air::wind_legend(traces)),
        Figure::Airspeed => legend.extend(air::airspeed_legend()),
        _ => {}
    }
    if !figure.powered_only() {
        legend.extend(powered::phase_legend(traces));
    }
    legend
}

/// Draw the panels of `figure` on `body` (below the legend).
fn draw_figure(figure: Figure, body: &Area, traces: &[Trace]) -> Result<()> {
    let time = Some(TIME_DESC);
    let panel = |y_desc, column, with_bounds: bool| Panel {
        y_desc,
        column,
        bounds: Bound::of_figure(figure).filter(|_| with_bounds),
    };
    let one = |y_desc, column, with_bounds| {
        draw_time_panel(body, traces, &panel(y_desc, column, with_bounds), time)
    };
    match figure {
        Figure::Altitude => draw_altitude(body, traces),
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
            )
        }
        Figure::Alpha => one("angle of attack α (deg)", col_alpha, false),
        Figure::DynamicPressure => one("dynamic pressure Q (Pa)", col_q, true),
        Figure::Mach => one("Mach number (–)", col_mach, false),
        Figure::Pitch => one("pitch angle θ (deg)", col_theta, false),
        Figure::FlightPath => one("flight-path angle γ (deg)", col_gamma, false),
        Figure::Wind => air::draw_wind(body, traces, TIME_DESC),
        Figure::Airspeed => air::draw_airspeed(body, traces, TIME_DESC),
        Figure::HeatRate => one(HEAT_RATE_DESC, col_heat_rate, true),
        Figure::Load => one(LOAD_DESC, col_load, true),
        Figure::Mass => powered::draw_mass(body, traces, TIME_DESC),
        Figure::Throttle => powered::draw_powered_panel(body, traces, &THROTTLE, TIME_DESC),
        Figure::ThrustDirection => {
            powered::draw_powered_panel(body, traces, &THRUST_DIRECTION, TIME_DESC)
        }
    }
}
