//! A deadline on request bodies. hyper bounds the time to send headers
//! (`--header-read-timeout-secs`) but not the body: a client that declares
//! `Content-Length: 1000` and sends 10 bytes, or a chunked body that never
//! ends, would hold a handler and its connection for ever. Every body must
//! arrive whole within `--body-timeout-s` of the end of its headers; past
//! that, reading it fails, and whatever the handler made of the failure is
//! replaced by 408 with `Connection: close`, which closes the connection
//! (its unread rest cannot be skipped).

use std::future::Future;
use std::pin::Pin;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::task::{Context, Poll};

use axum::body::{Body, Bytes};
use axum::extract::{Request, State};
use axum::middleware::Next;
use axum::response::{IntoResponse, Response};
use hyper::body::{Body as HttpBody, Frame, SizeHint};
use tokio::time::{Instant, Sleep};

use super::{ApiError, AppState};

/// The body error once the deadline has passed.
#[derive(Debug, thiserror::Error)]
#[error("the request body did not arrive in time")]
struct BodyTimedOut;

/// A body that fails once `deadline` has passed with data still to come.
struct DeadlineBody {
    inner: Body,
    deadline: Pin<Box<Sleep>>,
    /// Set when the deadline cut the body: the middleware then answers 408.
    expired: Arc<AtomicBool>,
}

impl HttpBody for DeadlineBody {
    type Data = Bytes;
    type Error = axum::Error;

    fn poll_frame(
        self: Pin<&mut Self>,
        cx: &mut Context<'_>,
    ) -> Poll<Option<Result<Frame<Bytes>, axum::Error>>> {
        let this = self.get_mut();
        if this.expired.load(Ordering::Relaxed) {
            return Poll::Ready(Some(Err(axum::Error::new(BodyTimedOut))));
        }
        if let Poll::Ready(frame) = Pin::new(&mut this.inner).poll_frame(cx) {
            return Poll::Ready(frame);
        }
        if this.deadline.as_mut().poll(cx).is_ready() {
            this.expired.store(true, Ordering::Relaxed);
            return Poll::Ready(Some(Err(axum::Error::new(BodyTimedOut))));
        }
        Poll::Pending
    }

    fn is_end_stream(&self) -> bool {
        self.inner.is_end_stream()
    }

    fn size_hint(&self) -> SizeHint {
        self.inner.size_hint()
    }
}

/// The middleware: every body under the deadline, 408 when it cut one.
pub async fn limit_body_time(State(state): State<AppState>, req: Request, next: Next) -> Response {
    if req.body().is_end_stream() {
        return next.run(req).await;
    }
    let timeout = state.config.body_timeout;
    let expired = Arc::new(AtomicBool::new(false));
    let deadline = Box::pin(tokio::time::sleep_until(Instant::now() + timeout));
    let flag = expired.clone();
    let req = req.map(move |inner| {
        Body::new(DeadlineBody {
            inner,
            deadline,
            expired: flag,
        })
    });
    let resp = next.run(req).await;
    if expired.load(Ordering::Relaxed) {
        tracing::info!(
            timeout_s = timeout.as_secs(),
            "request body incomplete at its deadline: 408, connection closed"
        );
        return ApiError::BodyTimeout {
            seconds: timeout.as_secs(),
        }
        .into_response();
    }
    resp
}
