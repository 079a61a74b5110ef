-- Cancel across nodes (docs/scale.md, "Cancelling a job another node
-- runs"): as SQLite's 0008. A cancel that reaches a node other than the one
-- running the job stamps `cancel_requested_at` (RFC 3339 UTC text) and
-- notifies `edlopt_job_cancel` with the job id; the running node stops the
-- solve and stores the partial result as `cancelled`. A request whose node
-- died is finished as `cancelled` when its lease expires, not re-queued.
ALTER TABLE jobs ADD COLUMN cancel_requested_at TEXT;
