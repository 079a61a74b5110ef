//! The figures of an `entry_3dof` result (3-DOF entry over a round,
//! rotating planet), one job or several overlaid: the ground track
//! (latitude against longitude on an equirectangular map, one degree the
//! same length on both axes), altitude against speed with the terminal
//! target, the bank and angle-of-attack histories with the bounds the case
//! sets, the heat rate with its bound and the heat load it integrates to,
//! the dynamic pressure and the sensed load with theirs, the Mach number
//! and the flight-path angle. Time runs from 0 at the initial state. From
//! the stored [`EntryResult`]; the browser draws the same
//! (`assets/figures.js`, `entry3dof`).

use anyhow::Result;
use plotters::prelude::*;

use super::draw::{
    AXIS_COLOR, Area, BOUND_COLOR, Chart, HEIGHT, LegendItem, Sample, WIDTH, color, err, extent,
    legend_strip, line_style, message_svg_sized, padded, points, styled_chart,
};
use crate::case::entry_3dof::{Entry3dofCase, EntryControlSpec, FieldName};
use crate::entry_3dof::report::{EntryResult, EntryTrajectoryOut};

/// One 3-DOF job's result drawn on a figure, with its case (the bounds and
/// targets drawn).
#[derive(Debug, Clone)]
pub struct EntryTrace<'a> {
    /// Legend label (the job's name or id).
    pub label: String,
    /// Palette index.
    pub color: usize,
    pub result: &'a EntryResult,
    pub case: &'a Entry3dofCase,
}

/// The figures of a 3-DOF result.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EntryFigure {
    /// Latitude against longitude (deg), equirectangular.
    GroundTrack,
    /// Altitude (km) against planet-relative speed (km/s).
    AltitudeSpeed,
    /// Bank angle (deg) vs time, with the case's bounds.
    Bank,
    /// Angle of attack (deg) vs time, with the case's bounds.
    Alpha,
    /// Heat rate (W/m²) vs time, with the case's bound.
    HeatRate,
    /// Heat load (MJ/m²) vs time: the heat rate integrated from the start.
    HeatLoad,
    /// Dynamic pressure (Pa) vs time, with the case's bound.
    DynamicPressure,
    /// Sensed load (Earth g) vs time, with the case's bound.
    Load,
    /// Mach number vs time (an atmosphere with a temperature only).
    Mach,
    /// Flight-path angle (deg) vs time, with its terminal target.
    FlightPath,
}

impl EntryFigure {
    pub const ALL: [EntryFigure; 10] = [
        EntryFigure::GroundTrack,
        EntryFigure::AltitudeSpeed,
        EntryFigure::Bank,
        EntryFigure::Alpha,
        EntryFigure::HeatRate,
        EntryFigure::HeatLoad,
        EntryFigure::DynamicPressure,
        EntryFigure::Load,
        EntryFigure::Mach,
        EntryFigure::FlightPath,
    ];

    /// The name in URLs (`/dashboard/plots/{id}/{slug}.svg` of a 3-DOF job).
    pub fn slug(self) -> &'static str {
        match self {
            EntryFigure::GroundTrack => "ground_track",
            EntryFigure::AltitudeSpeed => "altitude_speed",
            EntryFigure::Bank => "bank",
            EntryFigure::Alpha => "alpha",
            EntryFigure::HeatRate => "heat_rate",
            EntryFigure::HeatLoad => "heat_load",
            EntryFigure::DynamicPressure => "q",
            EntryFigure::Load => "load",
            EntryFigure::Mach => "mach",
            EntryFigure::FlightPath => "gamma",
        }
    }

    pub fn from_slug(s: &str) -> Option<EntryFigure> {
        EntryFigure::ALL.into_iter().find(|f| f.slug() == s)
    }

    pub fn title(self) -> &'static str {
        match self {
            EntryFigure::GroundTrack => "Ground track",
            EntryFigure::AltitudeSpeed => "Altitude vs speed",
            EntryFigure::Bank => "Bank angle vs time",
            EntryFigure::Alpha => "Angle of attack vs time",
            EntryFigure::HeatRate => "Heat rate vs time",
            EntryFigure::HeatLoad => "Heat load vs time",
            EntryFigure::DynamicPressure => "Dynamic pressure vs time",
            EntryFigure::Load => "Sensed load vs time",
            EntryFigure::Mach => "Mach number vs time",
            EntryFigure::FlightPath => "Flight-path angle vs time",
        }
    }
}

/// The x-axis title of every time panel.
const TIME_DESC: &str = "time t (s) from the initial state";

