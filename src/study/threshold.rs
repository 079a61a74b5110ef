//! The feasibility threshold: the largest value of one case parameter at
//! which the solve still succeeds, by continuation with warm starts (the
//! thesis' Tables 6-7 to 6-9).
//!
//! Start at `start` (from the built-in guess). After a success, step up by
//! the current step, warm-starting from the last success, and let the step
//! double back towards `step`. After a failure, halve the step (down to
//! `min_step`) and retry from the last success. When a `min_step` step fails
//! from the last success, try that value once more from the built-in guess;
//! if that fails too, the search ends. It also ends at `max`.
//!
//! A success short of converged (`stalled`: the entry constraints met, the
//! optimum not proven) is retried at the same value before the search goes
//! on: from the nearest converged attempt, when that is not where it
//! started, then from the built-in guess. The first retry that converges
//! becomes the success the search continues from.
//!
//! [`ThresholdSearch`] is a pure state machine: [`ThresholdSearch::next`]
//! says what to run, [`ThresholdSearch::record`] takes its outcome. Replaying
//! stored outcomes into a fresh search restores it exactly (how the service
//! resumes a search after a restart).

use serde::{Deserialize, Serialize};

use crate::status::JobStatus;

/// Most attempts one search makes.
pub const MAX_ATTEMPTS: usize = 1000;

/// The search's parameters (`sweep` of a threshold study).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ThresholdSpec {
    pub path: String,
    pub start: f64,
    pub step: f64,
    pub min_step: f64,
    pub max: f64,
}

/// How an attempt starts.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Start {
    /// The built-in first guess.
    Guess,
    /// The last successful attempt's result.
    Warm,
}

impl Start {
    pub fn as_str(self) -> &'static str {
        match self {
            Start::Guess => "guess",
            Start::Warm => "warm",
        }
    }

    pub fn parse(s: &str) -> Option<Start> {
        match s {
            "guess" => Some(Start::Guess),
            "warm" => Some(Start::Warm),
            _ => None,
        }
    }
}

/// One solve the search asks for.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Attempt {
    pub value: f64,
    pub start: Start,
    /// For [`Start::Warm`]: the index (in attempt order) of the success to start from.
    pub from: Option<usize>,
}

/// The first value that failed, and how.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FirstFailed {
    pub value: f64,
    pub status: JobStatus,
}

/// Where the search ended (or stands, while it runs).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ThresholdOutcome {
    pub path: String,
    pub largest_succeeded: Option<f64>,
    /// Index of the attempt that reached it.
    pub largest_succeeded_index: Option<usize>,
    pub first_failed: Option<FirstFailed>,
    /// Whether the search has ended.
    pub finished: bool,
    /// Whether it ended because it reached `max`.
    pub reached_max: bool,
}

/// What to do next.
#[derive(Debug, Clone, PartialEq)]
pub enum Next {
    Run(Attempt),
    Done(ThresholdOutcome),
}

/// The continuation state machine.
#[derive(Debug, Clone)]
pub struct ThresholdSearch {
    spec: ThresholdSpec,
    /// `(value, index)` of the last success.
    last: Option<(f64, usize)>,
    step: f64,
    /// Attempts recorded so far, with whether each succeeded and its status.
    history: Vec<(Attempt, bool, JobStatus)>,
    /// The status of the warm attempt a guess retry follows.
    warm_failure: Option<JobStatus>,
    /// `(value, index)` of the last converged attempt.
    converged: Option<(f64, usize)>,
    /// Retries still to run of a stalled success, in order.
    retries: Vec<Attempt>,
    /// The stalled value reached `max`: finish once its retries are done.
    max_after_retries: bool,
    done: Option<ThresholdOutcome>,
}

/// Values on a 1e-9 grid, so that steps add up exactly.
fn snap(v: f64) -> f64 {
    (v * 1e9).round() / 1e9
}

impl ThresholdSearch {
    pub fn new(spec: ThresholdSpec) -> ThresholdSearch {
        let step = spec.step;
        ThresholdSearch {
            spec,
            last: None,
            step,
            history: Vec::new(),
            warm_failure: None,
            converged: None,
            retries: Vec::new(),
            max_after_retries: false,
            done: None,
        }
    }

