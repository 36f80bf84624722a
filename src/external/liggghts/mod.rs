//! LIGGGHTS-PUBLIC 3.8.0: deck generation ([`deck`]), invocation ([`run`]) and output parsing
//! ([`parse`]). See spec/external-codes.md §2 for every convention used here.

pub mod deck;
pub mod parse;
pub mod run;