/// Why one result has nothing to draw on a figure.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EntryGap {
    /// The flight was not flown (out of model, failed before a flight).
    NoTrajectory,
    /// The case has no heat-rate model: no heat rate, no heat load.
    NoHeatModel,
    /// The atmosphere has no temperature: no speed of sound, no Mach.
    NoMach,
}

impl EntryGap {
    /// What `r` lacks to be drawn on `figure`, if anything.
    pub fn of(figure: EntryFigure, r: &EntryResult) -> Option<EntryGap> {
        if r.trajectory.t_s.len() < 2 {
            return Some(EntryGap::NoTrajectory);
        }
        match figure {
            EntryFigure::HeatRate | EntryFigure::HeatLoad if r.max_heat_rate_w_m2.is_none() => {
                Some(EntryGap::NoHeatModel)
            }
            EntryFigure::Mach if !r.trajectory.mach.iter().any(|m| m.is_finite()) => {
                Some(EntryGap::NoMach)
            }
            _ => None,
        }
    }

    /// The figure's message when no result has it.
    fn message(self, whose: &str) -> String {
        match self {
            EntryGap::NoTrajectory => "no trajectory to plot".into(),
            EntryGap::NoHeatModel => format!("no heat-rate model in {whose} case"),
            EntryGap::NoMach => {
                format!("no Mach number: {whose} atmosphere has no temperature")
            }
        }
    }

    /// The remark after a job's name in the legend of a figure others draw.
    fn remark(self) -> &'static str {
        match self {
            EntryGap::NoTrajectory => "no trajectory",
            EntryGap::NoHeatModel => "no heat-rate model",
            EntryGap::NoMach => "no Mach",
        }
    }
}

/// One series of a 3-DOF trajectory, in its stored unit.
type Column = fn(&EntryTrajectoryOut) -> Vec<f64>;

fn col_bank(t: &EntryTrajectoryOut) -> Vec<f64> {
    t.bank_deg.clone()
}
fn col_alpha(t: &EntryTrajectoryOut) -> Vec<f64> {
    t.alpha_deg.clone()
}
fn col_heat_rate(t: &EntryTrajectoryOut) -> Vec<f64> {
    t.heat_rate_w_m2.clone()
}
fn col_heat_load_mj_m2(t: &EntryTrajectoryOut) -> Vec<f64> {
    heat_load_j_m2(&t.t_s, &t.heat_rate_w_m2)
        .into_iter()
        .map(|j| j / 1e6)
        .collect()
}
fn col_q(t: &EntryTrajectoryOut) -> Vec<f64> {
    t.q_pa.clone()
}
fn col_load(t: &EntryTrajectoryOut) -> Vec<f64> {
    t.load_g.clone()
}
fn col_mach(t: &EntryTrajectoryOut) -> Vec<f64> {
    t.mach.clone()
}
fn col_gamma(t: &EntryTrajectoryOut) -> Vec<f64> {
    t.flight_path_deg.clone()
}

/// The heat load (J/m²) from the start at every node: the trapezoid rule
/// over the stored heat-rate column (the result's `heat_load_j_m2` is the
/// flight's own integral; the two agree to the grid's resolution). A
/// non-finite node adds nothing.
pub fn heat_load_j_m2(t_s: &[f64], heat_rate_w_m2: &[f64]) -> Vec<f64> {
    let mut out = Vec::with_capacity(t_s.len());
    let mut sum = 0.0;
    for k in 0..t_s.len().min(heat_rate_w_m2.len()) {
        if k > 0 {
            let dt = t_s[k] - t_s[k - 1];
            let step = 0.5 * (heat_rate_w_m2[k] + heat_rate_w_m2[k - 1]) * dt;
            if step.is_finite() {
                sum += step;
            }
        }
        out.push(sum);
    }
    out
}

/// A horizontal line across a time panel: a bound or a target.
#[derive(Debug, Clone, PartialEq)]
pub struct Level {
    pub value: f64,
    pub label: String,
}

/// The `min_deg`, `max_deg` and `fixed_deg` a case sets for one control
/// (the solver's defaults, ±90° and ±180°, are not drawn).
fn control_levels(name: &str, spec: &EntryControlSpec) -> Vec<Level> {
    let mut out = Vec::new();
    if let Some(v) = spec.min_deg {
        out.push(Level {
            value: v,
            label: format!("{name} min {v}°"),
        });
    }
    if let Some(v) = spec.max_deg {
        out.push(Level {
            value: v,
            label: format!("{name} max {v}°"),
        });
    }
    if let Some(v) = spec.fixed_deg {
        out.push(Level {
            value: v,
            label: format!("{name} fixed {v}°"),
        });
    }
    out
}

