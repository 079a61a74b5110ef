//! The HTTP layer under the router: the accept loop with header-read and
//! idle timeouts, the checks of a request's head (one allowed `Host`, no NUL
//! in the target) and how it reached us ([`Transport`]).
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
use axum::extract::{ConnectInfo, FromRequestParts, Query, Request, State};
use axum::http::request::Parts;
use axum::http::{HeaderMap, header};
use axum::middleware::Next;
use axum::response::{IntoResponse, Response};
use hyper_util::rt::{TokioIo, TokioTimer};
use hyper_util::service::TowerToHyperService;
use tokio::net::TcpListener;
use tokio::sync::watch;
use tokio_util::sync::CancellationToken;
use tower::ServiceExt;
use tracing::{debug, warn};

use super::AppState;
use super::error::{ApiError, TeamError};
use crate::user_text::NUL_RULE;
use crate::web::HostPolicy;

/// How the browser reached this server: `over_tls` when a trusted proxy
/// (`--trusted-proxy`, the connecting peer) says `X-Forwarded-Proto: https`.
/// Set on every request by [`check_head`]; absent, plain HTTP.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Transport {
    pub over_tls: bool,
}

impl<S: Send + Sync> FromRequestParts<S> for Transport {
    type Rejection = std::convert::Infallible;

    async fn from_request_parts(parts: &mut Parts, _state: &S) -> Result<Self, Self::Rejection> {
        Ok(parts
            .extensions
            .get::<Transport>()
            .copied()
            .unwrap_or_default())
    }
}

/// The transport of a request from `peer` with these headers: the last
/// `X-Forwarded-Proto` value (the one the nearest proxy added) counts, and
/// only from a trusted peer.
pub fn transport(headers: &HeaderMap, peer: Option<IpAddr>, trusted: &[IpAddr]) -> Transport {
    // A dual-stack listener sees IPv4 peers as `::ffff:a.b.c.d`.
    let from_proxy = peer.is_some_and(|p| trusted.contains(&p.to_canonical()));
    let proto = headers
        .get_all("x-forwarded-proto")
        .iter()
        .filter_map(|v| v.to_str().ok())
        .flat_map(|v| v.split(','))
        .next_back()
        .map(str::trim);
    Transport {
        over_tls: from_proxy && proto.is_some_and(|p| p.eq_ignore_ascii_case("https")),
    }
}

/// Why a request head is refused before any route sees it.
fn refuse_head(req: &Request, hosts: &HostPolicy) -> Option<ApiError> {
    let mut host_headers = req.headers().get_all(header::HOST).iter();
    let first = host_headers.next();
    if host_headers.next().is_some() {
        // Two `Host`s: a proxy and this server could each believe another one.
        return Some(ApiError::BadHeader {
            field: "Host".into(),
            message: "sent more than once".into(),
        });
    }
    let host = first
        .and_then(|v| v.to_str().ok())
        .map(str::to_string)
        .or_else(|| req.uri().authority().map(|a| a.to_string()));
    match host {
        Some(h) if hosts.allows(&h) => {}
        Some(h) => return Some(ApiError::BadHost(h)),
        None => return Some(ApiError::BadHost(String::new())),
    }
    // NUL can only come percent-encoded: no resource has it in its name.
    if req.uri().path().contains("%00") {
        return Some(ApiError::NoRoute);
    }
    nul_in_query(req.uri()).map(ApiError::from)
}

/// A query parameter whose name or value holds NUL: 422 naming it.
fn nul_in_query(uri: &axum::http::Uri) -> Option<TeamError> {
    if !uri.query().is_some_and(|q| q.contains("%00")) {
        return None;
    }
    let Query(pairs) = Query::<Vec<(String, String)>>::try_from_uri(uri).ok()?;
    pairs
        .into_iter()
        .find(|(k, v)| k.contains('\0') || v.contains('\0'))
        .map(|(k, _)| TeamError::invalid(k.replace('\0', "\\0"), NUL_RULE))
}

/// Middleware: 400 `invalid_host` unless there is one `Host` header and it
/// is allowed; 404 / 422 for NUL in the path / a query parameter; the
/// request's [`Transport`] recorded.
pub async fn check_head(State(state): State<AppState>, mut req: Request, next: Next) -> Response {
    if let Some(e) = refuse_head(&req, &state.config.hosts) {
        return e.into_response();
    }
    let peer = req
        .extensions()
        .get::<ConnectInfo<SocketAddr>>()
        .map(|c| c.0.ip());
    let t = transport(req.headers(), peer, &state.config.trusted_proxies);
    req.extensions_mut().insert(t);
    next.run(req).await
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
        // The peer's address, for `Transport` (is it a trusted proxy?).
        let service = TowerToHyperService::new(app.clone().map_request(
            move |mut req: axum::http::Request<hyper::body::Incoming>| {
                req.extensions_mut().insert(ConnectInfo(remote));
                req
            },
        ));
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
    fn forwarded_proto_counts_from_a_trusted_peer_only() {
        let proxy: IpAddr = "10.0.0.7".parse().unwrap();
        let mut h = HeaderMap::new();
        h.insert("x-forwarded-proto", "https".parse().unwrap());
        assert!(transport(&h, Some(proxy), &[proxy]).over_tls);
        let mapped: IpAddr = "::ffff:10.0.0.7".parse().unwrap();
        assert!(transport(&h, Some(mapped), &[proxy]).over_tls);
        assert!(!transport(&h, Some("10.0.0.8".parse().unwrap()), &[proxy]).over_tls);
        assert!(!transport(&h, None, &[proxy]).over_tls);
        assert!(!transport(&h, Some(proxy), &[]).over_tls);
        // The nearest proxy's value is the last one.
        h.insert("x-forwarded-proto", "https, http".parse().unwrap());
        assert!(!transport(&h, Some(proxy), &[proxy]).over_tls);
        h.insert("x-forwarded-proto", "http,HTTPS".parse().unwrap());
        assert!(transport(&h, Some(proxy), &[proxy]).over_tls);
        assert!(!transport(&HeaderMap::new(), Some(proxy), &[proxy]).over_tls);
    }

    #[test]
    fn nul_in_a_query_names_the_parameter() {
        let uri = |s: &str| s.parse::<axum::http::Uri>().unwrap();
        assert!(nul_in_query(&uri("/v1/jobs?name=a%2500b")).is_none());
        assert!(nul_in_query(&uri("/v1/jobs?name=ab")).is_none());
        match nul_in_query(&uri("/v1/jobs?limit=1&q=a%00b")) {
            Some(TeamError::InvalidField { field, .. }) => assert_eq!(field, "q"),
            other => panic!("{other:?}"),
        }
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
