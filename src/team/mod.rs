//! Team use: roles, API tokens, identities and the checks on
//! tags and notes. Storage is in `store::team`, HTTP in `api::auth`,
//! `api::tokens` and `api::annotations`.
//!
//! Tokens follow crates.io: a readable prefix (`edl_`) and 32 bytes from the
//! OS RNG in hex (256 bits); only their SHA-256 is stored, compared in
//! constant time. A slow password hash adds nothing for random tokens and
//! could not serve as a lookup key.

use std::fmt;
use std::str::FromStr;
use std::time::Duration;

use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};
use subtle::ConstantTimeEq;

/// What a token may do. Ordered: each role may do what the one before may.
#[derive(
    Debug,
    Clone,
    Copy,
    PartialEq,
    Eq,
    PartialOrd,
    Ord,
    Hash,
    Serialize,
    Deserialize,
    sqlx::Type,
    clap::ValueEnum,
)]
#[serde(rename_all = "lowercase")]
#[sqlx(type_name = "TEXT", rename_all = "lowercase")]
pub enum Role {
    /// Reads everything.
    Viewer,
    /// Also submits, imports, and annotates, cancels and deletes their own.
    Editor,
    /// Also acts on anyone's resources and manages tokens.
    Admin,
}

impl Role {
    pub const ALL: [Role; 3] = [Role::Viewer, Role::Editor, Role::Admin];

    pub fn as_str(self) -> &'static str {
        match self {
            Role::Viewer => "viewer",
            Role::Editor => "editor",
            Role::Admin => "admin",
        }
    }
}

impl fmt::Display for Role {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

impl FromStr for Role {
    type Err = String;
    fn from_str(s: &str) -> Result<Role, String> {
        Role::ALL
            .into_iter()
            .find(|r| r.as_str() == s)
            .ok_or_else(|| format!("unknown role {s:?}; expected viewer, editor or admin"))
    }
}

/// The kinds of resource that carry an owner, tags, a note and a history.
/// Studies join with their own table.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize, sqlx::Type)]
#[serde(rename_all = "lowercase")]
#[sqlx(type_name = "TEXT", rename_all = "lowercase")]
pub enum ResourceKind {
    Job,
    Study,
}

impl ResourceKind {
    /// The table holding the resource's `id`, `owner`, `note`,
    /// `annotation_version` and `deleted_at` columns.
    pub fn table(self) -> &'static str {
        match self {
            ResourceKind::Job => "jobs",
            ResourceKind::Study => "studies",
        }
    }
}

/// What a history entry records.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, sqlx::Type)]
#[serde(rename_all = "lowercase")]
#[sqlx(type_name = "TEXT", rename_all = "lowercase")]
pub enum Action {
    Submit,
    Import,
    Cancel,
    Annotate,
    Delete,
}

/// Who is asking: a token's name and role (`local` / admin with auth off).
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct Identity {
    pub name: String,
    pub role: Role,
}

impl Identity {
    /// The identity of every request when the server runs with `--auth off`.
    pub fn local() -> Identity {
        Identity {
            name: LOCAL_OWNER.to_string(),
            role: Role::Admin,
        }
    }

    /// Whether this identity may change a resource owned by `owner`.
    pub fn may_modify(&self, owner: &str) -> bool {
        self.role == Role::Admin || (self.role >= Role::Editor && self.name == owner)
    }
}

/// The owner of jobs submitted without identity (and of pre-team jobs).
pub const LOCAL_OWNER: &str = "local";
/// The readable prefix of every token.
pub const TOKEN_PREFIX: &str = "edl_";
/// Random bytes per token (256 bits).
const TOKEN_BYTES: usize = 32;

/// A new random secret with `prefix` (`edl_` for tokens).
pub fn random_secret(prefix: &str) -> Result<String, getrandom::Error> {
    let mut bytes = [0u8; TOKEN_BYTES];
    getrandom::fill(&mut bytes)?;
    Ok(format!("{prefix}{}", hex::encode(bytes)))
}

/// A new API token.
pub fn new_token() -> Result<String, getrandom::Error> {
    random_secret(TOKEN_PREFIX)
}

/// SHA-256 of a secret, as stored.
pub fn digest(secret: &str) -> [u8; 32] {
    Sha256::digest(secret.as_bytes()).into()
}

/// Constant-time equality of two digests.
pub fn digest_eq(a: &[u8], b: &[u8]) -> bool {
    a.ct_eq(b).into()
}

pub use crate::user_text::{MAX_NOTE_BYTES, MAX_TAGS, check_note};
use crate::user_text::{MAX_TAG_CHARS, MAX_TOKEN_NAME_CHARS};