    pub fn spec(&self) -> &ThresholdSpec {
        &self.spec
    }

    /// The attempts recorded so far.
    pub fn attempts(&self) -> usize {
        self.history.len()
    }

    /// The current step.
    pub fn step(&self) -> f64 {
        self.step
    }

    /// The next solve to run, or the outcome once the search has ended.
    pub fn next(&self) -> Next {
        if let Some(d) = &self.done {
            return Next::Done(d.clone());
        }
        if let Some(a) = self.retries.first() {
            return Next::Run(*a);
        }
        let Some((last, idx)) = self.last else {
            return Next::Run(Attempt {
                value: self.spec.start,
                start: Start::Guess,
                from: None,
            });
        };
        if let Some((a, false, _)) = self.history.last()
            && a.start == Start::Warm
            && self.warm_failure.is_some()
        {
            // A min_step failure from the last success: the built-in guess, same value.
            return Next::Run(Attempt {
                value: a.value,
                start: Start::Guess,
                from: None,
            });
        }
        Next::Run(Attempt {
            value: snap((last + self.step).min(self.spec.max)),
            start: Start::Warm,
            from: Some(idx),
        })
    }

    /// The outcome so far (final once [`ThresholdSearch::next`] says `Done`).
    pub fn outcome(&self) -> ThresholdOutcome {
        if let Some(d) = &self.done {
            return d.clone();
        }
        ThresholdOutcome {
            path: self.spec.path.clone(),
            largest_succeeded: self.last.map(|l| l.0),
            largest_succeeded_index: self.last.map(|l| l.1),
            first_failed: None,
            finished: false,
            reached_max: false,
        }
    }

    fn finish(&mut self, first_failed: Option<FirstFailed>, reached_max: bool) {
        self.done = Some(ThresholdOutcome {
            path: self.spec.path.clone(),
            largest_succeeded: self.last.map(|l| l.0),
            largest_succeeded_index: self.last.map(|l| l.1),
            first_failed,
            finished: true,
            reached_max,
        });
    }

    /// Record the outcome of the attempt [`ThresholdSearch::next`] asked for.
    pub fn record(&mut self, attempt: Attempt, success: bool, status: JobStatus) {
        if self.done.is_some() {
            return;
        }
        let index = self.history.len();
        self.history.push((attempt, success, status));
        let min_step = self.spec.min_step;
        let converged = status == JobStatus::Converged;
        if converged {
            self.converged = Some((attempt.value, index));
        }
        if !self.retries.is_empty() {
            self.retries.remove(0);
            if converged {
                self.last = Some((attempt.value, index));
                self.retries.clear();
            }
            if self.retries.is_empty() && self.max_after_retries {
                self.finish(None, true);
            }
        } else if success {
            self.last = Some((attempt.value, index));
            if attempt.start == Start::Warm || attempt.value != self.spec.start {
                self.step = snap((2.0 * self.step).min(self.spec.step));
            }
            self.warm_failure = None;
            if !converged {
                self.retries = self.retries_of(attempt);
            }
            if attempt.value >= self.spec.max {
                if self.retries.is_empty() {
                    self.finish(None, true);
                } else {
                    self.max_after_retries = true;
                }
            }
        } else if self.last.is_none() {
            // The start itself failed.
            self.finish(
                Some(FirstFailed {
                    value: attempt.value,
                    status,
                }),
                false,
            );
        } else if attempt.start == Start::Guess {
            // The min_step value failed from the last success and from the guess.
            // The warm attempt's failure says more, unless it only left the model.
            let status = match self.warm_failure.take() {
                Some(warm) if warm != JobStatus::OutOfModel => warm,
                _ => status,
            };
            self.finish(
                Some(FirstFailed {
                    value: attempt.value,
                    status,
                }),
                false,
            );
        } else if self.step > min_step + 1e-12 {
            self.step = snap((self.step / 2.0).max(min_step));
        } else {
            self.warm_failure = Some(status);
        }
        if self.done.is_none() && self.history.len() >= MAX_ATTEMPTS {
            self.finish(None, false);
        }
    }

