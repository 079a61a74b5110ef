//! Writes `docs/validation.md`, whole: edlopt next to the thesis (docs/model.md §9).
//!
//!     cargo run --release --example validate > docs/validation.md
//!
//! The tables are solved here; "Reading the tables" and "Design choices
//! measured" are hand-written files beside this one, included as they are.

use std::sync::atomic::AtomicBool;
use std::time::Instant;

use edlopt::case::{Case, Direction, WindDirection, WindProfile, WindSpec};
use edlopt::optimizer::{Interrupt, NoObserver, StartPoint, solve};
use edlopt::result::{SolveResult, SolveStatus};
use edlopt::study::threshold::{Attempt, Start, ThresholdSearch, ThresholdSpec};

fn case(name: &str) -> Case {
    let path = format!("{}/examples/{name}.json", env!("CARGO_MANIFEST_DIR"));
    Case::from_json(&std::fs::read_to_string(path).expect("shipped case")).expect("valid case")
}

/// Solve, optionally warm-started from an earlier result (the thesis' continuation).
fn timed(c: &Case, from: Option<&SolveResult>) -> (SolveResult, f64) {
    let start = from.map(StartPoint::from_result);
    let t = Instant::now();
    let r = solve(
        c,
        start.as_ref(),
        &mut NoObserver,
        Interrupt::new(&AtomicBool::new(false)),
    );
    (r, t.elapsed().as_secs_f64())
}

fn opt(v: Option<f64>, digits: usize) -> String {
    v.map_or("—".into(), |v| format!("{v:.digits$}"))
}

const HEADER: &str = "| case | thesis | status | delta_c (deg) | D0 (m) | t_s1 (s) | mass (kg) | max Q (Pa) | penalty (kg) | psi x / y / vx (m, m, m/s) | iterations (+ pre-solve) | wall (s) |\n|---|---|---|---|---|---|---|---|---|---|---|---|";

fn row(label: &str, thesis: &str, r: &SolveResult, secs: f64) -> String {
    let v = &r.constraint_violation;
    format!(
        "| {label} | {thesis} | {} | {:.3} | {} | {} | {:.2} | {:.1} | {:.4} | {:.1} / {:.1} / {:.3} | {} | {:.2} |",
        r.status.as_str(),
        r.design.cone_half_angle_deg,
        opt(r.design.parachute_diameter_m, 2),
        opt(r.design.switch_time_s, 2),
        r.mass_kg.total,
        r.max_q_pa,
        r.penalty,
        v.x_m,
        v.y_m,
        v.vx_mps,
        iterations(r),
        secs
    )
}

/// The case's own iterations, and the pre-solves' after a plus when there were any.
fn iterations(r: &SolveResult) -> String {
    match r.presolve_iterations {
        0 => r.iterations.to_string(),
        n => format!("{} (+{n})", r.iterations),
    }
}

fn wind(profile: WindProfile, scale: f64, direction: WindDirection) -> WindSpec {
    WindSpec {
        profile,
        scale,
        direction,
    }
}

fn glide() {
    println!("## Glide phase (thesis Chapter 5)\n");
    println!("{HEADER}");
    let (r, s) = timed(&case("glide_baseline"), None);
    println!("{}", row("5-1 glide, no bound", "527 Pa, 19.5°", &r, s));
    for (q, thesis) in [
        (500.0, "499 Pa, 19.8°"),
        (450.0, "450 Pa, 20.3°"),
        (400.0, "400 Pa, 21.3°"),
        (350.0, "377 Pa, 23.8°"),
        (300.0, "382 Pa, 23.8°"),
    ] {
        let mut c = case("glide_baseline");
        c.constraints.q_max_pa = Some(q);
        let (r, s) = timed(&c, None);
        println!("{}", row(&format!("5-1 glide, Qmax {q}"), thesis, &r, s));
    }
    let (r, s) = timed(&case("glide_head_least_100"), None);
    println!(
        "{}",
        row("5-2 glide, head wind least 100 %", "586 Pa, 19.5°", &r, s)
    );
    let mut c = case("glide_baseline");
    c.constraints.alpha_max_deg = 45.0;
    let (r, s) = timed(&c, None);
    println!("{}", row("glide, no Q bound, alpha_max 45°", "—", &r, s));
}

