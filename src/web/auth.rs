//! How requests are identified (`--auth on|off`) and the per-token record
//! of use; the middleware and the sign-in routes are `api::auth`'s.

use std::collections::HashMap;
use std::sync::Mutex;
use std::time::{Duration, Instant};

use crate::store::Store;

/// `last_used_at` is written at most this often per token.
pub const TOUCH_PERIOD: Duration = Duration::from_secs(60);

/// `edlopt serve --auth on|off`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum AuthMode {
    /// Every `/v1` request needs a token.
    On,
    /// One person on their own machine: no identity, every owner is `local`.
    Off,
}

/// Authentication state shared by the handlers.
pub struct Auth {
    pub mode: AuthMode,
    /// When each token's `last_used_at` was last written.
    touched: Mutex<HashMap<String, Instant>>,
}

impl Auth {
    pub fn new(mode: AuthMode) -> Auth {
        Auth {
            mode,
            touched: Mutex::new(HashMap::new()),
        }
    }

    /// Record a use of `name`, writing it at most once per [`TOUCH_PERIOD`].
    pub fn touch(&self, store: &Store, name: &str) {
        let now = Instant::now();
        {
            let mut t = self.touched.lock().unwrap_or_else(|p| p.into_inner());
            if t.get(name)
                .is_some_and(|at| now.duration_since(*at) < TOUCH_PERIOD)
            {
                return;
            }
            t.insert(name.to_string(), now);
        }
        let store = store.clone();
        let name = name.to_string();
        tokio::spawn(async move {
            if let Err(e) = store.touch_token(&name, &crate::store::now_rfc3339()).await {
                tracing::warn!(error = %e, token = %name, "cannot record token use");
            }
        });
    }
}
