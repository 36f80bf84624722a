//! LIGGGHTS-PUBLIC 3.8.0: deck generation ([`deck`]), invocation ([`run`]) and output parsing
//! ([`parse`]). `docs/cross-code.md` describes every convention used here.

pub mod deck;
pub mod parse;
pub mod run;
