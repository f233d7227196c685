//! The serialized FMU state: a versioned, pointer-free, little-endian byte format.
//!
//! Layout: magic `CRFMU2ST` (8 bytes), format version (u32), GUID (u32 length + UTF-8),
//! glue section (u32 length + bytes), model payload (u32 length + bytes), then a SHA-256
//! checksum (first 8 bytes) of everything before it. A blob with another magic, version or
//! GUID, a wrong length or checksum is refused before anything is changed.

use super::variables::{Kind, Value};
use sha2::{Digest, Sha256};
use thiserror::Error;

/// The 8 magic bytes that open a serialized state.
pub const MAGIC: &[u8; 8] = b"CRFMU2ST";
/// The format version this library writes and reads: 3 from release 0.3.0 (the closed loop's
/// state as one record, `cablerobot_core::sim::LoopState`).
pub const VERSION: u32 = 3;

/// The releases that wrote each earlier format version, for the refusal's message.
const WRITTEN_BY: [(u32, &str); 2] = [(1, "0.1.0"), (2, "0.2.0")];

/// " (written by release X)" for a format version an earlier release wrote, else nothing.
fn written_by(version: u32) -> String {
    WRITTEN_BY
        .iter()
        .find(|(v, _)| *v == version)
        .map_or_else(String::new, |(_, r)| format!(" (written by release {r})"))
}
const CHECKSUM_LEN: usize = 8;

/// Why a blob was refused.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum StateError {
    /// Too short for what it says it holds.
    #[error(
        "serialized FMU state is truncated: needed {needed} more bytes at offset {offset} of {len}"
    )]
    Truncated {
        /// Where reading stopped.
        offset: usize,
        /// Bytes still needed.
        needed: usize,
        /// Blob length.
        len: usize,
    },
    /// Not a state of this library.
    #[error("serialized FMU state has a wrong magic (not written by this FMU)")]
    BadMagic,
    /// Another format version.
    #[error("serialized FMU state has format version {found}{by}; this FMU reads version {expected} only (a state saved by another release of this FMU cannot be restored: save it again with this one)", by = written_by(*.found))]
    Version {
        /// Found.
        found: u32,
        /// Expected.
        expected: u32,
    },
    /// Another model or model version.
    #[error("serialized FMU state belongs to GUID {found}, this instance is {expected}")]
    Guid {
        /// Found.
        found: String,
        /// Expected.
        expected: String,
    },
    /// The checksum does not match: the blob was damaged.
    #[error("serialized FMU state is corrupted (checksum mismatch)")]
    Checksum,
    /// A field holds an impossible value.
    #[error("serialized FMU state is invalid: {0}")]
    Invalid(String),
    /// Bytes left over after the last field.
    #[error("serialized FMU state has {0} unexpected trailing bytes")]
    Trailing(usize),
}

/// Appends little-endian fields to a buffer.
#[derive(Debug, Default, Clone)]
pub struct Writer {
    buf: Vec<u8>,
}

impl Writer {
    /// An empty writer.
    pub fn new() -> Self {
        Self::default()
    }
    /// The bytes written.
    pub fn into_bytes(self) -> Vec<u8> {
        self.buf
    }
    /// A f64 (bit pattern, so NaN payloads and -0 survive).
    pub fn f64(&mut self, x: f64) {
        self.buf.extend_from_slice(&x.to_bits().to_le_bytes());
    }
    /// Several f64.
    pub fn f64s(&mut self, xs: &[f64]) {
        for &x in xs {
            self.f64(x);
        }
    }
    /// A u64.
    pub fn u64(&mut self, x: u64) {
        self.buf.extend_from_slice(&x.to_le_bytes());
    }
    /// A u32.
    pub fn u32(&mut self, x: u32) {
        self.buf.extend_from_slice(&x.to_le_bytes());
    }
    /// An i32.
    pub fn i32(&mut self, x: i32) {
        self.buf.extend_from_slice(&x.to_le_bytes());
    }
    /// A bool as one byte.
    pub fn bool(&mut self, b: bool) {
        self.buf.push(b as u8);
    }
    /// Several bools.
    pub fn bools(&mut self, bs: &[bool]) {
        for &b in bs {
            self.bool(b);
        }
    }
    /// Length-prefixed bytes.
    pub fn bytes(&mut self, b: &[u8]) {
        self.u32(b.len() as u32);
        self.buf.extend_from_slice(b);
    }
    /// A length-prefixed UTF-8 string.
    pub fn str(&mut self, s: &str) {
        self.bytes(s.as_bytes());
    }
    /// A variable's value, in the encoding of its type (the type is not written: the reader
    /// knows it from the variable, see [`Reader::value`]).
    pub fn value(&mut self, v: &Value) {
        match v {
            Value::Real(x) => self.f64(*x),
            Value::Integer(i) => self.i32(*i),
            Value::Boolean(b) => self.bool(*b),
            Value::String(s) => self.str(s),
        }
    }
}

