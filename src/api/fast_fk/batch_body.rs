//! A fast reader for the body of a large batch: `{"configurations": [[7 numbers], ...], ...}`,
//! and for the most common single request, `{"joints": [7 numbers]}`.
//!
//! serde_json spends most of a batch request in its general number and sequence machinery. This
//! reader takes the batch array apart itself: an item that is a plain array of seven JSON numbers
//! without an exponent (the way clients print joint angles) is read here, any other item (an
//! object keyed by joint name, `1e-05`, 20 digits) by serde alone, and the other fields are left to
//! serde as a small object of their own. Whatever serde refuses, or the reader does not expect
//! around the items (a syntax error, an escaped key, a repeated batch key), makes it give up, and
//! the caller parses the whole body the general way, so every error, pointer and message is the
//! general path's. A number it reads is bit for bit the `f64` serde_json reads from the same text
//! (see the tests).

use serde::Deserialize;
use serde_json::value::RawValue;

use crate::api::wire::JointInput as JointsIn;
use crate::model::N_JOINTS;

/// A body split into its batch and everything else.
#[derive(Debug)]
pub struct SplitBody {
    /// The body's other members, in their order and verbatim, as a JSON object.
    pub rest: Vec<u8>,
    /// The batch items, each a plain array of seven numbers.
    pub items: Vec<JointsIn>,
}

/// Splits `body` (a JSON object) into the array under `key`, read as joint vectors, and the
/// other members, or `None` when the general parser should read the body: the key is absent, the
/// array is empty or longer than `max_items`, or anything in the body is not of the plain shape
/// described in the module docs.
pub fn split_joint_batch(body: &[u8], key: &str, max_items: usize) -> Option<SplitBody> {
    let mut i = skip_ws(body, 0);
    expect(body, &mut i, b'{')?;
    let mut rest = Vec::with_capacity(128);
    rest.push(b'{');
    let mut items = None;
    i = skip_ws(body, i);
    if body.get(i) != Some(&b'}') {
        loop {
            i = skip_ws(body, i);
            let name = plain_key(body, &mut i)?;
            i = skip_ws(body, i);
            expect(body, &mut i, b':')?;
            i = skip_ws(body, i);
            if name == key.as_bytes() {
                if items.is_some() {
                    return None;
                }
                items = Some(joint_arrays(body, &mut i, max_items)?);
            } else {
                let mut de = serde_json::Deserializer::from_slice(&body[i..]);
                let raw = <&RawValue>::deserialize(&mut de).ok()?.get().as_bytes();
                // `raw` borrows from `body[i..]`, starting at its first byte (no leading blanks).
                let end = i + (raw.as_ptr() as usize - body[i..].as_ptr() as usize) + raw.len();
                if rest.len() > 1 {
                    rest.push(b',');
                }
                rest.push(b'"');
                rest.extend_from_slice(name);
                rest.extend_from_slice(b"\":");
                rest.extend_from_slice(raw);
                i = end;
            }
            i = skip_ws(body, i);
            match body.get(i) {
                Some(b',') => i += 1,
                Some(b'}') => break,
                _ => return None,
            }
        }
    }
    i += 1;
    if skip_ws(body, i) != body.len() {
        return None;
    }
    rest.push(b'}');
    Some(SplitBody { rest, items: items? })
}

/// The seven numbers of a body that is exactly `{"<key>": [7 plain numbers]}` (blanks allowed
/// around every token), read as serde reads them; `None` for any other body (the general parser
/// reads it).
pub fn single_joint_array(body: &[u8], key: &str) -> Option<[f64; N_JOINTS]> {
    let mut i = skip_ws(body, 0);
    expect(body, &mut i, b'{')?;
    i = skip_ws(body, i);
    if plain_key(body, &mut i)? != key.as_bytes() {
        return None;
    }
    i = skip_ws(body, i);
    expect(body, &mut i, b':')?;
    i = skip_ws(body, i);
    let q = plain_array(body, &mut i)?;
    i = skip_ws(body, i);
    expect(body, &mut i, b'}')?;
    (skip_ws(body, i) == body.len()).then_some(q)
}

#[inline]
fn skip_ws(b: &[u8], mut i: usize) -> usize {
    while let Some(b' ' | b'\t' | b'\n' | b'\r') = b.get(i) {
        i += 1;
    }
    i
}

#[inline]
fn expect(b: &[u8], i: &mut usize, c: u8) -> Option<()> {
    if b.get(*i) == Some(&c) {
        *i += 1;
        Some(())
    } else {
        None
    }
}

