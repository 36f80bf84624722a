//! Provenance: content hashes of cases, beds and states, and the code version that produced a
//! result.

use sha2::{Digest, Sha256};

/// Incremental SHA-256 hasher with a hex digest.
#[derive(Default, Clone)]
pub struct Hasher(Sha256);

impl Hasher {
    /// A fresh hasher.
    pub fn new() -> Self {
        Self(Sha256::new())
    }
    /// Feeds bytes.
    pub fn update(&mut self, bytes: impl AsRef<[u8]>) {
        self.0.update(bytes.as_ref());
    }
    /// Feeds the exact bit pattern of an f64.
    pub fn update_f64(&mut self, x: f64) {
        self.0.update(x.to_bits().to_le_bytes());
    }
    /// Lower-case hex digest (64 characters).
    pub fn hex(self) -> String {
        self.0.finalize().iter().map(|b| format!("{b:02x}")).collect()
    }
}

/// SHA-256 of `bytes` as lower-case hex.
pub fn sha256_hex(bytes: impl AsRef<[u8]>) -> String {
    let mut h = Hasher::new();
    h.update(bytes);
    h.hex()
}

/// The version of this build of ejecta (crate version).
pub const VERSION: &str = env!("CARGO_PKG_VERSION");

/// `git describe --always --dirty` of the source tree this binary was built from.
pub const GIT_REV: &str = env!("EJECTA_GIT_REV");

/// The current UTC time in RFC 3339 form (seconds), from the system clock.
pub fn utc_now() -> String {
    let secs = std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map(|d| d.as_secs()).unwrap_or(0);
    let days = secs / 86_400;
    let rem = secs % 86_400;
    // civil-from-days (H. Hinnant's algorithm)
    let z = days as i64 + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let y = yoe + era * 400;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    let y = if m <= 2 { y + 1 } else { y };
    format!("{y:04}-{m:02}-{d:02}T{:02}:{:02}:{:02}Z", rem / 3600, (rem % 3600) / 60, rem % 60)
}
