-- Team use of studies (issue 13 meets issue 14): the columns the shared
-- annotation code (`store::team`, `ResourceKind::Study`) needs, as jobs got
-- in 0003. `owner` is already there (0004, `local` for existing studies).

ALTER TABLE studies ADD COLUMN note TEXT NOT NULL DEFAULT '';
ALTER TABLE studies ADD COLUMN annotation_version INTEGER NOT NULL DEFAULT 0;
ALTER TABLE studies ADD COLUMN deleted_at TEXT;

CREATE INDEX studies_owner_seq ON studies (owner, seq);

-- Studies that existed before this migration were submitted by their owner.
INSERT INTO history (kind, resource_id, at, actor, action, detail_json)
    SELECT 'study', id, created_at, owner, 'submit', NULL FROM studies;
