//! How a result is stored: its JSON compressed (raw DEFLATE), and beside it
//! the summary (the result without its series: the trajectory and the
//! control grid) as plain JSON, so that
//! reads of a job never touch the large part.

use std::io::{Read, Write};
use std::sync::Arc;

use flate2::Compression;
use flate2::read::DeflateDecoder;
use flate2::write::DeflateEncoder;
use serde_json::Value;

use serde::Serialize;

use super::StoreError;
use crate::entry_3dof::report::EntryResult;
use crate::result::SolveResult;

/// `results.encoding` of a compressed result.
pub const DEFLATE: &str = "deflate";
/// `results.encoding` of a result stored before compression (migration 0002).
pub const JSON: &str = "json";

/// Largest decompressed result accepted (a corrupt or hostile blob must not
/// exhaust memory). The step and duration limits keep real results far below.
const MAX_RESULT_BYTES: u64 = 256 << 20;

/// A result ready to be written: computed on the worker thread, so the
/// writer task spends no time serialising or compressing.
#[derive(Debug, Clone)]
pub struct EncodedResult {
    pub data: Vec<u8>,
    pub summary_json: String,
    pub summary: Arc<Value>,
    pub mass_kg: Option<f64>,
    pub max_q_pa: Option<f64>,
    /// The objective's value of a result whose objective is not the mass
    /// (an `entry_3dof` result).
    pub objective_value: Option<f64>,
    /// Size of the JSON before compression (for logs and benchmarks).
    pub json_bytes: usize,
}

fn finite(v: f64) -> Option<f64> {
    v.is_finite().then_some(v)
}

/// Serialise and compress a planar result, and take its summary.
pub fn encode(r: &SolveResult) -> Result<EncodedResult, StoreError> {
    encode_with(r, finite(r.mass_kg.total), finite(r.max_q_pa), None)
}

/// Serialise and compress an `entry_3dof` result, and take its summary.
pub fn encode_entry(r: &EntryResult) -> Result<EncodedResult, StoreError> {
    encode_with(
        r,
        None,
        r.max_q_pa.and_then(finite),
        r.objective_value.and_then(finite),
    )
}

fn encode_with<R: Serialize>(
    r: &R,
    mass_kg: Option<f64>,
    max_q_pa: Option<f64>,
    objective_value: Option<f64>,
) -> Result<EncodedResult, StoreError> {
    let json = serde_json::to_vec(r).map_err(|e| StoreError::Encode(e.to_string()))?;
    let mut enc = DeflateEncoder::new(Vec::with_capacity(json.len() / 4), Compression::new(5));
    enc.write_all(&json)
        .map_err(|e| StoreError::Encode(e.to_string()))?;
    let data = enc
        .finish()
        .map_err(|e| StoreError::Encode(e.to_string()))?;
    let mut summary = serde_json::to_value(r).map_err(|e| StoreError::Encode(e.to_string()))?;
    // The summary is read on every job page and list: the series (the
    // trajectory, the control grid) stay in the blob.
    if let Some(o) = summary.as_object_mut() {
        o.remove("trajectory");
        o.remove("control_grid");
    }
    Ok(EncodedResult {
        data,
        summary_json: summary.to_string(),
        summary: Arc::new(summary),
        mass_kg,
        max_q_pa,
        objective_value,
        json_bytes: json.len(),
    })
}

/// The stored bytes back to the result's JSON text.
pub fn decode(job_id: &str, encoding: &str, data: &[u8]) -> Result<String, StoreError> {
    let bytes = match encoding {
        JSON => data.to_vec(),
        DEFLATE => {
            let mut out = Vec::with_capacity(data.len() * 4);
            DeflateDecoder::new(data)
                .take(MAX_RESULT_BYTES + 1)
                .read_to_end(&mut out)
                .map_err(|e| StoreError::Decode(format!("result of job {job_id}: {e}")))?;
            if out.len() as u64 > MAX_RESULT_BYTES {
                return Err(StoreError::Decode(format!(
                    "result of job {job_id}: larger than {MAX_RESULT_BYTES} bytes"
                )));
            }
            out
        }
        other => {
            return Err(StoreError::Decode(format!(
                "result of job {job_id}: unknown encoding {other:?}"
            )));
        }
    };
    String::from_utf8(bytes).map_err(|e| StoreError::Decode(format!("result of job {job_id}: {e}")))
}

/// Compress a result stored as plain JSON (a row from before migration 0002).
pub fn compress_json(json: &[u8]) -> Result<Vec<u8>, StoreError> {
    let mut enc = DeflateEncoder::new(Vec::with_capacity(json.len() / 4), Compression::new(5));
    enc.write_all(json)
        .map_err(|e| StoreError::Encode(e.to_string()))?;
    enc.finish().map_err(|e| StoreError::Encode(e.to_string()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn compressed_and_legacy_rows_decode_to_the_same_text() {
        let json = br#"{"status":"converged","trajectory":{"t_s":[0.0,null]}}"#;
        let packed = compress_json(json).unwrap();
        assert_eq!(
            decode("j", DEFLATE, &packed).unwrap(),
            decode("j", JSON, json).unwrap()
        );
        assert!(decode("j", DEFLATE, b"not deflate at all").is_err());
        assert!(decode("j", "zip", json).is_err());
    }
}
