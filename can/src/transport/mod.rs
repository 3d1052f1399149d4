//! Transports: a blocking send / receive-with-deadline interface and three
//! backends.
//!
//! * [`socketcan::SocketCanBus`]: Linux SocketCAN (real adapters, vcan);
//! * [`udp::UdpMulticastBus`]: python-can's `udp_multicast` wire format on
//!   loopback;
//! * [`memory::VirtualBus`]: in-memory bus with virtual time, for
//!   deterministic tests.
//!
//! Time: every transport has its own monotonic clock ([`Transport::now`],
//! a `Duration` since the transport was opened; virtual on the in-memory
//! bus). Deadlines and frame timestamps are on that clock.

pub mod memory;
#[cfg(all(feature = "transports", target_os = "linux"))]
pub mod socketcan;
/// SocketCAN off Linux: the same names, and every open refused with
/// [`TransportError::Unsupported`] saying what to use instead.
#[cfg(all(feature = "transports", not(target_os = "linux")))]
pub mod socketcan {
    use std::time::Duration;

    use super::{Transport, TransportError, TransportStats};
    use crate::frame::CanFrame;

    /// Why SocketCAN cannot be opened here.
    pub const LINUX_ONLY: &str =
        "SocketCAN is Linux-only; use --bus udp with the python-can bridge";

    /// Always [`TransportError::Unsupported`] ([`LINUX_ONLY`]).
    pub fn probe() -> Result<(), TransportError> {
        Err(TransportError::Unsupported(LINUX_ONLY.into()))
    }

    /// Never constructed off Linux ([`SocketCanBus::open`] refuses).
    #[derive(Debug)]
    pub struct SocketCanBus {
        never: std::convert::Infallible,
    }

    impl SocketCanBus {
        /// Always [`TransportError::Unsupported`] ([`LINUX_ONLY`]).
        pub fn open(_iface: &str) -> Result<Self, TransportError> {
            Err(TransportError::Unsupported(LINUX_ONLY.into()))
        }

        /// The interface name.
        pub fn iface(&self) -> &str {
            match self.never {}
        }
    }

    impl Transport for SocketCanBus {
        fn send(&mut self, _frame: &CanFrame) -> Result<(), TransportError> {
            match self.never {}
        }
        fn recv_until(&mut self, _deadline: Duration) -> Result<Option<CanFrame>, TransportError> {
            match self.never {}
        }
        fn now(&self) -> Duration {
            match self.never {}
        }
        fn stats(&self) -> TransportStats {
            match self.never {}
        }
    }
}
#[cfg(feature = "transports")]
pub mod udp;

use std::time::Duration;

use crate::frame::CanFrame;

/// Transport failures. Error *frames* are not errors: they are delivered as
/// frames with `err == true`.
#[derive(Debug, thiserror::Error)]
pub enum TransportError {
    /// The backend cannot work on this machine (e.g. no AF_CAN in the kernel).
    #[error("{0}")]
    Unsupported(String),
    /// An I/O error while opening, sending or receiving.
    #[error("{context}: {source}")]
    Io {
        /// What was being done.
        context: String,
        /// The OS error.
        source: std::io::Error,
    },
    /// The frame cannot be represented by this transport.
    #[error("cannot send {0}: {1}")]
    BadFrame(CanFrame, &'static str),
    /// The other end is gone (in-memory bus closed).
    #[error("bus closed")]
    Closed,
}

impl TransportError {
    pub(crate) fn io(context: impl Into<String>, source: std::io::Error) -> Self {
        TransportError::Io {
            context: context.into(),
            source,
        }
    }
}

/// Counters a transport keeps about traffic it dropped.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct TransportStats {
    /// Frames sent.
    pub sent: u64,
    /// Frames delivered by `recv_until`.
    pub received: u64,
    /// Own frames seen again and dropped (UDP multicast loops them back).
    pub own_dropped: u64,
    /// Frames this crate cannot represent (CAN FD, 29-bit ids), dropped.
    pub foreign_dropped: u64,
    /// Undecodable datagrams / frames, dropped.
    pub malformed: u64,
}

/// A CAN bus endpoint.
pub trait Transport {
    /// Send one frame (blocking until queued).
    fn send(&mut self, frame: &CanFrame) -> Result<(), TransportError>;

    /// The next frame from another node (error frames included), waiting at
    /// most until `deadline` on [`Transport::now`]'s clock; `Ok(None)` when
    /// the deadline passed. A deadline in the past polls.
    fn recv_until(&mut self, deadline: Duration) -> Result<Option<CanFrame>, TransportError>;

    /// The transport's clock.
    fn now(&self) -> Duration;

    /// Traffic counters.
    fn stats(&self) -> TransportStats;

    /// Wait at most `timeout` from now.
    fn recv_timeout(&mut self, timeout: Duration) -> Result<Option<CanFrame>, TransportError> {
        let deadline = self.now() + timeout;
        self.recv_until(deadline)
    }

    /// Busy polling: `recv_until` spins on a non-blocking socket until a frame
    /// arrives or the deadline passes, instead of sleeping in the kernel. The
    /// thread keeps its core (and its caches warm) between frames, which cuts the
    /// latency of a loop that waits for every frame (HIL), at the cost of one core
    /// at 100 %. Transports without it refuse (the default).
    fn set_busy_poll(&mut self, on: bool) -> Result<(), TransportError> {
        if on {
            Err(TransportError::Unsupported(
                "busy polling is not available on this transport".into(),
            ))
        } else {
            Ok(())
        }
    }

    /// Drop every frame already received; returns how many.
    fn flush(&mut self) -> Result<usize, TransportError> {
        let mut n = 0;
        loop {
            let now = self.now();
            match self.recv_until(now)? {
                Some(_) => n += 1,
                None => return Ok(n),
            }
        }
    }
}

impl<T: Transport + ?Sized> Transport for &mut T {
    fn send(&mut self, frame: &CanFrame) -> Result<(), TransportError> {
        (**self).send(frame)
    }
    fn set_busy_poll(&mut self, on: bool) -> Result<(), TransportError> {
        (**self).set_busy_poll(on)
    }
    fn recv_until(&mut self, deadline: Duration) -> Result<Option<CanFrame>, TransportError> {
        (**self).recv_until(deadline)
    }
    fn now(&self) -> Duration {
        (**self).now()
    }
    fn stats(&self) -> TransportStats {
        (**self).stats()
    }
}

impl<T: Transport + ?Sized> Transport for Box<T> {
    fn send(&mut self, frame: &CanFrame) -> Result<(), TransportError> {
        (**self).send(frame)
    }
    fn set_busy_poll(&mut self, on: bool) -> Result<(), TransportError> {
        (**self).set_busy_poll(on)
    }
    fn recv_until(&mut self, deadline: Duration) -> Result<Option<CanFrame>, TransportError> {
        (**self).recv_until(deadline)
    }
    fn now(&self) -> Duration {
        (**self).now()
    }
    fn stats(&self) -> TransportStats {
        (**self).stats()
    }
}

/// Remaining time until `deadline`, at least 1 µs (socket timeouts cannot be 0).
#[cfg(feature = "transports")]
pub(crate) fn remaining(now: Duration, deadline: Duration) -> Duration {
    deadline
        .checked_sub(now)
        .unwrap_or(Duration::ZERO)
        .max(Duration::from_micros(1))
}
