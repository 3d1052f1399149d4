//! The paper's discrete-time blind-grasping control law (eqs. 6-20).
