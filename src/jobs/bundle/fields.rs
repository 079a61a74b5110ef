//! The form of a bundle's fields, checked before its result is re-flown:
//! typed provenance (server name, job id, times), and a result whose shape
//! the re-flight can read (design in range, columns of one length, times
//! that run backward from landing). Nothing here needs a simulation.

use serde_json::{Value, json};

use super::BundleError;
use crate::case::{Case, DesignSpec};
use crate::dynamics::Phase;
use crate::optimizer::Settings;
use crate::result::{ControlGrid, ProgressEvent, SolveResult, SolveStage};
use crate::simulator::SimConfig;
use crate::store::time::{canonical_rfc3339, now_rfc3339};

/// Longest `source.server` (bytes): a DNS name (253) and a port.
pub const MAX_SERVER_NAME_BYTES: usize = 260;
/// Longest `result.stop_reason` (bytes); the solver's are a line.
const MAX_STOP_REASON_BYTES: usize = 4096;
/// How far in the future a bundle's `created_at` may lie (clock skew), s.
const CREATED_AT_SKEW_S: u64 = 300;

/// At most 80 characters of user text, for quoting it in a message.
pub fn excerpt(s: &str) -> String {
    const MAX: usize = 80;
    match s.char_indices().nth(MAX) {
        Some((i, _)) => format!("{}…", &s[..i]),
        None => s.to_string(),
    }
}

/// The note's bounds and characters, as every note's (`user_text`).
pub fn check_note(note: &str) -> Result<(), BundleError> {
    crate::user_text::check_note(note).map_err(|m| BundleError::new("note", m))
}

/// `{"server", "job_id"}` of a bundle's source: a server name
/// (`host[:port]`, as exports write it after `http://` or `https://`) and
/// the job's UUID (or null, for a job that was itself imported without one).
pub fn source(server: &str, job_id: Option<&str>) -> Result<Value, BundleError> {
    check_server_name(server).map_err(|m| BundleError::new("source.server", m))?;
    let job_id = job_id
        .map(|id| {
            uuid::Uuid::try_parse(id)
                .map(|u| u.hyphenated().to_string())
                .map_err(|_| {
                    BundleError::new("source.job_id", format!("{:?} is not a UUID", excerpt(id)))
                })
        })
        .transpose()?;
    Ok(json!({"server": server, "job_id": job_id}))
}

/// A server name: `[http://|https://]host[:port]`, the host a DNS name, an
/// IPv4 address or a bracketed IPv6 address.
fn check_server_name(s: &str) -> Result<(), String> {
    if s.len() > MAX_SERVER_NAME_BYTES {
        return Err(format!("at most {MAX_SERVER_NAME_BYTES} bytes"));
    }
    let bad = || {
        format!(
            "{:?} is not a server name ([http://]host[:port])",
            excerpt(s)
        )
    };
    let rest = s
        .strip_prefix("http://")
        .or_else(|| s.strip_prefix("https://"))
        .unwrap_or(s);
    let port = if let Some(v6) = rest.strip_prefix('[') {
        let (addr, after) = v6.split_once(']').ok_or_else(bad)?;
        addr.parse::<std::net::Ipv6Addr>().map_err(|_| bad())?;
        match after {
            "" => None,
            p => Some(p.strip_prefix(':').ok_or_else(bad)?),
        }
    } else {
        let (host, port) = match rest.rsplit_once(':') {
            Some((h, p)) => (h, Some(p)),
            None => (rest, None),
        };
        let label_ok = |l: &str| {
            (1..=63).contains(&l.len())
                && l.bytes().all(|c| c.is_ascii_alphanumeric() || c == b'-')
                && !l.starts_with('-')
                && !l.ends_with('-')
        };
        if host.len() > 253 || !host.split('.').all(label_ok) {
            return Err(bad());
        }
        port
    };
    if let Some(p) = port
        && !(p.bytes().all(|c| c.is_ascii_digit()) && p.parse::<u16>().is_ok_and(|n| n > 0))
    {
        return Err(bad());
    }
    Ok(())
}

/// An RFC 3339 time in the stored form; `created_at` may not lie in the future.
pub fn time(field: &str, text: &str) -> Result<String, BundleError> {
    let t = canonical_rfc3339(text).ok_or_else(|| {
        BundleError::new(
            field,
            format!(
                "{:?} is not an RFC 3339 date-time (e.g. 2026-01-31T12:00:00.000Z)",
                excerpt(text)
            ),
        )
    })?;
    let latest = crate::store::time::rfc3339_in(std::time::Duration::from_secs(CREATED_AT_SKEW_S));
    if field == "created_at" && t > latest {
        return Err(BundleError::new(
            field,
            format!("{t} is in the future (now {})", now_rfc3339()),
        ));
    }
    Ok(t)
}

