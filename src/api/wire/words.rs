//! serde's error messages as a request's problem says them: in JSON's words, without serde_json's
//! position (a pointer says where).

/// A serde error as a request's problem says it: without serde_json's " at line L column C" (a
/// pointer says where more usefully), and in JSON's words ([`json_words`]).
pub fn serde_detail(e: &serde_json::Error) -> String {
    strip_position_str(&e.to_string())
}

/// [`serde_detail`] of a message already written out.
pub fn strip_position_str(s: &str) -> String {
    json_words(match s.rfind(" at line ") {
        Some(i) => &s[..i],
        None => s,
    })
}

/// serde's words for the types it expected or found, said as JSON names them: `f64` is a
/// number, `u64` or `usize` a non-negative integer, `struct PoseIn` an object, a sequence an
/// array and a map an object; an enum (a name) is a string. A struct given as an array of the
/// wrong length is expected as an object.
pub fn json_words(s: &str) -> String {
    let mut out = s.to_string();
    // "invalid length 0, expected struct PoseIn with 4 elements": an array where an object goes.
    if let (Some(i), Some(j)) = (out.find("invalid length "), out.find(", expected struct "))
        && i < j
        && out[j..].contains(" element")
    {
        out = format!("{}invalid type: an array, expected an object", &out[..i]);
    }
    while let Some(i) = out.find("expected struct ") {
        let name_end = out[i + 16..]
            .find(|c: char| !(c.is_alphanumeric() || c == '_'))
            .map_or(out.len(), |k| i + 16 + k);
        let mut end = name_end;
        if out[end..].starts_with(" with ") {
            end = out[end..].find("element").map_or(end, |k| {
                let e = end + k + "element".len();
                if out[e..].starts_with('s') { e + 1 } else { e }
            });
        }
        out.replace_range(i..end, "expected an object");
    }
    for (rust, json) in [
        ("expected f64", "expected a number"),
        ("expected f32", "expected a number"),
        ("expected usize", "expected a non-negative integer"),
        ("expected u64", "expected a non-negative integer"),
        ("expected u32", "expected a non-negative integer"),
        ("expected u16", "expected a non-negative integer"),
        ("expected u8", "expected a non-negative integer"),
        ("expected i64", "expected an integer"),
        ("expected i32", "expected an integer"),
        ("expected a sequence", "expected an array"),
        ("expected a map", "expected an object"),
        ("invalid type: sequence", "invalid type: an array"),
        ("invalid type: map", "invalid type: an object"),
        // A request's enums are names (serde would also read `{"name": null}`).
        ("invalid value: map, expected map with a single key", "invalid type: an object, expected a string"),
        ("expected string or map", "expected a string"),
    ] {
        out = out.replace(rust, json);
    }
    out
}

/// A number for messages: up to six decimals, no trailing zeros; a magnitude under 1e-6 or from
/// 1e6 up in exponent form.
pub fn fmt_num(x: f64) -> String {
    let x = x + 0.0; // no "-0"
    // Very large or very small magnitudes in exponent form (1e300, not 301 digits).
    if x.is_finite() && x != 0.0 && !(1e-6..1e6).contains(&x.abs()) {
        return format!("{x:e}");
    }
    let s = format!("{x:.6}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    s.to_string()
}
