-- Claiming and leases (issue 15 stage 3, docs/scale.md). A worker claims a
-- queued job by setting `status = 'running'`, `attempts = attempts + 1` (the
-- run counter every fenced write checks), `lease_owner` (its node id) and
-- `lease_expires_at` (RFC 3339 UTC text, like every timestamp here); it
-- renews the lease while it solves. Both lease columns are cleared when the
-- job leaves `running`, so only running jobs carry them.
ALTER TABLE jobs ADD COLUMN lease_owner      TEXT;
ALTER TABLE jobs ADD COLUMN lease_expires_at TEXT;
CREATE INDEX jobs_lease ON jobs (status, lease_expires_at);
