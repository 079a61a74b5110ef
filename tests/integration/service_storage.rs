//! Storage failures are reported, not disguised: the real server runs under
//! a file-size limit (`RLIMIT_FSIZE`, with SIGXFSZ ignored so a write past it
//! fails with EFBIG as on a full disk). Submits then answer 503
//! `storage_unavailable` with the cause, `/healthz` answers 503, and once the
//! limit is lifted (space returns) the service recovers by itself and every
//! accepted job reaches a final status.

use crate::common;

use std::os::unix::process::CommandExt;
use std::time::{Duration, Instant};

use common::*;
use serde_json::Value;

const T: Duration = Duration::from_secs(180);

/// Soft file-size limit of the server: a few hundred kB of WAL and database.
const LIMIT_BYTES: u64 = 1 << 20;

fn set_fsize_limit(pid: i32, soft: u64) -> std::io::Result<()> {
    let lim = libc::rlimit {
        rlim_cur: soft as libc::rlim_t,
        rlim_max: libc::RLIM_INFINITY,
    };
    // SAFETY: prlimit with a valid rlimit struct and a null old-limit pointer.
    let rc = unsafe { libc::prlimit(pid, libc::RLIMIT_FSIZE, &lim, std::ptr::null_mut()) };
    if rc == 0 {
        Ok(())
    } else {
        Err(std::io::Error::last_os_error())
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_full_disk_answers_503_and_the_service_recovers_when_space_returns() {
    let dir = tempfile::tempdir().unwrap();
    let db = dir.path().join("jobs.db");
    let s = Server::start_configured(&db, 1, &[], |cmd| {
        // SAFETY: only async-signal-safe calls between fork and exec.
        unsafe {
            cmd.pre_exec(|| {
                libc::signal(libc::SIGXFSZ, libc::SIG_IGN);
                let lim = libc::rlimit {
                    rlim_cur: LIMIT_BYTES as libc::rlim_t,
                    rlim_max: libc::RLIM_INFINITY,
                };
                if libc::setrlimit(libc::RLIMIT_FSIZE, &lim) != 0 {
                    return Err(std::io::Error::last_os_error());
                }
                Ok(())
            });
        }
    });
    let c = client();
    let (st, _) = get_json(&c, &s.url("/healthz")).await;
    assert_eq!(st, 200);

    // Fill the allowance with jobs (each stores a result) until writes fail.
    let mut accepted: Vec<String> = Vec::new();
    let mut refused: Option<(reqwest::header::HeaderMap, Value)> = None;
    let t0 = Instant::now();
    while refused.is_none() && t0.elapsed() < T {
        let r = c
            .post(s.url("/v1/jobs"))
            .json(&case(&format!("fill {}", accepted.len()), 1))
            .send()
            .await
            .unwrap();
        match r.status().as_u16() {
            201 => accepted.push(
                r.json::<Value>().await.unwrap()["id"]
                    .as_str()
                    .unwrap()
                    .into(),
            ),
            503 => refused = Some((r.headers().clone(), r.json().await.unwrap())),
            other => panic!(
                "submit answered {other}: {}",
                r.text().await.unwrap_or_default()
            ),
        }
        // Let the worker store results between submits, so the results fill the file too.
        tokio::time::sleep(Duration::from_millis(50)).await;
    }
    let (headers, e) = refused.expect("writes never failed under the file-size limit");
    assert_eq!(e["error"], "storage_unavailable", "{e}");
    let cause = e["cause"].as_str().unwrap_or("");
    assert!(cause.contains("disk"), "the cause is named: {e}");
    assert!(headers.contains_key("retry-after"));
    assert!(!accepted.is_empty());

    let (st, h) = get_json(&c, &s.url("/healthz")).await;
    assert_eq!(
        (st, h["status"].as_str()),
        (503, Some("storage_unavailable")),
        "{h}"
    );
    // Reads still work meanwhile.
    let (st, _) = get_json(&c, &s.url("/v1/jobs?limit=5")).await;
    assert_eq!(st, 200);

    // Space returns.
    set_fsize_limit(s.child.id() as i32, u64::MAX).unwrap();
    poll(Duration::from_secs(30), "healthz to recover", || async {
        let (st, _) = get_json(&c, &s.url("/healthz")).await;
        (st == 200).then_some(())
    })
    .await;
    let last = submit(&c, &s, &case("after recovery", 1)).await["id"]
        .as_str()
        .unwrap()
        .to_string();
    accepted.push(last);
    // No job left stuck: every accepted one ends.
    for id in &accepted {
        let j = wait_finished(&c, &s, id, T).await;
        assert_ne!(j["status"], "failed", "{j}\nlog:\n{}", s.log_text());
    }
}
