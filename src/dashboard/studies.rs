//! The dashboard's study figures: mass, each design parameter and
//! max Q against the swept parameter, one line per value of a second swept
//! parameter, the threshold marked. SVG drawn server-side by plotters, like
//! the job figures in [`super::plots`].
//!
//! `GET /dashboard/studies/{id}/{figure}.svg`, `{figure}` one of
//! [`STUDY_FIGURES`]; `/studies` and `/studies/{id}` are pages of the shell.

use anyhow::{Result, anyhow};
use axum::extract::{Path, State};
use axum::http::StatusCode;
use axum::response::Response;
use axum::routing::get;
use plotters::prelude::*;

use super::plots::{self, color};
use crate::case::ProblemKind;
use crate::store::studies::PointRecord;
use crate::study::{PointRow, number};
use crate::web::{AppState, Route};

/// Slugs of the study figures, with their axis titles.
pub const STUDY_FIGURES: [(&str, &str); 5] = [
    ("mass", "total mass (kg)"),
    ("cone_half_angle_deg", "cone half-angle δc (deg)"),
    ("parachute_diameter_m", "parachute diameter D0 (m)"),
    ("switch_time_s", "deployment time t_s1 (s)"),
    ("max_q_pa", "max dynamic pressure (Pa)"),
];

/// The study pages (the shell, public) and figures (read the store).
pub fn routes() -> Vec<Route> {
    vec![
        Route::public("/studies", get(super_page)),
        Route::public("/studies/{id}", get(super_page_id)),
        Route::identity("/dashboard/studies/{id}/{figure}", get(study_plot)),
    ]
}

async fn super_page() -> Response {
    super::html_page()
}

async fn super_page_id(Path(_id): Path<String>) -> Response {
    super::html_page()
}

/// One line of a study figure.
#[derive(Debug, Clone)]
pub struct Line {
    pub label: String,
    pub color: usize,
    /// `(x, y, succeeded)`, in x order.
    pub points: Vec<(f64, f64, bool)>,
}

fn y_of(row: &PointRow, figure: &str) -> Option<f64> {
    let d = row.design;
    match figure {
        "mass" => row.mass_kg,
        "cone_half_angle_deg" => d.and_then(|d| d.cone_half_angle_deg),
        "parachute_diameter_m" => d.and_then(|d| d.parachute_diameter_m),
        "switch_time_s" => d.and_then(|d| d.switch_time_s),
        "max_q_pa" => row.max_q_pa,
        _ => None,
    }
}

/// The lines of a figure: x = the first swept path, one line per value of
/// the other paths (in order of appearance).
pub fn lines(paths: &[String], rows: &[PointRow], figure: &str) -> Vec<Line> {
    let Some(x_path) = paths.first() else {
        return Vec::new();
    };
    let mut out: Vec<(String, Line)> = Vec::new();
    for r in rows {
        let (Some(x), Some(y)) = (r.value(x_path), y_of(r, figure)) else {
            continue;
        };
        let key: Vec<String> = paths[1..]
            .iter()
            .map(|p| {
                format!(
                    "{p} = {}",
                    r.value(p).map_or(serde_json::Value::Null, number)
                )
            })
            .collect();
        let key = key.join(", ");
        let n = out.len();
        let line = match out.iter_mut().find(|(k, _)| *k == key) {
            Some((_, l)) => l,
            None => {
                out.push((
                    key.clone(),
                    Line {
                        label: if key.is_empty() { "points".into() } else { key },
                        color: n,
                        points: Vec::new(),
                    },
                ));
                &mut out[n].1
            }
        };
        line.points.push((x, y, r.status.is_success()));
    }
    for (_, l) in &mut out {
        l.points.sort_by(|a, b| a.0.total_cmp(&b.0));
    }
    out.into_iter().map(|(_, l)| l).collect()
}

fn err<E: std::fmt::Display>(e: E) -> anyhow::Error {
    anyhow!("{e}")
}

fn padded(lo: f64, hi: f64) -> (f64, f64) {
    if !(lo.is_finite() && hi.is_finite()) {
        return (0.0, 1.0);
    }
    let span = hi - lo;
    let pad = if span > 0.0 {
        0.08 * span
    } else {
        (lo.abs() * 0.01).max(0.5)
    };
    (lo - pad, hi + pad)
}

