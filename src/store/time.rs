//! Timestamps as stored: RFC 3339 UTC with milliseconds, fixed width, so
//! that text order is time order on both backends.

use std::time::{Duration, SystemTime, UNIX_EPOCH};

/// The current UTC time as RFC 3339 with milliseconds, e.g. `2026-12-13T02:31:59.123Z`.
pub fn now_rfc3339() -> String {
    rfc3339_at(SystemTime::now())
}

/// RFC 3339 of `now - age` (for age cut-offs).
pub fn rfc3339_ago(age: Duration) -> String {
    rfc3339_at(SystemTime::now() - age)
}

/// RFC 3339 of `now + ahead` (for expiry times).
pub fn rfc3339_in(ahead: Duration) -> String {
    rfc3339_at(SystemTime::now() + ahead)
}

fn rfc3339_at(t: SystemTime) -> String {
    let t = t.duration_since(UNIX_EPOCH).unwrap_or_default();
    format_rfc3339(t.as_secs() as i64, t.subsec_millis())
}

pub(crate) fn format_rfc3339(secs: i64, millis: u32) -> String {
    let days = secs.div_euclid(86_400);
    let sod = secs.rem_euclid(86_400);
    // Howard Hinnant's civil_from_days.
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let y = yoe + era * 400;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    let y = if m <= 2 { y + 1 } else { y };
    format!(
        "{y:04}-{m:02}-{d:02}T{:02}:{:02}:{:02}.{millis:03}Z",
        sod / 3600,
        (sod / 60) % 60,
        sod % 60
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rfc3339_formatting() {
        assert_eq!(format_rfc3339(0, 0), "1970-01-01T00:00:00.000Z");
        assert_eq!(format_rfc3339(951_782_400, 5), "2000-02-29T00:00:00.005Z");
        assert_eq!(
            format_rfc3339(1_796_960_000 + 3_661, 999),
            "2026-12-11T04:34:21.999Z"
        );
        assert!(rfc3339_ago(Duration::from_secs(1)) < rfc3339_in(Duration::from_secs(1)));
    }
}
