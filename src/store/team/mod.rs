//! Storage of team use: tokens, sessions, annotations (tags and
//! notes with a version counter), soft deletion, history and purging.
//!
//! These writes go straight to the pool rather than through the writer task:
//! they are rare, single statements or short transactions, and SQLite's
//! busy timeout serialises them with the writer's batches. The `edlopt token`
//! and `edlopt gc` commands use them beside a running server the same way.
//!
//! Annotation functions take a [`crate::team::ResourceKind`] so studies reuse
//! them: the kind's table must have `id`, `owner`, `note`,
//! `annotation_version` and `deleted_at` columns.

//!
//! One file per job: [`tokens`], [`sessions`], [`annotations`], [`history`],
//! [`import`] and [`purge`] (soft deletion and `edlopt gc`).

mod annotations;
mod history;
mod import;
mod purge;
mod sessions;
mod tokens;

pub use annotations::{AnnotateOutcome, AnnotationPatch, Annotations};
pub use history::HistoryEntry;
pub(in crate::store) use history::record_tx;
pub use import::ImportedJob;
pub use purge::GcReport;
pub use tokens::TokenInfo;
