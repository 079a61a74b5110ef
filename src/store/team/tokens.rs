//! API tokens: created, listed, revoked, and the identity a presented token stands for.

use serde::Serialize;

use crate::store::db::on_pool;
use crate::store::{Store, StoreError, now_rfc3339};
use crate::team::{self, Identity, Role};

/// A token as listed (never the token itself).
#[derive(Debug, Clone, Serialize, sqlx::FromRow)]
pub struct TokenInfo {
    pub name: String,
    pub role: Role,
    pub created_at: String,
    pub last_used_at: Option<String>,
}

/// A token or session joined with its token: who it is, and the stored hash.
#[derive(sqlx::FromRow)]
pub(super) struct IdentityRow {
    name: String,
    role: Role,
    hash: Vec<u8>,
}

impl IdentityRow {
    /// The identity, if the stored hash is the presented one (compared in constant time).
    pub(super) fn identity_if(self, digest: &[u8]) -> Option<Identity> {
        team::digest_eq(&self.hash, digest).then_some(Identity {
            name: self.name,
            role: self.role,
        })
    }
}

impl Store {
    /// Create a token; `Ok(None)` if the name is taken. Returns the token
    /// (the only time it exists outside its holder's hands).
    pub async fn create_token(&self, name: &str, role: Role) -> Result<Option<String>, StoreError> {
        let token = team::new_token().map_err(|e| StoreError::Decode(format!("OS RNG: {e}")))?;
        let res = on_pool!(&self.pool, p => sqlx::query(
            "INSERT INTO tokens (name, role, hash, created_at) VALUES ($1, $2, $3, $4)
             ON CONFLICT (name) DO NOTHING",
        )
        .bind(name)
        .bind(role)
        .bind(&team::digest(&token)[..])
        .bind(now_rfc3339())
        .execute(p)
        .await.map(|r| r.rows_affected()))?;
        Ok((res == 1).then_some(token))
    }

    pub async fn list_tokens(&self) -> Result<Vec<TokenInfo>, StoreError> {
        Ok(on_pool!(&self.pool, p => sqlx::query_as(
            "SELECT name, role, created_at, last_used_at FROM tokens ORDER BY created_at, name",
        )
        .fetch_all(p)
        .await)?)
    }

    pub async fn token_count(&self) -> Result<u64, StoreError> {
        let n: i64 = on_pool!(&self.pool, p => sqlx::query_scalar("SELECT COUNT(*) FROM tokens")
            .fetch_one(p)
            .await)?;
        Ok(n.max(0) as u64)
    }

    /// Revoke (delete) a token and its dashboard sessions; whether it existed.
    pub async fn revoke_token(&self, name: &str) -> Result<bool, StoreError> {
        let res = on_pool!(&self.pool, p => sqlx::query("DELETE FROM tokens WHERE name = $1")
            .bind(name)
            .execute(p)
            .await.map(|r| r.rows_affected()))?;
        Ok(res == 1)
    }

    /// The identity of a presented token, if it is a live one.
    pub async fn identify_token(&self, token: &str) -> Result<Option<Identity>, StoreError> {
        let d = team::digest(token);
        let row: Option<IdentityRow> = on_pool!(&self.pool, p => sqlx::query_as("SELECT name, role, hash FROM tokens WHERE hash = $1")
            .bind(&d[..])
            .fetch_optional(p)
            .await)?;
        Ok(row.and_then(|r| r.identity_if(&d)))
    }

    /// Set a token's `last_used_at` (callers rate-limit this).
    pub async fn touch_token(&self, name: &str, at: &str) -> Result<(), StoreError> {
        on_pool!(&self.pool, p => sqlx::query("UPDATE tokens SET last_used_at = $1 WHERE name = $2")
            .bind(at)
            .bind(name)
            .execute(p)
            .await.map(|r| r.rows_affected()))?;
        Ok(())
    }
}
