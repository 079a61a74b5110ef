//! The figures of the air the vehicle flies through: the wind along x vs
//! time (for one job, with its altitude on a right-hand axis, so the wind can
//! be read against the height it blows at), and the airspeed |v − w| with the
//! ground speed |v| vs time. Both from the stored trajectory
//! (`wind_mps`, `vx_mps`, `vy_mps`, `y_m`); the browser draws the same
//! quantities (`assets/figures.js`).

use anyhow::Result;
use plotters::prelude::*;

use super::draw::{
    AXIS_COLOR, Area, DESC_PX, DOT_GAP_PX, DOT_PX, FONT, GRID_COLOR, LABEL_PX, LegendItem, Sample,
    color, err, extent, line_style, padded, points, styled_chart, tick_format,
};
use super::powered::shade_powered;
use super::trajectory::{Trace, mark_deployments, time_range};
use crate::result::TrajectoryOut;

/// Axis titles, with their units and sign convention (docs/model.md: the
/// wind blows along x, positive downrange).
pub(super) const WIND_DESC: &str = "wind w (m/s, + along x)";
pub(super) const ALTITUDE_DESC: &str = "altitude y (km)";
pub(super) const SPEED_DESC: &str = "airspeed |v − w|, ground speed |v| (m/s)";

/// Legend entries of the wind figure after the jobs': the altitude, drawn
/// for one job only (as the browser does: one right axis per job would not fit).
pub(super) fn wind_legend(traces: &[Trace]) -> Vec<LegendItem> {
    match traces {
        [one] => vec![LegendItem::new(
            "altitude y (km), right axis",
            color(one.color),
            Sample::Dotted,
        )],
        _ => Vec::new(),
    }
}

/// Legend entries of the airspeed figure after the jobs': which line is which speed.
pub(super) fn airspeed_legend() -> Vec<LegendItem> {
    vec![
        LegendItem::new("airspeed |v − w|", AXIS_COLOR, Sample::Line),
        LegendItem::new("ground speed |v|", AXIS_COLOR, Sample::Dotted),
    ]
}

/// Speed relative to the air, |(vx − w, vy)| (m/s): the wind blows along x only.
pub fn airspeed_mps(t: &TrajectoryOut) -> Vec<f64> {
    t.vx_mps
        .iter()
        .zip(&t.vy_mps)
        .zip(&t.wind_mps)
        .map(|((vx, vy), w)| (vx - w).hypot(*vy))
        .collect()
}

/// Speed over the ground, |(vx, vy)| (m/s).
pub fn ground_speed_mps(t: &TrajectoryOut) -> Vec<f64> {
    t.vx_mps
        .iter()
        .zip(&t.vy_mps)
        .map(|(vx, vy)| vx.hypot(*vy))
        .collect()
}

/// A dotted line through `pts`: the second quantity of a job, in its colour.
fn dotted(
    pts: Vec<(f64, f64)>,
    c: RGBColor,
) -> DashedLineSeries<std::vec::IntoIter<(f64, f64)>, u32> {
    DashedLineSeries::new(pts, DOT_PX, DOT_GAP_PX, line_style(c, 2))
}

/// Airspeed (solid) and ground speed (dotted) of every trace, in its colour.
pub(super) fn draw_airspeed(area: &Area, traces: &[Trace], x_desc: &str) -> Result<()> {
    let series: Vec<(Vec<f64>, Vec<f64>)> = traces
        .iter()
        .map(|t| {
            let tr = &t.result.trajectory;
            (airspeed_mps(tr), ground_speed_mps(tr))
        })
        .collect();
    let (lo, hi) = extent(series.iter().flat_map(|(a, g)| a.iter().chain(g)));
    // Speeds are magnitudes: the axis starts at 0 so they compare at a glance.
    let (y0, y1) = padded(lo.min(0.0), hi, 0.06);
    let mut chart = styled_chart(area, time_range(traces), (y0, y1), Some(x_desc), SPEED_DESC)?;
    shade_powered(&mut chart, traces, (y0, y1))?;
    for (tr, (air, ground)) in traces.iter().zip(&series) {
        let t = &tr.result.trajectory.t_s;
        chart
            .draw_series(LineSeries::new(
                points(t, air),
                line_style(color(tr.color), 2),
            ))
            .map_err(err)?;
        chart
            .draw_series(dotted(points(t, ground), color(tr.color)))
            .map_err(err)?;
    }
    mark_deployments(&mut chart, traces, (y0, y1))
}

