//! The same test bodies on both backends: SQLite (a file in the test's temp
//! dir) and PostgreSQL (a fresh database on the cluster whose URL
//! `.ci/postgres.sh start` exports as `EDLOPT_TEST_POSTGRES_URL`).

use std::ffi::OsStr;
use std::path::{Path, PathBuf};

use sqlx::Connection;

/// The env variable naming the test cluster (an admin URL on it).
pub const PG_URL_ENV: &str = "EDLOPT_TEST_POSTGRES_URL";

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Backend {
    Sqlite,
    Postgres,
}

impl Backend {
    /// PostgreSQL if the test cluster is configured; otherwise `None`, with a
    /// skip message (or a panic when `EDLOPT_REQUIRE_POSTGRES` is set, as in CI).
    pub fn postgres(test: &str) -> Option<Backend> {
        if std::env::var_os(PG_URL_ENV).is_some() {
            return Some(Backend::Postgres);
        }
        assert!(
            std::env::var_os("EDLOPT_REQUIRE_POSTGRES").is_none(),
            "{test}: EDLOPT_REQUIRE_POSTGRES is set but {PG_URL_ENV} is not"
        );
        eprintln!(
            "SKIPPED {test} on PostgreSQL: {PG_URL_ENV} is not set \
             (eval \"$(.ci/postgres.sh start)\" exports it)"
        );
        None
    }

    /// A new, empty database for one test, named after `name` (SQLite: the
    /// file `dir/name`).
    pub async fn db(self, dir: &Path, name: &str) -> Db {
        match self {
            Backend::Sqlite => Db {
                arg: dir.join(name).to_string_lossy().into_owned(),
                dir: dir.to_path_buf(),
                stem: name.to_string(),
                backend: self,
            },
            Backend::Postgres => {
                let admin = std::env::var(PG_URL_ENV).expect("checked by Backend::postgres");
                let db_name = format!("edlopt_{}", uuid::Uuid::new_v4().simple());
                let mut conn = sqlx::PgConnection::connect(&admin)
                    .await
                    .expect("connecting to the test cluster");
                sqlx::query(sqlx::AssertSqlSafe(format!("CREATE DATABASE {db_name}")))
                    .execute(&mut conn)
                    .await
                    .expect("creating a test database");
                conn.close().await.ok();
                let base = admin.rsplit_once('/').map_or(admin.as_str(), |(b, _)| b);
                Db {
                    arg: format!("{base}/{db_name}"),
                    dir: dir.to_path_buf(),
                    stem: name.to_string(),
                    backend: self,
                }
            }
        }
    }
}

/// One test's database: what `--database` gets.
#[derive(Debug, Clone)]
pub struct Db {
    arg: String,
    dir: PathBuf,
    stem: String,
    pub backend: Backend,
}

impl Db {
    /// The `--database` value.
    pub fn as_str(&self) -> &str {
        &self.arg
    }

    /// Where a server on this database writes its log.
    pub fn log_path(&self, unique: u128) -> PathBuf {
        self.dir.join(format!("{}.log.{unique}", self.stem))
    }

    /// A scalar query, beside a running server.
    pub async fn scalar(&self, sql: &str) -> i64 {
        let sql = sqlx::AssertSqlSafe(sql.to_string());
        match self.backend {
            Backend::Sqlite => {
                let opts = sqlx::sqlite::SqliteConnectOptions::new()
                    .filename(&self.arg)
                    .read_only(true);
                let mut conn = sqlx::SqliteConnection::connect_with(&opts).await.unwrap();
                let n: i64 = sqlx::query_scalar(sql).fetch_one(&mut conn).await.unwrap();
                conn.close().await.ok();
                n
            }
            Backend::Postgres => {
                let mut conn = sqlx::PgConnection::connect(&self.arg).await.unwrap();
                let n: i64 = sqlx::query_scalar(sql).fetch_one(&mut conn).await.unwrap();
                conn.close().await.ok();
                n
            }
        }
    }
}

impl Db {
    /// The same PostgreSQL database under another connection parameter
    /// (e.g. `application_name=node-a`, to tell nodes apart in its views).
    pub fn with_param(&self, param: &str) -> Db {
        assert_eq!(
            self.backend,
            Backend::Postgres,
            "a URL parameter needs PostgreSQL"
        );
        let sep = if self.arg.contains('?') { '&' } else { '?' };
        Db {
            arg: format!("{}{sep}{param}", self.arg),
            ..self.clone()
        }
    }