/// Token names: 1-64 characters of `[A-Za-z0-9_.@-]`.
pub fn check_token_name(name: &str) -> Result<(), String> {
    if name.is_empty() || name.chars().count() > MAX_TOKEN_NAME_CHARS {
        return Err(format!("must be 1 to {MAX_TOKEN_NAME_CHARS} characters"));
    }
    if !name
        .chars()
        .all(|c| c.is_ascii_alphanumeric() || matches!(c, '_' | '.' | '@' | '-'))
    {
        return Err("may contain only A-Z a-z 0-9 _ . @ -".into());
    }
    Ok(())
}

/// Check one tag: 1-64 characters of `[A-Za-z0-9_.:/-]`.
pub fn check_tag(tag: &str) -> Result<(), String> {
    if tag.is_empty() || tag.chars().count() > MAX_TAG_CHARS {
        return Err(format!("a tag has 1 to {MAX_TAG_CHARS} characters"));
    }
    if !tag
        .chars()
        .all(|c| c.is_ascii_alphanumeric() || matches!(c, '_' | '.' | ':' | '/' | '-'))
    {
        return Err(format!(
            "tag {tag:?} may contain only A-Z a-z 0-9 _ . : / -"
        ));
    }
    Ok(())
}

/// Check a tag list; returns it sorted without repeats. The error names the
/// field (`tags` or `tags[i]`) and the rule.
pub fn normalise_tags(tags: &[String]) -> Result<Vec<String>, (String, String)> {
    if tags.len() > MAX_TAGS {
        return Err(("tags".into(), format!("at most {MAX_TAGS} tags")));
    }
    for (i, t) in tags.iter().enumerate() {
        check_tag(t).map_err(|m| (format!("tags[{i}]"), m))?;
    }
    let mut out = tags.to_vec();
    out.sort();
    out.dedup();
    Ok(out)
}

/// A duration like `30d`, `12h`, `45m`, `10s` (or plain seconds).
pub fn parse_age(s: &str) -> Result<Duration, String> {
    let s = s.trim();
    let (num, unit) = match s.find(|c: char| !c.is_ascii_digit()) {
        Some(i) => s.split_at(i),
        None => (s, "s"),
    };
    let n: u64 = num
        .parse()
        .map_err(|_| format!("{s:?} is not a duration like 30d, 12h, 45m or 10s"))?;
    let secs = match unit {
        "s" => 1,
        "m" => 60,
        "h" => 3600,
        "d" => 86_400,
        "w" => 7 * 86_400,
        _ => {
            return Err(format!(
                "unknown unit {unit:?} in {s:?}; use s, m, h, d or w"
            ));
        }
    };
    n.checked_mul(secs)
        .map(Duration::from_secs)
        .ok_or_else(|| format!("{s:?} is too long"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tokens_are_prefixed_random_and_hashed() {
        let a = new_token().unwrap();
        let b = new_token().unwrap();
        assert!(a.starts_with("edl_") && a.len() == 4 + 64);
        assert_ne!(a, b);
        assert!(digest_eq(&digest(&a), &digest(&a)));
        assert!(!digest_eq(&digest(&a), &digest(&b)));
        assert!(!digest_eq(&digest(&a), &[0u8; 3]));
    }

    #[test]
    fn roles_are_ordered_and_parse() {
        assert!(Role::Viewer < Role::Editor && Role::Editor < Role::Admin);
        assert_eq!("editor".parse::<Role>(), Ok(Role::Editor));
        assert!("root".parse::<Role>().is_err());
        let id = Identity {
            name: "ann".into(),
            role: Role::Editor,
        };
        assert!(id.may_modify("ann") && !id.may_modify("bob"));
        let v = Identity {
            name: "ann".into(),
            role: Role::Viewer,
        };
        assert!(!v.may_modify("ann"));
        assert!(Identity::local().may_modify("bob"));
    }

    #[test]
    fn tags_and_ages() {
        assert_eq!(
            normalise_tags(&["b".into(), "a".into(), "b".into()]).unwrap(),
            ["a", "b"]
        );
        assert_eq!(
            normalise_tags(&["ok".into(), "no space".into()])
                .unwrap_err()
                .0,
            "tags[1]"
        );
        assert!(normalise_tags(&vec!["x".to_string(); 33]).is_err());
        assert!(check_tag(&"x".repeat(65)).is_err());
        assert!(check_tag("team/a:b-c_d.e").is_ok());
        assert_eq!(parse_age("30d").unwrap(), Duration::from_secs(30 * 86_400));
        assert_eq!(parse_age("0s").unwrap(), Duration::ZERO);
        assert_eq!(parse_age("90").unwrap(), Duration::from_secs(90));
        assert!(parse_age("3y").is_err() && parse_age("d").is_err());
    }
}