/// Reads fields written by [`Writer`], refusing truncation.
#[derive(Debug, Clone)]
pub struct Reader<'a> {
    buf: &'a [u8],
    pos: usize,
    finite: bool,
}

impl<'a> Reader<'a> {
    /// A reader at the start of `buf`.
    pub fn new(buf: &'a [u8]) -> Self {
        Self {
            buf,
            pos: 0,
            finite: false,
        }
    }

    /// A reader that refuses NaN and infinite f64: for payloads where every real value is
    /// finite by construction, so a non-finite one means a damaged or forged blob.
    pub fn finite_only(buf: &'a [u8]) -> Self {
        Self {
            finite: true,
            ..Self::new(buf)
        }
    }
    fn take(&mut self, n: usize) -> Result<&'a [u8], StateError> {
        if self.buf.len() - self.pos < n {
            return Err(StateError::Truncated {
                offset: self.pos,
                needed: n - (self.buf.len() - self.pos),
                len: self.buf.len(),
            });
        }
        let s = &self.buf[self.pos..self.pos + n];
        self.pos += n;
        Ok(s)
    }
    fn array<const N: usize>(&mut self) -> Result<[u8; N], StateError> {
        let mut a = [0u8; N];
        a.copy_from_slice(self.take(N)?);
        Ok(a)
    }
    /// A f64.
    pub fn f64(&mut self) -> Result<f64, StateError> {
        let offset = self.pos;
        let x = f64::from_bits(u64::from_le_bytes(self.array()?));
        if self.finite && !x.is_finite() {
            return Err(StateError::Invalid(format!(
                "the real value at byte {offset} of the model state is {x}: every stored real must be finite"
            )));
        }
        Ok(x)
    }
    /// `N` f64.
    pub fn f64s<const N: usize>(&mut self) -> Result<[f64; N], StateError> {
        let mut a = [0.0; N];
        for x in &mut a {
            *x = self.f64()?;
        }
        Ok(a)
    }
    /// A u64.
    pub fn u64(&mut self) -> Result<u64, StateError> {
        Ok(u64::from_le_bytes(self.array()?))
    }
    /// A u32.
    pub fn u32(&mut self) -> Result<u32, StateError> {
        Ok(u32::from_le_bytes(self.array()?))
    }
    /// An i32.
    pub fn i32(&mut self) -> Result<i32, StateError> {
        Ok(i32::from_le_bytes(self.array()?))
    }
    /// A bool (0 or 1; anything else is invalid).
    pub fn bool(&mut self) -> Result<bool, StateError> {
        match self.take(1)?[0] {
            0 => Ok(false),
            1 => Ok(true),
            b => Err(StateError::Invalid(format!(
                "byte {b} at offset {} is not a Boolean",
                self.pos - 1
            ))),
        }
    }
    /// `N` bools.
    pub fn bools<const N: usize>(&mut self) -> Result<[bool; N], StateError> {
        let mut a = [false; N];
        for b in &mut a {
            *b = self.bool()?;
        }
        Ok(a)
    }
    /// Length-prefixed bytes.
    pub fn bytes(&mut self) -> Result<&'a [u8], StateError> {
        let n = self.u32()? as usize;
        self.take(n)
    }
    /// A length-prefixed UTF-8 string.
    pub fn str(&mut self) -> Result<&'a str, StateError> {
        let b = self.bytes()?;
        std::str::from_utf8(b).map_err(|e| StateError::Invalid(format!("string: {e}")))
    }
    /// A value of type `t` written by [`Writer::value`].
    pub fn value(&mut self, t: Kind) -> Result<Value, StateError> {
        Ok(match t {
            Kind::Real => Value::Real(self.f64()?),
            Kind::Integer => Value::Integer(self.i32()?),
            Kind::Boolean => Value::Boolean(self.bool()?),
            Kind::String => Value::String(self.str()?.to_owned()),
        })
    }
    /// Refuses trailing bytes.
    pub fn finish(&self) -> Result<(), StateError> {
        match self.buf.len() - self.pos {
            0 => Ok(()),
            n => Err(StateError::Trailing(n)),
        }
    }
}