fn coupled() {
    println!("\n## Glide + parachute (thesis Chapter 6), |alpha| <= 60°\n");
    println!("{HEADER}");
    let (base, s) = timed(&case("glide_parachute_baseline"), None);
    println!(
        "{}",
        row(
            "6-1 coupled, no bound",
            "1350 Pa, 3087.7 kg, 19.4°, 13.7 m, -34.2 s",
            &base,
            s
        )
    );
    let (r, s) = timed(&case("glide_parachute_qmax600"), None);
    println!(
        "{}",
        row(
            "6-3 coupled, Qmax 600, from the thesis' guess",
            "600 Pa, 3089.7 kg, 19.4°, 14.2 m, -30.4 s",
            &r,
            s
        )
    );
    // Table 6-3 by continuation: each bound warm-starts from the previous result.
    let mut prev = base.clone();
    for (q, thesis) in [
        (1000.0, "1000 Pa, 3088.2 kg, 19.4°, 13.8 m, -33.0 s"),
        (800.0, "799 Pa, 3088.8 kg, 19.4°, 14.0 m, -31.9 s"),
        (600.0, "600 Pa, 3089.7 kg, 19.4°, 14.2 m, -30.4 s"),
        (400.0, "400 Pa, 3091.9 kg, 19.5°, 14.8 m, -26.8 s"),
    ] {
        let mut c = case("glide_parachute_baseline");
        c.constraints.q_max_pa = Some(q);
        let (r, s) = timed(&c, Some(&prev));
        println!(
            "{}",
            row(&format!("6-3 coupled, Qmax {q}, warm start"), thesis, &r, s)
        );
        prev = r;
    }
    for (profile, table, thesis) in [
        (
            WindProfile::LeastExtreme,
            "6-4",
            "1466 Pa, 3078.0 kg, 19.4°, 10.6 m, -25.2 s",
        ),
        (
            WindProfile::MedianOscillatory,
            "6-5",
            "1550 Pa, 3075.8 kg, 19.4°, 9.7 m, -23.5 s",
        ),
        (
            WindProfile::MostExtreme,
            "6-6",
            "1621 Pa, 3064.5 kg, 19.4°, 2.5 m, -19.1 s",
        ),
    ] {
        let mut c = case("glide_parachute_baseline");
        c.wind = wind(profile, 1.0, WindDirection::Head);
        let (r, s) = timed(&c, None);
        let label = format!("{table} coupled, head wind {} 100 %", profile_name(profile));
        println!("{}", row(&label, thesis, &r, s));
    }
}

fn profile_name(p: WindProfile) -> &'static str {
    match p {
        WindProfile::None => "none",
        WindProfile::LeastExtreme => "least",
        WindProfile::MedianOscillatory => "median",
        WindProfile::MostExtreme => "most",
    }
}

/// Tables 6-7 to 6-9: the largest tail wind reached by continuation (the
/// library's threshold search, `edlopt::study::threshold`, as a threshold
/// study runs it): 5 % steps, halved on failure down to 0.25 %.
fn tail_winds() {
    println!("\n## Tail winds by continuation (thesis Tables 6-7 to 6-9)\n");
    println!(
        "Each run warm-starts from the previous converged one, from the no-wind optimum. The scale steps by 5 %; when a run"
    );
    println!(
        "does not converge the step halves (0.25 % at least) and doubles back after a success; the loop stops when a 0.25 % step\nfails even from the built-in guess (that run's status is shown). This is `edlopt::study::threshold`, the search a\nthreshold study runs (`docs/studies.md`, `examples/study_tail_*.json`)."
    );
    println!();
    println!(
        "| profile | thesis largest | largest converged | its mass (kg) | D0 (m) | t_s1 (s) | next scale: status | runs | wall (s) |"
    );
    println!("|---|---|---|---|---|---|---|---|---|");
    let (base, _) = timed(&case("glide_parachute_baseline"), None);
    for (profile, thesis) in [
        (WindProfile::LeastExtreme, "91 %"),
        (WindProfile::MedianOscillatory, "53 %"),
        (WindProfile::MostExtreme, "19 %"),
    ] {
        let t0 = Instant::now();
        let spec = ThresholdSpec {
            path: "wind.scale".into(),
            start: 0.0,
            step: 0.05,
            min_step: 0.0025,
            max: 1.0,
        };
        // Successful results by attempt index (the warm starts), stop reasons of every attempt.
        let mut kept: Vec<Option<SolveResult>> = Vec::new();
        let mut reasons: Vec<String> = Vec::new();
        let outcome = ThresholdSearch::new(spec).run(|a: &Attempt| {
            if kept.is_empty() {
                // The start (no wind) is the baseline already solved.
                kept.push(Some(base.clone()));
                reasons.push(base.stop_reason.clone());
                return (base.status == SolveStatus::Converged, base.status.into());
            }
            let mut c = case("glide_parachute_baseline");
            c.wind = wind(profile, a.value, WindDirection::Tail);
            let from = match a.start {
                Start::Warm => a.from.and_then(|i| kept[i].as_ref()),
                Start::Guess => None,
            };
            let (r, _) = timed(&c, from);
            let ok = r.status == SolveStatus::Converged;
            reasons.push(r.stop_reason.clone());
            let status = r.status.into();
            kept.push(ok.then_some(r));
            (ok, status)
        });
        let reached = outcome.largest_succeeded.unwrap_or(0.0);
        let r = outcome
            .largest_succeeded_index
            .and_then(|i| kept[i].as_ref())
            .unwrap_or(&base);
        let next = outcome.first_failed.as_ref().map_or("—".to_string(), |f| {
            format!(
                "{:.1} %: {} ({})",
                f.value * 100.0,
                f.status,
                reasons.last().map_or("", String::as_str)
            )
        });
        println!(
            "| {} | {thesis} | {:.1} % | {:.2} | {} | {} | {next} | {} | {:.1} |",
            profile_name(profile),
            reached * 100.0,
            r.mass_kg.total,
            opt(r.design.parachute_diameter_m, 2),
            opt(r.design.switch_time_s, 2),
            reasons.len() - 1,
            t0.elapsed().as_secs_f64()
        );
    }
}

