//! The HTTP layer under the router: the accept loop with header-read and
//! idle timeouts, the `Host` check, and headers every response carries.
//!
//! `axum::serve` sets no timer on hyper, so a connection that sends half a
//! request line is held forever (slowloris). This loop serves each connection
//! with hyper's HTTP/1 builder and a tokio timer: `header_read_timeout` runs
//! from the moment hyper waits for a request head, which is when the
//! connection opens and again each time a keep-alive connection goes idle
//! after a response (hyper >= 1.6). So one knob bounds both the time to send
//! headers and the idle time between requests; a response in progress (an
//! SSE stream) is never cut by it.

use std::net::{IpAddr, SocketAddr};
use std::time::Duration;

use axum::Router;
use axum::extract::{Request, State};
use axum::http::header;
use axum::middleware::Next;
use axum::response::{IntoResponse, Response};
use hyper_util::rt::{TokioIo, TokioTimer};
use hyper_util::service::TowerToHyperService;
use tokio::net::TcpListener;
use tokio::sync::watch;
use tokio_util::sync::CancellationToken;
use tracing::{debug, warn};

use super::{ApiError, AppState};

/// Which `Host` header values this server answers (DNS rebinding protection:
/// a page on `evil.example` that resolves its name to 127.0.0.1 sends
/// `Host: evil.example`, which a loopback server refuses).
#[derive(Debug, Clone)]
pub struct HostPolicy {
    port: u16,
    /// Host names or IP literals (lowercase, IPv6 in brackets) accepted with
    /// the bound port (or with no port when the bound port is 80).
    names: Vec<String>,
    /// `--allowed-host` entries: `name` (any port) or `name:port`.
    extra: Vec<(String, Option<u16>)>,
    /// Unspecified bind (0.0.0.0 / [::]): any IP literal is accepted, as no
    /// rebinding goes through a literal.
    any_ip_literal: bool,
}

fn split_host(h: &str) -> Option<(String, Option<u16>)> {
    let h = h.trim().to_ascii_lowercase();
    if h.is_empty() {
        return None;
    }
    if let Some(rest) = h.strip_prefix('[') {
        let (ip, after) = rest.split_once(']')?;
        let port = match after {
            "" => None,
            p => Some(p.strip_prefix(':')?.parse().ok()?),
        };
        return Some((format!("[{ip}]"), port));
    }
    match h.rsplit_once(':') {
        Some((name, port)) if !name.contains(':') => {
            Some((name.to_string(), Some(port.parse().ok()?)))
        }
        Some(_) => None, // an IPv6 literal without brackets is not a valid Host
        None => Some((h, None)),
    }
}

fn is_ip_literal(name: &str) -> bool {
    let bare = name.trim_start_matches('[').trim_end_matches(']');
    bare.parse::<IpAddr>().is_ok()
}

impl HostPolicy {
    pub fn new(bound: SocketAddr, allowed: &[String]) -> HostPolicy {
        let ip = bound.ip();
        let literal = match ip {
            IpAddr::V4(v4) => v4.to_string(),
            IpAddr::V6(v6) => format!("[{v6}]"),
        };
        let mut names = vec![literal];
        if ip.is_loopback() || ip.is_unspecified() {
            names.extend(["localhost", "127.0.0.1", "[::1]"].map(String::from));
        }
        let extra = allowed
            .iter()
            .filter_map(|a| split_host(a))
            .collect::<Vec<_>>();
        HostPolicy {
            port: bound.port(),
            names,
            extra,
            any_ip_literal: ip.is_unspecified(),
        }
    }

    /// Whether a request with this `Host` value is served.
    pub fn allows(&self, host: &str) -> bool {
        let Some((name, port)) = split_host(host) else {
            return false;
        };
        if self
            .extra
            .iter()
            .any(|(n, p)| *n == name && (p.is_none() || *p == port))
        {
            return true;
        }
        // Behind a port mapping (a container on 0.0.0.0) clients see another
        // port than the bound one; rebinding needs a name, never a port, so an
        // unspecified bind accepts its names and literals with any port.
        let port_ok = self.any_ip_literal || port.map_or(self.port == 80, |p| p == self.port);
        port_ok && (self.names.contains(&name) || (self.any_ip_literal && is_ip_literal(&name)))
    }
}

