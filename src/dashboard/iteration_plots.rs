//! The figure routes drawn from stored iteration histories rather than from
//! a result: `convergence` (one job) and the [`History`] figures (`cone`,
//! `chute`, `step`; one job or a comparison). `super` routes
//! `/dashboard/plots/{id}/{figure}.svg` and `/dashboard/compare/{figure}.svg`
//! here when `{figure}` is one of them.

use axum::http::StatusCode;
use axum::response::Response;

use super::plots::{self, History, Run};
use super::{label_of, labels_of, svg, svg_error, svg_message};
use crate::result::ProgressEvent;
use crate::store::JobRecord;
use crate::web::AppState;

/// Most iterations a figure reads.
const MAX_ITERATIONS: u32 = 100_000;
/// Most iterations a figure draws per job: a longer history is thinned.
const MAX_DRAWN: usize = 4000;

/// Thin a long iteration history for drawing (keeps the first and last).
fn thin(events: Vec<ProgressEvent>, max: usize) -> Vec<ProgressEvent> {
    if events.len() <= max {
        return events;
    }
    let step = events.len().div_ceil(max);
    let last = events.len() - 1;
    events
        .into_iter()
        .enumerate()
        .filter(|(i, _)| i.is_multiple_of(step) || *i == last)
        .map(|(_, e)| e)
        .collect()
}

/// One job's iteration figure, or `None` when `name` is not one.
pub(super) async fn job_plot(state: &AppState, job: &JobRecord, name: &str) -> Option<Response> {
    // `None`: the convergence figure; it has one job only.
    let history = match name {
        "convergence" => None,
        other => Some(History::from_slug(other)?),
    };
    let size = history.map_or(plots::CONV_SIZE, History::size);
    let events = match state.store.iterations(&job.id, None, MAX_ITERATIONS).await {
        Ok(ev) => thin(ev, MAX_DRAWN),
        Err(e) => return Some(svg_error(e)),
    };
    if events.is_empty() && job.is_terminal() {
        let message = format!(
            "no iterations recorded: the job ended {} before its first iteration",
            job.status.as_str().replace('_', " ")
        );
        return Some(svg(
            StatusCode::OK,
            plots::message_svg_sized(&message, size),
            true,
        ));
    }
    let drawn = match history {
        None => plots::convergence_svg(&events),
        Some(h) => {
            let run = Run {
                label: label_of(job),
                color: 0,
                events: &events,
            };
            plots::history_svg(h, &[run])
        }
    };
    // Not cached (the convergence figure never was): a running job adds iterations.
    Some(match drawn {
        Ok(s) => svg(StatusCode::OK, s, false),
        Err(e) => svg_error(e),
    })
}

/// A history figure of several jobs overlaid; colour = position in `ids`.
pub(super) async fn compare_plot(state: &AppState, ids: &[String], history: History) -> Response {
    let mut loaded: Vec<(usize, JobRecord, Vec<ProgressEvent>)> = Vec::new();
    let mut complete = true;
    for (i, id) in ids.iter().enumerate() {
        let job = match state.store.job(id).await {
            Ok(Some(j)) => j,
            Ok(None) => {
                complete = false;
                continue;
            }
            Err(e) => return svg_error(e),
        };
        match state.store.iterations(id, None, MAX_ITERATIONS).await {
            Ok(ev) if !ev.is_empty() => loaded.push((i, job, thin(ev, MAX_DRAWN))),
            Ok(_) => complete = false,
            // As for the trajectory figures: one unreadable history must not
            // take the others down.
            Err(e) => {
                tracing::warn!(job_id = ?id, error = %e, "history left out of a comparison");
                complete = false;
            }
        }
    }
    if loaded.is_empty() {
        return svg_message(
            StatusCode::CONFLICT,
            "none of the selected jobs has an iteration",
            plots::HEIGHT,
        );
    }
    let jobs: Vec<&JobRecord> = loaded.iter().map(|(_, j, _)| j).collect();
    let runs: Vec<Run> = loaded
        .iter()
        .zip(labels_of(&jobs))
        .map(|((i, _, events), label)| Run {
            label,
            color: *i,
            events,
        })
        .collect();
    let all_final = complete && jobs.iter().all(|j| j.is_terminal());
    match plots::history_svg(history, &runs) {
        Ok(s) => svg(StatusCode::OK, s, all_final),
        Err(e) => svg_error(e),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn thinning_keeps_ends() {
        let ev: Vec<ProgressEvent> = (0..10_001).map(ProgressEvent::sample).collect();
        let t = thin(ev, MAX_DRAWN);
        assert!(t.len() <= MAX_DRAWN + 1);
        assert_eq!(t.first().unwrap().iteration, 0);
        assert_eq!(t.last().unwrap().iteration, 10_000);
    }
}
