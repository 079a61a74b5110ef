//! The figure routes of `entry_3dof` jobs: `super` routes
//! `/dashboard/plots/{id}/{figure}.svg` of a 3-DOF job here, and
//! `/dashboard/compare/{figure}.svg` when the figure is a 3-DOF one
//! ([`FigureKind`]). The figures themselves are [`plots::entry_figure_svg`].

use axum::http::StatusCode;
use axum::response::Response;

use super::plots::{self, EntryFigure, EntryTrace};
use super::{label_of, labels_of, svg, svg_error, svg_message};
use crate::case::JobCase;
use crate::case::entry_3dof::Entry3dofCase;
use crate::entry_3dof::report::EntryResult;
use crate::store::JobRecord;
use crate::web::AppState;

/// Which jobs a compare figure overlays: the name of a 3-DOF figure that a
/// planar one shares (`alpha`, `q`, `heat_rate`, `load`, `mach`, `gamma`)
/// means the planar figure unless `kind=entry_3dof` says otherwise.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FigureKind {
    Planar,
    Entry3dof,
}

impl FigureKind {
    pub const ALL: [FigureKind; 2] = [FigureKind::Planar, FigureKind::Entry3dof];

    pub fn as_str(self) -> &'static str {
        match self {
            FigureKind::Planar => "planar",
            FigureKind::Entry3dof => crate::case::entry_3dof::PROBLEM,
        }
    }

    pub fn parse(s: &str) -> Option<FigureKind> {
        FigureKind::ALL.into_iter().find(|k| k.as_str() == s)
    }
}

/// A job's stored 3-DOF result (`None`: none yet).
async fn entry_result(state: &AppState, id: &str) -> Result<Option<EntryResult>, String> {
    let Some(text) = state
        .store
        .result_json(id)
        .await
        .map_err(|e| e.to_string())?
    else {
        return Ok(None);
    };
    serde_json::from_str(&text)
        .map(Some)
        .map_err(|e| format!("3-DOF result of job {id}: {e}"))
}

/// One 3-DOF job's figure.
pub(super) async fn job_plot(
    state: &AppState,
    job: &JobRecord,
    case: &Entry3dofCase,
    name: &str,
) -> Response {
    let Some(figure) = EntryFigure::from_slug(name) else {
        return svg_message(
            StatusCode::NOT_FOUND,
            &format!("no such figure for an {} job", job.problem),
            plots::HEIGHT,
        );
    };
    let result = match entry_result(state, &job.id).await {
        Ok(Some(r)) => r,
        Ok(None) => {
            return svg_message(
                StatusCode::CONFLICT,
                &format!("no result yet (job {})", job.status),
                plots::HEIGHT,
            );
        }
        Err(e) => return svg_error(e),
    };
    let trace = EntryTrace {
        label: label_of(job),
        color: 0,
        result: &result,
        case,
    };
    match plots::entry_figure_svg(figure, &[trace], &[]) {
        Ok(s) => svg(StatusCode::OK, s, job.is_terminal()),
        Err(e) => svg_error(e),
    }
}

/// A 3-DOF figure of several jobs overlaid; colour = position in `ids`.
/// Planar jobs among them are named in the legend as not overlaid.
pub(super) async fn compare_plot(
    state: &AppState,
    ids: &[String],
    figure: EntryFigure,
) -> Response {
    let mut loaded: Vec<(usize, JobRecord, Entry3dofCase, EntryResult)> = Vec::new();
    let mut planar: Vec<String> = Vec::new();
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
        let case = match &job.case {
            JobCase::Entry3dof(c) => c.clone(),
            JobCase::Planar(_) => {
                planar.push(label_of(&job));
                continue;
            }
        };
        match entry_result(state, id).await {
            Ok(Some(r)) => loaded.push((i, job, case, r)),
            Ok(None) => complete = false,
            // One unreadable result must not take the others down.
            Err(e) => {
                tracing::warn!(job_id = ?id, error = %e, "result left out of a comparison");
                complete = false;
            }
        }
    }
    if loaded.is_empty() {
        return svg_message(
            StatusCode::CONFLICT,
            "none of the selected jobs is a 3-DOF job with a result",
            plots::HEIGHT,
        );
    }
    let jobs: Vec<&JobRecord> = loaded.iter().map(|(_, j, _, _)| j).collect();
    let labels = labels_of(&jobs);
    let traces: Vec<EntryTrace> = loaded
        .iter()
        .zip(labels)
        .map(|((i, _, case, result), label)| EntryTrace {
            label,
            color: *i,
            result,
            case,
        })
        .collect();
    let all_final = complete && loaded.iter().all(|(_, j, _, _)| j.is_terminal());
    match plots::entry_figure_svg(figure, &traces, &planar) {
        Ok(s) => svg(StatusCode::OK, s, all_final),
        Err(e) => svg_error(e),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn figure_kinds_parse_their_names() {
        for k in FigureKind::ALL {
            assert_eq!(FigureKind::parse(k.as_str()), Some(k));
        }
        assert_eq!(FigureKind::parse("entry_3dof"), Some(FigureKind::Entry3dof));
        assert_eq!(FigureKind::parse("glide"), None);
    }
}