/// Middleware: 400 `invalid_host` unless the `Host` header is allowed.
pub async fn check_host(State(state): State<AppState>, req: Request, next: Next) -> Response {
    let host = req
        .headers()
        .get(header::HOST)
        .and_then(|v| v.to_str().ok())
        .map(str::to_string)
        .or_else(|| req.uri().authority().map(|a| a.to_string()));
    match host {
        Some(h) if state.config.hosts.allows(&h) => next.run(req).await,
        Some(h) => ApiError::BadHost(h).into_response(),
        None => ApiError::BadHost(String::new()).into_response(),
    }
}

/// Serve `app` on `listener` until `shutdown`; then stop accepting, let every
/// connection finish its response (bounded by `drain`), and return.
pub async fn serve(
    listener: TcpListener,
    app: Router,
    shutdown: CancellationToken,
    header_read_timeout: Duration,
    drain: Duration,
) {
    let (close_tx, close_rx) = watch::channel(());
    loop {
        let (stream, remote) = tokio::select! {
            r = listener.accept() => match r {
                Ok(x) => x,
                Err(e) => {
                    // Out of descriptors and the like: back off, keep serving.
                    warn!(error = %e, "accept failed");
                    tokio::time::sleep(Duration::from_millis(50)).await;
                    continue;
                }
            },
            _ = shutdown.cancelled() => break,
        };
        let _ = stream.set_nodelay(true);
        let service = TowerToHyperService::new(app.clone());
        let close_rx = close_rx.clone();
        let token = shutdown.clone();
        tokio::spawn(async move {
            let mut builder = hyper::server::conn::http1::Builder::new();
            builder
                .timer(TokioTimer::new())
                .header_read_timeout(header_read_timeout)
                .keep_alive(true);
            let conn = builder.serve_connection(TokioIo::new(stream), service);
            let mut conn = std::pin::pin!(conn);
            let r = tokio::select! {
                r = conn.as_mut() => r,
                _ = token.cancelled() => {
                    conn.as_mut().graceful_shutdown();
                    conn.as_mut().await
                }
            };
            if let Err(e) = r {
                debug!(%remote, error = %e, "connection ended with an error");
            }
            drop(close_rx);
        });
    }
    drop(listener);
    drop(close_rx);
    if tokio::time::timeout(drain, close_tx.closed())
        .await
        .is_err()
    {
        warn!("connections still open after {drain:?}; closing them");
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn policy(bind: &str, extra: &[&str]) -> HostPolicy {
        let extra: Vec<String> = extra.iter().map(|s| s.to_string()).collect();
        HostPolicy::new(bind.parse().unwrap(), &extra)
    }

    #[test]
    fn loopback_bind_accepts_loopback_names_with_its_port_only() {
        let p = policy("127.0.0.1:8080", &[]);
        for ok in [
            "127.0.0.1:8080",
            "localhost:8080",
            "LOCALHOST:8080",
            "[::1]:8080",
        ] {
            assert!(p.allows(ok), "{ok}");
        }
        for bad in [
            "evil.example:8080",
            "localhost:9090",
            "localhost",
            "127.0.0.2:8080",
            "",
            "::1:8080",
            "localhost:80x",
        ] {
            assert!(!p.allows(bad), "{bad}");
        }
    }

    #[test]
    fn allowed_hosts_with_and_without_port() {
        let p = policy("127.0.0.1:8080", &["edlopt.example", "proxy.local:443"]);
        assert!(p.allows("edlopt.example"));
        assert!(p.allows("edlopt.example:8080"));
        assert!(p.allows("proxy.local:443"));
        assert!(!p.allows("proxy.local:8080"));
    }

    #[test]
    fn unspecified_bind_accepts_ip_literals_not_names() {
        let p = policy("0.0.0.0:8080", &[]);
        assert!(p.allows("10.1.2.3:8080"));
        assert!(p.allows("[fe80::1]:8080"));
        assert!(p.allows("localhost:8080"));
        assert!(p.allows("localhost:9000"), "docker run -p 9000:8080");
        assert!(!p.allows("evil.example:8080"));
        assert!(!p.allows("evil.example:9000"));
    }
}
