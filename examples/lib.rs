//! Example programs: see `examples/*.rs`.
