//! The job list (`GET /v1/jobs`): its filters, search terms and sort order,
//! and their SQL on each backend. Only fixed fragments are spliced into the
//! statement; every user value is bound.

use serde::{Deserialize, Serialize};
use serde_json::{Value, json};
use sqlx::AssertSqlSafe;

use super::db::{Dialect, on_pool};
use super::rows::{JOB_COLUMNS, JobRow};
use super::{JobRecord, Store, StoreError};
use crate::status::JobStatus;
use crate::team::ResourceKind;

/// Filters of a job listing.
#[derive(Debug, Clone, Default)]
pub struct ListFilter {
    pub status: Option<JobStatus>,
    pub problem: Option<String>,
    /// Case-insensitive substring of the name.
    pub name: Option<String>,
    /// Jobs of this owner only.
    pub owner: Option<String>,
    /// Jobs carrying every one of these tags.
    pub tags: Vec<String>,
    /// Only the points of this study.
    pub study_id: Option<String>,
    /// Leave out every study's points (jobs submitted on their own only).
    pub hide_study_points: bool,
    /// Search terms, all of which must match (see [`term_matches`]).
    pub search: Vec<String>,
    pub sort: JobSort,
    pub limit: u32,
    pub offset: u32,
}

/// Column the job list is ordered by; `descending` reverses it. Ties (and
/// jobs without the value, last either way) keep newest first.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct JobSort {
    pub key: SortKey,
    pub descending: bool,
}

impl Default for JobSort {
    /// Newest first.
    fn default() -> Self {
        JobSort {
            key: SortKey::Created,
            descending: true,
        }
    }
}

/// The sortable columns of the job list (`?sort=`, `-` prefix for descending).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SortKey {
    #[default]
    Created,
    Name,
    Problem,
    Status,
    Iteration,
    MassKg,
    MaxQPa,
}

impl SortKey {
    pub const ALL: [&'static str; 7] = [
        "created",
        "name",
        "problem",
        "status",
        "iteration",
        "mass_kg",
        "max_q_pa",
    ];

    pub fn parse(s: &str) -> Option<SortKey> {
        serde_json::from_value(Value::String(s.to_string())).ok()
    }

    /// The SQL expression; a final mass or max Q falls back to the running
    /// job's latest iterate, as the list shows it. Text is compared byte by
    /// byte on both backends (SQLite's BINARY; PostgreSQL's `"C"` collation,
    /// whatever the database's own), so the order is the same.
    fn column(self, d: Dialect) -> &'static str {
        match self {
            SortKey::Created => "seq",
            SortKey::Name => d.pick("lower(name)", r#"lower(name) COLLATE "C""#),
            SortKey::Problem => d.pick("problem", r#"problem COLLATE "C""#),
            SortKey::Status => d.pick("status", r#"status COLLATE "C""#),
            SortKey::Iteration => "progress_iteration",
            SortKey::MassKg => "COALESCE(mass_kg, progress_mass_kg)",
            SortKey::MaxQPa => "COALESCE(max_q_pa, progress_max_q_pa)",
        }
    }
}

impl JobSort {
    /// `ORDER BY` clause: only fixed column expressions, never user text.
    fn order_by(self, d: Dialect) -> String {
        let dir = if self.descending { "DESC" } else { "ASC" };
        match self.key {
            SortKey::Created => format!("seq {dir}"),
            k => format!("({c}) IS NULL, {c} {dir}, seq DESC", c = k.column(d)),
        }
    }
}

/// The search terms as bound: a JSON array of `{"text": term, "pa": number
/// or null}`. The number is parsed here, once, so that both backends compare
/// a Q bound as the same `f64` and PostgreSQL never casts user text (a cast
/// of a term that is not a number would fail the whole query).
fn search_json(terms: &[String]) -> String {
    let terms: Vec<Value> = terms
        .iter()
        .map(|t| {
            let pa = t.parse::<f64>().ok().filter(|v| v.is_finite());
            json!({ "text": t, "pa": pa })
        })
        .collect();
    Value::Array(terms).to_string()
}

/// The bound terms as rows `term(word, pa)`: SQLite's `json_each`;
/// PostgreSQL's `jsonb_array_elements` over the text cast to `jsonb` (`->>`
/// gives SQL NULL for a JSON null, and `pa` is a number we wrote).
fn search_terms_table(d: Dialect) -> &'static str {
    d.pick(
        "(SELECT json_extract(value, '$.text') AS word, json_extract(value, '$.pa') AS pa
           FROM json_each($9))",
        "(SELECT t ->> 'text' AS word, (t ->> 'pa')::float8 AS pa
           FROM jsonb_array_elements($9::jsonb) AS t)",
    )
}

