//! Placeholder bench (filled in later).
fn main() {}