/// A key without escapes or control characters; `i` moves past its closing quote.
fn plain_key<'a>(b: &'a [u8], i: &mut usize) -> Option<&'a [u8]> {
    expect(b, i, b'"')?;
    let start = *i;
    loop {
        match *b.get(*i)? {
            b'"' => break,
            b'\\' | 0..=0x1f => return None,
            _ => *i += 1,
        }
    }
    let key = &b[start..*i];
    *i += 1;
    std::str::from_utf8(key).ok()?;
    Some(key)
}

/// `[item, ...]` with one to `max_items` joint vectors. A plain array of seven numbers is read
/// here; any other item (an object, an exponent, a wrong length) by serde on its own, as the
/// general parser would read it; `None` when serde refuses an item.
fn joint_arrays(b: &[u8], i: &mut usize, max_items: usize) -> Option<Vec<JointsIn>> {
    expect(b, i, b'[')?;
    // About 70 bytes an item for six-decimal angles: reserve without trusting the estimate.
    let mut items = Vec::with_capacity(((b.len() - *i) / 64).min(max_items));
    loop {
        *i = skip_ws(b, *i);
        if items.len() == max_items {
            return None;
        }
        let start = *i;
        match plain_array(b, i) {
            Some(q) => items.push(JointsIn::Array(q)),
            None => {
                let mut stream = serde_json::Deserializer::from_slice(&b[start..]).into_iter::<JointsIn>();
                items.push(stream.next()?.ok()?);
                *i = start + stream.byte_offset();
            }
        }
        *i = skip_ws(b, *i);
        match b.get(*i) {
            Some(b',') => *i += 1,
            Some(b']') => {
                *i += 1;
                return Some(items);
            }
            _ => return None,
        }
    }
}

/// `[n, n, n, n, n, n, n]` of numbers [`number`] reads.
#[inline]
fn plain_array(b: &[u8], i: &mut usize) -> Option<[f64; N_JOINTS]> {
    expect(b, i, b'[')?;
    let mut q = [0.0; N_JOINTS];
    for (k, x) in q.iter_mut().enumerate() {
        *i = skip_ws(b, *i);
        *x = number(b, i)?;
        *i = skip_ws(b, *i);
        expect(b, i, if k + 1 < N_JOINTS { b',' } else { b']' })?;
    }
    Some(q)
}

/// Exact powers of ten (every one up to 1e22 is an `f64`).
const POW10: [f64; 23] = [
    1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18,
    1e19, 1e20, 1e21, 1e22,
];

/// A JSON number `-?(0|[1-9][0-9]*)(\.[0-9]+)?` with at most 19 digits (not counting a lone
/// integer `0`), read with serde_json's own arithmetic: the digits as a `u64`, converted to `f64`,
/// divided by the exact power of ten of the fraction (an integer is converted alone; `-0` is
/// `-0.0`). `None` for anything else, including numbers with an exponent.
#[inline]
fn number(b: &[u8], i: &mut usize) -> Option<f64> {
    let negative = b.get(*i) == Some(&b'-');
    if negative {
        *i += 1;
    }
    let mut digits: u64 = 0;
    let mut count = 0usize;
    match *b.get(*i)? {
        b'0' => *i += 1,
        b'1'..=b'9' => count = digit_run(b, i, &mut digits, 0)?,
        _ => return None,
    }
    let mut fraction = 0usize;
    if b.get(*i) == Some(&b'.') {
        *i += 1;
        fraction = digit_run(b, i, &mut digits, count)? - count;
        if fraction == 0 {
            return None;
        }
    }
    if matches!(b.get(*i), Some(b'e' | b'E' | b'0'..=b'9')) {
        return None;
    }
    let magnitude = digits as f64 / POW10[fraction];
    Some(if negative { -magnitude } else { magnitude })
}

/// Appends the run of ASCII digits at `b[*i..]` to `digits` and moves past it; returns the
/// number of digits read so far (`count` before), or `None` past 19 digits.
#[inline]
fn digit_run(b: &[u8], i: &mut usize, digits: &mut u64, mut count: usize) -> Option<usize> {
    loop {
        let (n, value) = match b.get(*i..*i + 8) {
            Some(chunk) => eight_digits(u64::from_le_bytes(chunk.try_into().ok()?)),
            None => {
                // The last few bytes of the body, one at a time.
                let mut n = 0;
                let mut value = 0;
                while let Some(&c @ b'0'..=b'9') = b.get(*i + n) {
                    value = value * 10 + u64::from(c - b'0');
                    n += 1;
                }
                (n, value)
            }
        };
        if count + n > 19 {
            return None;
        }
        *digits = *digits * POW10_U64[n] + value;
        count += n;
        *i += n;
        if n < 8 {
            return Some(count);
        }
    }
}

