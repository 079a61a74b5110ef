//! The bounds on text users send (names, tags, notes, filters): the one
//! place their limits are defined. Each check returns the rule broken; the
//! caller names its field and picks its error type.
//!
//! No text may hold NUL: PostgreSQL's `text` cannot store it, and SQLite
//! would keep what PostgreSQL refuses, so both backends refuse it here,
//! before any statement runs.

/// Longest name of a job (its case's `name`) or a study, in characters.
pub const MAX_NAME_CHARS: usize = 200;
/// Longest tag, in characters.
pub const MAX_TAG_CHARS: usize = 64;
/// Most tags on one job or study.
pub const MAX_TAGS: usize = 32;
/// Longest note, in bytes (UTF-8 markdown).
pub const MAX_NOTE_BYTES: usize = 64 * 1024;
/// Longest token name, in characters.
pub const MAX_TOKEN_NAME_CHARS: usize = 64;
/// Longest text filter of a listing (`?name=`, `?owner=`, `?q=`,
/// `?study_id=`), in characters: nothing stored is longer than a name.
pub const MAX_FILTER_CHARS: usize = MAX_NAME_CHARS;

/// The rule NUL breaks, for every field.
pub const NUL_RULE: &str = "must not contain NUL (U+0000)";

/// NUL anywhere.
pub fn check_no_nul(s: &str) -> Result<(), String> {
    if s.contains('\0') {
        Err(NUL_RULE.into())
    } else {
        Ok(())
    }
}

/// At most `max` characters, and no NUL.
pub fn check_chars(s: &str, max: usize) -> Result<(), String> {
    check_no_nul(s)?;
    let n = s.chars().count();
    if n > max {
        return Err(format!("{n} characters; at most {max}"));
    }
    Ok(())
}

/// A job's or a study's name.
pub fn check_name(s: &str) -> Result<(), String> {
    check_chars(s, MAX_NAME_CHARS)
}

/// A note: at most [`MAX_NOTE_BYTES`] of markdown, no NUL.
pub fn check_note(s: &str) -> Result<(), String> {
    check_no_nul(s)?;
    if s.len() > MAX_NOTE_BYTES {
        return Err(format!(
            "{} bytes; at most {MAX_NOTE_BYTES} bytes of markdown",
            s.len()
        ));
    }
    Ok(())
}

/// A listing's text filter.
pub fn check_filter(s: &str) -> Result<(), String> {
    check_chars(s, MAX_FILTER_CHARS)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_count_characters_not_bytes() {
        assert!(check_name(&"é".repeat(MAX_NAME_CHARS)).is_ok());
        assert!(check_name(&"é".repeat(MAX_NAME_CHARS + 1)).is_err());
        assert!(check_name("").is_ok());
    }

    #[test]
    fn nul_is_refused_everywhere() {
        for check in [check_name, check_note, check_filter, check_no_nul] {
            assert_eq!(check("a\0b").unwrap_err(), NUL_RULE);
            assert!(check("a\u{1}b").is_ok());
        }
    }

    #[test]
    fn notes_count_bytes() {
        assert!(check_note(&"x".repeat(MAX_NOTE_BYTES)).is_ok());
        assert!(check_note(&"x".repeat(MAX_NOTE_BYTES + 1)).is_err());
        // 2 bytes each: half as many characters fit.
        assert!(check_note(&"é".repeat(MAX_NOTE_BYTES / 2 + 1)).is_err());
    }
}
