//! Generic in-house FMI 3.0 Co-Simulation export layer (C ABI, state machine, clocks, FMU state)
model-description.workspace = true.
