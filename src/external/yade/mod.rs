//! YADE 2023.02a: deck generation ([`deck`]), invocation ([`run`]) and output parsing
//! ([`parse`]). See spec/external-codes.md §3 for every convention used here.

pub mod deck;
pub mod parse;
pub mod run;