fn checksum(bytes: &[u8]) -> [u8; CHECKSUM_LEN] {
    let d = Sha256::digest(bytes);
    let mut c = [0u8; CHECKSUM_LEN];
    c.copy_from_slice(&d[..CHECKSUM_LEN]);
    c
}

/// Wraps the glue and model sections into a blob.
pub fn seal(guid: &str, glue: &[u8], model: &[u8]) -> Vec<u8> {
    let mut w = Writer::new();
    w.buf.extend_from_slice(MAGIC);
    w.u32(VERSION);
    w.str(guid);
    w.bytes(glue);
    w.bytes(model);
    let c = checksum(&w.buf);
    w.buf.extend_from_slice(&c);
    w.buf
}

/// Checks a blob and returns its (glue, model) sections.
pub fn open<'a>(blob: &'a [u8], guid: &str) -> Result<(&'a [u8], &'a [u8]), StateError> {
    if blob.len() < MAGIC.len() + 4 + CHECKSUM_LEN {
        return Err(StateError::Truncated {
            offset: 0,
            needed: MAGIC.len() + 4 + CHECKSUM_LEN - blob.len(),
            len: blob.len(),
        });
    }
    if &blob[..MAGIC.len()] != MAGIC {
        return Err(StateError::BadMagic);
    }
    let (body, sum) = blob.split_at(blob.len() - CHECKSUM_LEN);
    let mut r = Reader::new(body);
    r.take(MAGIC.len())?;
    let version = r.u32()?;
    if version != VERSION {
        return Err(StateError::Version {
            found: version,
            expected: VERSION,
        });
    }
    if checksum(body) != sum {
        return Err(StateError::Checksum);
    }
    let found = r.str()?;
    if found != guid {
        return Err(StateError::Guid {
            found: found.to_owned(),
            expected: guid.to_owned(),
        });
    }
    let glue = r.bytes()?;
    let model = r.bytes()?;
    r.finish()?;
    Ok((glue, model))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn seal_open_round_trip_and_refusals() {
        let blob = seal("{g}", b"glue", b"model");
        assert_eq!(open(&blob, "{g}").unwrap(), (&b"glue"[..], &b"model"[..]));
        assert!(matches!(open(&blob, "{h}"), Err(StateError::Guid { .. })));
        for n in 0..blob.len() {
            assert!(open(&blob[..n], "{g}").is_err(), "truncated at {n}");
        }
        for i in 0..blob.len() {
            let mut b = blob.clone();
            b[i] ^= 0x10;
            assert!(open(&b, "{g}").is_err(), "bit flip at {i}");
        }
    }

    #[test]
    fn an_earlier_format_is_refused_with_the_release_that_wrote_it() {
        let blob = seal("{g}", b"glue", b"model");
        let mut b = blob[..blob.len() - CHECKSUM_LEN].to_vec();
        b[8..12].copy_from_slice(&2u32.to_le_bytes());
        let d = Sha256::digest(&b);
        b.extend_from_slice(&d[..CHECKSUM_LEN]);
        let e = open(&b, "{g}").unwrap_err();
        assert_eq!(
            e,
            StateError::Version {
                found: 2,
                expected: VERSION
            }
        );
        let msg = e.to_string();
        assert!(
            msg.contains("format version 2 (written by release 0.2.0)")
                && msg.contains(&format!("reads version {VERSION} only")),
            "{msg}"
        );
    }
}
