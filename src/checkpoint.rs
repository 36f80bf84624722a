//! Framing of binary checkpoints (bed preparation, runs):
//!
//! ```text
//! offset  size  content
//!      0     8  tag naming the kind (`EJ-RUN  `, `EJ-BED  `)
//!      8     4  format version (u32, little endian)
//!     12     8  body length in bytes (u64, little endian)
//!     20    32  SHA-256 of the body
//!     52     …  body: the gzip-compressed postcard encoding of the state, which must be
//!                 consumed exactly
//! ```
//!
//! Compression halves a run's checkpoint (21 MB against 10.8 MB for the paper's 5-mm bed early in
//! the impact), so a checkpoint of a run at full scale fits a repository while the run goes on.
//!
//! A checkpoint of another format (another engine-state layout) is refused before it is decoded,
//! with a message saying which build wrote it, instead of being misread; a truncated checkpoint
//! or one whose body does not match its SHA-256 (flipped bits, a partial copy) is refused as
//! damaged, so nothing is ever resumed from it.

use flate2::{Compression, read::GzDecoder, write::GzEncoder};
use sha2::{Digest, Sha256};
use std::io::{Read, Write};

/// Current checkpoint format. Format 1 had no frame; format 2 added `Particles::quiet` and
/// `WorldConfig::sleep` (sleeping grains); format 3 added the body length and its SHA-256 to the
/// frame; format 4 added the `reach` stop rule's speed envelopes and the stop-rule check to runs;
/// format 5 added `Particles::anchor` and `Sleep::wake` (sleeping by displacement, wake speed);
/// format 6 compresses the body and keeps only the cross-work-item pairs' transposed index.
pub const FORMAT: u32 = 6;

/// Bytes of the frame before the body (tag, format, body length, SHA-256).
pub const HEADER_LEN: usize = 8 + 4 + 8 + 32;

/// Frames the encoded state `state` as a checkpoint of kind `tag` (compressing it).
pub fn frame(tag: &[u8; 8], state: &[u8]) -> Vec<u8> {
    let mut gz = GzEncoder::new(Vec::with_capacity(state.len() / 2), Compression::default());
    gz.write_all(state).expect("writing to memory");
    let body = gz.finish().expect("writing to memory");
    let body = body.as_slice();
    let mut out = Vec::with_capacity(HEADER_LEN + body.len());
    out.extend_from_slice(tag);
    out.extend_from_slice(&FORMAT.to_le_bytes());
    out.extend_from_slice(&(body.len() as u64).to_le_bytes());
    out.extend_from_slice(&Sha256::digest(body));
    out.extend_from_slice(body);
    out
}

