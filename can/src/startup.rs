//! The v4 driver's startup handshake: flush → SERVO_OFF → RTR INFORMATION
//! (checked) → RTR SERIAL → SET_PERIOD → SERVO_ON.
//!
//! Split in two so a runner can validate its own configuration between
//! identifying the hand and switching the servos on: [`identify`] (flush,
//! SERVO_OFF, INFORMATION, SERIAL) and [`start`] (SET_PERIOD, SERVO_ON).
//! On any error after SERVO_OFF the caller should still run
//! [`crate::session::safe_stop`].

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Duration;

use crate::protocol::{Codec, Information, Message, Periods, Status};
use crate::transport::{Transport, TransportError};

/// What the hand must report to be accepted.
#[derive(Clone, Debug, PartialEq)]
pub struct InfoCheck {
    /// Required hand side (0 = right, 1 = left), if any.
    pub hand: Option<u8>,
    /// Minimum firmware version, if any.
    pub min_fw_version: Option<u16>,
    /// Accepted hardware versions (empty: any).
    pub hw_versions: Vec<u16>,
    /// Status bits that reject the hand.
    pub status_fault_mask: u8,
}

impl Default for InfoCheck {
    fn default() -> Self {
        Self {
            hand: None,
            min_fw_version: None,
            hw_versions: Vec::new(),
            status_fault_mask: Status::FAULT_MASK,
        }
    }
}

/// Handshake settings.
#[derive(Clone, Debug, PartialEq)]
pub struct HandshakeConfig {
    /// Device ids.
    pub codec: Codec,
    /// How long to wait for each reply.
    pub reply_timeout: Duration,
    /// RTR attempts per request.
    pub attempts: u32,
    /// Ask for SERIAL (the v4 driver does); a missing reply is an error.
    pub require_serial: bool,
    /// The INFORMATION check.
    pub check: InfoCheck,
    /// Report periods to set (position every 3 ms by default).
    pub periods: Periods,
    /// Raised (SIGINT / SIGTERM): the waits for a reply end within
    /// [`STOP_POLL`] with [`StartupError::Stopped`], whatever `reply_timeout`.
    pub stop: StopFlag,
}

/// Longest single wait of the handshake while a [`StopFlag`] is set up.
pub const STOP_POLL: Duration = Duration::from_millis(20);

/// A shared stop flag for [`HandshakeConfig`] (none by default). Two flags are
/// equal when both are absent or both are the same flag.
#[derive(Clone, Debug, Default)]
pub struct StopFlag(pub Option<Arc<AtomicBool>>);

impl StopFlag {
    /// Is the flag raised?
    pub fn raised(&self) -> bool {
        self.0.as_ref().is_some_and(|f| f.load(Ordering::SeqCst))
    }
}

impl PartialEq for StopFlag {
    fn eq(&self, other: &Self) -> bool {
        match (&self.0, &other.0) {
            (None, None) => true,
            (Some(a), Some(b)) => Arc::ptr_eq(a, b),
            _ => false,
        }
    }
}

impl Default for HandshakeConfig {
    fn default() -> Self {
        Self {
            codec: Codec::default(),
            reply_timeout: Duration::from_millis(200),
            attempts: 3,
            require_serial: true,
            check: InfoCheck::default(),
            periods: Periods::position_only(3),
            stop: StopFlag::default(),
        }
    }
}

/// What the hand said about itself.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct HandInfo {
    /// INFORMATION reply.
    pub info: Information,
    /// SERIAL reply (ASCII, NUL-padded), if asked for.
    pub serial: Option<[u8; 8]>,
    /// Frames dropped by the initial flush.
    pub flushed: usize,
}

impl HandInfo {
    /// The serial number as text.
    pub fn serial_string(&self) -> Option<String> {
        self.serial.map(|s| {
            String::from_utf8_lossy(&s)
                .trim_end_matches(['\0', ' '])
                .to_string()
        })
    }
}