    /// The retries of a stalled success: from the nearest converged
    /// attempt (if it did not start there), then from the guess (if it did
    /// not start from it).
    fn retries_of(&self, stalled: Attempt) -> Vec<Attempt> {
        let neighbour = self
            .converged
            .filter(|&(_, i)| stalled.start == Start::Guess || stalled.from != Some(i))
            .map(|(_, i)| Attempt {
                value: stalled.value,
                start: Start::Warm,
                from: Some(i),
            });
        let guess = (stalled.start == Start::Warm).then_some(Attempt {
            value: stalled.value,
            start: Start::Guess,
            from: None,
        });
        neighbour.into_iter().chain(guess).collect()
    }

    /// Run the whole search with `solve(attempt) -> (success, status)`.
    pub fn run(mut self, mut solve: impl FnMut(&Attempt) -> (bool, JobStatus)) -> ThresholdOutcome {
        loop {
            match self.next() {
                Next::Done(o) => return o,
                Next::Run(a) => {
                    let (ok, status) = solve(&a);
                    self.record(a, ok, status);
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spec(step: f64, min_step: f64, max: f64) -> ThresholdSpec {
        ThresholdSpec {
            path: "wind.scale".into(),
            start: 0.0,
            step,
            min_step,
            max,
        }
    }

    /// Run against a problem that succeeds up to `limit` (warm) and records the trail.
    fn trail(
        s: ThresholdSpec,
        limit: f64,
        guess_limit: f64,
    ) -> (ThresholdOutcome, Vec<(f64, Start)>) {
        let mut seen = Vec::new();
        let o = ThresholdSearch::new(s).run(|a| {
            seen.push((a.value, a.start));
            let ok = match a.start {
                Start::Warm => a.value <= limit,
                Start::Guess => a.value <= guess_limit,
            };
            (
                ok,
                if ok {
                    JobStatus::Converged
                } else {
                    JobStatus::Infeasible
                },
            )
        });
        (o, seen)
    }

    #[test]
    fn steps_halve_on_failure_and_double_back_after_success() {
        let (o, seen) = trail(spec(0.05, 0.01, 2.0), 0.13, 0.0);
        assert_eq!(o.largest_succeeded, Some(0.125));
        assert_eq!(
            o.first_failed,
            Some(FirstFailed {
                value: 0.135,
                status: JobStatus::Infeasible
            })
        );
        assert!(o.finished && !o.reached_max);
        let values: Vec<f64> = seen.iter().map(|s| s.0).collect();
        // 0 (guess), 0.05, 0.10, 0.15 fails, 0.125, 0.175 fails (step back to 0.05),
        // 0.15 fails (0.025), 0.1375 fails (0.0125), 0.135 fails (0.01), guess 0.135 fails.
        assert_eq!(
            values,
            [
                0.0, 0.05, 0.1, 0.15, 0.125, 0.175, 0.15, 0.1375, 0.135, 0.135
            ]
        );
        assert_eq!(seen[0].1, Start::Guess);
        assert_eq!(seen.last().unwrap().1, Start::Guess);
        assert!(seen[1..seen.len() - 1].iter().all(|s| s.1 == Start::Warm));
    }

    #[test]
    fn a_guess_retry_can_rescue_the_search() {
        // Warm starts fail beyond 0.3, the built-in guess works up to 0.32.
        let (o, seen) = trail(spec(0.1, 0.01, 1.0), 0.3, 0.32);
        assert!(seen.iter().any(|s| s.1 == Start::Guess && s.0 > 0.0));
        assert!(o.largest_succeeded.unwrap() >= 0.31, "{o:?}");
    }

    #[test]
    fn it_stops_at_max_and_when_the_start_fails() {
        let (o, seen) = trail(spec(0.3, 0.1, 1.0), 5.0, 5.0);
        assert!(o.reached_max && o.finished);
        assert_eq!(o.largest_succeeded, Some(1.0));
        assert_eq!(
            seen.iter().map(|s| s.0).collect::<Vec<_>>(),
            [0.0, 0.3, 0.6, 0.9, 1.0]
        );
        let (o, seen) = trail(spec(0.3, 0.1, 1.0), -1.0, -1.0);
        assert_eq!(seen.len(), 1);
        assert_eq!(o.largest_succeeded, None);
        assert_eq!(o.first_failed.unwrap().value, 0.0);
    }

    fn outcome(ok: bool) -> JobStatus {
        if ok {
            JobStatus::Converged
        } else {
            JobStatus::Infeasible
        }
    }

    /// The outcome and the `(value, start, from)` of every attempt of a
    /// search whose attempts end as `status` says.
    fn attempts(
        s: ThresholdSpec,
        status: impl Fn(&Attempt) -> JobStatus,
    ) -> (ThresholdOutcome, Vec<(f64, Start, Option<usize>)>) {
        let mut seen = Vec::new();
        let o = ThresholdSearch::new(s).run(|a| {
            seen.push((a.value, a.start, a.from));
            let st = status(a);
            (st.is_success(), st)
        });
        (o, seen)
    }

    #[test]
    fn a_stalled_success_is_retried_from_the_guess_and_the_search_goes_on_from_it() {
        // 0.2 stalls warm and converges from the guess; everything else converges.
        let (o, trail) = attempts(spec(0.1, 0.1, 0.3), |a| {
            if a.value == 0.2 && a.start == Start::Warm {
                JobStatus::Stalled
            } else {
                JobStatus::Converged
            }
        });
        // The stalled 0.2 started from the converged 0.1, so there is no other
        // converged neighbour: one retry, from the guess (attempt 3), which
        // the next step starts from.
        assert_eq!(
            trail,
            [
                (0.0, Start::Guess, None),
                (0.1, Start::Warm, Some(0)),
                (0.2, Start::Warm, Some(1)),
                (0.2, Start::Guess, None),
                (0.3, Start::Warm, Some(3)),
            ]
        );
        assert!(o.reached_max);
    }

    #[test]
    fn a_stalled_success_from_a_stalled_one_is_retried_from_the_nearest_converged() {
        // Warm starts stall beyond 0.1 unless they start from attempt 1 (0.1,
        // converged) at 0.3; the guess always stalls there.
        let (o, trail) = attempts(spec(0.1, 0.1, 0.3), |a| match (a.value, a.from) {
            (v, _) if v <= 0.1 => JobStatus::Converged,
            (v, Some(1)) if v > 0.25 => JobStatus::Converged,
            _ => JobStatus::Stalled,
        });
        assert_eq!(
            trail,
            [
                (0.0, Start::Guess, None),
                (0.1, Start::Warm, Some(0)),
                (0.2, Start::Warm, Some(1)),
                // Started from the converged 0.1: the guess only.
                (0.2, Start::Guess, None),
                // Both stalled: the search goes on from the first, stalled 0.2.
                (0.3, Start::Warm, Some(2)),
                // From the nearest converged (0.1) it converges: no guess retry,
                // and the search, at max, ends.
                (0.3, Start::Warm, Some(1)),
            ]
        );
        assert!(o.reached_max && o.finished);
        assert_eq!(o.largest_succeeded_index, Some(5));
    }

    #[test]
    fn replaying_recorded_outcomes_resumes_the_search() {
        let s = spec(0.05, 0.01, 2.0);
        let mut full = ThresholdSearch::new(s.clone());
        let mut log = Vec::new();
        for _ in 0..6 {
            let Next::Run(a) = full.next() else { panic!() };
            let ok = a.value <= 0.13;
            full.record(a, ok, outcome(ok));
            log.push((a, ok));
        }
        let mut replay = ThresholdSearch::new(s);
        for (a, ok) in &log {
            assert_eq!(replay.next(), Next::Run(*a));
            replay.record(*a, *ok, outcome(*ok));
        }
        assert_eq!(replay.next(), full.next());
        assert_eq!(replay.step(), full.step());
    }
}
