//! Paging and keys at their edges: a studies page far past the end, and an
//! `Idempotency-Key` outliving its lifetime.

use crate::common;

use std::time::Duration;

use common::*;

/// The spec bounds a studies `offset` below only: any such offset is a page,
/// empty past the end, echoing the offset asked for.
async fn a_studies_offset_far_past_the_end_is_an_empty_page(backend: Backend) {
    let dir = tempfile::tempdir().unwrap();
    let s = Server::start(&backend.db(dir.path(), "s.db").await, 1);
    let c = client();
    let (st, v) = get_json(&c, &s.url("/v1/studies?offset=129218095458043")).await;
    assert_eq!(st, 200, "{v}");
    assert_eq!(v["studies"], serde_json::json!([]), "{v}");
    assert_eq!(v["offset"], 129218095458043u64, "{v}");
    assert_eq!(v["total"], 0, "{v}");
    // Past i64 too: still a page, not an error.
    let (st, v) = get_json(&c, &s.url(&format!("/v1/studies?offset={}", u64::MAX))).await;
    assert_eq!(st, 200, "{v}");
    assert_eq!(v["offset"], u64::MAX, "{v}");
    // Not a number is still refused, naming the parameter.
    let (st, v) = get_json(&c, &s.url("/v1/studies?offset=-1")).await;
    assert_eq!(st, 400, "{v}");
    assert_eq!(v["field"], "offset", "{v}");
}

async fn post_with_key(c: &reqwest::Client, s: &Server, key: &str, name: &str) -> (u16, String) {
    let r = c
        .post(s.url("/v1/jobs"))
        .header("Idempotency-Key", key)
        .json(&case(name, 1))
        .send()
        .await
        .unwrap();
    let st = r.status().as_u16();
    let v: serde_json::Value = r.json().await.unwrap();
    (st, v["id"].as_str().unwrap_or_default().to_string())
}

/// Within its lifetime a key answers with its job; after it, the key is
/// released and names a new job (and the old job keeps its own id).
async fn an_idempotency_key_names_its_job_for_its_lifetime_only(backend: Backend) {
    let dir = tempfile::tempdir().unwrap();
    let s = Server::start_with(
        &backend.db(dir.path(), "s.db").await,
        1,
        &["--idempotency-key-lifetime-s", "2"],
    );
    let c = client();
    let (st, first) = post_with_key(&c, &s, "k-1", "first").await;
    assert_eq!(st, 201);
    let (st, again) = post_with_key(&c, &s, "k-1", "first").await;
    assert_eq!((st, again.as_str()), (200, first.as_str()));
    // Another case under the live key is still refused.
    let (st, _) = post_with_key(&c, &s, "k-1", "other").await;
    assert_eq!(st, 422);
    tokio::time::sleep(Duration::from_millis(2_300)).await;
    let (st, fresh) = post_with_key(&c, &s, "k-1", "other").await;
    assert_eq!(st, 201, "an expired key names a new job");
    assert_ne!(fresh, first);
    let (st, replay) = post_with_key(&c, &s, "k-1", "other").await;
    assert_eq!((st, replay.as_str()), (200, fresh.as_str()));
    // The first job is still there, under its own id.
    assert_eq!(job(&c, &s, &first).await["id"], first.as_str());
}

both_backends!(
    a_studies_offset_far_past_the_end_is_an_empty_page,
    an_idempotency_key_names_its_job_for_its_lifetime_only,
);
