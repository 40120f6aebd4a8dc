//! How answers write JSON: serde_json's compact form, with zero written as `0.0`, never `-0.0`.
//!
//! A negative zero is a sign of where a number came from (a product with a negative factor), not a
//! value a client should have to handle: `-0.0 == 0.0`, but printed it reads as a sign error, and
//! some clients keep it. Every answer goes through [`to_vec`] or [`to_writer`] (the hand-written
//! fast path adds `+0.0` to each number, which is the same).

use std::io;

use serde::Serialize;
use serde_json::ser::{CompactFormatter, Formatter};

/// serde_json's [`CompactFormatter`], with `-0.0` written as `0.0`.
#[derive(Clone, Copy, Debug, Default)]
pub struct PlainZero;

impl Formatter for PlainZero {
    #[inline]
    fn write_f64<W: ?Sized + io::Write>(&mut self, writer: &mut W, value: f64) -> io::Result<()> {
        // IEEE 754: -0.0 + 0.0 is +0.0 under round to nearest; every other value is unchanged.
        CompactFormatter.write_f64(writer, value + 0.0)
    }

    #[inline]
    fn write_f32<W: ?Sized + io::Write>(&mut self, writer: &mut W, value: f32) -> io::Result<()> {
        CompactFormatter.write_f32(writer, value + 0.0)
    }
}

/// `value` as compact JSON bytes, with no negative zero.
pub fn to_vec<T: ?Sized + Serialize>(value: &T) -> serde_json::Result<Vec<u8>> {
    let mut out = Vec::with_capacity(128);
    to_writer(&mut out, value)?;
    Ok(out)
}

/// `value` as compact JSON appended to `writer`, with no negative zero.
pub fn to_writer<W: io::Write, T: ?Sized + Serialize>(writer: W, value: &T) -> serde_json::Result<()> {
    let mut ser = serde_json::Serializer::with_formatter(writer, PlainZero);
    value.serialize(&mut ser)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn negative_zero_is_written_as_zero_and_nothing_else_changes() {
        let values = [-0.0, 0.0, -1.5, 1e-300, -1e300, f64::NAN, 0.1 + 0.2];
        let ours = String::from_utf8(to_vec(&values).unwrap()).unwrap();
        assert_eq!(ours, "[0.0,0.0,-1.5,1e-300,-1e+300,null,0.30000000000000004]");
        let plain = serde_json::to_string(&[-1.5, 1e-300, -1e300, 0.1 + 0.2]).unwrap();
        assert_eq!(String::from_utf8(to_vec(&[-1.5, 1e-300, -1e300, 0.1 + 0.2]).unwrap()).unwrap(), plain);
        assert_eq!(String::from_utf8(to_vec(&[-0.0f32]).unwrap()).unwrap(), "[0.0]");
    }
}
