//! Allegro Hand v4 CAN protocol, transports and HIL building blocks.
//!
//! * [`cycle_map`]: a complete position set → the controller's inputs, its
//!   torques → duty (the HIL loop and the controller FMU's bus terminal);
//! * [`frame`]: [`CanFrame`], the frame type of every transport;
//! * [`joint_map`]: the joint-mapping file (controller joints and contacts ↔
//!   the hand's 16 joints and 4 tactile fingers, locked joints, torque → duty);
//! * [`lsbus`]: the FMI-LS-BUS 1.0.0 CAN bus operations (encode/decode, no I/O);
//! * [`protocol`]: encode/decode of every v4 message and of the project's
//!   tactile frames ([`protocol::tactile`]); CONFIG is deliberately not
//!   encodable;
//! * [`scaling`]: counts ↔ angle, torque → duty with clamps;
//! * [`transport`]: the [`Transport`] trait; SocketCAN, python-can UDP
//!   multicast and in-memory (virtual time) backends;
//! * [`session`]: the cycle assembler, watchdog and safe stop;
//! * [`startup`]: the v4 startup handshake;
//! * [`sim`]: a simulated hand for the in-memory bus.
//!
//! The DBC files in `can/dbc/` describe the same frames (device id 0).

#![deny(clippy::unwrap_used)]
#![cfg_attr(test, allow(clippy::unwrap_used))]

pub mod cycle_map;
pub mod dbc;
pub mod frame;
pub mod joint_map;
pub mod lsbus;
pub mod protocol;
pub mod scaling;
pub mod session;
pub mod sim;
pub mod startup;
pub mod transport;

pub use frame::CanFrame;
pub use protocol::{Codec, DeviceId, Finger, Message};
pub use transport::{Transport, TransportError};