/// Checks the frame of a checkpoint of kind `tag` (tag, format, length, SHA-256) and decodes its
/// state; the error says why a checkpoint cannot be read (the caller names the file).
pub fn decode<T: serde::de::DeserializeOwned>(tag: &[u8; 8], bytes: &[u8]) -> Result<T, String> {
    let kind = String::from_utf8_lossy(tag).trim().to_string();
    let n = bytes.len().min(8);
    if bytes.len() < 12 && bytes[..n] == tag[..n] {
        return Err(format!("truncated {kind} checkpoint: {} bytes, shorter than its frame", bytes.len()));
    }
    if bytes.len() < 12 || &bytes[..8] != tag {
        return Err(format!(
            "not a framed {kind} checkpoint: an unframed checkpoint of an older ejecta (format 1), or not a checkpoint at all; continue it with the version that wrote it"
        ));
    }
    let version = u32::from_le_bytes(bytes[8..12].try_into().expect("4 bytes"));
    if version != FORMAT {
        return Err(format!(
            "checkpoint format {version}, this build reads format {FORMAT}; continue it with the build that wrote it"
        ));
    }
    if bytes.len() < HEADER_LEN {
        return Err(format!(
            "truncated {kind} checkpoint: {} bytes, shorter than its {HEADER_LEN}-byte frame header",
            bytes.len()
        ));
    }
    let len = u64::from_le_bytes(bytes[12..20].try_into().expect("8 bytes"));
    let body = &bytes[HEADER_LEN..];
    if len != body.len() as u64 {
        let what = if (body.len() as u64) < len { "truncated" } else { "damaged" };
        return Err(format!(
            "{what} {kind} checkpoint: the frame announces {len} bytes of state, the file holds {}",
            body.len()
        ));
    }
    if Sha256::digest(body).as_slice() != &bytes[20..HEADER_LEN] {
        return Err(format!(
            "damaged {kind} checkpoint: the SHA-256 of its {} bytes of state does not match the one recorded when it was written",
            body.len()
        ));
    }
    let mut state = Vec::with_capacity(2 * body.len());
    GzDecoder::new(body)
        .read_to_end(&mut state)
        .map_err(|e| format!("damaged {kind} checkpoint: its state does not decompress ({e})"))?;
    match postcard::take_from_bytes::<T>(&state) {
        Ok((state, [])) => Ok(state),
        Ok((_, rest)) => Err(format!("{} unread bytes after the state: a damaged checkpoint", rest.len())),
        Err(e) => Err(format!("damaged checkpoint ({e})")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The state is stored compressed: forty equal numbers take far less than their 320 bytes.
    #[test]
    fn the_state_is_stored_compressed() {
        let state = postcard::to_stdvec(&(7u32, String::from("state"), vec![1.5f64; 40])).unwrap();
        let framed = framed();
        assert!(framed.len() < HEADER_LEN + state.len() / 4, "{} bytes framed for {}", framed.len(), state.len());
        assert_eq!(&framed[HEADER_LEN..HEADER_LEN + 2], &[0x1f, 0x8b], "a gzip stream");
        // A body that is not a gzip stream but carries a matching SHA-256 is refused as damaged.
        let mut raw = framed[..HEADER_LEN].to_vec();
        raw[12..20].copy_from_slice(&(state.len() as u64).to_le_bytes());
        raw[20..HEADER_LEN].copy_from_slice(&Sha256::digest(&state));
        raw.extend_from_slice(&state);
        let e = decode::<State>(b"EJ-TEST ", &raw).unwrap_err();
        assert!(e.starts_with("damaged EJ-TEST checkpoint: its state does not decompress"), "{e}");
    }

    fn framed() -> Vec<u8> {
        let body = postcard::to_stdvec(&(7u32, String::from("state"), vec![1.5f64; 40])).unwrap();
        frame(b"EJ-TEST ", &body)
    }

    type State = (u32, String, Vec<f64>);

    #[test]
    fn round_trip_and_refusals() {
        let framed = framed();
        let body = &framed[HEADER_LEN..];
        assert_eq!(decode::<State>(b"EJ-TEST ", &framed).unwrap(), (7, "state".into(), vec![1.5; 40]));
        // An unframed (format 1) checkpoint and another kind are refused before decoding.
        assert!(decode::<State>(b"EJ-TEST ", body).unwrap_err().contains("older ejecta (format 1)"));
        assert!(decode::<State>(b"EJ-OTHER", &framed).is_err());
        let mut newer = framed.clone();
        newer[8] = 9;
        assert!(decode::<State>(b"EJ-TEST ", &newer).unwrap_err().contains("format 9"));
        // A format-2 frame (tag, version, body) is refused by its version, not misread.
        let mut v2 = b"EJ-TEST ".to_vec();
        v2.extend_from_slice(&2u32.to_le_bytes());
        v2.extend_from_slice(body);
        let e = decode::<State>(b"EJ-TEST ", &v2).unwrap_err();
        assert!(e.contains(&format!("checkpoint format 2, this build reads format {FORMAT}")), "{e}");
    }

    /// Any flipped bit in the body or its recorded SHA-256, and any truncation, is refused.
    #[test]
    fn flipped_bits_and_truncation_are_refused() {
        let framed = framed();
        for i in HEADER_LEN - 32..framed.len() {
            for bit in [0u8, 3, 7] {
                let mut bad = framed.clone();
                bad[i] ^= 1 << bit;
                let e = decode::<State>(b"EJ-TEST ", &bad).unwrap_err();
                assert!(e.starts_with("damaged EJ-TEST checkpoint: the SHA-256"), "byte {i} bit {bit}: {e}");
            }
        }
        for cut in 0..framed.len() {
            let e = decode::<State>(b"EJ-TEST ", &framed[..cut]).unwrap_err();
            assert!(e.starts_with("truncated EJ-TEST checkpoint"), "cut at {cut}: {e}");
        }
        let mut longer = framed.clone();
        longer.push(0);
        assert!(decode::<State>(b"EJ-TEST ", &longer).unwrap_err().starts_with("damaged EJ-TEST checkpoint"));
    }
}