fn directions() {
    println!("\n## Search directions\n");
    println!(
        "`solver.direction`: `newton_cg` (the default), `lbfgs`, and the thesis' `steepest_descent`; 500 iterations at most."
    );
    println!();
    println!(
        "| case | direction | status | delta_c (deg) | mass (kg) | max Q (Pa) | iterations | wall (s) |"
    );
    println!("|---|---|---|---|---|---|---|---|");
    for (label, q) in [("glide, no bound", None), ("glide, Qmax 400", Some(400.0))] {
        for dir in [
            Direction::NewtonCg,
            Direction::Lbfgs,
            Direction::SteepestDescent,
        ] {
            let mut c = case("glide_baseline");
            c.constraints.q_max_pa = q;
            c.solver.direction = Some(dir);
            let (r, s) = timed(&c, None);
            println!(
                "| {label} | {} | {} | {:.3} | {:.3} | {:.1} | {} | {:.2} |",
                r.solver.direction,
                r.status.as_str(),
                r.design.cone_half_angle_deg,
                r.mass_kg.total,
                r.max_q_pa,
                r.iterations,
                s
            );
        }
    }
}

/// The header, as `docs/validation.md` opens.
const HEADER_TEXT: &str = "# Validation against the thesis

This file is written, whole, by one command (a release build; about ten
minutes on a 2-core machine, most of it the Table 6-3 chain and the
tail-wind searches):

    cargo run --release --example validate > docs/validation.md

The tables are this repository's defaults on the shipped cases, no per-case
tuning, one case at a time with its backward sweep on all cores; the wall
column is the machine that ran it (it and nothing else changes between
runs on one binary). Thesis columns: max Q (Pa), delta_c (deg), and for the
coupled problem mass (kg), D0 (m), t_s1 (s) — docs/model.md §9. The side by
side with the independent IPOPT transcription is `tools/ipopt/results/compare.md`.
";

/// The 3-DOF Shuttle side by side with dymos: the current run of
/// `tools/dymos/run.sh --edlopt target/release/edlopt`, which times both on
/// the same machine in one run (dymos is not in CI: it needs a Python venv
/// with IPOPT).
fn entry_3dof_against_dymos() {
    println!("\n## 3-DOF: Betts' Shuttle against dymos\n");
    println!(
        "Both Shuttle variants (docs/entry_3dof.md §6) solved by edlopt and by dymos' own \
         example (Radau 50 segments x order 3, IPOPT), timed in one run of \
         `tools/dymos/run.sh --edlopt target/release/edlopt` on the same machine; edlopt's \
         time is its whole `edlopt solve` process, dymos' its IPOPT solve, run_driver and \
         process times. The table is `tools/dymos/results/shuttle.md` as that run wrote it.\n"
    );
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tools/dymos/results/shuttle.md"
    );
    match std::fs::read_to_string(path) {
        Ok(text) => {
            for line in text.lines() {
                match line.strip_prefix("# ") {
                    Some(stamp) => println!("Measured {stamp}."),
                    None => println!("{line}"),
                }
            }
        }
        Err(e) => println!("(no run recorded: {e})"),
    }
}

fn main() {
    if cfg!(debug_assertions) {
        eprintln!("note: the dev profile; docs/validation.md's wall times are the release build's");
    }
    println!("{HEADER_TEXT}");
    glide();
    coupled();
    tail_winds();
    directions();
    entry_3dof_against_dymos();
    println!("\n## Reading the tables\n");
    println!("{}", include_str!("validation_notes.md").trim_end());
    println!();
    print!("{}", include_str!("validation_design.md"));
}
