//! python-can `udp_multicast`-compatible bus.
//!
//! Wire format (python-can 4.6, `can/interfaces/udp_multicast/utils.py`):
//! one UDP datagram per frame, a msgpack map with the keys `timestamp`
//! (float s), `arbitration_id`, `is_extended_id`, `is_remote_frame`,
//! `is_error_frame`, `channel` (nil), `dlc`, `data` (bin; empty for remote
//! frames), `is_fd`, `bitrate_switch`, `error_state_indicator`. Defaults:
//! group 239.74.163.2 (IPv4; python-can's default channel is an IPv6 group,
//! IPv6 is not supported here), port 43113, TTL / hop limit 1.
//!
//! Own frames: every member of the group, the sender included, receives a
//! datagram. This bus sends from its own socket (bound to an ephemeral port
//! on the multicast interface) and drops datagrams whose source is that
//! socket, so it never hears itself; other processes' frames come through.
//!
//! Loopback only by default: the group is joined on, and sent through,
//! 127.0.0.1 ([`UdpConfig::interface`]), so nothing leaves the machine.
//! Note that a stock python-can `UdpMulticastBus` joins and sends through the
//! default route's interface; `tests/hil/loopbus.py` pins it to loopback.
//!
//! Error frames carry the SocketCAN error class in `arbitration_id` and the
//! details in `data`. CAN FD and 29-bit frames are dropped (counted in
//! [`TransportStats::foreign_dropped`]).

use std::net::{Ipv4Addr, SocketAddr, SocketAddrV4, UdpSocket};
use std::time::{Duration, Instant, SystemTime, UNIX_EPOCH};

use serde::{Deserialize, Serialize};
use socket2::{Domain, Protocol, Socket, Type};

use super::{Transport, TransportError, TransportStats, remaining};
use crate::frame::CanFrame;

/// python-can's default IPv4 group.
pub const DEFAULT_GROUP: Ipv4Addr = Ipv4Addr::new(239, 74, 163, 2);
/// python-can's default port.
pub const DEFAULT_PORT: u16 = 43113;

/// Where the bus lives.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct UdpConfig {
    /// IPv4 multicast group.
    pub group: Ipv4Addr,
    /// UDP port.
    pub port: u16,
    /// Local interface address used to join and to send (127.0.0.1).
    pub interface: Ipv4Addr,
    /// Multicast TTL (1).
    pub ttl: u32,
}

impl Default for UdpConfig {
    fn default() -> Self {
        Self {
            group: DEFAULT_GROUP,
            port: DEFAULT_PORT,
            interface: Ipv4Addr::LOCALHOST,
            ttl: 1,
        }
    }
}

impl UdpConfig {
    /// Loopback, default group, given port.
    pub fn loopback(port: u16) -> Self {
        Self {
            port,
            ..Self::default()
        }
    }
}

#[derive(Serialize)]
struct WireOut<'a> {
    timestamp: f64,
    arbitration_id: u32,
    is_extended_id: bool,
    is_remote_frame: bool,
    is_error_frame: bool,
    channel: Option<&'a str>,
    dlc: u8,
    #[serde(serialize_with = "ser_bytes")]
    data: &'a [u8],
    is_fd: bool,
    bitrate_switch: bool,
    error_state_indicator: bool,
}

fn ser_bytes<S: serde::Serializer>(b: &&[u8], s: S) -> Result<S::Ok, S::Error> {
    s.serialize_bytes(b)
}

#[derive(Deserialize)]
struct WireIn {
    #[serde(default)]
    #[allow(dead_code)]
    timestamp: f64,
    arbitration_id: u32,
    #[serde(default)]
    is_extended_id: bool,
    #[serde(default)]
    is_remote_frame: bool,
    #[serde(default)]
    is_error_frame: bool,
    #[serde(default)]
    dlc: Option<u8>,
    #[serde(default, deserialize_with = "de_bytes")]
    data: Vec<u8>,
    #[serde(default)]
    is_fd: bool,
}

fn de_bytes<'de, D: serde::Deserializer<'de>>(d: D) -> Result<Vec<u8>, D::Error> {
    struct V;
    impl<'de> serde::de::Visitor<'de> for V {
        type Value = Vec<u8>;
        fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
            f.write_str("bytes")
        }
        fn visit_bytes<E: serde::de::Error>(self, v: &[u8]) -> Result<Vec<u8>, E> {
            Ok(v.to_vec())
        }
        fn visit_byte_buf<E: serde::de::Error>(self, v: Vec<u8>) -> Result<Vec<u8>, E> {
            Ok(v)
        }
        fn visit_unit<E: serde::de::Error>(self) -> Result<Vec<u8>, E> {
            Ok(Vec::new())
        }
        fn visit_none<E: serde::de::Error>(self) -> Result<Vec<u8>, E> {
            Ok(Vec::new())
        }
        fn visit_seq<A: serde::de::SeqAccess<'de>>(self, mut a: A) -> Result<Vec<u8>, A::Error> {
            let mut v = Vec::new();
            while let Some(b) = a.next_element::<u8>()? {
                v.push(b);
            }
            Ok(v)
        }
    }
    d.deserialize_any(V)
}