/// The lines a figure draws for one case: control bounds, path bounds,
/// the flight-path angle's terminal target.
pub fn levels(figure: EntryFigure, case: &Entry3dofCase) -> Vec<Level> {
    let bound = |v: Option<f64>, label: &dyn Fn(f64) -> String| {
        v.filter(|v| v.is_finite())
            .map(|value| Level {
                value,
                label: label(value),
            })
            .into_iter()
            .collect::<Vec<_>>()
    };
    let k = &case.constraints;
    match figure {
        EntryFigure::Bank => control_levels("bank", &case.controls.bank),
        EntryFigure::Alpha => control_levels("α", &case.controls.alpha),
        EntryFigure::HeatRate => bound(k.heat_rate_max_w_m2, &|v| {
            format!("heat-rate bound {v:.0} W/m²")
        }),
        EntryFigure::DynamicPressure => bound(k.q_max_pa, &|v| format!("Q bound {v:.0} Pa")),
        EntryFigure::Load => bound(k.load_max_g, &|v| format!("load bound {v} g")),
        EntryFigure::FlightPath => bound(
            case.terminal.get(FieldName::FlightPathDeg).map(|t| t.value),
            &|v| format!("terminal target {v}°"),
        ),
        _ => Vec::new(),
    }
}

/// The `(x, y)` target of the altitude–speed figure in km and km/s, from
/// the case's terminal altitude and speed (either may be missing).
pub fn altitude_speed_target(case: &Entry3dofCase) -> (Option<f64>, Option<f64>) {
    let km = |f: FieldName| case.terminal.get(f).map(|t| t.value / 1000.0);
    (km(FieldName::SpeedMps), km(FieldName::AltitudeM))
}

/// Widen the narrower of two ranges so one unit is the same number of
/// pixels on both axes of a `(w, h)` plot (the ground track's map).
pub fn equal_aspect(x: (f64, f64), y: (f64, f64), (w, h): (f64, f64)) -> ((f64, f64), (f64, f64)) {
    let (dx, dy) = (x.1 - x.0, y.1 - y.0);
    if !(dx > 0.0 && dy > 0.0 && w > 0.0 && h > 0.0) {
        return (x, y);
    }
    let per_px = (dx / w).max(dy / h);
    let grow = |(lo, hi): (f64, f64), span: f64| {
        let mid = 0.5 * (lo + hi);
        (mid - 0.5 * span, mid + 0.5 * span)
    };
    (grow(x, per_px * w), grow(y, per_px * h))
}

/// The pixel size of every 3-DOF figure.
pub fn entry_figure_size(_figure: EntryFigure) -> (u32, u32) {
    (WIDTH, HEIGHT)
}

fn whose(traces: &[EntryTrace]) -> &'static str {
    if traces.len() == 1 {
        "this job's"
    } else {
        "these jobs'"
    }
}

/// One 3-DOF figure for one or more results, overlaid; `left_out` names
/// the selected jobs it does not draw (planar ones in a comparison), said
/// in its legend.
pub fn entry_figure_svg(
    figure: EntryFigure,
    traces: &[EntryTrace],
    left_out: &[String],
) -> Result<String> {
    let size = entry_figure_size(figure);
    let gaps: Vec<Option<EntryGap>> = traces
        .iter()
        .map(|t| EntryGap::of(figure, t.result))
        .collect();
    if gaps.iter().all(Option::is_some) {
        let gap = gaps
            .iter()
            .flatten()
            .copied()
            .find(|g| *g != EntryGap::NoTrajectory)
            .unwrap_or(EntryGap::NoTrajectory);
        return Ok(message_svg_sized(&gap.message(whose(traces)), size));
    }
    let drawn: Vec<&EntryTrace> = traces
        .iter()
        .zip(&gaps)
        .filter(|(_, g)| g.is_none())
        .map(|(t, _)| t)
        .collect();
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, size).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let legend = legend(figure, traces, &gaps, left_out);
        let body = legend_strip(&root, &legend)?;
        match figure {
            EntryFigure::GroundTrack => draw_ground_track(&body, &drawn)?,
            EntryFigure::AltitudeSpeed => draw_altitude_speed(&body, &drawn)?,
            _ => draw_time_panel(&body, figure, &drawn)?,
        }
        root.present().map_err(err)?;
    }
    Ok(buf)
}

