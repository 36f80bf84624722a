//! YADE 2023.02a: deck generation ([`deck`]), invocation ([`run`]) and output parsing
//! ([`parse`]). `docs/cross-code.md` describes every convention used here.

pub mod deck;
pub mod parse;
pub mod run;

/// Marker file the YADE script writes when it has finished (relative to the deck directory).
pub use deck::DONE;
