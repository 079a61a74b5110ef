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

/// An RFC 3339 date-time (`2026-12-13T02:31:59.123Z`, `2026-12-13T04:31:59+02:00`,
/// any fraction) in the stored form: UTC, milliseconds (the fraction
/// truncated). `None` for anything else, and for years outside 1970–9999
/// once in UTC (the stored form is fixed-width from the epoch on).
pub fn canonical_rfc3339(text: &str) -> Option<String> {
    let b = text.as_bytes();
    if !(20..=40).contains(&b.len()) {
        return None;
    }
    let num = |from: usize, len: usize| -> Option<i64> {
        let digits = b.get(from..from + len)?;
        digits.iter().all(u8::is_ascii_digit).then(|| {
            digits
                .iter()
                .fold(0i64, |n, d| n * 10 + i64::from(d - b'0'))
        })
    };
    let sep = |at: usize, c: &[u8]| b.get(at).is_some_and(|x| c.contains(x));
    if !(sep(4, b"-") && sep(7, b"-") && sep(10, b"Tt") && sep(13, b":") && sep(16, b":")) {
        return None;
    }
    let (year, month, day) = (num(0, 4)?, num(5, 2)?, num(8, 2)?);
    let (hour, minute, second) = (num(11, 2)?, num(14, 2)?, num(17, 2)?);
    let leap = year % 4 == 0 && (year % 100 != 0 || year % 400 == 0);
    let month_days = [
        31,
        if leap { 29 } else { 28 },
        31,
        30,
        31,
        30,
        31,
        31,
        30,
        31,
        30,
        31,
    ];
    if !(1..=12).contains(&month)
        || !(1..=month_days[month as usize - 1]).contains(&day)
        || hour > 23
        || minute > 59
        // 60: a leap second.
        || second > 60
    {
        return None;
    }
    let mut at = 19;
    let mut millis = 0u32;
    if sep(at, b".") {
        let digits = b[at + 1..]
            .iter()
            .take_while(|c| c.is_ascii_digit())
            .count();
        if digits == 0 {
            return None;
        }
        for k in 0..3 {
            let d = if k < digits { b[at + 1 + k] - b'0' } else { 0 };
            millis = millis * 10 + u32::from(d);
        }
        at += 1 + digits;
    }
    let offset_s = match b.get(at..)? {
        [b'Z' | b'z'] => 0,
        [sign @ (b'+' | b'-'), _, _, b':', _, _] => {
            let (h, m) = (num(at + 1, 2)?, num(at + 4, 2)?);
            if h > 23 || m > 59 {
                return None;
            }
            let s = h * 3600 + m * 60;
            if *sign == b'+' { s } else { -s }
        }
        _ => return None,
    };
    let secs =
        days_from_civil(year, month, day) * 86_400 + hour * 3600 + minute * 60 + second - offset_s;
    // 1970-01-01 to 9999-12-31 (UTC).
    if !(0..253_402_300_800).contains(&secs) {
        return None;
    }
    Some(format_rfc3339(secs, millis))
}

/// Days from 1970-01-01 of a civil date (Howard Hinnant's days_from_civil).
fn days_from_civil(y: i64, m: i64, d: i64) -> i64 {
    let y = if m <= 2 { y - 1 } else { y };
    let era = y.div_euclid(400);
    let yoe = y - era * 400;
    let mp = (m + 9) % 12;
    let doy = (153 * mp + 2) / 5 + d - 1;
    let doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
    era * 146_097 + doe - 719_468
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

    #[test]
    fn rfc3339_parsing_gives_the_stored_form() {
        for (text, stored) in [
            ("2026-12-11T04:34:21.999Z", "2026-12-11T04:34:21.999Z"),
            ("2026-12-11t04:34:21z", "2026-12-11T04:34:21.000Z"),
            (
                "2026-12-11T06:34:21.99987+02:00",
                "2026-12-11T04:34:21.999Z",
            ),
            ("2000-02-29T23:30:00-01:00", "2000-03-01T00:30:00.000Z"),
            ("1970-01-01T00:00:00Z", "1970-01-01T00:00:00.000Z"),
            ("2016-12-31T23:59:60Z", "2017-01-01T00:00:00.000Z"),
        ] {
            assert_eq!(canonical_rfc3339(text).as_deref(), Some(stored), "{text}");
        }
        let now = now_rfc3339();
        assert_eq!(canonical_rfc3339(&now), Some(now));
        for bad in [
            "not a date",
            "",
            "2026-12-11",
            "2026-12-11 04:34:21Z",
            "2026-13-11T04:34:21Z",
            "2026-02-29T04:34:21Z",
            "2026-12-11T24:00:00Z",
            "2026-12-11T04:34:21",
            "2026-12-11T04:34:21.Z",
            "2026-12-11T04:34:21+2:00",
            "2026-12-11T04:34:21+02:00x",
            "1969-12-31T23:59:59Z",
            "+026-12-11T04:34:21Z",
            "2026-12-11T04:34:21\u{0}Z",
        ] {
            assert_eq!(canonical_rfc3339(bad), None, "{bad:?}");
        }
    }
}