/// The time panel of `figure`: its series and its y-axis title.
fn time_panel(figure: EntryFigure) -> (Column, &'static str) {
    match figure {
        EntryFigure::Bank => (col_bank, "bank angle σ (deg)"),
        EntryFigure::Alpha => (col_alpha, "angle of attack α (deg)"),
        EntryFigure::HeatRate => (col_heat_rate, "heat rate (W/m²)"),
        EntryFigure::HeatLoad => (col_heat_load_mj_m2, "heat load (MJ/m²)"),
        EntryFigure::DynamicPressure => (col_q, "dynamic pressure Q (Pa)"),
        EntryFigure::Load => (col_load, "sensed load (Earth g)"),
        EntryFigure::Mach => (col_mach, "Mach number (–)"),
        EntryFigure::FlightPath | EntryFigure::GroundTrack | EntryFigure::AltitudeSpeed => {
            (col_gamma, "flight-path angle γ (deg)")
        }
    }
}

/// The lines of every drawn trace, deduplicated by label.
fn all_levels(figure: EntryFigure, traces: &[&EntryTrace]) -> Vec<Level> {
    let mut out: Vec<Level> = Vec::new();
    for t in traces {
        for l in levels(figure, t.case) {
            if !out.iter().any(|o| o.label == l.label) {
                out.push(l);
            }
        }
    }
    out
}

fn legend(
    figure: EntryFigure,
    traces: &[EntryTrace],
    gaps: &[Option<EntryGap>],
    left_out: &[String],
) -> Vec<LegendItem> {
    let mut items: Vec<LegendItem> = traces
        .iter()
        .zip(gaps)
        .map(|(t, g)| {
            let label = match g {
                Some(g) => format!("{} ({})", t.label, g.remark()),
                None => t.label.clone(),
            };
            LegendItem::new(label, color(t.color), Sample::Line)
        })
        .collect();
    let drawn: Vec<&EntryTrace> = traces
        .iter()
        .zip(gaps)
        .filter(|(_, g)| g.is_none())
        .map(|(t, _)| t)
        .collect();
    match figure {
        EntryFigure::GroundTrack | EntryFigure::AltitudeSpeed => {
            items.push(LegendItem::new("initial state", AXIS_COLOR, Sample::Ring));
            if figure == EntryFigure::AltitudeSpeed
                && drawn.iter().any(|t| {
                    let (v, h) = altitude_speed_target(t.case);
                    v.is_some() || h.is_some()
                })
            {
                items.push(LegendItem::new(
                    "terminal target",
                    BOUND_COLOR,
                    Sample::Dashed,
                ));
            }
        }
        EntryFigure::HeatLoad => {
            for t in &drawn {
                if let Some(q) = t.result.heat_load_j_m2 {
                    items.push(LegendItem::new(
                        format!("total {:.1} MJ/m² (flight integral)", q / 1e6),
                        color(t.color),
                        Sample::Dotted,
                    ));
                }
            }
        }
        _ => {
            for l in all_levels(figure, &drawn) {
                items.push(LegendItem::new(l.label, BOUND_COLOR, Sample::Dashed));
            }
        }
    }
    for name in left_out {
        items.push(LegendItem::new(
            format!("not overlaid: {name} (not a 3-DOF job)"),
            AXIS_COLOR,
            Sample::Blank,
        ));
    }
    items
}

/// The plot area of `body` (its size less the axis label areas of
/// [`styled_chart`]).
fn plot_px(body: &Area) -> (f64, f64) {
    let (w, h) = body.dim_in_pixel();
    (
        f64::from(w).max(100.0) - 70.0 - 30.0,
        f64::from(h).max(100.0) - 46.0 - 8.0,
    )
}

fn draw_ground_track(body: &Area, traces: &[&EntryTrace]) -> Result<()> {
    let lon = extent(
        traces
            .iter()
            .flat_map(|t| &t.result.trajectory.longitude_deg),
    );
    let lat = extent(
        traces
            .iter()
            .flat_map(|t| &t.result.trajectory.latitude_deg),
    );
    let (x, y) = equal_aspect(
        padded(lon.0, lon.1, 0.04),
        padded(lat.0, lat.1, 0.06),
        plot_px(body),
    );
    let mut chart = styled_chart(body, x, y, Some("longitude (deg)"), "latitude (deg)")?;
    for t in traces {
        let tr = &t.result.trajectory;
        draw_line(
            &mut chart,
            points(&tr.longitude_deg, &tr.latitude_deg),
            t.color,
        )?;
        mark_start(
            &mut chart,
            tr.longitude_deg.first(),
            tr.latitude_deg.first(),
        )?;
    }
    Ok(())
}

