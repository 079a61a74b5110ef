//! The job list (`GET /v1/jobs`): its filters, search terms and sort order,
//! and their SQL on each backend, built with sqlx's `QueryBuilder` (`?` on
//! SQLite, `$n` on PostgreSQL). Only fixed fragments are spliced into the
//! statement; every user value is bound.

use serde::{Deserialize, Serialize};
use serde_json::{Value, json};
use sqlx::{Database, Encode, QueryBuilder, Type};

use super::db::{Dialect, on_pool};
use super::rows::{JOB_COLUMNS, JobRow};
use super::{JobRecord, Store, StoreError};
use crate::case::ProblemKind;
use crate::status::JobStatus;
use crate::team::ResourceKind;

/// Filters of a job listing.
#[derive(Debug, Clone, Default)]
pub struct ListFilter {
    pub status: Option<JobStatus>,
    pub problem: Option<ProblemKind>,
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

/// `WHERE` of a job listing, every user value bound. A condition is
/// pushed only when its filter is set.
fn push_list_where<DB: Database>(
    qb: &mut QueryBuilder<DB>,
    d: Dialect,
    f: &ListFilter,
    tags: &[String],
) where
    JobStatus: for<'t> Encode<'t, DB> + Type<DB>,
    ProblemKind: for<'t> Encode<'t, DB> + Type<DB>,
    ResourceKind: for<'t> Encode<'t, DB> + Type<DB>,
    String: for<'t> Encode<'t, DB> + Type<DB>,
    i64: for<'t> Encode<'t, DB> + Type<DB>,
{
    qb.push(" WHERE deleted_at IS NULL");
    if let Some(status) = f.status {
        qb.push(" AND status = ").push_bind(status);
    }
    if let Some(problem) = f.problem {
        qb.push(" AND problem = ").push_bind(problem);
    }
    if let Some(name) = &f.name {
        qb.push(d.pick(
            " AND instr(lower(name), lower(",
            " AND strpos(lower(name), lower(",
        ))
        .push_bind(name.clone())
        .push(")) > 0");
    }
    if let Some(owner) = &f.owner {
        qb.push(" AND owner = ").push_bind(owner.clone());
    }
    push_tags_filter(qb, ResourceKind::Job, "jobs.id", tags);
    if let Some(study_id) = &f.study_id {
        qb.push(" AND study_id = ").push_bind(study_id.clone());
    }
    if f.hide_study_points {
        qb.push(" AND study_id IS NULL");
    }
    if !f.search.is_empty() {
        // A job is out if any term matches nothing; a comparison with a NULL
        // (no Q bound, a term that is no number) is "unknown", which counts
        // as no match, hence the COALESCE. The terms are rows `term(word,
        // pa)`: SQLite's `json_each`; PostgreSQL's `jsonb_array_elements`
        // over the text cast to `jsonb` (`->>` gives SQL NULL for a JSON
        // null, and `pa` is a number we wrote).
        qb.push(d.pick(
            " AND NOT EXISTS (SELECT 1 FROM (SELECT json_extract(value, '$.text') AS word,
                json_extract(value, '$.pa') AS pa FROM json_each(",
            " AND NOT EXISTS (SELECT 1 FROM (SELECT t ->> 'text' AS word,
                (t ->> 'pa')::float8 AS pa FROM jsonb_array_elements(",
        ))
        .push_bind(search_json(&f.search))
        .push(d.pick("))", "::jsonb) AS t)"))
        .push(format!(
            " term WHERE NOT COALESCE({}, FALSE))",
            term_matches(d)
        ));
    }
}

/// `AND` the resource carries every one of `tags` (sorted, no duplicates),
/// `id_column` naming the listed resource's id; nothing when there are none.
pub(super) fn push_tags_filter<DB: Database>(
    qb: &mut QueryBuilder<DB>,
    kind: ResourceKind,
    id_column: &str,
    tags: &[String],
) where
    ResourceKind: for<'t> Encode<'t, DB> + Type<DB>,
    String: for<'t> Encode<'t, DB> + Type<DB>,
    i64: for<'t> Encode<'t, DB> + Type<DB>,
{
    if tags.is_empty() {
        return;
    }
    qb.push(" AND (SELECT COUNT(*) FROM tags t WHERE t.kind = ")
        .push_bind(kind)
        .push(format!(" AND t.resource_id = {id_column} AND t.tag IN ("));
    let mut list = qb.separated(", ");
    for tag in tags {
        list.push_bind(tag.clone());
    }
    qb.push(")) = ")
        .push_bind(i64::try_from(tags.len()).unwrap_or(i64::MAX));
}

/// Sorted, without duplicates: each tag is counted once.
pub(super) fn distinct_tags(tags: &[String]) -> Vec<String> {
    let mut tags = tags.to_vec();
    tags.sort();
    tags.dedup();
    tags
}

impl Store {
    /// A page of jobs in `f.sort`'s order, and the number matching the filter.
    pub async fn list(&self, f: &ListFilter) -> Result<(Vec<JobRecord>, u64), StoreError> {
        let tags = distinct_tags(&f.tags);
        let dialect = self.pool.dialect();
        let order = f.sort.order_by(dialect);
        let rows: Vec<JobRow> = on_pool!(&self.pool, p => {
            let mut qb = QueryBuilder::new(format!("SELECT {JOB_COLUMNS} FROM jobs"));
            push_list_where(&mut qb, dialect, f, &tags);
            qb.push(format!(" ORDER BY {order} LIMIT "))
                .push_bind(i64::from(f.limit))
                .push(" OFFSET ")
                .push_bind(i64::from(f.offset));
            qb.build_query_as().fetch_all(p).await
        })?;
        let total: i64 = on_pool!(&self.pool, p => {
            let mut qb = QueryBuilder::new("SELECT COUNT(*) FROM jobs");
            push_list_where(&mut qb, dialect, f, &tags);
            qb.build_query_scalar().fetch_one(p).await
        })?;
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
