//! Linux SocketCAN backend (real adapters such as PEAK PCAN-USB as `can0`,
//! or `vcan`).
//!
//! [`probe`] tells whether the kernel has AF_CAN at all; [`SocketCanBus::open`]
//! runs it first so that a kernel without SocketCAN gives
//! [`TransportError::Unsupported`] with the message
//! "no SocketCAN in this kernel" instead of a bare errno.
//!
//! Receive deadlines use `set_read_timeout` (microsecond resolution), not
//! `read_frame_timeout`, which truncates to whole milliseconds.

use std::time::{Duration, Instant};

use socketcan::{
    CanFrame as ScFrame, EmbeddedFrame, Frame as _, Socket, SocketOptions, StandardId,
};

use super::{Transport, TransportError, TransportStats, remaining};
use crate::frame::CanFrame;

const AF_CAN: i32 = 29;
const CAN_RAW: i32 = 1;

/// Can this kernel open a raw CAN socket?
pub fn probe() -> Result<(), TransportError> {
    match socket2::Socket::new(
        socket2::Domain::from(AF_CAN),
        socket2::Type::RAW,
        Some(socket2::Protocol::from(CAN_RAW)),
    ) {
        Ok(_) => Ok(()),
        Err(e) => Err(TransportError::Unsupported(format!(
            "no SocketCAN in this kernel: opening an AF_CAN raw socket failed: {e}"
        ))),
    }
}

/// A raw CAN socket bound to one interface, all error frames enabled.
#[derive(Debug)]
pub struct SocketCanBus {
    sock: socketcan::CanSocket,
    iface: String,
    epoch: Instant,
    stats: TransportStats,
    last_timeout: Option<Duration>,
}

impl SocketCanBus {
    /// Open `iface` (e.g. `can0`, `vcan0`).
    pub fn open(iface: &str) -> Result<Self, TransportError> {
        probe()?;
        let sock = socketcan::CanSocket::open(iface)
            .map_err(|e| TransportError::io(format!("SocketCAN open {iface}"), e))?;
        sock.set_error_filter_accept_all()
            .map_err(|e| TransportError::io(format!("SocketCAN {iface} error filter"), e))?;
        Ok(Self {
            sock,
            iface: iface.to_owned(),
            epoch: Instant::now(),
            stats: TransportStats::default(),
            last_timeout: None,
        })
    }

    /// The interface name.
    pub fn iface(&self) -> &str {
        &self.iface
    }
}

fn to_socketcan(f: &CanFrame) -> Result<ScFrame, TransportError> {
    if f.err {
        return Err(TransportError::BadFrame(*f, "error frames cannot be sent"));
    }
    let id = u16::try_from(f.id)
        .ok()
        .and_then(StandardId::new)
        .ok_or(TransportError::BadFrame(*f, "not an 11-bit id"))?;
    let frame = if f.rtr {
        ScFrame::new_remote(id, usize::from(f.dlc))
    } else {
        ScFrame::new(id, f.payload())
    };
    frame.ok_or(TransportError::BadFrame(*f, "invalid frame"))
}

fn from_socketcan(f: &ScFrame) -> Option<CanFrame> {
    match f {
        ScFrame::Error(e) => {
            let mut d = [0u8; 8];
            let src = e.data();
            d[..src.len().min(8)].copy_from_slice(&src[..src.len().min(8)]);
            Some(CanFrame::error(e.error_bits(), d))
        }
        _ if f.is_extended() => None,
        ScFrame::Remote(_) => CanFrame::remote(f.raw_id(), f.dlc().min(8) as u8).ok(),
        ScFrame::Data(_) => CanFrame::new(f.raw_id(), f.data()).ok(),
    }
}

impl Transport for SocketCanBus {
    fn send(&mut self, frame: &CanFrame) -> Result<(), TransportError> {
        let f = to_socketcan(frame)?;
        self.sock
            .write_frame(&f)
            .map_err(|e| TransportError::io(format!("SocketCAN {} write", self.iface), e))?;
        self.stats.sent += 1;
        Ok(())
    }

