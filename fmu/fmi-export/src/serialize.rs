//! The byte form of an FMU state (fmi2SerializeFMUstate / fmi2DeSerializeFMUstate).
//!
//! Unlike a raw memory copy it survives a rebuild of the binary and can be checked:
//!
//! | bytes | content |
//! |---|---|
//! | 8 | magic `FMI2STAT` |
//! | 4 | format version, little endian |
//! | 38 | the model's GUID, so a state of another model or interface is refused |
//! | 8 | payload length, little endian |
//! | n | payload: the snapshot in postcard (serde) encoding |
//! | 4 | CRC-32 of everything before it |

use crate::ExportError;
use serde::{de::DeserializeOwned, Serialize};

const MAGIC: &[u8; 8] = b"FMI2STAT";
const FORMAT_VERSION: u32 = 1;
const GUID_LEN: usize = 38;
const HEADER_LEN: usize = 8 + 4 + GUID_LEN + 8;

/// Encodes a snapshot with its header and checksum.
pub fn encode<T: Serialize>(snapshot: &T, guid: &str) -> Result<Vec<u8>, ExportError> {
    encode_bytes(snapshot, guid).map_err(ExportError::FmuState)
}

fn encode_bytes<T: Serialize>(snapshot: &T, guid: &str) -> Result<Vec<u8>, String> {
    let payload =
        postcard::to_stdvec(snapshot).map_err(|e| format!("cannot encode the FMU state: {e}"))?;
    let mut guid_bytes = [b' '; GUID_LEN];
    let g = guid.as_bytes();
    guid_bytes[..g.len().min(GUID_LEN)].copy_from_slice(&g[..g.len().min(GUID_LEN)]);
    let mut out = Vec::with_capacity(HEADER_LEN + payload.len() + 4);
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    out.extend_from_slice(&guid_bytes);
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(&payload);
    let crc = crc32fast::hash(&out);
    out.extend_from_slice(&crc.to_le_bytes());
    Ok(out)
}

/// Decodes bytes made by [`encode`] for the same GUID; every defect is a message, never a panic.
pub fn decode<T: DeserializeOwned>(bytes: &[u8], guid: &str) -> Result<T, ExportError> {
    decode_bytes(bytes, guid).map_err(ExportError::FmuState)
}

fn decode_bytes<T: DeserializeOwned>(bytes: &[u8], guid: &str) -> Result<T, String> {
    if bytes.len() < HEADER_LEN + 4 {
        return Err(format!(
            "{} bytes is too short for an FMU state (at least {})",
            bytes.len(),
            HEADER_LEN + 4
        ));
    }
    if &bytes[..8] != MAGIC {
        return Err("the bytes are not an FMU state of this exporter (bad magic)".into());
    }
    let version = u32::from_le_bytes(bytes[8..12].try_into().unwrap_or_default());
    if version != FORMAT_VERSION {
        return Err(format!(
            "FMU state format version {version} is not {FORMAT_VERSION}"
        ));
    }
    let stored_guid = String::from_utf8_lossy(&bytes[12..12 + GUID_LEN]);
    if stored_guid.trim_end() != guid {
        return Err(format!(
            "the FMU state belongs to GUID {}, not {guid}",
            stored_guid.trim_end()
        ));
    }
    let length = u64::from_le_bytes(
        bytes[12 + GUID_LEN..HEADER_LEN]
            .try_into()
            .unwrap_or_default(),
    );
    let expected = (HEADER_LEN as u64)
        .checked_add(length)
        .and_then(|n| n.checked_add(4));
    if expected != Some(bytes.len() as u64) {
        return Err(format!(
            "the FMU state is {} bytes but its header announces {}",
            bytes.len(),
            expected.map_or("an impossible size".to_string(), |n| n.to_string())
        ));
    }
    let body_end = bytes.len() - 4;
    let crc = u32::from_le_bytes(bytes[body_end..].try_into().unwrap_or_default());
    if crc32fast::hash(&bytes[..body_end]) != crc {
        return Err("the FMU state fails its checksum (corrupted bytes)".into());
    }
    postcard::from_bytes(&bytes[HEADER_LEN..body_end])
        .map_err(|e| format!("cannot decode the FMU state: {e}"))
}

#[cfg(test)]
mod tests {
    use super::{decode, encode};

    const GUID: &str = "{00000000-0000-0000-0000-000000000001}";

    #[test]
    fn round_trip_is_exact() {
        let data = (1.0f64 / 3.0, vec![1u8, 2, 3], String::from("x"));
        let bytes = encode(&data, GUID).unwrap();
        let back: (f64, Vec<u8>, String) = decode(&bytes, GUID).unwrap();
        assert_eq!(back.0.to_bits(), data.0.to_bits());
        assert_eq!(back, data);
    }

    #[test]
    fn every_defect_is_refused() {
        let bytes = encode(&42u32, GUID).unwrap();
        assert!(decode::<u32>(&bytes, "{other}").is_err());
        for cut in 0..bytes.len() {
            assert!(
                decode::<u32>(&bytes[..cut], GUID).is_err(),
                "truncated to {cut}"
            );
        }
        for i in 0..bytes.len() {
            let mut bad = bytes.clone();
            bad[i] ^= 0x5a;
            assert!(decode::<u32>(&bad, GUID).is_err(), "byte {i} flipped");
        }
    }
}
