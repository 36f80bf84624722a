//! Framing of binary checkpoints (bed preparation, runs): an 8-byte tag naming the kind, the
//! format version (u32, little endian), then the postcard encoding of the state, which must be
//! consumed exactly. A checkpoint of another engine-state layout is refused before it is
//! decoded, with a message saying which build wrote it, instead of being misread.

/// Current checkpoint format. Format 1 had no frame; format 2
/// added `Particles::quiet` and `WorldConfig::sleep` (sleeping grains).
pub const FORMAT: u32 = 2;

/// Frames `body` as a checkpoint of kind `tag`.
pub fn frame(tag: &[u8; 8], body: &[u8]) -> Vec<u8> {
    let mut out = Vec::with_capacity(12 + body.len());
    out.extend_from_slice(tag);
    out.extend_from_slice(&FORMAT.to_le_bytes());
    out.extend_from_slice(body);
    out
}

/// Checks the frame of a checkpoint of kind `tag` and decodes its state; the error says why a
/// checkpoint cannot be read.
pub fn decode<T: serde::de::DeserializeOwned>(tag: &[u8; 8], bytes: &[u8]) -> Result<T, String> {
    if bytes.len() < 12 || &bytes[..8] != tag {
        return Err(format!(
            "not a framed {} checkpoint: an unframed checkpoint of an older ejecta (format 1), or not a checkpoint at all; continue it with the version that wrote it",
            String::from_utf8_lossy(tag).trim()
        ));
    }
    let version = u32::from_le_bytes(bytes[8..12].try_into().expect("4 bytes"));
    if version != FORMAT {
        return Err(format!(
            "checkpoint format {version}, this build reads format {FORMAT}; continue it with the build that wrote it"
        ));
    }
    match postcard::take_from_bytes::<T>(&bytes[12..]) {
        Ok((state, [])) => Ok(state),
        Ok((_, rest)) => Err(format!("{} unread bytes after the state: a damaged checkpoint", rest.len())),
        Err(e) => Err(format!("damaged checkpoint ({e})")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_and_refusals() {
        let body = postcard::to_stdvec(&(7u32, String::from("state"))).unwrap();
        let framed = frame(b"EJ-TEST ", &body);
        assert_eq!(decode::<(u32, String)>(b"EJ-TEST ", &framed).unwrap(), (7, "state".into()));
        // An unframed (format 1) checkpoint and another kind are refused before decoding.
        assert!(decode::<(u32, String)>(b"EJ-TEST ", &body).unwrap_err().contains("older ejecta (format 1)"));
        assert!(decode::<(u32, String)>(b"EJ-OTHER", &framed).is_err());
        let mut newer = framed.clone();
        newer[8] = 9;
        assert!(decode::<(u32, String)>(b"EJ-TEST ", &newer).unwrap_err().contains("format 9"));
        let mut longer = framed.clone();
        longer.push(0);
        assert!(decode::<(u32, String)>(b"EJ-TEST ", &longer).unwrap_err().contains("unread bytes"));
    }
}