/// Why the handshake failed.
#[derive(Debug, thiserror::Error)]
pub enum StartupError {
    /// The transport failed.
    #[error(transparent)]
    Transport(#[from] TransportError),
    /// No reply to an RTR request.
    #[error("no {0} reply after {1} attempts")]
    NoReply(&'static str, u32),
    /// INFORMATION did not pass the check.
    #[error("hand rejected: {0}")]
    Rejected(String),
    /// The stop flag was raised while waiting for a reply.
    #[error("stop requested while waiting for the {0} reply")]
    Stopped(&'static str),
}

fn wait_reply<T: Transport + ?Sized>(
    t: &mut T,
    cfg: &HandshakeConfig,
    request: Message,
    name: &'static str,
    mut accept: impl FnMut(&Message) -> bool,
) -> Result<Message, StartupError> {
    for _ in 0..cfg.attempts.max(1) {
        t.send(&cfg.codec.encode(&request))?;
        let deadline = t.now() + cfg.reply_timeout;
        loop {
            if cfg.stop.raised() {
                return Err(StartupError::Stopped(name));
            }
            let now = t.now();
            if now >= deadline {
                break;
            }
            let until = match cfg.stop.0 {
                Some(_) => deadline.min(now + STOP_POLL),
                None => deadline,
            };
            match t.recv_until(until)? {
                Some(f) => {
                    if let Ok(m) = cfg.codec.decode(&f)
                        && accept(&m)
                    {
                        return Ok(m);
                    }
                }
                None if until >= deadline => break,
                None => {}
            }
        }
    }
    Err(StartupError::NoReply(name, cfg.attempts.max(1)))
}

/// Check INFORMATION against `check`.
pub fn check_info(info: &Information, check: &InfoCheck) -> Result<(), String> {
    if let Some(h) = check.hand
        && info.hand != h
    {
        return Err(format!(
            "hand type {} ({}), expected {h}",
            info.hand,
            if info.is_right() { "right" } else { "left" }
        ));
    }
    if let Some(min) = check.min_fw_version
        && info.fw_version < min
    {
        return Err(format!(
            "firmware version {:#06x} below {min:#06x}",
            info.fw_version
        ));
    }
    if !check.hw_versions.is_empty() && !check.hw_versions.contains(&info.hw_version) {
        return Err(format!(
            "hardware version {:#06x} not in {:x?}",
            info.hw_version, check.hw_versions
        ));
    }
    let f = info.status.faults(check.status_fault_mask);
    if f != 0 {
        return Err(format!(
            "status faults: {}",
            Status(f).describe().join(", ")
        ));
    }
    Ok(())
}

/// flush → SERVO_OFF → RTR INFORMATION (checked) → RTR SERIAL.
pub fn identify<T: Transport + ?Sized>(
    t: &mut T,
    cfg: &HandshakeConfig,
) -> Result<HandInfo, StartupError> {
    let flushed = t.flush()?;
    t.send(&cfg.codec.encode(&Message::ServoOff))?;
    let m = wait_reply(t, cfg, Message::InformationRequest, "INFORMATION", |m| {
        matches!(m, Message::Information(_))
    })?;
    let Message::Information(info) = m else {
        return Err(StartupError::NoReply("INFORMATION", cfg.attempts));
    };
    check_info(&info, &cfg.check).map_err(StartupError::Rejected)?;
    let serial = if cfg.require_serial {
        match wait_reply(t, cfg, Message::SerialRequest, "SERIAL", |m| {
            matches!(m, Message::Serial(_))
        })? {
            Message::Serial(s) => Some(s),
            _ => None,
        }
    } else {
        None
    };
    Ok(HandInfo {
        info,
        serial,
        flushed,
    })
}

/// SET_PERIOD → SERVO_ON. Returns the transport time at which SERVO_ON was
/// sent (arm the watchdog there).
pub fn start<T: Transport + ?Sized>(
    t: &mut T,
    cfg: &HandshakeConfig,
) -> Result<Duration, StartupError> {
    t.send(&cfg.codec.encode(&Message::SetPeriod(cfg.periods)))?;
    t.send(&cfg.codec.encode(&Message::ServoOn))?;
    Ok(t.now())
}

/// [`identify`] then [`start`].
pub fn handshake<T: Transport + ?Sized>(
    t: &mut T,
    cfg: &HandshakeConfig,
) -> Result<(HandInfo, Duration), StartupError> {
    let info = identify(t, cfg)?;
    let at = start(t, cfg)?;
    Ok((info, at))
}
