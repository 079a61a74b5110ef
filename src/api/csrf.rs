//! Cross-site request forgery: what a page on another site can make a
//! browser send to this server, refused for every state-changing request
//! (`POST`, `PATCH`, `PUT`, `DELETE`) in every `--auth` mode.
//!
//! - A request the browser marks as another site's (`Sec-Fetch-Site` other
//!   than `same-origin` or `none`), or whose `Origin` is not this server's
//!   (`http://` or `https://` and the request's own `Host`), is 403
//!   `cross_site`. A client that sends neither header (curl, scripts) is no
//!   browser and is served.
//! - A body must be declared `application/json` (415): forms and
//!   `text/plain`, which a cross-site page may post without a preflight,
//!   are refused. A request without a body (a cancel, a delete) needs no
//!   `Content-Type`, but one that names another type is still refused.
//!
//! Cookie requests are held to more: [`same_origin`] must say yes (see
//! `auth`), as a session cookie rides along with any cross-site request.

use axum::extract::Request;
use axum::http::{HeaderMap, Method, header};
use axum::middleware::Next;
use axum::response::{IntoResponse, Response};

use super::error::{ApiError, TeamError};

/// Methods that change nothing, so need no CSRF check.
pub fn is_safe(method: &Method) -> bool {
    matches!(*method, Method::GET | Method::HEAD | Method::OPTIONS)
}

/// Whether `origin` (an `Origin` header value) is this server, as the
/// request's `Host` names it.
fn origin_is_host(origin: &str, host: Option<&str>) -> bool {
    let Some(host) = host else { return false };
    origin
        .strip_prefix("http://")
        .or_else(|| origin.strip_prefix("https://"))
        .is_some_and(|o| o.eq_ignore_ascii_case(host))
}

fn header_str(headers: &HeaderMap, name: impl header::AsHeaderName) -> Option<&str> {
    headers.get(name).and_then(|v| v.to_str().ok())
}

/// Whether a browser says this request comes from another site.
pub fn cross_site(headers: &HeaderMap) -> bool {
    if let Some(site) = headers.get("sec-fetch-site") {
        let site = site.to_str().unwrap_or("");
        if !(site.eq_ignore_ascii_case("same-origin") || site.eq_ignore_ascii_case("none")) {
            return true;
        }
    }
    match headers.get(header::ORIGIN) {
        None => false,
        Some(o) => !origin_is_host(o.to_str().unwrap_or(""), header_str(headers, header::HOST)),
    }
}

/// Whether a browser says this request comes from this server's own pages:
/// its `Origin`, or failing that its `Sec-Fetch-Site`, names this server.
pub fn same_origin(headers: &HeaderMap) -> bool {
    if let Some(origin) = header_str(headers, header::ORIGIN) {
        return origin_is_host(origin, header_str(headers, header::HOST)) && !cross_site(headers);
    }
    header_str(headers, "sec-fetch-site").is_some_and(|v| v.eq_ignore_ascii_case("same-origin"))
}

/// Whether the request carries a body (declared length above 0, or chunked).
fn has_body(headers: &HeaderMap) -> bool {
    headers.contains_key(header::TRANSFER_ENCODING)
        || header_str(headers, header::CONTENT_LENGTH)
            .is_some_and(|n| n.trim().parse::<u64>().map_or(true, |n| n > 0))
}

/// 415 unless a body (or a declared type) is `application/json`.
pub fn require_json(headers: &HeaderMap) -> Result<(), ApiError> {
    let Some(ct) = headers.get(header::CONTENT_TYPE) else {
        return if has_body(headers) {
            Err(ApiError::UnsupportedMediaType(String::new()))
        } else {
            Ok(())
        };
    };
    let ct = String::from_utf8_lossy(ct.as_bytes()).into_owned();
    let essence = ct.split(';').next().unwrap_or("").trim();
    if essence.eq_ignore_ascii_case("application/json") {
        Ok(())
    } else {
        Err(ApiError::UnsupportedMediaType(ct))
    }
}

/// The middleware: 403 for a cross-site state change, 415 for a body not
/// declared JSON.
pub async fn refuse_cross_site(req: Request, next: Next) -> Response {
    if is_safe(req.method()) {
        return next.run(req).await;
    }
    if cross_site(req.headers()) {
        return ApiError::from(TeamError::CrossSite).into_response();
    }
    if let Err(e) = require_json(req.headers()) {
        return e.into_response();
    }
    next.run(req).await
}

#[cfg(test)]
mod tests {
    use super::*;
    use axum::http::HeaderValue;

    fn headers(pairs: &[(&'static str, &'static str)]) -> HeaderMap {
        let mut h = HeaderMap::new();
        h.insert(header::HOST, HeaderValue::from_static("127.0.0.1:8080"));
        for (k, v) in pairs {
            h.append(*k, HeaderValue::from_static(v));
        }
        h
    }

    #[test]
    fn browsers_on_other_sites_are_cross_site() {
        assert!(!cross_site(&headers(&[])), "curl sends neither header");
        for ok in [
            &[("origin", "http://127.0.0.1:8080")][..],
            &[("origin", "https://127.0.0.1:8080")],
            &[("sec-fetch-site", "same-origin")],
            &[("sec-fetch-site", "none")],
            &[
                ("origin", "http://127.0.0.1:8080"),
                ("sec-fetch-site", "same-origin"),
            ],
        ] {
            assert!(!cross_site(&headers(ok)), "{ok:?}");
        }
        for bad in [
            &[("origin", "http://evil.example")][..],
            &[("origin", "null")],
            &[("origin", "http://127.0.0.1:8081")],
            &[("origin", "http://127.0.0.1:8080.evil.example")],
            &[("sec-fetch-site", "cross-site")],
            &[("sec-fetch-site", "same-site")],
            &[
                ("origin", "http://127.0.0.1:8080"),
                ("sec-fetch-site", "cross-site"),
            ],
        ] {
            assert!(cross_site(&headers(bad)), "{bad:?}");
        }
    }

    #[test]
    fn same_origin_needs_a_positive_sign() {
        assert!(!same_origin(&headers(&[])));
        assert!(same_origin(&headers(&[(
            "origin",
            "http://127.0.0.1:8080"
        )])));
        assert!(same_origin(&headers(&[("sec-fetch-site", "same-origin")])));
        assert!(!same_origin(&headers(&[("sec-fetch-site", "none")])));
        assert!(!same_origin(&headers(&[("origin", "http://evil.example")])));
        assert!(!same_origin(&headers(&[
            ("origin", "http://127.0.0.1:8080"),
            ("sec-fetch-site", "cross-site")
        ])));
    }

    #[test]
    fn bodies_must_be_declared_json() {
        assert!(require_json(&headers(&[])).is_ok(), "no body, no type");
        assert!(require_json(&headers(&[("content-length", "0")])).is_ok());
        assert!(require_json(&headers(&[("content-length", "5")])).is_err());
        assert!(require_json(&headers(&[("transfer-encoding", "chunked")])).is_err());
        assert!(require_json(&headers(&[("content-type", "text/plain")])).is_err());
        assert!(
            require_json(&headers(&[
                ("content-type", "Application/JSON; charset=utf-8"),
                ("content-length", "5")
            ]))
            .is_ok()
        );
        assert!(require_json(&headers(&[("content-type", "application/jsonx")])).is_err());
    }
}