/// The result's shape: the design the problem has, in the range a case's
/// design may take; a trajectory whose columns all have one length, whose
/// times run from landing (t = 0) strictly backward, whose phases are the
/// problem's, and whose controls are finite where they are flown.
pub fn check_result(case: &Case, r: &SolveResult) -> Result<(), BundleError> {
    check_design(case, r)?;
    if let Some(g) = &r.control_grid {
        check_control_grid(case, g)?;
    }
    if r.stop_reason.len() > MAX_STOP_REASON_BYTES {
        return Err(BundleError::new(
            "result.stop_reason",
            format!("at most {MAX_STOP_REASON_BYTES} bytes"),
        ));
    }
    let limit = Settings::from_case(case).max_iterations;
    if r.iterations > limit {
        return Err(BundleError::new(
            "result.iterations",
            format!(
                "{} iterations; the case allows at most {limit}",
                r.iterations
            ),
        ));
    }
    let t = &r.trajectory;
    if t.t_s.is_empty() {
        return Err(BundleError::new(
            "result.trajectory",
            "empty: nothing to re-fly",
        ));
    }
    let n = t.t_s.len();
    for (name, column) in t.columns() {
        if column.len() != n {
            return Err(BundleError::new(
                format!("result.trajectory.{name}"),
                format!("{} values; t_s has {n}", column.len()),
            ));
        }
    }
    if t.phase.len() != n {
        return Err(BundleError::new(
            "result.trajectory.phase",
            format!("{} values; t_s has {n}", t.phase.len()),
        ));
    }
    check_times(&t.t_s)?;
    let phases: Vec<Phase> = Phase::ALL
        .into_iter()
        .filter(|p| match p {
            Phase::Glide => true,
            Phase::Parachute => case.problem.has_parachute(),
            Phase::Powered => case.problem.is_powered(),
        })
        .collect();
    let mut flown = Vec::with_capacity(n);
    for (k, label) in t.phase.iter().enumerate() {
        let Some(p) = phases.iter().find(|p| p.as_str() == label) else {
            return Err(BundleError::new(
                "result.trajectory.phase",
                format!(
                    "[{k}] {:?} is not a phase of a {} case",
                    excerpt(label),
                    case.problem.as_str()
                ),
            ));
        };
        flown.push(*p);
    }
    for (name, column, phase) in [
        ("alpha_deg", &t.alpha_deg, Phase::Glide),
        ("throttle", &t.throttle, Phase::Powered),
        (
            "thrust_direction_deg",
            &t.thrust_direction_deg,
            Phase::Powered,
        ),
    ] {
        if let Some(k) = (0..n).find(|&k| flown[k] == phase && !column[k].is_finite()) {
            return Err(BundleError::new(
                format!("result.trajectory.{name}"),
                format!(
                    "[{k}] is not a finite number (the {} phase flies it)",
                    phase.as_str()
                ),
            ));
        }
    }
    Ok(())
}

/// A recorded control grid: on the case's step, finite, the angle of
/// attack inside the case's box, a powered grid exactly when the problem
/// has a powered phase (throttle in [0, 1]).
fn check_control_grid(case: &Case, g: &ControlGrid) -> Result<(), BundleError> {
    let field = |f: &str| format!("result.control_grid.{f}");
    let step_s = SimConfig::from_case(case).step_s;
    if g.step_s != step_s {
        return Err(BundleError::new(
            field("step_s"),
            format!("{} s; the case flies {step_s} s", g.step_s),
        ));
    }
    let alpha_max = case.constraints.alpha_max_deg.to_radians();
    let powered = case.problem.is_powered();
    for (name, values, range, flown) in [
        ("alpha_rad", &g.alpha_rad, (-alpha_max, alpha_max), true),
        ("throttle", &g.throttle, (0.0, 1.0), powered),
        (
            "thrust_direction_rad",
            &g.thrust_direction_rad,
            (-f64::MAX, f64::MAX),
            powered,
        ),
    ] {
        if values.is_empty() == flown {
            let why = if flown { "required" } else { "absent" };
            return Err(BundleError::new(
                field(name),
                format!("{why} in a {} result", case.problem.as_str()),
            ));
        }
        // A bound's last bits: alpha is flown as alpha_max sin(u / alpha_max).
        let slack = 1e-12 * range.1.abs().min(1.0);
        if let Some(k) = values
            .iter()
            .position(|v| !(v.is_finite() && *v >= range.0 - slack && *v <= range.1 + slack))
        {
            return Err(BundleError::new(
                field(name),
                format!(
                    "[{k}] = {} is not a finite number in [{}, {}]",
                    values[k], range.0, range.1
                ),
            ));
        }
    }
    if g.throttle.len() != g.thrust_direction_rad.len() {
        return Err(BundleError::new(
            field("thrust_direction_rad"),
            format!(
                "{} values; throttle has {}",
                g.thrust_direction_rad.len(),
                g.throttle.len()
            ),
        ));
    }
    Ok(())
}

