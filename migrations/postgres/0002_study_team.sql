-- As SQLite's 0005_study_team.sql: the annotation columns of studies.

ALTER TABLE studies ADD COLUMN note TEXT NOT NULL DEFAULT '';
ALTER TABLE studies ADD COLUMN annotation_version BIGINT NOT NULL DEFAULT 0;
ALTER TABLE studies ADD COLUMN deleted_at TEXT;

CREATE INDEX studies_owner_seq ON studies (owner, seq);

INSERT INTO history (kind, resource_id, at, actor, action, detail_json)
    SELECT 'study', id, created_at, owner, 'submit', NULL FROM studies;
