-- Cancel across nodes (docs/scale.md, "Cancelling a job another node
-- runs"): a cancel that reaches a node other than the one running the job
-- stamps `cancel_requested_at` (RFC 3339 UTC text) on the running job; its
-- node sees it (a notification, or its next lease renewal), stops the solve
-- and stores the partial result as `cancelled`. Meaningful only while the
-- job is `running`. SQLite has one node, so the column stays NULL there;
-- the schemas are kept alike.
ALTER TABLE jobs ADD COLUMN cancel_requested_at TEXT;