/// Times from landing: `t_s[0] = 0`, then finite and strictly decreasing.
fn check_times(t_s: &[f64]) -> Result<(), BundleError> {
    let field = "result.trajectory.t_s";
    if t_s[0] != 0.0 {
        return Err(BundleError::new(
            field,
            format!("[0] is {}; a trajectory starts at landing, t = 0", t_s[0]),
        ));
    }
    for k in 1..t_s.len() {
        if !t_s[k].is_finite() {
            return Err(BundleError::new(
                field,
                format!("[{k}] is not a finite number"),
            ));
        }
        if t_s[k] >= t_s[k - 1] {
            return Err(BundleError::new(
                field,
                format!(
                    "[{k}] = {} does not precede [{}] = {}: times run strictly backward from landing",
                    t_s[k],
                    k - 1,
                    t_s[k - 1]
                ),
            ));
        }
    }
    Ok(())
}

/// The stated design: the problem's parameters, each present, finite and
/// in the range the case's own design guess may take (the case's rules,
/// applied to the stated values).
fn check_design(case: &Case, r: &SolveResult) -> Result<(), BundleError> {
    let d = &r.design;
    let (coupled, powered) = (case.problem.has_parachute(), case.problem.is_powered());
    for (name, value, expected) in [
        ("parachute_diameter_m", d.parachute_diameter_m, coupled),
        ("switch_time_s", d.switch_time_s, coupled),
        ("ignition_time_s", d.ignition_time_s, powered),
        ("max_thrust_n", d.max_thrust_n, powered),
        ("propellant_mass_kg", d.propellant_mass_kg, powered),
    ] {
        if value.is_some() != expected {
            let why = if expected { "required" } else { "absent" };
            return Err(BundleError::new(
                format!("result.design.{name}"),
                format!("{why} in a {} result", case.problem.as_str()),
            ));
        }
    }
    let mut stated = case.clone();
    stated.design = DesignSpec {
        cone_half_angle_deg: d.cone_half_angle_deg,
        parachute_diameter_m: d
            .parachute_diameter_m
            .unwrap_or(case.design.parachute_diameter_m),
        switch_time_s: d.switch_time_s.unwrap_or(case.design.switch_time_s),
        ignition_time_s: d.ignition_time_s,
        max_thrust_n: d.max_thrust_n,
        propellant_mass_kg: d.propellant_mass_kg,
        fixed: case.design.fixed.clone(),
    };
    stated
        .validate()
        .map_err(|e| BundleError::new(format!("result.{}", e.field), e.rule))
}

/// The iteration history: rows numbered strictly increasing (as stored, one
/// event per iteration), each stage within the case's
/// `solver.max_iterations`: a pre-solve stage's iterations by their number
/// in the stage (a pre-solve runs at most that many), the case's own by
/// their row number from its first (rows without a stage are the case's).
pub fn check_iterations(case: &Case, iterations: &[ProgressEvent]) -> Result<(), BundleError> {
    let limit = Settings::from_case(case).max_iterations;
    let mut last: Option<u32> = None;
    let mut first_main: Option<u32> = None;
    for (k, e) in iterations.iter().enumerate() {
        let (within, field) = if e.stage == SolveStage::Main {
            let first = *first_main.get_or_insert(e.iteration);
            (e.iteration.saturating_sub(first), "iteration")
        } else {
            (e.stage_iteration, "stage_iteration")
        };
        if within > limit {
            return Err(BundleError::new(
                format!("iterations[{k}].{field}"),
                format!("{within} is past the case's solver.max_iterations ({limit})"),
            ));
        }
        if last.is_some_and(|l| e.iteration <= l) {
            return Err(BundleError::new(
                format!("iterations[{k}].iteration"),
                format!(
                    "{} does not follow {}: iterations are numbered strictly increasing",
                    e.iteration,
                    last.unwrap_or(0)
                ),
            ));
        }
        last = Some(e.iteration);
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn server_names_are_hosts_with_an_optional_port() {
        for ok in [
            "http://127.0.0.1:8080",
            "https://edl.example.org",
            "edl-1.example.org:443",
            "localhost",
            "unknown",
            "[::1]:8080",
            "http://[2001:db8::1]",
        ] {
            assert_eq!(check_server_name(ok), Ok(()), "{ok}");
        }
        for bad in [
            "",
            "http://",
            "evil.example\r\nX-Injected: 1",
            "a b",
            "host:0",
            "host:70000",
            "host:",
            "-host",
            "ftp://host",
            "[::1",
            "[nope]:80",
            "host/path",
            "host..example",
        ] {
            assert!(check_server_name(bad).is_err(), "{bad:?}");
        }
        assert!(check_server_name(&"a".repeat(300)).is_err());
    }

    #[test]
    fn a_source_job_id_is_normalised_to_a_hyphenated_uuid() {
        let v = source("h:1", Some("67E55044-10B1-426F-9247-BB680E5FE0C8")).unwrap();
        assert_eq!(v["job_id"], "67e55044-10b1-426f-9247-bb680e5fe0c8");
        assert_eq!(source("h", None).unwrap()["job_id"], Value::Null);
        assert_eq!(source("h", Some("x")).unwrap_err().field, "source.job_id");
    }
}
