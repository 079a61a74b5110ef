//! `--database`: a file path or `sqlite:PATH` selects SQLite (one node),
//! `postgres://…` or `postgresql://…` selects PostgreSQL (many nodes).

use std::fmt;
use std::path::{Path, PathBuf};
use std::str::FromStr;

use super::StoreError;

/// Where the store lives.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum DatabaseUrl {
    Sqlite(PathBuf),
    Postgres(String),
}

impl FromStr for DatabaseUrl {
    type Err = StoreError;

    fn from_str(s: &str) -> Result<DatabaseUrl, StoreError> {
        let s = s.trim();
        if s.starts_with("postgres://") || s.starts_with("postgresql://") {
            return Ok(DatabaseUrl::Postgres(s.to_string()));
        }
        let path = match s.strip_prefix("sqlite:") {
            Some(rest) => rest.strip_prefix("//").unwrap_or(rest),
            None => s,
        };
        if path.is_empty() || path.contains("://") {
            return Err(StoreError::BadUrl(s.to_string()));
        }
        Ok(DatabaseUrl::Sqlite(PathBuf::from(path)))
    }
}

impl From<&Path> for DatabaseUrl {
    fn from(p: &Path) -> DatabaseUrl {
        DatabaseUrl::Sqlite(p.to_path_buf())
    }
}

impl fmt::Display for DatabaseUrl {
    /// For logs: a PostgreSQL URL without its password.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            DatabaseUrl::Sqlite(p) => write!(f, "{}", p.display()),
            DatabaseUrl::Postgres(url) => f.write_str(&redact(url)),
        }
    }
}

fn redact(url: &str) -> String {
    let Some((scheme, rest)) = url.split_once("://") else {
        return url.to_string();
    };
    let Some((userinfo, host)) = rest.split_once('@') else {
        return url.to_string();
    };
    match userinfo.split_once(':') {
        Some((user, _)) => format!("{scheme}://{user}:***@{host}"),
        None => format!("{scheme}://{userinfo}@{host}"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paths_and_urls_select_the_backend() {
        let p = |s: &str| s.parse::<DatabaseUrl>().unwrap();
        assert_eq!(p("./edlopt.db"), DatabaseUrl::Sqlite("./edlopt.db".into()));
        assert_eq!(
            p("sqlite:/tmp/a.db"),
            DatabaseUrl::Sqlite("/tmp/a.db".into())
        );
        assert_eq!(
            p("sqlite:///tmp/a.db"),
            DatabaseUrl::Sqlite("/tmp/a.db".into())
        );
        assert_eq!(
            p("postgres://u@127.0.0.1:5432/edl"),
            DatabaseUrl::Postgres("postgres://u@127.0.0.1:5432/edl".into())
        );
        assert!("mysql://x/y".parse::<DatabaseUrl>().is_err());
        assert!("".parse::<DatabaseUrl>().is_err());
        assert_eq!(
            p("postgresql://u:secret@h/db").to_string(),
            "postgresql://u:***@h/db"
        );
    }
}
