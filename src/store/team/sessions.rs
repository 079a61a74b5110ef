//! Dashboard sessions: a cookie secret standing for a token until it expires.

use std::time::Duration;

use super::tokens::IdentityRow;
use crate::store::db::on_pool;
use crate::store::time::rfc3339_in;
use crate::store::{Store, StoreError, now_rfc3339};
use crate::team::{self, Identity};

impl Store {
    /// Start a dashboard session for a token; returns the session secret.
    pub async fn create_session(
        &self,
        token_name: &str,
        lifetime: Duration,
    ) -> Result<String, StoreError> {
        let secret =
            team::random_secret("").map_err(|e| StoreError::Decode(format!("OS RNG: {e}")))?;
        let expires = rfc3339_in(lifetime);
        on_pool!(&self.pool, p => sqlx::query(
            "INSERT INTO sessions (hash, token_name, created_at, expires_at) VALUES ($1, $2, $3, $4)",
        )
        .bind(&team::digest(&secret)[..])
        .bind(token_name)
        .bind(now_rfc3339())
        .bind(expires)
        .execute(p)
        .await.map(|r| r.rows_affected()))?;
        Ok(secret)
    }

    /// The identity behind a session cookie, if the session (and its token) lives.
    pub async fn identify_session(&self, secret: &str) -> Result<Option<Identity>, StoreError> {
        let d = team::digest(secret);
        let row: Option<IdentityRow> = on_pool!(&self.pool, p => sqlx::query_as(
            "SELECT t.name, t.role, s.hash FROM sessions s JOIN tokens t ON t.name = s.token_name
             WHERE s.hash = $1 AND s.expires_at > $2",
        )
        .bind(&d[..])
        .bind(now_rfc3339())
        .fetch_optional(p)
        .await)?;
        Ok(row.and_then(|r| r.identity_if(&d)))
    }

    pub async fn delete_session(&self, secret: &str) -> Result<(), StoreError> {
        on_pool!(&self.pool, p => sqlx::query("DELETE FROM sessions WHERE hash = $1 OR expires_at <= $2")
            .bind(&team::digest(secret)[..])
            .bind(now_rfc3339())
            .execute(p)
            .await.map(|r| r.rows_affected()))?;
        Ok(())
    }
}