/// Encode a frame as a python-can msgpack datagram.
pub fn encode_datagram(frame: &CanFrame, timestamp: f64) -> Result<Vec<u8>, TransportError> {
    let payload: &[u8] = if frame.err {
        &frame.data[..usize::from(frame.dlc.min(8))]
    } else {
        frame.payload()
    };
    let w = WireOut {
        timestamp,
        arbitration_id: frame.id,
        is_extended_id: false,
        is_remote_frame: frame.rtr,
        is_error_frame: frame.err,
        channel: None,
        dlc: frame.dlc,
        data: payload,
        is_fd: false,
        bitrate_switch: false,
        error_state_indicator: false,
    };
    if frame.dlc > 8 || (!frame.err && frame.id > crate::frame::MAX_STANDARD_ID) {
        return Err(TransportError::BadFrame(*frame, "not a CAN 2.0A frame"));
    }
    rmp_serde::to_vec_named(&w).map_err(|_| TransportError::BadFrame(*frame, "msgpack encoding"))
}

/// What a received datagram turned out to be.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Datagram {
    /// A CAN 2.0A frame.
    Frame(CanFrame),
    /// Valid, but CAN FD or a 29-bit id: not representable here.
    Foreign,
    /// Not a python-can message.
    Malformed,
}

/// Decode a python-can msgpack datagram.
pub fn decode_datagram(bytes: &[u8]) -> Datagram {
    let Ok(w) = rmp_serde::from_slice::<WireIn>(bytes) else {
        return Datagram::Malformed;
    };
    if w.is_fd || w.is_extended_id {
        return Datagram::Foreign;
    }
    let dlc = w.dlc.unwrap_or(w.data.len() as u8);
    if dlc > 8 || w.data.len() > 8 {
        return Datagram::Malformed;
    }
    let frame = if w.is_error_frame {
        let mut d = [0u8; 8];
        d[..w.data.len()].copy_from_slice(&w.data);
        let mut f = CanFrame::error(w.arbitration_id, d);
        f.dlc = dlc;
        Ok(f)
    } else if w.is_remote_frame {
        CanFrame::remote(w.arbitration_id, dlc)
    } else if usize::from(dlc) != w.data.len() {
        return Datagram::Malformed;
    } else {
        CanFrame::new(w.arbitration_id, &w.data)
    };
    match frame {
        Ok(f) => Datagram::Frame(f),
        Err(_) => Datagram::Malformed,
    }
}

/// Sleeps until `sock` is readable or `timeout` has passed (`ppoll`, nanosecond
/// timeout on the high-resolution timers). A signal ends the wait early (the
/// caller loops and checks its deadline).
#[cfg(not(windows))]
fn wait_readable(sock: &UdpSocket, timeout: Duration) -> Result<(), TransportError> {
    use std::os::fd::AsRawFd;
    let mut pfd = libc::pollfd {
        fd: sock.as_raw_fd(),
        events: libc::POLLIN,
        revents: 0,
    };
    let ts = libc::timespec {
        tv_sec: libc::time_t::try_from(timeout.as_secs()).unwrap_or(libc::time_t::MAX),
        tv_nsec: libc::c_long::from(timeout.subsec_nanos() as i32),
    };
    // SAFETY: one valid pollfd, a valid timespec, no signal mask change.
    let rc = unsafe { libc::ppoll(&mut pfd, 1, &ts, std::ptr::null()) };
    if rc < 0 {
        let e = std::io::Error::last_os_error();
        if e.kind() != std::io::ErrorKind::Interrupted {
            return Err(TransportError::io("udp_multicast ppoll", e));
        }
    }
    Ok(())
}

