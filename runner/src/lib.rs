//! Co-simulation master over the fmi crate, and the HIL runner.