/// The digits that begin eight bytes read little-endian (the first byte lowest): how many there
/// are (0 to 8) and their value, with SWAR arithmetic in one register.
#[inline(always)]
fn eight_digits(v: u64) -> (usize, u64) {
    const LO: u64 = 0x0f0f_0f0f_0f0f_0f0f;
    const HI: u64 = 0xf0f0_f0f0_f0f0_f0f0;
    // A byte is a digit when its high nibble is 3 and its low nibble is at most 9 (adding 6 to
    // the low nibble does not carry into the high one).
    let bad = ((v & HI) ^ 0x3030_3030_3030_3030) | (((v & LO) + 0x0606_0606_0606_0606) & HI);
    // The top bit of every byte that is not zero in `bad`.
    let flags = (((bad & 0x7f7f_7f7f_7f7f_7f7f) + 0x7f7f_7f7f_7f7f_7f7f) | bad) & 0x8080_8080_8080_8080;
    let n = (flags.trailing_zeros() / 8) as usize;
    if n == 0 {
        return (0, 0);
    }
    // The n digits as the last ones of an eight-digit number (zeros in front), then its value
    // by pairs, fours and eights (the method of fast_float's `parse_eight_digits`).
    let d = (v << (8 * (8 - n))) & LO;
    let d = d.wrapping_mul(10 * 256 + 1) >> 8;
    let d = (d & 0x00ff_00ff_00ff_00ff).wrapping_mul(100 * 65_536 + 1) >> 16;
    (n, (d & 0x0000_ffff_0000_ffff).wrapping_mul((10_000 << 32) + 1) >> 32)
}

const POW10_U64: [u64; 9] = [1, 10, 100, 1_000, 10_000, 100_000, 1_000_000, 10_000_000, 100_000_000];

#[cfg(test)]
mod tests {
    use super::*;

    fn serde_number(text: &str) -> f64 {
        serde_json::from_str::<f64>(text).unwrap()
    }

    fn read(text: &str) -> Option<f64> {
        let b = text.as_bytes();
        let mut i = 0;
        let x = number(b, &mut i)?;
        (i == b.len()).then_some(x)
    }

    #[test]
    fn numbers_are_serde_json_bit_for_bit() {
        let mut state = 0x9e3779b97f4a7c15u64;
        let mut next = move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        let mut read_count = 0;
        for n in 0..200_000 {
            let r = next();
            let int = match n % 4 {
                0 => 0,
                1 => r % 10,
                2 => r % 1000,
                _ => r % 10_000_000_000,
            };
            let frac_digits = (next() % 21) as usize;
            let frac = next() % 10u64.pow(frac_digits.min(19) as u32).max(1);
            let sign = if next() % 2 == 0 { "-" } else { "" };
            let text = if frac_digits == 0 {
                format!("{sign}{int}")
            } else {
                format!("{sign}{int}.{frac:0w$}", w = frac_digits)
            };
            let expected = serde_number(&text);
            // Also followed by more of a body, so that every digit is read eight at a time.
            let padded = format!("{text}, 0.5]]}}");
            let mut i = 0;
            let again = number(padded.as_bytes(), &mut i);
            assert_eq!(again.map(f64::to_bits), read(&text).map(f64::to_bits), "{text}");
            assert!(again.is_none() || i == text.len(), "{text}");
            match read(&text) {
                Some(x) => {
                    assert_eq!(x.to_bits(), expected.to_bits(), "{text}");
                    read_count += 1;
                }
                None => {
                    let digits = text.trim_start_matches('-').trim_start_matches("0.").replace('.', "");
                    assert!(digits.len() > 19, "{text}");
                }
            }
        }
        assert!(read_count > 150_000, "{read_count}");
        for text in [
            "0",
            "-0",
            "0.0",
            "-0.0",
            "1",
            "-1.5",
            "3.141592653589793",
            "0.1",
            "9007199254740993",
            "0.12345678901234568",
            "-0.000000000000000001",
            "1234567890.123456789",
        ] {
            assert_eq!(read(text).unwrap().to_bits(), serde_number(text).to_bits(), "{text}");
        }
    }

