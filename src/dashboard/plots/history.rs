//! The per-iteration histories of the design variables and of the step
//! scale, from the stored iteration events: the cone half-angle δc, the
//! parachute diameter D0 beside the deployment time t_s1 (a coupled job), and
//! the step scale on a log scale. One job, or several overlaid in their
//! palette colours (the browser's twins are in `assets/figures.js`).

use anyhow::Result;
use plotters::prelude::*;

use super::draw::{
    Area, HEIGHT, LegendItem, Sample, WIDTH, color, err, extent, legend_strip, line_style,
    log_range, message_svg_sized, padded, styled_chart, styled_log_chart,
};
use crate::result::ProgressEvent;

/// The iteration-history figures beside the convergence figure.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum History {
    /// Cone half-angle δc per iteration.
    Cone,
    /// Parachute diameter D0 and deployment time t_s1 per iteration, side by side.
    Chute,
    /// The step scale per iteration, log scale.
    Step,
}

impl History {
    pub const ALL: [History; 3] = [History::Cone, History::Chute, History::Step];

    /// The name used in URLs (`/dashboard/plots/{id}/{slug}.svg`, `/dashboard/compare/{slug}.svg`).
    pub fn slug(self) -> &'static str {
        match self {
            History::Cone => "cone",
            History::Chute => "chute",
            History::Step => "step",
        }
    }

    pub fn from_slug(s: &str) -> Option<History> {
        History::ALL.into_iter().find(|h| h.slug() == s)
    }

    /// The pixel size: D0 and t_s1 side by side make a wide one, like vx and vy.
    pub fn size(self) -> (u32, u32) {
        match self {
            History::Chute => (2 * WIDTH, HEIGHT),
            _ => (WIDTH, HEIGHT),
        }
    }
}

/// One job's iteration history drawn on a figure.
#[derive(Debug, Clone)]
pub struct Run<'a> {
    /// Legend label (the job's name or id).
    pub label: String,
    /// Palette index.
    pub color: usize,
    pub events: &'a [ProgressEvent],
}

const ITERATION_DESC: &str = "iteration";
const CONE_DESC: &str = "cone half-angle δc (deg)";
const D0_DESC: &str = "parachute diameter D0 (m)";
const TS_DESC: &str = "deployment time t_s1 (s)";
const STEP_DESC: &str = "step scale (–)   [log scale]";

type Pick = fn(&ProgressEvent) -> Option<f64>;

fn cone(e: &ProgressEvent) -> Option<f64> {
    Some(e.design.cone_half_angle_deg)
}
fn d0(e: &ProgressEvent) -> Option<f64> {
    e.design.parachute_diameter_m
}
fn ts(e: &ProgressEvent) -> Option<f64> {
    e.design.switch_time_s
}
fn step(e: &ProgressEvent) -> Option<f64> {
    Some(e.step_scale).filter(|s| *s > 0.0)
}

/// `(iteration, value)` of one run where the value is finite.
fn series(run: &Run, pick: Pick) -> Vec<(f64, f64)> {
    run.events
        .iter()
        .filter_map(|e| pick(e).map(|v| (e.iteration as f64, v)))
        .filter(|(_, v)| v.is_finite())
        .collect()
}

/// The iteration axis of every run: from 0, at least one iteration wide.
fn iteration_range(runs: &[Run]) -> (f64, f64) {
    let its: Vec<f64> = runs
        .iter()
        .flat_map(|r| r.events.iter().map(|e| e.iteration as f64))
        .collect();
    let (lo, hi) = extent(&its);
    if lo > hi {
        return (0.0, 1.0);
    }
    (lo.min(0.0), hi.max(lo + 1.0))
}

/// One linear panel of `pick` for every run.
fn draw_linear(area: &Area, runs: &[Run], pick: Pick, y_desc: &str) -> Result<()> {
    let data: Vec<Vec<(f64, f64)>> = runs.iter().map(|r| series(r, pick)).collect();
    let (lo, hi) = extent(data.iter().flatten().map(|(_, v)| v));
    let y = padded(lo, hi, 0.06);
    let mut chart = styled_chart(area, iteration_range(runs), y, Some(ITERATION_DESC), y_desc)?;
    for (run, pts) in runs.iter().zip(data) {
        chart
            .draw_series(LineSeries::new(pts, line_style(color(run.color), 2)))
            .map_err(err)?;
    }
    Ok(())
}

/// The step scale of every run on a log axis (non-positive steps left out).
fn draw_step(area: &Area, runs: &[Run]) -> Result<()> {
    let data: Vec<Vec<(f64, f64)>> = runs.iter().map(|r| series(r, step)).collect();
    let (lo, hi) = log_range(data.iter().flatten().map(|(_, v)| *v), (1e-3, 1.0));
    // A little past the whole decades: plotters labels no tick on the edge
    // of a log axis, and a constant step scale spans a single decade.
    let y = (lo * 0.8, hi * 1.25);
    let mut chart = styled_log_chart(area, iteration_range(runs), y, ITERATION_DESC, STEP_DESC)?;
    for (run, pts) in runs.iter().zip(data) {
        chart
            .draw_series(LineSeries::new(pts, line_style(color(run.color), 2)))
            .map_err(err)?;
    }
    Ok(())
}

/// One history figure for one or more jobs, overlaid.
pub fn history_svg(figure: History, runs: &[Run]) -> Result<String> {
    let size = figure.size();
    if runs.iter().all(|r| r.events.is_empty()) {
        return Ok(message_svg_sized("waiting for the first iteration…", size));
    }
    if figure == History::Chute && !runs.iter().any(|r| !series(r, d0).is_empty()) {
        return Ok(message_svg_sized(
            "no parachute: D0 and t_s1 are design variables of a coupled (glide + parachute) job",
            size,
        ));
    }
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, size).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let legend: Vec<LegendItem> = runs
            .iter()
            .map(|r| LegendItem::new(r.label.clone(), color(r.color), Sample::Line))
            .collect();
        let body = legend_strip(&root, &legend)?;
        match figure {
            History::Cone => draw_linear(&body, runs, cone, CONE_DESC)?,
            History::Chute => {
                let (w, _) = body.dim_in_pixel();
                let (left, right) = body.split_horizontally(w / 2);
                draw_linear(&left, runs, d0, D0_DESC)?;
                draw_linear(&right, runs, ts, TS_DESC)?;
            }
            History::Step => draw_step(&body, runs)?,
        }
        root.present().map_err(err)?;
    }
    Ok(buf)
}