    fn recv_until(&mut self, deadline: Duration) -> Result<Option<CanFrame>, TransportError> {
        loop {
            let now = self.now();
            let timeout = remaining(now, deadline);
            if self.last_timeout != Some(timeout) {
                self.sock
                    .set_read_timeout(timeout)
                    .map_err(|e| TransportError::io("SocketCAN set timeout", e))?;
                self.last_timeout = Some(timeout);
            }
            match self.sock.read_frame() {
                Ok(f) => match from_socketcan(&f) {
                    Some(c) => {
                        self.stats.received += 1;
                        return Ok(Some(c.at(self.now())));
                    }
                    None => self.stats.foreign_dropped += 1,
                },
                Err(e)
                    if matches!(
                        e.kind(),
                        std::io::ErrorKind::WouldBlock | std::io::ErrorKind::TimedOut
                    ) =>
                {
                    if self.now() >= deadline {
                        return Ok(None);
                    }
                }
                Err(e) if e.kind() == std::io::ErrorKind::Interrupted => {}
                Err(e) => {
                    return Err(TransportError::io(
                        format!("SocketCAN {} read", self.iface),
                        e,
                    ));
                }
            }
        }
    }

    fn now(&self) -> Duration {
        self.epoch.elapsed()
    }

    fn stats(&self) -> TransportStats {
        self.stats
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frame_conversion_round_trips() {
        let d = CanFrame::new(0x18C, &[1, 2, 3, 4, 5, 6, 7, 8]).unwrap();
        let r = CanFrame::remote(0x220, 8).unwrap();
        for f in [d, r] {
            let sc = to_socketcan(&f).unwrap();
            assert_eq!(from_socketcan(&sc), Some(f));
        }
        assert!(to_socketcan(&CanFrame::error(0x40, [0; 8])).is_err());
    }

    /// On a kernel without AF_CAN (like the CI machine), the SocketCAN tests
    /// that need a `vcan0` cannot run: they are `#[ignore]`d. This test
    /// checks what *can* be checked here: that the backend says so clearly.
    /// On a kernel with SocketCAN it checks the probe succeeds instead.
    #[test]
    fn reports_missing_kernel_support_clearly() {
        match probe() {
            Err(TransportError::Unsupported(msg)) => {
                eprintln!(
                    "SocketCAN: skipped: no SocketCAN in this kernel; the vcan tests are \
                     #[ignore]d (run `cargo test -p allegro-can -- --ignored` where vcan0 exists)"
                );
                assert!(msg.starts_with("no SocketCAN in this kernel"), "{msg}");
                let err = SocketCanBus::open("vcan0").map(|_| ()).unwrap_err();
                assert!(
                    err.to_string().contains("no SocketCAN in this kernel"),
                    "{err}"
                );
            }
            Err(other) => panic!("unexpected probe error: {other}"),
            Ok(()) => {
                // SocketCAN exists: a missing interface is an I/O error, not
                // "unsupported".
                let err = SocketCanBus::open("nonexistent-can9")
                    .map(|_| ())
                    .unwrap_err();
                assert!(matches!(err, TransportError::Io { .. }), "{err}");
            }
        }
    }

    /// Needs `modprobe vcan && ip link add vcan0 type vcan && ip link set vcan0 up`.
    #[test]
    #[ignore = "needs vcan0 (SocketCAN kernel support)"]
    fn vcan_round_trip_with_deadlines() {
        let mut a = SocketCanBus::open("vcan0").unwrap();
        let mut b = SocketCanBus::open("vcan0").unwrap();
        let d = CanFrame::new(0x080, &[1, 2, 3, 4, 5, 6, 7, 8]).unwrap();
        let r = CanFrame::remote(0x200, 7).unwrap();
        a.send(&d).unwrap();
        a.send(&r).unwrap();
        let t = Duration::from_secs(1);
        assert!(b.recv_timeout(t).unwrap().unwrap().same_content(&d));
        assert!(b.recv_timeout(t).unwrap().unwrap().same_content(&r));
        // Raw sockets do not loop back their own frames by default
        // (CAN_RAW_RECV_OWN_MSGS is off).
        let start = a.now();
        assert_eq!(a.recv_timeout(Duration::from_micros(1500)).unwrap(), None);
        let waited = a.now() - start;
        assert!(waited >= Duration::from_micros(1500) && waited < Duration::from_millis(100));
    }
}