/// The wind range `(y0, y1)`, with 0 in view (a calm stretch reads as 0,
/// not as the bottom of the axis).
fn wind_range(traces: &[Trace]) -> (f64, f64) {
    let (lo, hi) = extent(traces.iter().flat_map(|t| &t.result.trajectory.wind_mps));
    if lo > hi {
        return padded(0.0, 0.0, 0.06);
    }
    padded(lo.min(0.0), hi.max(0.0), 0.06)
}

/// The wind of every trace; for one trace, its altitude on a right axis.
pub(super) fn draw_wind(area: &Area, traces: &[Trace], x_desc: &str) -> Result<()> {
    let x = time_range(traces);
    let y = wind_range(traces);
    let [one] = traces else {
        let mut chart = styled_chart(area, x, y, Some(x_desc), WIND_DESC)?;
        shade_powered(&mut chart, traces, y)?;
        for tr in traces {
            let traj = &tr.result.trajectory;
            chart
                .draw_series(LineSeries::new(
                    points(&traj.t_s, &traj.wind_mps),
                    line_style(color(tr.color), 2),
                ))
                .map_err(err)?;
        }
        return mark_deployments(&mut chart, traces, y);
    };
    let traj = &one.result.trajectory;
    let km: Vec<f64> = traj.y_m.iter().map(|y| y / 1000.0).collect();
    let (a_lo, a_hi) = extent(&km);
    let a = padded(a_lo.min(0.0), a_hi, 0.05);
    // styled_chart's builder, with room for the right-hand axis.
    let mut chart = ChartBuilder::on(area)
        .margin_top(8)
        .margin_right(8)
        .margin_left(8)
        .x_label_area_size(46)
        .y_label_area_size(70)
        .right_y_label_area_size(70)
        .build_cartesian_2d(x.0..x.1, y.0..y.1)
        .map_err(err)?
        .set_secondary_coord(x.0..x.1, a.0..a.1);
    let xf = tick_format(x.0, x.1);
    let yf = tick_format(y.0, y.1);
    let af = tick_format(a.0, a.1);
    chart
        .configure_mesh()
        .light_line_style(TRANSPARENT)
        .bold_line_style(GRID_COLOR)
        .axis_style(AXIS_COLOR)
        .label_style((FONT, LABEL_PX).into_font().color(&AXIS_COLOR))
        .axis_desc_style((FONT, DESC_PX).into_font())
        .x_label_formatter(&xf)
        .y_label_formatter(&yf)
        .x_desc(x_desc)
        .y_desc(WIND_DESC)
        .x_labels(10)
        .y_labels(7)
        .draw()
        .map_err(err)?;
    chart
        .configure_secondary_axes()
        .axis_style(AXIS_COLOR)
        .label_style((FONT, LABEL_PX).into_font().color(&AXIS_COLOR))
        .axis_desc_style((FONT, DESC_PX).into_font())
        .y_label_formatter(&af)
        .y_desc(ALTITUDE_DESC)
        .y_labels(7)
        .draw()
        .map_err(err)?;
    shade_powered(&mut chart, traces, y)?;
    chart
        .draw_series(LineSeries::new(
            points(&traj.t_s, &traj.wind_mps),
            line_style(color(one.color), 2),
        ))
        .map_err(err)?;
    chart
        .draw_secondary_series(dotted(points(&traj.t_s, &km), color(one.color)))
        .map_err(err)?;
    mark_deployments(&mut chart, traces, y)
}
