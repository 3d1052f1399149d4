//! Example programs: see `examples/*.rs`; [`experiment`] is the Section IV-B set-up
//! shared by `experiment_linked` and the experiment tests.
#![allow(non_snake_case)]

pub mod experiment;
