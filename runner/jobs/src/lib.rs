//! `grasp-jobs`: the runner's jobs over the FMU pair.
//!
//! - [`pair`]: one co-simulation of the controller FMU with the plant FMU
//!   ([`pair::RunSpec`], [`pair::run_pair`]);
//! - [`resume`]: a run split across processes (both FMU states saved and resumed);
//! - [`paper`]: the paper job (Table I scenario, three laws, both contact models:
//!   table, CSVs, summary, Fig. 6 / Fig. 7 style figures);
//! - [`experiments`]: Section IV-B at scale 1 (Table II, Fig. 9 style figures);
//! - [`slip`]: the slip metric (tolerance, tension apart, graded times), stability
//!   and Theorem 2's ε₀ of a run, shared by the jobs and `grasp-runner run`;
//! - [`svg`]: the dependency-free figures; each job writes its runs' replay pages
//!   (`grasp_replay::write_job_page`).
#![deny(clippy::unwrap_used)]

pub mod experiments;
pub mod pair;
pub mod paper;
pub mod resume;
pub mod slip;
pub mod svg;