/// Windows: sleeps until `sock` is readable or `timeout` has passed (`WSAPoll`;
/// Windows has no `ppoll`). `WSAPoll` counts in whole milliseconds: the timeout is
/// rounded up, so the wait never ends before the deadline it was computed for (a
/// frame ends it at once); a deadline may pass by up to 1 ms plus the system
/// timer's granularity (15.6 ms on a stock Windows, 1 ms under wine).
#[cfg(windows)]
fn wait_readable(sock: &UdpSocket, timeout: Duration) -> Result<(), TransportError> {
    use std::os::windows::io::AsRawSocket;
    use windows_sys::Win32::Networking::WinSock::{
        POLLRDNORM, SOCKET, SOCKET_ERROR, WSAEINTR, WSAGetLastError, WSAPOLLFD, WSAPoll,
    };
    let mut pfd = WSAPOLLFD {
        fd: sock.as_raw_socket() as SOCKET,
        events: POLLRDNORM,
        revents: 0,
    };
    let ms = i32::try_from(timeout.as_nanos().div_ceil(1_000_000)).unwrap_or(i32::MAX);
    // SAFETY: one valid WSAPOLLFD for a socket this bus owns.
    let rc = unsafe { WSAPoll(&mut pfd, 1, ms) };
    if rc == SOCKET_ERROR {
        // SAFETY: no arguments; the calling thread's last Winsock error.
        let code = unsafe { WSAGetLastError() };
        if code != WSAEINTR {
            return Err(TransportError::io(
                "udp_multicast WSAPoll",
                std::io::Error::from_raw_os_error(code),
            ));
        }
    }
    Ok(())
}

/// A node on a python-can `udp_multicast` bus.
#[derive(Debug)]
pub struct UdpMulticastBus {
    rx: UdpSocket,
    tx: UdpSocket,
    own: SocketAddr,
    dest: SocketAddr,
    epoch: Instant,
    stats: TransportStats,
    buf: Vec<u8>,
    /// [`Transport::set_busy_poll`]: spin on the (always non-blocking) receiving
    /// socket instead of sleeping in `ppoll`.
    busy_poll: bool,
}

impl UdpMulticastBus {
    /// Join the group on `cfg.interface` and open the sending socket.
    pub fn open(cfg: UdpConfig) -> Result<Self, TransportError> {
        if !cfg.group.is_multicast() {
            return Err(TransportError::Unsupported(format!(
                "{} is not an IPv4 multicast group",
                cfg.group
            )));
        }
        let ctx = |what: &str| format!("udp_multicast {}:{}: {what}", cfg.group, cfg.port);
        let rx = Socket::new(Domain::IPV4, Type::DGRAM, Some(Protocol::UDP))
            .map_err(|e| TransportError::io(ctx("socket"), e))?;
        rx.set_reuse_address(true)
            .map_err(|e| TransportError::io(ctx("SO_REUSEADDR"), e))?;
        // Windows has no SO_REUSEPORT: its SO_REUSEADDR alone lets every node bind
        // the port (under wine it is the host's SO_REUSEADDR, which shares a UDP port
        // with the Linux nodes, whose sockets have SO_REUSEADDR too).
        #[cfg(not(windows))]
        rx.set_reuse_port(true)
            .map_err(|e| TransportError::io(ctx("SO_REUSEPORT"), e))?;
        rx.bind(&SocketAddrV4::new(Ipv4Addr::UNSPECIFIED, cfg.port).into())
            .map_err(|e| TransportError::io(ctx("bind"), e))?;
        rx.join_multicast_v4(&cfg.group, &cfg.interface)
            .map_err(|e| TransportError::io(ctx("join group"), e))?;
        // Always non-blocking: a blocking wait is `ppoll` with a nanosecond timeout
        // (SO_RCVTIMEO counts in scheduler ticks, so a receive deadline, i.e. the
        // HIL watchdog's, could pass by up to a tick: 4 ms at HZ = 250). On Windows
        // the wait is `WSAPoll` (milliseconds, see `wait_readable`).
        rx.set_nonblocking(true)
            .map_err(|e| TransportError::io(ctx("non-blocking"), e))?;
        let tx = Socket::new(Domain::IPV4, Type::DGRAM, Some(Protocol::UDP))
            .map_err(|e| TransportError::io(ctx("socket"), e))?;
        tx.set_multicast_if_v4(&cfg.interface)
            .map_err(|e| TransportError::io(ctx("IP_MULTICAST_IF"), e))?;
        tx.set_multicast_ttl_v4(cfg.ttl)
            .map_err(|e| TransportError::io(ctx("IP_MULTICAST_TTL"), e))?;
        tx.set_multicast_loop_v4(true)
            .map_err(|e| TransportError::io(ctx("IP_MULTICAST_LOOP"), e))?;
        tx.bind(&SocketAddrV4::new(cfg.interface, 0).into())
            .map_err(|e| TransportError::io(ctx("bind sender"), e))?;
        let tx: UdpSocket = tx.into();
        let own = tx
            .local_addr()
            .map_err(|e| TransportError::io(ctx("local address"), e))?;
        Ok(Self {
            rx: rx.into(),
            tx,
            own,
            dest: SocketAddrV4::new(cfg.group, cfg.port).into(),
            epoch: Instant::now(),
            stats: TransportStats::default(),
            buf: vec![0u8; 4096],
            busy_poll: false,
        })
    }