    #[test]
    fn eight_digits_at_a_time() {
        for (text, n, value) in [
            (&b"12345678"[..], 8, 12345678),
            (b"1234567,", 7, 1234567),
            (b"0,234567", 1, 0),
            (b"9]", 1, 9),
            (b",1234567", 0, 0),
            (b"00000001", 8, 1),
            (b"99999999", 8, 99999999),
            (b"123:5678", 3, 123),
            (b"12/45678", 2, 12),
        ] {
            let mut chunk = [b' '; 8];
            chunk[..text.len()].copy_from_slice(text);
            assert_eq!(
                eight_digits(u64::from_le_bytes(chunk)),
                (n, value),
                "{}",
                String::from_utf8_lossy(text)
            );
        }
    }

    #[test]
    fn anything_unusual_is_left_to_serde() {
        for text in [
            "",
            "-",
            "01",
            "1.",
            ".5",
            "+1",
            "1e3",
            "1E-3",
            "1.5e2",
            "12345678901234567890",
            "0.12345678901234567890",
            "0.00000000000000000001",
            "NaN",
            "Infinity",
            "-x",
            "1.2.3",
        ] {
            assert_eq!(read(text), None, "{text}");
        }
    }

    #[test]
    fn splits_a_batch_from_the_other_members() {
        let body = br#" { "arm" : "right", "configurations": [ [0, 1, -2.5, 3.25, 0.5, -0.0, 7] ,[1,1,1,1,1,1,1]],
            "tool": {"position": {"x": 0, "y": 0, "z": 0.1}, "rpy": {"roll": 0, "pitch": 0, "yaw": 1e-3}} } "#;
        let s = split_joint_batch(body, "configurations", 10).unwrap();
        assert_eq!(
            std::str::from_utf8(&s.rest).unwrap(),
            r#"{"arm":"right","tool":{"position": {"x": 0, "y": 0, "z": 0.1}, "rpy": {"roll": 0, "pitch": 0, "yaw": 1e-3}}}"#
        );
        assert_eq!(
            s.items,
            vec![JointsIn::Array([0.0, 1.0, -2.5, 3.25, 0.5, -0.0, 7.0]), JointsIn::Array([1.0; 7])]
        );
        let s = split_joint_batch(br#"{"configurations":[[1,2,3,4,5,6,7]]}"#, "configurations", 1).unwrap();
        assert_eq!(s.rest, b"{}");
        // Items of other shapes are read by serde, as the general parser reads them.
        let body =
            br#"{"configurations": [[1,2,3,4,5,6,1e-5], {"s0": 1, "w2": 2} , [1,2], [1,2,3,4,5,6,7]]}"#;
        let s = split_joint_batch(body, "configurations", 4).unwrap();
        let general: Vec<JointsIn> = serde_json::from_str::<serde_json::Value>(
            std::str::from_utf8(body).unwrap(),
        )
        .unwrap()["configurations"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| serde_json::from_value(v.clone()).unwrap())
            .collect();
        assert_eq!(s.items, general);
        assert_eq!(s.items[0], JointsIn::Array([1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 1e-5]));
    }

    #[test]
    fn gives_up_on_bodies_of_another_shape() {
        let q = "[1,2,3,4,5,6,7]";
        for body in [
            format!(r#"{{"joints": {q}}}"#),
            r#"{"configurations": []}"#.to_string(),
            format!(r#"{{"configurations": [{q},{q},{q}]}}"#),
            format!(r#"{{"configurations": [{q}], "configurations": [{q}]}}"#),
            format!(r#"{{"configurations": [{q}, {{"s0": 1, "s0": 2}}]}}"#),
            format!(r#"{{"configurations": [{q}, [1,2,3,4,5,6,1e400]]}}"#),
            format!(r#"{{"configurations": [{q}, [1,2,3,4,5,6,NaN]]}}"#),
            format!(r#"{{"configurations": [{q}, [1,2,3,4,5,6,7}}]}}"#),
            format!(r#"{{"configurations": [{q},]}}"#),
            format!(r#"{{"configurations": [{q}]}} x"#),
            format!(r#"{{"configurations": [{q}], }}"#),
            format!(r#"{{"configurations": [{q}], "arm": }}"#),
            format!(r#"{{"configurations": [{q}], "arm": "left}}"#),
            format!(r#"{{"config\u0075rations": [{q}]}}"#),
            format!(r#"[{{"configurations": [{q}]}}]"#),
        ] {
            assert!(split_joint_batch(body.as_bytes(), "configurations", 2).is_none(), "{body}");
        }
    }
}
