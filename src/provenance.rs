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
