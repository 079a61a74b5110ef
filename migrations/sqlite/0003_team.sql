-- Team use (issue 13): API tokens, dashboard sessions, ownership, tags,
-- notes, soft deletion and a per-resource history of who did what.
-- Existing jobs (from a single-user server) are owned by `local`.

CREATE TABLE tokens (
    name         TEXT PRIMARY KEY NOT NULL,
    role         TEXT NOT NULL CHECK (role IN ('viewer', 'editor', 'admin')),
    -- SHA-256 of the whole token; the token itself is never stored.
    hash         BLOB NOT NULL UNIQUE,
    created_at   TEXT NOT NULL,
    last_used_at TEXT
);

-- Dashboard sign-ins: the cookie carries a random session id whose SHA-256
-- is stored here. Revoking the token ends its sessions (cascade).
CREATE TABLE sessions (
    hash       BLOB PRIMARY KEY NOT NULL,
    token_name TEXT NOT NULL REFERENCES tokens (name) ON DELETE CASCADE,
    created_at TEXT NOT NULL,
    expires_at TEXT NOT NULL
) WITHOUT ROWID;

ALTER TABLE jobs ADD COLUMN owner TEXT NOT NULL DEFAULT 'local';
ALTER TABLE jobs ADD COLUMN note TEXT NOT NULL DEFAULT '';
ALTER TABLE jobs ADD COLUMN annotation_version INTEGER NOT NULL DEFAULT 0;
ALTER TABLE jobs ADD COLUMN deleted_at TEXT;
-- For an imported job: {"server", "job_id"} of where it came from.
ALTER TABLE jobs ADD COLUMN source_json TEXT;

CREATE INDEX jobs_owner_seq ON jobs (owner, seq);

-- Tags of any resource kind ('job', later 'study'), keyed by id, never by name.
CREATE TABLE tags (
    kind        TEXT NOT NULL,
    resource_id TEXT NOT NULL,
    tag         TEXT NOT NULL,
    PRIMARY KEY (kind, resource_id, tag)
) WITHOUT ROWID;

CREATE INDEX tags_by_tag ON tags (kind, tag);

-- Who did what to a resource: submissions, cancels, annotations, deletions,
-- imports. Status changes are in `transitions`; this table names the actor.
CREATE TABLE history (
    seq         INTEGER PRIMARY KEY AUTOINCREMENT,
    kind        TEXT NOT NULL,
    resource_id TEXT NOT NULL,
    at          TEXT NOT NULL,
    actor       TEXT NOT NULL,
    action      TEXT NOT NULL,
    detail_json TEXT
);

CREATE INDEX history_by_resource ON history (kind, resource_id, seq);

-- Jobs that existed before this migration were submitted by `local`.
INSERT INTO history (kind, resource_id, at, actor, action, detail_json)
    SELECT 'job', id, created_at, 'local', 'submit', NULL FROM jobs;