    /// The address own frames come from.
    pub fn own_address(&self) -> SocketAddr {
        self.own
    }
}

impl Transport for UdpMulticastBus {
    fn send(&mut self, frame: &CanFrame) -> Result<(), TransportError> {
        let ts = SystemTime::now()
            .duration_since(UNIX_EPOCH)
            .map(|d| d.as_secs_f64())
            .unwrap_or(0.0);
        let bytes = encode_datagram(frame, ts)?;
        let n = self
            .tx
            .send_to(&bytes, self.dest)
            .map_err(|e| TransportError::io("udp_multicast send", e))?;
        if n != bytes.len() {
            return Err(TransportError::io(
                "udp_multicast send",
                std::io::Error::other("short datagram write"),
            ));
        }
        self.stats.sent += 1;
        Ok(())
    }

    fn set_busy_poll(&mut self, on: bool) -> Result<(), TransportError> {
        self.busy_poll = on;
        Ok(())
    }

    fn recv_until(&mut self, deadline: Duration) -> Result<Option<CanFrame>, TransportError> {
        loop {
            match self.rx.recv_from(&mut self.buf) {
                Ok((n, from)) => {
                    let at = self.now();
                    if from == self.own {
                        self.stats.own_dropped += 1;
                        continue;
                    }
                    match decode_datagram(self.buf.get(..n).unwrap_or(&[])) {
                        Datagram::Frame(f) => {
                            self.stats.received += 1;
                            return Ok(Some(f.at(at)));
                        }
                        Datagram::Foreign => self.stats.foreign_dropped += 1,
                        Datagram::Malformed => self.stats.malformed += 1,
                    }
                }
                Err(e)
                    if matches!(
                        e.kind(),
                        std::io::ErrorKind::WouldBlock | std::io::ErrorKind::TimedOut
                    ) =>
                {
                    let now = self.now();
                    if now >= deadline {
                        return Ok(None);
                    }
                    if self.busy_poll {
                        std::hint::spin_loop();
                    } else {
                        wait_readable(&self.rx, remaining(now, deadline))?;
                    }
                }
                Err(e) if e.kind() == std::io::ErrorKind::Interrupted => {}
                Err(e) => return Err(TransportError::io("udp_multicast receive", e)),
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

    /// A port unlikely to clash with parallel test runs.
    fn test_port(salt: u16) -> u16 {
        40000 + (std::process::id() as u16 % 2000) * 4 + salt
    }

    #[test]
    fn datagram_round_trip_and_python_keys() {
        let f = CanFrame::new(0x080, &[1, 2, 3, 4, 5, 6, 7, 8]).unwrap();
        let b = encode_datagram(&f, 12.5).unwrap();
        // A map of 11 entries whose keys are python-can's.
        assert_eq!(b[0], 0x8B);
        for key in [
            "timestamp",
            "arbitration_id",
            "is_extended_id",
            "is_remote_frame",
            "is_error_frame",
            "channel",
            "dlc",
            "data",
            "is_fd",
            "bitrate_switch",
            "error_state_indicator",
        ] {
            assert!(
                b.windows(key.len()).any(|w| w == key.as_bytes()),
                "missing {key}"
            );
        }
        // data is msgpack bin 8 (0xC4) of length 8.
        let pos = b.windows(4).position(|w| w == b"data").unwrap();
        assert_eq!(&b[pos + 4..pos + 6], &[0xC4, 8]);
        assert_eq!(decode_datagram(&b), Datagram::Frame(f));
        let r = CanFrame::remote(0x200, 7).unwrap();
        assert_eq!(
            decode_datagram(&encode_datagram(&r, 0.0).unwrap()),
            Datagram::Frame(r)
        );
        let e = CanFrame::error(0x40, [0, 0x20, 0, 0, 0, 0, 0, 0]);
        assert_eq!(
            decode_datagram(&encode_datagram(&e, 0.0).unwrap()),
            Datagram::Frame(e)
        );
        assert_eq!(decode_datagram(b"\x01\x02"), Datagram::Malformed);
    }

    #[test]
    fn decodes_what_python_can_packs() {
        // msgpack.packb({... python-can pack_message of
        // Message(arbitration_id=0x184, data=[1,2], is_extended_id=False)},
        // use_bin_type=True), keys in python-can's order, timestamp 0.0.
        let mut b = vec![0x8B];
        let key = |b: &mut Vec<u8>, k: &str| {
            b.push(0xA0 | k.len() as u8);
            b.extend_from_slice(k.as_bytes());
        };
        key(&mut b, "timestamp");
        b.extend_from_slice(&[0xCB, 0, 0, 0, 0, 0, 0, 0, 0]);
        key(&mut b, "arbitration_id");
        b.extend_from_slice(&[0xCD, 0x01, 0x84]);
        key(&mut b, "is_extended_id");
        b.push(0xC2);
        key(&mut b, "is_remote_frame");
        b.push(0xC2);
        key(&mut b, "is_error_frame");
        b.push(0xC2);
        key(&mut b, "channel");
        b.push(0xC0);
        key(&mut b, "dlc");
        b.push(2);
        key(&mut b, "data");
        b.extend_from_slice(&[0xC4, 2, 1, 2]);
        key(&mut b, "is_fd");
        b.push(0xC2);
        key(&mut b, "bitrate_switch");
        b.push(0xC2);
        key(&mut b, "error_state_indicator");
        b.push(0xC2);
        assert_eq!(
            decode_datagram(&b),
            Datagram::Frame(CanFrame::new(0x184, &[1, 2]).unwrap())
        );
        // The same with is_extended_id = True is dropped as foreign.
        let pos = b.windows(14).position(|w| w == b"is_extended_id").unwrap();
        b[pos + 14] = 0xC3;
        assert_eq!(decode_datagram(&b), Datagram::Foreign);
    }

    #[test]
    fn two_nodes_on_loopback_ignore_their_own_frames() {
        let cfg = UdpConfig::loopback(test_port(0));
        let mut a = UdpMulticastBus::open(cfg).unwrap();
        let mut b = UdpMulticastBus::open(cfg).unwrap();
        let data = CanFrame::new(0x084, &[9, 8, 7, 6, 5, 4, 3, 2]).unwrap();
        let rtr = CanFrame::remote(0x200, 7).unwrap();
        a.send(&data).unwrap();
        a.send(&rtr).unwrap();
        let t = Duration::from_secs(5);
        let got1 = b.recv_timeout(t).unwrap().unwrap();
        let got2 = b.recv_timeout(t).unwrap().unwrap();
        assert!(got1.same_content(&data), "{got1}");
        assert!(got2.same_content(&rtr), "{got2}");
        // a heard neither of its own frames, but does hear b.
        b.send(&data).unwrap();
        let back = a.recv_timeout(t).unwrap().unwrap();
        assert!(back.same_content(&data));
        assert_eq!(a.recv_timeout(Duration::from_millis(50)).unwrap(), None);
        assert_eq!(b.recv_timeout(Duration::from_millis(50)).unwrap(), None);
        assert_eq!(a.stats().own_dropped, 2);
        assert_eq!(b.stats().own_dropped, 1);
        // A deadline in the past polls without blocking.
        let now = b.now();
        assert_eq!(b.recv_until(now).unwrap(), None);
    }

    #[test]
    fn busy_polling_receives_and_keeps_the_deadline() {
        let cfg = UdpConfig::loopback(test_port(1));
        let mut a = UdpMulticastBus::open(cfg).unwrap();
        let mut b = UdpMulticastBus::open(cfg).unwrap();
        b.set_busy_poll(true).unwrap();
        let data = CanFrame::new(0x084, &[1, 2, 3, 4, 5, 6, 7, 8]).unwrap();
        a.send(&data).unwrap();
        let got = b.recv_timeout(Duration::from_secs(5)).unwrap().unwrap();
        assert!(got.same_content(&data), "{got}");
        // nothing more: returns at the deadline, not before, not much after
        let t0 = b.now();
        assert_eq!(b.recv_timeout(Duration::from_millis(20)).unwrap(), None);
        let waited = b.now() - t0;
        assert!(waited >= Duration::from_millis(20), "{waited:?}");
        assert!(waited < Duration::from_secs(2), "{waited:?}");
        // own frames are still dropped; back to blocking mode works too
        b.send(&data).unwrap();
        assert_eq!(b.recv_timeout(Duration::from_millis(20)).unwrap(), None);
        b.set_busy_poll(false).unwrap();
        a.send(&data).unwrap();
        assert!(b.recv_timeout(Duration::from_secs(5)).unwrap().is_some());
        // a transport without it refuses, naming it
        let mut m = crate::transport::memory::VirtualBus::default().node();
        assert!(matches!(
            m.set_busy_poll(true),
            Err(TransportError::Unsupported(_))
        ));
    }
}
