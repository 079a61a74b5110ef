//! The observer of a solve with pre-solves: each stage's iterations reach
//! the caller's observer named by their stage and numbered on one row
//! sequence across the stages, so a history reads in the order it ran.

use super::Observer;
use crate::result::{ProgressEvent, SolveStage};

pub(super) struct Stages<'a> {
    inner: &'a mut dyn Observer,
    /// The next row number.
    rows: u32,
    /// The stage now running.
    pub stage: SolveStage,
}

impl<'a> Stages<'a> {
    pub fn new(inner: &'a mut dyn Observer) -> Stages<'a> {
        Stages {
            inner,
            rows: 0,
            stage: SolveStage::Main,
        }
    }
}

impl Observer for Stages<'_> {
    fn observe_iter(&mut self, event: &ProgressEvent) {
        // The run numbers its own iterations from 0: that is the stage's.
        let ev = ProgressEvent {
            iteration: self.rows,
            stage: self.stage,
            stage_iteration: event.iteration,
            ..event.clone()
        };
        self.rows = self.rows.saturating_add(1);
        self.inner.observe_iter(&ev);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_run_on_across_stages_and_each_stage_counts_its_own() {
        let mut seen = Vec::new();
        let mut sink = |e: &ProgressEvent| seen.push((e.iteration, e.stage, e.stage_iteration));
        let mut stages = Stages::new(&mut sink);
        stages.stage = SolveStage::Presolve;
        stages.observe_iter(&ProgressEvent::sample(0));
        stages.observe_iter(&ProgressEvent::sample(1));
        stages.stage = SolveStage::PresolveBounded;
        stages.observe_iter(&ProgressEvent::sample(0));
        stages.stage = SolveStage::Main;
        stages.observe_iter(&ProgressEvent::sample(0));
        assert_eq!(
            seen,
            vec![
                (0, SolveStage::Presolve, 0),
                (1, SolveStage::Presolve, 1),
                (2, SolveStage::PresolveBounded, 0),
                (3, SolveStage::Main, 0),
            ]
        );
    }
}