fn draw_altitude_speed(body: &Area, traces: &[&EntryTrace]) -> Result<()> {
    let km = |v: &[f64]| v.iter().map(|x| x / 1000.0).collect::<Vec<f64>>();
    let data: Vec<(Vec<f64>, Vec<f64>)> = traces
        .iter()
        .map(|t| {
            let tr = &t.result.trajectory;
            (km(&tr.speed_mps), km(&tr.altitude_m))
        })
        .collect();
    let targets: Vec<(Option<f64>, Option<f64>)> = traces
        .iter()
        .map(|t| altitude_speed_target(t.case))
        .collect();
    let (x_lo, x_hi) = extent(
        data.iter()
            .flat_map(|d| &d.0)
            .chain(targets.iter().filter_map(|t| t.0.as_ref())),
    );
    let (y_lo, y_hi) = extent(
        data.iter()
            .flat_map(|d| &d.1)
            .chain(targets.iter().filter_map(|t| t.1.as_ref())),
    );
    let (x0, x1) = padded(x_lo.min(0.0), x_hi, 0.03);
    let (y0, y1) = padded(y_lo.min(0.0), y_hi, 0.05);
    let mut chart = styled_chart(
        body,
        (x0, x1),
        (y0, y1),
        Some("planet-relative speed V (km/s)"),
        "altitude h (km)",
    )?;
    for (t, (xs, ys)) in traces.iter().zip(&data) {
        draw_line(&mut chart, points(xs, ys), t.color)?;
        mark_start(&mut chart, xs.first(), ys.first())?;
    }
    for target in targets {
        let lines: Vec<Vec<(f64, f64)>> = match target {
            (Some(v), Some(h)) => vec![vec![(v, y0), (v, h)], vec![(x0, h), (v, h)]],
            (Some(v), None) => vec![vec![(v, y0), (v, y1)]],
            (None, Some(h)) => vec![vec![(x0, h), (x1, h)]],
            (None, None) => Vec::new(),
        };
        for l in lines {
            chart
                .draw_series(DashedLineSeries::new(l, 8, 5, line_style(BOUND_COLOR, 1)))
                .map_err(err)?;
        }
    }
    Ok(())
}

fn draw_time_panel(body: &Area, figure: EntryFigure, traces: &[&EntryTrace]) -> Result<()> {
    let (column, y_desc) = time_panel(figure);
    let series: Vec<(&[f64], Vec<f64>)> = traces
        .iter()
        .map(|t| {
            (
                t.result.trajectory.t_s.as_slice(),
                column(&t.result.trajectory),
            )
        })
        .collect();
    let lines = all_levels(figure, traces);
    let (t_lo, t_hi) = extent(series.iter().flat_map(|s| s.0));
    let (mut y_lo, mut y_hi) = extent(series.iter().flat_map(|s| &s.1));
    // A bound near the data is brought into view; a far one (a bank bound
    // of -89° on a history within ±80°, say) too, as the engineer wants to
    // see how close the control came to it.
    for l in &lines {
        y_lo = y_lo.min(l.value);
        y_hi = y_hi.max(l.value);
    }
    if matches!(
        figure,
        EntryFigure::HeatRate | EntryFigure::HeatLoad | EntryFigure::DynamicPressure
    ) {
        y_lo = y_lo.min(0.0);
    }
    let (x0, x1) = padded(t_lo.min(0.0), t_hi, 0.01);
    let (y0, y1) = padded(y_lo, y_hi, 0.06);
    let mut chart = styled_chart(body, (x0, x1), (y0, y1), Some(TIME_DESC), y_desc)?;
    for (t, (ts, ys)) in traces.iter().zip(&series) {
        draw_line(&mut chart, points(ts, ys), t.color)?;
    }
    for l in lines {
        chart
            .draw_series(DashedLineSeries::new(
                vec![(x0, l.value), (x1, l.value)],
                10,
                5,
                line_style(BOUND_COLOR, 2),
            ))
            .map_err(err)?;
    }
    Ok(())
}

fn draw_line(chart: &mut Chart, pts: Vec<(f64, f64)>, c: usize) -> Result<()> {
    chart
        .draw_series(LineSeries::new(pts, line_style(color(c), 2)))
        .map_err(err)?;
    Ok(())
}

/// A ring at the initial state.
fn mark_start(chart: &mut Chart, x: Option<&f64>, y: Option<&f64>) -> Result<()> {
    if let (Some(&x), Some(&y)) = (x, y)
        && x.is_finite()
        && y.is_finite()
    {
        chart
            .draw_series(std::iter::once(Circle::new(
                (x, y),
                5,
                line_style(AXIS_COLOR, 2),
            )))
            .map_err(err)?;
    }
    Ok(())
}
