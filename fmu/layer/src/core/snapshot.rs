//! FMU state: get, set, free, serialise, de-serialise (spec 2.2.7.1-2), generic
//! over the model's plain-data state ([`crate::FmuModel::State`]).
//!
//! A [`Snapshot`] holds everything an instance is: the front end's state code
//! (its mode), time, all variable values
//! (clock flags included), clock intervals/shifts, the re-evaluation flag and a
//! copy of the model's state. A round trip restores the instance exactly.
//!
//! # Serialised form (format version [`FORMAT_VERSION`])
//!
//! | bytes | field |
//! |---|---|
//! | 8 | magic `FMUSTATE` |
//! | 4 | format version, u32 LE |
//! | 2 + k | model identifier: u16 LE length, UTF-8 |
//! | 8 | FNV-1a 64 of the instantiationToken |
//! | 8 | payload length p, u64 LE |
//! | p | payload: the layer's part (the front end's state code, u8; times, variables, clocks) in the little-endian codec of [`crate::core::codec`], then the model state as MessagePack (length-prefixed) |
//! | 8 | checksum: FNV-1a 64 over every byte before it |
//!
//! [`encode`] and [`decode`] are plain functions of the [`ModelInfo`] and bytes
//! (no FMI symbol involved): both front ends use them. A truncated,
//! corrupted, foreign or other-version state is refused with a message naming
//! the first check that failed.

use std::ffi::CString;

use serde::Serialize;
use serde::de::DeserializeOwned;

use crate::core::clock::ClockRuntime;
use crate::core::codec::{Reader, Writer};
use crate::core::scalar::Scalar;
use crate::core::table::ModelInfo;
use crate::core::values::Slot;
use crate::fnv::{FNV_OFFSET, fnv1a64};

/// The first 8 bytes of every serialised FMU state.
pub const MAGIC: &[u8; 8] = b"FMUSTATE";
/// The serialised form's version; another version is refused, naming both.
///
/// - 2: the first byte of the payload was the FMI 3.0 mode; the FMI 2.0 front
///   end wrapped such a state of an inner FMI 3.0 instance.
/// - 3: that byte is the front end's own state code (the FMI 3.0 mode, or the
///   FMI 2.0 state), the FMI 2.0 state has no inner FMI 3.0 instance.
pub const FORMAT_VERSION: u32 = 3;

/// One saved FMU state; `S` is the model's state type.
#[derive(Debug, Clone, PartialEq)]
pub struct Snapshot<S> {
    /// The front end's state code (the FMI 3.0 mode, the FMI 2.0 state), opaque
    /// to the core; the front end checks it on restore.
    pub(crate) phase: u8,
    pub(crate) time: f64,
    pub(crate) start_time: f64,
    pub(crate) stop_time: Option<f64>,
    pub(crate) dirty: bool,
    pub(crate) slots: Vec<Slot>,
    pub(crate) clocks: Vec<ClockRuntime>,
    pub(crate) model: S,
    /// The serialised bytes, made at most once per snapshot: the importer asks
    /// for the size, then for the bytes (see [`encoded`]).
    pub(crate) encoded: EncodedCache,
}

/// The cached serialised form of a [`Snapshot`]: not part of its value (equality
/// ignores it); a new snapshot starts without one.
#[derive(Debug, Clone, Default)]
pub struct EncodedCache(std::cell::OnceCell<Vec<u8>>);

impl PartialEq for EncodedCache {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

impl EncodedCache {
    /// The bytes, made by `f` on first use and then reused.
    pub(crate) fn get_or_try_init(
        &self,
        f: impl FnOnce() -> Result<Vec<u8>, String>,
    ) -> Result<&[u8], String> {
        if let Some(b) = self.0.get() {
            return Ok(b);
        }
        let b = f()?;
        Ok(self.0.get_or_init(|| b))
    }
}

/// The serialised bytes of `s`, encoded on first use and then reused.
pub fn encoded<'a, S: Serialize>(info: &ModelInfo, s: &'a Snapshot<S>) -> Result<&'a [u8], String> {
    s.encoded.get_or_try_init(|| encode(info, s))
}

impl<S> Snapshot<S> {
    /// The model's part.
    pub fn model(&self) -> &S {
        &self.model
    }

    /// The front end's state code.
    pub fn phase(&self) -> u8 {
        self.phase
    }

    /// The time of the state.
    pub fn time(&self) -> f64 {
        self.time
    }

    /// The start time of the state's run.
    pub fn start_time(&self) -> f64 {
        self.start_time
    }

    /// The first clock the state has active, if any.
    pub(crate) fn active_clock<'a>(
        &self,
        info: &'a ModelInfo,
    ) -> Option<&'a crate::core::table::Variable> {
        info.variables
            .iter()
            .zip(&self.slots)
            .find(|(_, s)| matches!(s, Slot::Clock { active: true, .. }))
            .map(|(v, _)| v)
    }

    /// The first value of a Float64 variable in the state (a parameter the
    /// front end needs before the state is restored).
    pub(crate) fn f64_of(&self, info: &ModelInfo, vr: u32) -> Option<f64> {
        match info.index_of(vr).and_then(|i| self.slots.get(i)) {
            Some(Slot::Float64(v)) => v.first().copied(),
            _ => None,
        }
    }
}

