//! The little-endian byte codec of FMU states (spec 2.2.7.2): the layer's own
//! snapshot format and the model-owned bytes of each FMU
//! ([`crate::FmuModel::serialize_state`]) are written with [`Writer`] and read
//! back with [`Reader`], whose every read is bounds-checked.

/// Appends values to a byte buffer.
#[derive(Debug)]
pub struct Writer<'a>(pub &'a mut Vec<u8>);

impl Writer<'_> {
    pub fn u8(&mut self, b: u8) {
        self.0.push(b);
    }
    pub fn u64(&mut self, x: u64) {
        self.0.extend_from_slice(&x.to_le_bytes());
    }
    /// The bits of `x` (NaN payloads and signed zeros survive).
    pub fn f64(&mut self, x: f64) {
        self.u64(x.to_bits());
    }
    pub fn f64s(&mut self, xs: &[f64]) {
        for &x in xs {
            self.f64(x);
        }
    }
    pub fn opt_f64(&mut self, x: Option<f64>) {
        match x {
            Some(v) => {
                self.u8(1);
                self.f64(v);
            }
            None => self.u8(0),
        }
    }
    pub fn bool(&mut self, b: bool) {
        self.u8(u8::from(b));
    }
    /// A length-prefixed byte string.
    pub fn bytes(&mut self, b: &[u8]) {
        self.u64(b.len() as u64);
        self.0.extend_from_slice(b);
    }
}

/// Reads what [`Writer`] wrote; a short or malformed input is an error, never a
/// read past the end.
#[derive(Debug)]
pub struct Reader<'a>(pub &'a [u8]);

impl<'a> Reader<'a> {
    pub fn take(&mut self, n: usize) -> Result<&'a [u8], String> {
        if self.0.len() < n {
            return Err(format!(
                "FMU state truncated: wanted {n} more bytes, {} left",
                self.0.len()
            ));
        }
        let (a, b) = self.0.split_at(n);
        self.0 = b;
        Ok(a)
    }
    pub fn u8(&mut self) -> Result<u8, String> {
        Ok(self.take(1)?[0])
    }
    pub fn u64(&mut self) -> Result<u64, String> {
        let b = self.take(8)?;
        let mut a = [0u8; 8];
        a.copy_from_slice(b);
        Ok(u64::from_le_bytes(a))
    }
    pub fn f64(&mut self) -> Result<f64, String> {
        Ok(f64::from_bits(self.u64()?))
    }
    pub fn f64s(&mut self, out: &mut [f64]) -> Result<(), String> {
        for x in out {
            *x = self.f64()?;
        }
        Ok(())
    }
    pub fn opt_f64(&mut self) -> Result<Option<f64>, String> {
        match self.u8()? {
            0 => Ok(None),
            1 => Ok(Some(self.f64()?)),
            x => Err(format!("FMU state: bad option tag {x}")),
        }
    }
    pub fn bool(&mut self) -> Result<bool, String> {
        match self.u8()? {
            0 => Ok(false),
            1 => Ok(true),
            x => Err(format!("FMU state: bad boolean byte {x}")),
        }
    }
    /// A count written with [`Writer::u64`] that must not exceed the bytes left
    /// (every counted element takes at least one byte), so a corrupt count cannot
    /// make the caller allocate without bound.
    pub fn count(&mut self) -> Result<usize, String> {
        let n = usize::try_from(self.u64()?).map_err(|_| "FMU state: length overflow")?;
        if n > self.0.len() {
            return Err(format!(
                "FMU state truncated: a count of {n} with {} bytes left",
                self.0.len()
            ));
        }
        Ok(n)
    }
    /// A byte string written with [`Writer::bytes`].
    pub fn bytes(&mut self) -> Result<&'a [u8], String> {
        let n = self.count()?;
        self.take(n)
    }
    /// Errors unless everything was read.
    pub fn finish(&self) -> Result<(), String> {
        if self.0.is_empty() {
            Ok(())
        } else {
            Err(format!("FMU state: {} trailing bytes", self.0.len()))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_and_truncation() {
        let mut buf = Vec::new();
        let mut w = Writer(&mut buf);
        w.u8(7);
        w.f64s(&[1.5, f64::NAN, -0.0]);
        w.opt_f64(Some(2.0));
        w.opt_f64(None);
        w.bool(true);
        w.bytes(b"abc");
        let mut r = Reader(&buf);
        assert_eq!(r.u8(), Ok(7));
        let mut xs = [0.0; 3];
        r.f64s(&mut xs).expect("f64s");
        assert_eq!(xs[0], 1.5);
        assert!(xs[1].is_nan());
        assert!(xs[2] == 0.0 && xs[2].is_sign_negative());
        assert_eq!(r.opt_f64(), Ok(Some(2.0)));
        assert_eq!(r.opt_f64(), Ok(None));
        assert_eq!(r.bool(), Ok(true));
        assert_eq!(r.bytes(), Ok(&b"abc"[..]));
        assert!(r.finish().is_ok());
        for cut in 0..buf.len() {
            let mut r = Reader(&buf[..cut]);
            let all = (|| -> Result<(), String> {
                r.u8()?;
                r.f64s(&mut xs)?;
                r.opt_f64()?;
                r.opt_f64()?;
                r.bool()?;
                r.bytes()?;
                Ok(())
            })();
            assert!(all.is_err(), "a state cut at {cut} bytes must be rejected");
        }
        let mut huge = Vec::new();
        Writer(&mut huge).u64(u64::MAX);
        assert!(Reader(&huge).count().is_err());
    }
}