    /// The same database through another URL (e.g. via a proxy).
    pub fn map_url(&self, f: impl FnOnce(&str) -> String) -> Db {
        Db {
            arg: f(&self.arg),
            ..self.clone()
        }
    }

    /// Rows of a PostgreSQL query, every column cast to text by the caller
    /// (`NULL` as the empty string), beside running servers.
    pub async fn rows(&self, sql: &str) -> Vec<Vec<String>> {
        use sqlx::Row;
        assert_eq!(self.backend, Backend::Postgres, "rows() reads PostgreSQL");
        let mut conn = sqlx::PgConnection::connect(&self.arg).await.unwrap();
        let rows = sqlx::query(sqlx::AssertSqlSafe(sql.to_string()))
            .fetch_all(&mut conn)
            .await
            .unwrap();
        conn.close().await.ok();
        rows.iter()
            .map(|r| {
                (0..r.len())
                    .map(|k| r.get::<Option<String>, _>(k).unwrap_or_default())
                    .collect()
            })
            .collect()
    }

    /// Run PostgreSQL statements (simple protocol: several at once).
    pub async fn execute(&self, sql: &str) {
        assert_eq!(
            self.backend,
            Backend::Postgres,
            "execute() runs on PostgreSQL"
        );
        let mut conn = sqlx::PgConnection::connect(&self.arg).await.unwrap();
        sqlx::raw_sql(sqlx::AssertSqlSafe(sql.to_string()))
            .execute(&mut conn)
            .await
            .unwrap();
        conn.close().await.ok();
    }
}

impl Db {
    /// Whether `secret` appears anywhere the database keeps tokens: the
    /// SQLite file and its WAL byte for byte; PostgreSQL's `tokens` and
    /// `sessions` rows, as text and in their hashes.
    pub async fn stores_secret(&self, secret: &str) -> bool {
        match self.backend {
            Backend::Sqlite => {
                let path = PathBuf::from(&self.arg);
                let raw = std::fs::read(&path).unwrap();
                let wal = std::fs::read(path.with_extension("db-wal")).unwrap_or_default();
                [raw, wal]
                    .iter()
                    .any(|b| b.windows(secret.len()).any(|w| w == secret.as_bytes()))
            }
            Backend::Postgres => {
                let mut conn = sqlx::PgConnection::connect(&self.arg).await.unwrap();
                let n: i64 = sqlx::query_scalar(
                    "SELECT (SELECT COUNT(*) FROM tokens t WHERE strpos(t::text, $1) > 0
                               OR position(convert_to($1, 'UTF8') IN t.hash) > 0)
                          + (SELECT COUNT(*) FROM sessions s WHERE strpos(s::text, $1) > 0
                               OR position(convert_to($1, 'UTF8') IN s.hash) > 0)",
                )
                .bind(secret)
                .fetch_one(&mut conn)
                .await
                .unwrap();
                conn.close().await.ok();
                n > 0
            }
        }
    }
}

impl AsRef<OsStr> for Db {
    fn as_ref(&self) -> &OsStr {
        OsStr::new(&self.arg)
    }
}

impl From<&Path> for Db {
    fn from(p: &Path) -> Db {
        Db {
            arg: p.to_string_lossy().into_owned(),
            dir: p
                .parent()
                .map_or_else(|| PathBuf::from("."), Path::to_path_buf),
            stem: p
                .file_name()
                .map_or_else(|| "db".into(), |n| n.to_string_lossy().into_owned()),
            backend: Backend::Sqlite,
        }
    }
}

impl From<&PathBuf> for Db {
    fn from(p: &PathBuf) -> Db {
        Db::from(p.as_path())
    }
}

impl From<&Db> for Db {
    fn from(d: &Db) -> Db {
        d.clone()
    }
}

/// `both_backends!(name)`: tests `name::sqlite` and `name::postgres` running
/// `async fn name(backend: Backend)`.
#[macro_export]
macro_rules! both_backends {
    ($($name:ident),* $(,)?) => {
        $(
            mod $name {
                use super::common::backend::Backend;

                #[tokio::test(flavor = "multi_thread", worker_threads = 2)]
                async fn sqlite() {
                    super::$name(Backend::Sqlite).await
                }

                #[tokio::test(flavor = "multi_thread", worker_threads = 2)]
                async fn postgres() {
                    if let Some(b) = Backend::postgres(stringify!($name)) {
                        super::$name(b).await
                    }
                }
            }
        )*
    };
}