/// What one search term matches, case-insensitively: a substring of the
/// name, a prefix of the id, a substring of the problem or of the wind
/// profile or direction, or, as a number, a Q bound (Pa) of either phase.
/// Columns are qualified, as the term table has names of its own. Case JSON
/// is TEXT on both backends: `json_extract` on SQLite, `::jsonb` and `#>>`
/// on PostgreSQL. `lower` folds ASCII on SQLite and follows the database's
/// ctype on PostgreSQL; ids, problems and wind names are ASCII.
fn term_matches(d: Dialect) -> &'static str {
    d.pick(
        "instr(lower(jobs.name), lower(term.word)) > 0
         OR substr(jobs.id, 1, length(term.word)) = lower(term.word)
         OR instr(jobs.problem, lower(term.word)) > 0
         OR instr(lower(COALESCE(json_extract(jobs.case_json, '$.wind.profile'), '')), lower(term.word)) > 0
         OR instr(lower(COALESCE(json_extract(jobs.case_json, '$.wind.direction'), '')), lower(term.word)) > 0
         OR json_extract(jobs.case_json, '$.constraints.q_max_pa') = term.pa
         OR json_extract(jobs.case_json, '$.constraints.q_max_parachute_pa') = term.pa",
        "strpos(lower(jobs.name), lower(term.word)) > 0
         OR starts_with(jobs.id, lower(term.word))
         OR strpos(jobs.problem, lower(term.word)) > 0
         OR strpos(lower(COALESCE(jobs.case_json::jsonb #>> '{wind,profile}', '')), lower(term.word)) > 0
         OR strpos(lower(COALESCE(jobs.case_json::jsonb #>> '{wind,direction}', '')), lower(term.word)) > 0
         OR (jobs.case_json::jsonb #>> '{constraints,q_max_pa}')::float8 = term.pa
         OR (jobs.case_json::jsonb #>> '{constraints,q_max_parachute_pa}')::float8 = term.pa",
    )
}

/// `WHERE` of a job listing; `$1`…`$10` as bound by [`Store::list`].
fn list_where(d: Dialect) -> String {
    let name = d.pick(
        "instr(lower(name), lower($3)) > 0",
        "strpos(lower(name), lower($3)) > 0",
    );
    let tags = d.pick(
        "SELECT value FROM json_each($6)",
        "SELECT jsonb_array_elements_text($6::jsonb)",
    );
    // A job is out if any term matches nothing; a comparison with a NULL
    // (no Q bound, a term that is no number) is "unknown", which counts as
    // no match, hence the COALESCE.
    let terms = search_terms_table(d);
    let matches = term_matches(d);
    format!(
        "WHERE ($1 IS NULL OR status = $1) AND ($2 IS NULL OR problem = $2)
           AND ($3 IS NULL OR {name})
           AND deleted_at IS NULL AND ($4 IS NULL OR owner = $4)
           AND ($5 = 0 OR (SELECT COUNT(*) FROM tags t WHERE t.kind = $7 AND t.resource_id = jobs.id
                            AND t.tag IN ({tags})) = $5)
           AND ($8 IS NULL OR study_id = $8)
           AND ($10 = 0 OR study_id IS NULL)
           AND NOT EXISTS (SELECT 1 FROM {terms} term WHERE NOT COALESCE({matches}, FALSE))"
    )
}

impl Store {
    /// A page of jobs in `f.sort`'s order, and the number matching the filter.
    pub async fn list(&self, f: &ListFilter) -> Result<(Vec<JobRecord>, u64), StoreError> {
        let mut tags = f.tags.clone();
        tags.sort();
        tags.dedup();
        let tags_json = serde_json::to_string(&tags).unwrap_or_else(|_| "[]".into());
        let search_json = search_json(&f.search);
        let dialect = self.pool.dialect();
        let filter = list_where(dialect);
        let rows_sql = format!(
            "SELECT {JOB_COLUMNS} FROM jobs {filter} ORDER BY {} LIMIT $11 OFFSET $12",
            f.sort.order_by(dialect)
        );
        let count_sql = format!("SELECT COUNT(*) FROM jobs {filter}");
        macro_rules! bind_filter {
            ($q:expr) => {
                $q.bind(f.status)
                    .bind(f.problem.as_deref())
                    .bind(f.name.as_deref())
                    .bind(f.owner.as_deref())
                    .bind(tags.len() as i64)
                    .bind(&tags_json)
                    .bind(ResourceKind::Job)
                    .bind(f.study_id.as_deref())
                    .bind(&search_json)
                    .bind(i64::from(f.hide_study_points))
            };
        }
        let rows: Vec<JobRow> = on_pool!(&self.pool, p => bind_filter!(sqlx::query_as(AssertSqlSafe(rows_sql)))
            .bind(i64::from(f.limit))
            .bind(i64::from(f.offset))
            .fetch_all(p)
            .await)?;
        let total: i64 = on_pool!(&self.pool, p => bind_filter!(sqlx::query_scalar(AssertSqlSafe(count_sql)))
            .fetch_one(p)
            .await)?;
        let mut jobs = rows
            .into_iter()
            .map(JobRecord::try_from)
            .collect::<Result<Vec<_>, _>>()?;
        self.fill_tags(&mut jobs).await?;
        Ok((jobs, total.max(0) as u64))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn search_terms_carry_their_number_only_when_they_are_one() {
        let terms = ["700", "1e3", "calm", "inf", "NaN", "7OO"].map(String::from);
        let v: Value = serde_json::from_str(&search_json(&terms)).unwrap();
        let pa: Vec<Option<f64>> = v
            .as_array()
            .unwrap()
            .iter()
            .map(|t| t["pa"].as_f64())
            .collect();
        assert_eq!(pa, [Some(700.0), Some(1000.0), None, None, None, None]);
        assert_eq!(v[2]["text"], "calm");
    }

    #[test]
    fn the_order_is_fixed_sql_for_every_key() {
        let s = JobSort {
            key: SortKey::Name,
            descending: false,
        };
        assert_eq!(
            s.order_by(Dialect::Postgres),
            r#"(lower(name) COLLATE "C") IS NULL, lower(name) COLLATE "C" ASC, seq DESC"#
        );
        assert_eq!(JobSort::default().order_by(Dialect::Sqlite), "seq DESC");
        for name in SortKey::ALL {
            assert!(SortKey::parse(name).is_some(), "{name}");
        }
    }
}
