//! FMU state: get, set, free, serialise, de-serialise (spec 2.2.7.1-2).
//!
//! A snapshot holds everything an instance is: mode, time, all variable values
//! (clock flags included), clock intervals/shifts, the re-evaluation flag and the
//! model's own bytes. A round trip restores the instance exactly. The serialised
//! form is a versioned little-endian byte string bound to the FMU's
//! instantiationToken, so a state of another FMU is rejected.

use std::ffi::CString;

use crate::codec::{Reader, Writer};
use crate::instance::{ClockRuntime, Mode};
use crate::table::ModelInfo;
use crate::values::Slot;

const MAGIC: &[u8; 8] = b"FMI3STv1";

/// One saved FMU state.
#[derive(Debug, Clone, PartialEq)]
pub struct Snapshot {
    pub(crate) mode: Mode,
    pub(crate) time: f64,
    pub(crate) start_time: f64,
    pub(crate) stop_time: Option<f64>,
    pub(crate) dirty: bool,
    pub(crate) slots: Vec<Slot>,
    pub(crate) clocks: Vec<ClockRuntime>,
    pub(crate) model: Vec<u8>,
}

fn token_hash(token: &str) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in token.bytes() {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

impl Snapshot {
    /// The serialised bytes.
    pub fn serialize(&self, info: &ModelInfo) -> Vec<u8> {
        let mut buf = Vec::with_capacity(256);
        let mut w = Writer(&mut buf);
        w.0.extend_from_slice(MAGIC);
        w.u64(token_hash(&info.instantiation_token));
        w.u8(self.mode.to_u8());
        w.f64(self.time);
        w.f64(self.start_time);
        w.opt_f64(self.stop_time);
        w.u8(u8::from(self.dirty));
        w.u64(self.slots.len() as u64);
        for s in &self.slots {
            match s {
                Slot::Float64(v) => {
                    w.u8(0);
                    w.u64(v.len() as u64);
                    v.iter().for_each(|x| w.f64(*x));
                }
                Slot::Int32(v) => {
                    w.u8(1);
                    w.u64(v.len() as u64);
                    v.iter().for_each(|x| w.u64(u64::from(*x as u32)));
                }
                Slot::Int64(v) => {
                    w.u8(2);
                    w.u64(v.len() as u64);
                    v.iter().for_each(|x| w.u64(*x as u64));
                }
                Slot::UInt64(v) => {
                    w.u8(3);
                    w.u64(v.len() as u64);
                    v.iter().for_each(|x| w.u64(*x));
                }
                Slot::Boolean(v) => {
                    w.u8(4);
                    w.u64(v.len() as u64);
                    v.iter().for_each(|x| w.u8(u8::from(*x)));
                }
                Slot::String(v) => {
                    w.u8(5);
                    w.u64(v.len() as u64);
                    v.iter().for_each(|x| w.bytes(x.as_bytes()));
                }
                Slot::Binary(v) => {
                    w.u8(6);
                    w.u64(v.len() as u64);
                    v.iter().for_each(|x| w.bytes(x));
                }
                Slot::Clock { active, ticked } => {
                    w.u8(7);
                    w.u8(u8::from(*active) | (u8::from(*ticked) << 1));
                }
            }
        }
        w.u64(self.clocks.len() as u64);
        for c in &self.clocks {
            w.opt_f64(c.interval);
            w.opt_f64(c.shift);
            w.opt_f64(c.reported);
        }
        w.bytes(&self.model);
        buf
    }

    /// Reads serialised bytes, checking they belong to this FMU and fit its table.
    pub fn deserialize(info: &ModelInfo, bytes: &[u8]) -> Result<Snapshot, String> {
        let mut r = Reader(bytes);
        if r.take(8)? != MAGIC {
            return Err("not a serialized FMU state of this layer".into());
        }
        if r.u64()? != token_hash(&info.instantiation_token) {
            return Err("the serialized FMU state belongs to another FMU".into());
        }
        let mode = Mode::from_u8(r.u8()?).ok_or("bad mode")?;
        let time = r.f64()?;
        let start_time = r.f64()?;
        let stop_time = r.opt_f64()?;
        let dirty = r.u8()? != 0;
        let n = r.count()?;
        if n != info.variables.len() {
            return Err(format!(
                "state has {n} variables, the FMU {}",
                info.variables.len()
            ));
        }
        let mut slots = Vec::with_capacity(n);
        for v in &info.variables {
            let tag = r.u8()?;
            let slot = if tag == 7 {
                let f = r.u8()?;
                Slot::Clock {
                    active: f & 1 != 0,
                    ticked: f & 2 != 0,
                }
            } else {
                let len = r.count()?;
                if len != v.element_count() {
                    return Err(format!("{:?}: {len} elements in the state", v.name));
                }
                match tag {
                    0 => Slot::Float64((0..len).map(|_| r.f64()).collect::<Result<_, _>>()?),
                    #[allow(clippy::cast_possible_truncation)]
                    1 => Slot::Int32(
                        (0..len)
                            .map(|_| r.u64().map(|x| x as u32 as i32))
                            .collect::<Result<_, _>>()?,
                    ),
                    2 => Slot::Int64(
                        (0..len)
                            .map(|_| r.u64().map(|x| x as i64))
                            .collect::<Result<_, _>>()?,
                    ),
                    3 => Slot::UInt64((0..len).map(|_| r.u64()).collect::<Result<_, _>>()?),
                    4 => Slot::Boolean(
                        (0..len)
                            .map(|_| r.u8().map(|x| x != 0))
                            .collect::<Result<_, _>>()?,
                    ),
                    5 => Slot::String(
                        (0..len)
                            .map(|_| {
                                r.bytes()
                                    .and_then(|b| CString::new(b).map_err(|e| e.to_string()))
                            })
                            .collect::<Result<_, _>>()?,
                    ),
                    6 => Slot::Binary(
                        (0..len)
                            .map(|_| r.bytes().map(<[u8]>::to_vec))
                            .collect::<Result<_, _>>()?,
                    ),
                    t => return Err(format!("bad slot tag {t}")),
                }
            };
            if std::mem::discriminant(&slot) != std::mem::discriminant(&Slot::initial(v)) {
                return Err(format!("{:?}: wrong type in the state", v.name));
            }
            slots.push(slot);
        }
        let nc = r.count()?;
        if nc != info.variables.len() {
            return Err("clock table size mismatch".into());
        }
        let mut clocks = Vec::with_capacity(nc);
        for _ in 0..nc {
            clocks.push(ClockRuntime {
                interval: r.opt_f64()?,
                shift: r.opt_f64()?,
                reported: r.opt_f64()?,
            });
        }
        let model = r.bytes()?.to_vec();
        if !r.0.is_empty() {
            return Err(format!(
                "{} trailing bytes in the serialized state",
                r.0.len()
            ));
        }
        Ok(Snapshot {
            mode,
            time,
            start_time,
            stop_time,
            dirty,
            slots,
            clocks,
            model,
        })
    }
}
