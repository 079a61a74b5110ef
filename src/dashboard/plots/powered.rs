//! The powered terminal phase (`glide_parachute_powered`, docs/model.md §12):
//! the throttle and the thrust direction vs time over the powered phase, the
//! mass vs time over the whole flight (each phase's mass, a step where the
//! phase changes, falling as the propellant burns in the powered phase), and
//! the shade that marks the powered phase on the other figures. From the
//! stored trajectory (`throttle`, `thrust_direction_deg`, `mass_kg`,
//! `phase`); the browser draws the same (`assets/figures.js`).

use anyhow::Result;
use plotters::prelude::*;

use super::draw::{
    Area, Chart, LegendItem, SHADE_ALPHA, Sample, color, err, extent, line_style, padded,
    styled_chart,
};
use super::trajectory::{Column, Trace, mark_deployments, phase_span, time_range};
use crate::result::TrajectoryOut;

/// The `phase` value of the powered phase's nodes.
pub(super) const POWERED: &str = "powered";
/// The powered phase's shade (Tableau green; the parachute's, in the
/// browser, is the palette's orange).
pub(super) const POWERED_COLOR: RGBColor = RGBColor(0x2C, 0xA0, 0x2C);

/// Axis titles, with units and sign convention.
pub(super) const THROTTLE_DESC: &str = "throttle u (0 to 1 of full thrust)";
pub(super) const THRUST_DIRECTION_DESC: &str = "thrust direction φ (deg from horizontal, + up)";
pub(super) const MASS_DESC: &str = "mass m (kg)";

/// A figure of the powered phase only: its series and y axis.
pub(super) struct PoweredPanel {
    pub(super) y_desc: &'static str,
    pub(super) column: Column,
    /// Values always in view (the throttle's 0 and 1).
    pub(super) y_span: Option<(f64, f64)>,
}

/// The `(t, value)` points of `column` over the powered phase.
fn powered_points(traj: &TrajectoryOut, column: Column) -> Vec<(f64, f64)> {
    traj.t_s
        .iter()
        .zip(column(traj))
        .zip(&traj.phase)
        .filter(|((t, v), p)| p.as_str() == POWERED && t.is_finite() && v.is_finite())
        .map(|((&t, &v), _)| (t, v))
        .collect()
}

/// Whether `column` has a value on the powered phase (a result without
/// one, or stored before the series existed, has none).
pub(super) fn has_powered_data(traj: &TrajectoryOut, column: Column) -> bool {
    !powered_points(traj, column).is_empty()
}

/// Legend entry of the powered phase's shade, where a trace flies one.
pub(super) fn phase_legend(traces: &[Trace]) -> Vec<LegendItem> {
    let any = traces
        .iter()
        .any(|t| phase_span(&t.result.trajectory, POWERED).is_some());
    if !any {
        return Vec::new();
    }
    vec![LegendItem::new(
        "powered phase",
        POWERED_COLOR,
        Sample::Band,
    )]
}

/// Shade `(x_lo, x_hi)` over the y range `(y0, y1)` of `chart`, behind what follows.
fn shade(chart: &mut Chart, (x_lo, x_hi): (f64, f64), (y0, y1): (f64, f64)) -> Result<()> {
    chart
        .draw_series(std::iter::once(Rectangle::new(
            [(x_lo, y0), (x_hi, y1)],
            POWERED_COLOR.mix(SHADE_ALPHA).filled(),
        )))
        .map_err(err)?;
    Ok(())
}

/// Shade every trace's powered phase on a time panel (x is time, s).
pub(super) fn shade_powered(chart: &mut Chart, traces: &[Trace], y: (f64, f64)) -> Result<()> {
    for tr in traces {
        if let Some(span) = phase_span(&tr.result.trajectory, POWERED) {
            shade(chart, span, y)?;
        }
    }
    Ok(())
}

/// Shade every trace's powered phase on the altitude figure (x is range, km).
pub(super) fn shade_powered_range(
    chart: &mut Chart,
    traces: &[Trace],
    y: (f64, f64),
) -> Result<()> {
    for tr in traces {
        let traj = &tr.result.trajectory;
        let (lo, hi) = extent(
            traj.x_m
                .iter()
                .zip(&traj.phase)
                .filter(|(_, p)| p.as_str() == POWERED)
                .map(|(x, _)| x),
        );
        if lo <= hi {
            shade(chart, (lo / 1000.0, hi / 1000.0), y)?;
        }
    }
    Ok(())
}

/// The time range of the powered phases of every trace, padded.
fn powered_time_range(traces: &[Trace]) -> (f64, f64) {
    let spans: Vec<(f64, f64)> = traces
        .iter()
        .filter_map(|t| phase_span(&t.result.trajectory, POWERED))
        .collect();
    let (lo, _) = extent(spans.iter().map(|s| &s.0));
    let (_, hi) = extent(spans.iter().map(|s| &s.1));
    padded(lo, hi, 0.02)
}

/// One powered-phase series of every trace vs time, over the powered phase only.
pub(super) fn draw_powered_panel(
    area: &Area,
    traces: &[Trace],
    panel: &PoweredPanel,
    x_desc: &str,
) -> Result<()> {
    let series: Vec<Vec<(f64, f64)>> = traces
        .iter()
        .map(|t| powered_points(&t.result.trajectory, panel.column))
        .collect();
    let (mut lo, mut hi) = extent(series.iter().flatten().map(|(_, v)| v));
    if let Some((a, b)) = panel.y_span {
        (lo, hi) = (lo.min(a), hi.max(b));
    }
    let y = padded(lo, hi, 0.06);
    let x = powered_time_range(traces);
    let mut chart = styled_chart(area, x, y, Some(x_desc), panel.y_desc)?;
    for (tr, pts) in traces.iter().zip(series) {
        chart
            .draw_series(LineSeries::new(pts, line_style(color(tr.color), 2)))
            .map_err(err)?;
    }
    Ok(())
}

/// The mass of a trajectory as drawn: through every node, with a vertical
/// step where the phase changes (each phase flies its own mass), at the
/// later node's time.
pub(super) fn mass_points(traj: &TrajectoryOut) -> Vec<(f64, f64)> {
    let (t, m) = (&traj.t_s, &traj.mass_kg);
    let mut out = Vec::with_capacity(t.len() + 2);
    for i in 0..t.len().min(m.len()) {
        if i > 0 && traj.phase.get(i) != traj.phase.get(i - 1) {
            let (later, earlier) = if t[i] > t[i - 1] {
                (i, i - 1)
            } else {
                (i - 1, i)
            };
            out.push((t[later], m[earlier]));
        }
        out.push((t[i], m[i]));
    }
    out.retain(|(t, m)| t.is_finite() && m.is_finite());
    out
}

/// The mass of every trace vs time over the whole flight.
pub(super) fn draw_mass(area: &Area, traces: &[Trace], x_desc: &str) -> Result<()> {
    let series: Vec<Vec<(f64, f64)>> = traces
        .iter()
        .map(|t| mass_points(&t.result.trajectory))
        .collect();
    let (lo, hi) = extent(series.iter().flatten().map(|(_, m)| m));
    let y = padded(lo, hi, 0.06);
    let mut chart = styled_chart(area, time_range(traces), y, Some(x_desc), MASS_DESC)?;
    shade_powered(&mut chart, traces, y)?;
    for (tr, pts) in traces.iter().zip(series) {
        chart
            .draw_series(LineSeries::new(pts, line_style(color(tr.color), 2)))
            .map_err(err)?;
    }
    mark_deployments(&mut chart, traces, y)
}