/// A study figure: `lines` against `x_desc`, `threshold` as a vertical line.
pub fn study_svg(
    x_desc: &str,
    y_desc: &str,
    lines: &[Line],
    threshold: Option<f64>,
) -> Result<String> {
    let all: Vec<(f64, f64)> = lines
        .iter()
        .flat_map(|l| l.points.iter().map(|p| (p.0, p.1)))
        .collect();
    if all.is_empty() {
        return Ok(plots::message_svg("no finished points yet", plots::HEIGHT));
    }
    let mut xs: Vec<f64> = all.iter().map(|p| p.0).collect();
    if let Some(t) = threshold {
        xs.push(t);
    }
    let x = padded(
        xs.iter().copied().fold(f64::INFINITY, f64::min),
        xs.iter().copied().fold(f64::NEG_INFINITY, f64::max),
    );
    let y = padded(
        all.iter().map(|p| p.1).fold(f64::INFINITY, f64::min),
        all.iter().map(|p| p.1).fold(f64::NEG_INFINITY, f64::max),
    );
    let mut buf = String::new();
    {
        let root =
            SVGBackend::with_string(&mut buf, (plots::WIDTH, plots::HEIGHT)).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let mut chart = ChartBuilder::on(&root)
            .margin_top(12)
            .margin_right(22)
            .margin_left(8)
            .x_label_area_size(46)
            .y_label_area_size(76)
            .build_cartesian_2d(x.0..x.1, y.0..y.1)
            .map_err(err)?;
        chart
            .configure_mesh()
            .light_line_style(TRANSPARENT)
            .bold_line_style(RGBColor(0xE4, 0xE7, 0xEB))
            .axis_style(RGBColor(0x55, 0x5B, 0x66))
            .label_style(("sans-serif", 13).into_font())
            .axis_desc_style(("sans-serif", 14).into_font())
            .x_desc(x_desc)
            .y_desc(y_desc)
            .x_labels(8)
            .y_labels(7)
            .draw()
            .map_err(err)?;
        if let Some(t) = threshold {
            let style = ShapeStyle::from(&RGBColor(0x33, 0x33, 0x33)).stroke_width(2);
            chart
                .draw_series(DashedLineSeries::new(vec![(t, y.0), (t, y.1)], 6, 4, style))
                .map_err(err)?
                .label(format!("threshold {}", number(t)))
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], style));
        }
        for l in lines {
            let c = color(l.color);
            let style = ShapeStyle::from(&c).stroke_width(2);
            let pts: Vec<(f64, f64)> = l.points.iter().map(|p| (p.0, p.1)).collect();
            chart
                .draw_series(LineSeries::new(pts, style))
                .map_err(err)?
                .label(l.label.clone())
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], style));
            chart
                .draw_series(l.points.iter().map(|&(px, py, ok)| {
                    if ok {
                        Circle::new((px, py), 4, c.filled()).into_dyn()
                    } else {
                        Cross::new((px, py), 5, ShapeStyle::from(&c).stroke_width(2)).into_dyn()
                    }
                }))
                .map_err(err)?;
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(RGBColor(0xC8, 0xCC, 0xD2))
            .label_font(("sans-serif", 13).into_font())
            .position(SeriesLabelPosition::UpperRight)
            .draw()
            .map_err(err)?;
        root.present().map_err(err)?;
    }
    Ok(buf)
}

async fn study_plot(
    State(state): State<AppState>,
    Path((id, file)): Path<(String, String)>,
) -> Response {
    let name = super::figure_name(&file);
    let Some((_, y_desc)) = STUDY_FIGURES.iter().find(|(s, _)| *s == name) else {
        return super::svg_message(StatusCode::NOT_FOUND, "no such figure", plots::HEIGHT);
    };
    let st = match state.store.study(&id).await {
        Ok(Some(s)) => s,
        Ok(None) => {
            return super::svg_message(StatusCode::NOT_FOUND, "no such study", plots::HEIGHT);
        }
        Err(e) => return super::svg_error(e),
    };
    if st.spec.base_case.problem() == ProblemKind::Glide
        && matches!(name, "parachute_diameter_m" | "switch_time_s")
    {
        return super::svg_message(
            StatusCode::NOT_FOUND,
            "a glide study has no parachute",
            plots::HEIGHT,
        );
    }
    let points = match state.store.study_points(&id).await {
        Ok(p) => p,
        Err(e) => return super::svg_error(e),
    };
    let rows: Vec<PointRow> = points
        .iter()
        .filter(|p| p.is_final())
        .map(PointRecord::row)
        .collect();
    let paths = st.spec.paths();
    let ls = lines(&paths, &rows, name);
    let threshold = st
        .threshold
        .as_ref()
        .and_then(|t| t["largest_succeeded"].as_f64());
    let x_desc = paths.first().cloned().unwrap_or_default();
    match study_svg(&x_desc, y_desc, &ls, threshold) {
        Ok(s) => super::svg(StatusCode::OK, s, st.status.is_terminal()),
        Err(e) => super::svg_error(e),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::status::JobStatus;
    use serde_json::json;

    fn row(q: f64, w: f64, mass: f64, status: JobStatus) -> PointRow {
        PointRow {
            index: 0,
            values: json!({"constraints.q_max_pa": q, "wind.scale": w}),
            job_id: None,
            status,
            iterations: Some(1),
            mass_kg: Some(mass),
            objective_value: None,
            max_q_pa: Some(q),
            design: None,
            wall_s: None,
            start: None,
            retry_job_id: None,
            attempt_job_ids: Vec::new(),
        }
    }

    #[test]
    fn one_line_per_value_of_the_second_parameter() {
        let paths = vec!["constraints.q_max_pa".to_string(), "wind.scale".to_string()];
        let rows = vec![
            row(500.0, 0.0, 3.0, JobStatus::Converged),
            row(500.0, 0.5, 4.0, JobStatus::Stalled),
            row(400.0, 0.0, 5.0, JobStatus::Infeasible),
            row(400.0, 0.5, 6.0, JobStatus::Converged),
        ];
        let ls = lines(&paths, &rows, "mass");
        assert_eq!(ls.len(), 2);
        assert_eq!(ls[0].label, "wind.scale = 0");
        assert_eq!(ls[0].points, vec![(400.0, 5.0, false), (500.0, 3.0, true)]);
        let svg = study_svg("constraints.q_max_pa", "mass", &ls, Some(450.0)).unwrap();
        assert!(
            svg.starts_with("<svg") && svg.contains("threshold 450"),
            "{svg}"
        );
        assert!(svg.contains("wind.scale = 0.5"));
    }
}