fn token_hash(token: &str) -> u64 {
    fnv1a64(token.as_bytes(), FNV_OFFSET)
}

fn write_slots(w: &mut Writer<'_>, slots: &[Slot]) {
    w.u64(slots.len() as u64);
    for s in slots {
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
}

fn read_slots(r: &mut Reader<'_>, info: &ModelInfo) -> Result<Vec<Slot>, String> {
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
            if f > 3 {
                return Err(format!("{:?}: bad clock flags {f}", v.name));
            }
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
                4 => Slot::Boolean((0..len).map(|_| r.bool()).collect::<Result<_, _>>()?),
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
    Ok(slots)
}

/// The serialised bytes of a snapshot (see the module for the layout).
pub fn encode<S: Serialize>(info: &ModelInfo, s: &Snapshot<S>) -> Result<Vec<u8>, String> {
    let model = rmp_serde::to_vec(&s.model)
        .map_err(|e| format!("the model state cannot be serialised: {e}"))?;
    let mut payload = Vec::with_capacity(256 + model.len());
    let mut w = Writer(&mut payload);
    w.u8(s.phase);
    w.f64(s.time);
    w.f64(s.start_time);
    w.opt_f64(s.stop_time);
    w.u8(u8::from(s.dirty));
    write_slots(&mut w, &s.slots);
    w.u64(s.clocks.len() as u64);
    for c in &s.clocks {
        w.opt_f64(c.interval);
        w.opt_f64(c.shift);
        w.opt_f64(c.reported);
    }
    w.bytes(&model);

    let id = info.description.model_identifier.as_bytes();
    let id_len = u16::try_from(id.len()).map_err(|_| "model identifier too long")?;
    let mut buf = Vec::with_capacity(40 + id.len() + payload.len());
    buf.extend_from_slice(MAGIC);
    buf.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    buf.extend_from_slice(&id_len.to_le_bytes());
    buf.extend_from_slice(id);
    buf.extend_from_slice(&token_hash(&info.instantiation_token).to_le_bytes());
    buf.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    buf.extend_from_slice(&payload);
    let sum = fnv1a64(&buf, FNV_OFFSET);
    buf.extend_from_slice(&sum.to_le_bytes());
    Ok(buf)
}

/// Reads serialised bytes, checking header, version, identity, length and
/// checksum before anything else, then that the content fits this FMU's table.
pub fn decode<S: DeserializeOwned>(info: &ModelInfo, bytes: &[u8]) -> Result<Snapshot<S>, String> {
    let mut r = Reader(bytes);
    let head = |e: String| format!("not a complete FMU state of this layer: {e}");
    if r.take(8).map_err(head)? != MAGIC {
        return Err("not a serialized FMU state of this layer (bad magic)".into());
    }
    let v = r.take(4).map_err(head)?;
    let version = u32::from_le_bytes([v[0], v[1], v[2], v[3]]);
    if version != FORMAT_VERSION {
        return Err(format!(
            "serialized FMU state format version {version}; this FMU reads version {FORMAT_VERSION}"
        ));
    }
    let l = r.take(2).map_err(head)?;
    let id_len = usize::from(u16::from_le_bytes([l[0], l[1]]));
    let id = r.take(id_len).map_err(head)?;
    let own = info.description.model_identifier.as_bytes();
    if id != own {
        return Err(format!(
            "the serialized FMU state belongs to FMU {:?}, not {:?}",
            String::from_utf8_lossy(id),
            info.description.model_identifier
        ));
    }
    if r.u64().map_err(head)? != token_hash(&info.instantiation_token) {
        return Err(
            "the serialized FMU state belongs to another build of this FMU (instantiationToken differs)"
                .into(),
        );
    }
    let p = r.u64().map_err(head)?;
    let left = r.0.len() as u64;
    if left < 8 || p != left - 8 {
        return Err(format!(
            "serialized FMU state truncated or extended: header says {p} payload bytes, {} present",
            left.saturating_sub(8)
        ));
    }
    let start = bytes.len() - r.0.len();
    let body_len = bytes.len() - 8;
    let mut sum = [0u8; 8];
    sum.copy_from_slice(&bytes[body_len..]);
    if u64::from_le_bytes(sum) != fnv1a64(&bytes[..body_len], FNV_OFFSET) {
        return Err("serialized FMU state corrupted: checksum mismatch".into());
    }
    let mut r = Reader(&bytes[start..body_len]);
    let phase = r.u8()?;
    let time = r.f64()?;
    let start_time = r.f64()?;
    let stop_time = r.opt_f64()?;
    let dirty = r.bool()?;
    let slots = read_slots(&mut r, info)?;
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
    let model_bytes = r.bytes()?;
    r.finish()?;
    check_content(info, (time, start_time, stop_time), &slots, &clocks)?;
    let model = rmp_serde::from_slice(model_bytes)
        .map_err(|e| format!("the model state does not decode: {e}"))?;
    Ok(Snapshot {
        phase,
        time,
        start_time,
        stop_time,
        dirty,
        slots,
        clocks,
        model,
        encoded: EncodedCache::default(),
    })
}

/// Checks what a decoded state says, not only that it is intact (the checksum
/// detects damage; a forged state with a recomputed checksum passes it):
/// finite times in order, intervals > 0 and shifts >= 0, and every parameter
/// and input value as a set call would check it (finite unless the variable
/// accepts non-finite values, within min/max, an enumeration item). The front
/// end checks its state code and which clocks may be active in it; outputs
/// and locals are the model's to check ([`crate::FmuModel::set_state`]). The
/// error names the field.
fn check_content(
    info: &ModelInfo,
    (time, start_time, stop_time): (f64, f64, Option<f64>),
    slots: &[Slot],
    clocks: &[ClockRuntime],
) -> Result<(), String> {
    use model_description::Causality;
    if !start_time.is_finite() {
        return Err(format!("start time {start_time} is not finite"));
    }
    if !(time.is_finite() && time >= start_time) {
        return Err(format!(
            "time {time} is not finite and >= the start time {start_time}"
        ));
    }
    if let Some(t1) = stop_time
        && !(t1.is_finite() && t1 >= start_time)
    {
        return Err(format!(
            "stop time {t1} is not finite and >= the start time {start_time}"
        ));
    }
    for ((v, slot), c) in info.variables.iter().zip(slots).zip(clocks) {
        let name = &v.name;
        if let Some(x) = c.interval
            && !(x.is_finite() && x > 0.0)
        {
            return Err(format!("clock {name:?}: interval {x} is not > 0"));
        }
        if let Some(x) = c.shift
            && !(x.is_finite() && x >= 0.0)
        {
            return Err(format!("clock {name:?}: shift {x} is not >= 0"));
        }
        if !matches!(
            v.causality,
            Causality::Parameter | Causality::StructuralParameter | Causality::Input
        ) {
            continue;
        }
        let bad = |why: String| format!("variable {name:?}: {why}");
        match slot {
            Slot::Float64(xs) => xs.iter().try_for_each(|x| x.check(v, info)).map_err(bad)?,
            Slot::Int32(xs) => xs.iter().try_for_each(|x| x.check(v, info)).map_err(bad)?,
            Slot::Int64(xs) => xs.iter().try_for_each(|x| x.check(v, info)).map_err(bad)?,
            Slot::UInt64(xs) => xs.iter().try_for_each(|x| x.check(v, info)).map_err(bad)?,
            _ => {}
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::core::table::{FmuDescription, Variable};

    fn info() -> &'static ModelInfo {
        let mut d = FmuDescription::new("T", "T");
        d.variables = vec![Variable::float64("x", 4001).parameter().start_f64(&[1.0])];
        Box::leak(Box::new(
            crate::core::validate::validated(d).expect("valid table"),
        ))
    }

    fn snapshot(info: &'static ModelInfo) -> Snapshot<u32> {
        let values = crate::core::values::Values::new(info);
        Snapshot {
            phase: 3,
            time: 0.5,
            start_time: 0.0,
            stop_time: None,
            dirty: false,
            slots: values.slots.clone(),
            clocks: vec![ClockRuntime::default(); info.variables.len()],
            model: 7,
            encoded: EncodedCache::default(),
        }
    }

    /// The bytes with another format version, the checksum recomputed.
    fn with_version(b: &[u8], v: u32) -> Vec<u8> {
        let mut b = b.to_vec();
        b[8..12].copy_from_slice(&v.to_le_bytes());
        let n = b.len() - 8;
        let sum = fnv1a64(&b[..n], FNV_OFFSET);
        b[n..].copy_from_slice(&sum.to_le_bytes());
        b
    }

    #[test]
    fn round_trip_and_old_versions_refused_by_name() {
        let info = info();
        let s = snapshot(info);
        let b = encode(info, &s).expect("encodes");
        assert_eq!(&b[8..12], &FORMAT_VERSION.to_le_bytes());
        let back: Snapshot<u32> = decode(info, &b).expect("decodes");
        assert_eq!(back, s);
        assert_eq!(back.phase(), 3);
        for old in [1, 2] {
            let e = decode::<u32>(info, &with_version(&b, old)).expect_err("old version refused");
            assert!(
                e.contains(&format!("format version {old}"))
                    && e.contains(&format!("reads version {FORMAT_VERSION}")),
                "{e}"
            );
        }
        assert_eq!(FORMAT_VERSION, 3, "the version of this layout");
    }
}
