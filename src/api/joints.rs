//! A joint vector as it arrives in a request, deserialised without boxing the common case.
//!
//! Batches are mostly plain arrays of seven numbers. [`JointsIn`] keeps such an array as
//! `[f64; 7]` (no `serde_json::Value` per element, no allocation) and everything else as JSON,
//! which [`super::types::parse_joint_positions`] then validates with its usual messages and
//! pointers. Objects are read strictly: a key given twice is an error (a `Value` would silently
//! keep the last one).

use std::fmt;

use serde::de::{self, Deserialize, Deserializer, MapAccess, SeqAccess, Visitor};
use serde_json::{Map, Number, Value};

use super::error::FieldError;
use super::types::{AngleUnit, LIMIT_SLACK_RAD, parse_joint_positions};
use crate::model::{Arm, JointVector, N_JOINTS};

/// A joint vector from a request: seven numbers, or any other JSON value to be validated.
#[derive(Clone, Debug, PartialEq)]
pub enum JointsIn {
    /// A plain array of seven numbers in chain order, in the request's angle unit.
    Array([f64; N_JOINTS]),
    /// Anything else (an object keyed by joint name, a wrong length, a wrong type).
    Json(Value),
}

impl JointsIn {
    /// The value as JSON (for validation with pointers and messages).
    pub fn to_value(&self) -> Value {
        match self {
            JointsIn::Array(a) => Value::Array(a.iter().map(|x| number(*x)).collect()),
            JointsIn::Json(v) => v.clone(),
        }
    }

    /// The joint positions in radians, checked against `arm`'s limits unless `check_limits` is
    /// false; errors point below `pointer` exactly as [`parse_joint_positions`] does.
    #[inline]
    pub fn positions(
        &self,
        pointer: impl FnOnce() -> String,
        arm: &Arm,
        unit: AngleUnit,
        check_limits: bool,
    ) -> Result<JointVector, Vec<FieldError>> {
        if let JointsIn::Array(a) = self {
            let q: JointVector = std::array::from_fn(|k| unit.to_rad(a[k]));
            let finite = q.iter().all(|x| x.is_finite());
            let inside = || {
                (0..N_JOINTS).all(|k| {
                    q[k] >= arm.limits[k].lower - LIMIT_SLACK_RAD
                        && q[k] <= arm.limits[k].upper + LIMIT_SLACK_RAD
                })
            };
            if finite && (!check_limits || inside()) {
                return Ok(q);
            }
        }
        // The rare path: the general parser gives the messages and pointers.
        match self {
            JointsIn::Json(v) => parse_joint_positions(v, &pointer(), arm, unit, check_limits),
            JointsIn::Array(_) => {
                parse_joint_positions(&self.to_value(), &pointer(), arm, unit, check_limits)
            }
        }
    }
}

fn number(x: f64) -> Value {
    Number::from_f64(x).map(Value::Number).unwrap_or(Value::Null)
}

impl<'de> Deserialize<'de> for JointsIn {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(JointsVisitor)
    }
}

struct JointsVisitor;

impl<'de> Visitor<'de> for JointsVisitor {
    type Value = JointsIn;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a joint vector")
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<JointsIn, A::Error> {
        let mut plain = [0.0; N_JOINTS];
        let mut n = 0;
        let mut other: Option<Vec<Value>> = None;
        while let Some(e) = seq.next_element::<Element>()? {
            if other.is_none() {
                if let (true, Element::Number(x)) = (n < N_JOINTS, &e) {
                    plain[n] = *x;
                    n += 1;
                    continue;
                }
                other = Some(plain[..n].iter().map(|x| number(*x)).collect());
            }
            if let Some(o) = other.as_mut() {
                o.push(match e {
                    Element::Number(x) => number(x),
                    Element::Other(v) => v,
                });
            }
        }
        Ok(match other {
            None if n == N_JOINTS => JointsIn::Array(plain),
            None => JointsIn::Json(Value::Array(plain[..n].iter().map(|x| number(*x)).collect())),
            Some(o) => JointsIn::Json(Value::Array(o)),
        })
    }

    fn visit_map<A: MapAccess<'de>>(self, map: A) -> Result<JointsIn, A::Error> {
        StrictVisitor.visit_map(map).map(JointsIn::Json)
    }

    fn visit_bool<E: de::Error>(self, v: bool) -> Result<JointsIn, E> {
        Ok(JointsIn::Json(Value::Bool(v)))
    }

    fn visit_i64<E: de::Error>(self, v: i64) -> Result<JointsIn, E> {
        Ok(JointsIn::Json(Value::from(v)))
    }

    fn visit_u64<E: de::Error>(self, v: u64) -> Result<JointsIn, E> {
        Ok(JointsIn::Json(Value::from(v)))
    }

    fn visit_f64<E: de::Error>(self, v: f64) -> Result<JointsIn, E> {
        Ok(JointsIn::Json(number(v)))
    }

    fn visit_str<E: de::Error>(self, v: &str) -> Result<JointsIn, E> {
        Ok(JointsIn::Json(Value::String(v.to_string())))
    }

    fn visit_unit<E: de::Error>(self) -> Result<JointsIn, E> {
        Ok(JointsIn::Json(Value::Null))
    }

    fn visit_none<E: de::Error>(self) -> Result<JointsIn, E> {
        Ok(JointsIn::Json(Value::Null))
    }

    fn visit_some<D: Deserializer<'de>>(self, d: D) -> Result<JointsIn, D::Error> {
        d.deserialize_any(self)
    }
}

/// An element of a joint array: a number, read without building a `Value`, or anything else.
enum Element {
    Number(f64),
    Other(Value),
}

impl<'de> Deserialize<'de> for Element {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(ElementVisitor)
    }
}

struct ElementVisitor;

impl<'de> Visitor<'de> for ElementVisitor {
    type Value = Element;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a joint value")
    }

    fn visit_f64<E: de::Error>(self, v: f64) -> Result<Element, E> {
        Ok(Element::Number(v))
    }

    fn visit_i64<E: de::Error>(self, v: i64) -> Result<Element, E> {
        Ok(Element::Number(v as f64))
    }

    fn visit_u64<E: de::Error>(self, v: u64) -> Result<Element, E> {
        Ok(Element::Number(v as f64))
    }

    fn visit_seq<A: SeqAccess<'de>>(self, seq: A) -> Result<Element, A::Error> {
        StrictVisitor.visit_seq(seq).map(Element::Other)
    }

    fn visit_map<A: MapAccess<'de>>(self, map: A) -> Result<Element, A::Error> {
        StrictVisitor.visit_map(map).map(Element::Other)
    }

    fn visit_bool<E: de::Error>(self, v: bool) -> Result<Element, E> {
        Ok(Element::Other(Value::Bool(v)))
    }

    fn visit_str<E: de::Error>(self, v: &str) -> Result<Element, E> {
        Ok(Element::Other(Value::String(v.to_string())))
    }

    fn visit_unit<E: de::Error>(self) -> Result<Element, E> {
        Ok(Element::Other(Value::Null))
    }

    fn visit_none<E: de::Error>(self) -> Result<Element, E> {
        Ok(Element::Other(Value::Null))
    }

    fn visit_some<D: Deserializer<'de>>(self, d: D) -> Result<Element, D::Error> {
        d.deserialize_any(self)
    }
}

/// A JSON value whose objects may not repeat a key.
#[derive(Clone, Debug, PartialEq)]
pub struct StrictValue(pub Value);

impl<'de> Deserialize<'de> for StrictValue {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(StrictVisitor).map(StrictValue)
    }
}

/// `#[serde(deserialize_with = "strict_value")]` for an `Option<Value>` field.
pub fn strict_value<'de, D: Deserializer<'de>>(d: D) -> Result<Option<Value>, D::Error> {
    Option::<StrictValue>::deserialize(d).map(|v| v.map(|v| v.0))
}

struct StrictVisitor;

impl<'de> Visitor<'de> for StrictVisitor {
    type Value = Value;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("any JSON value")
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Value, A::Error> {
        let mut out = Vec::with_capacity(seq.size_hint().unwrap_or(0).min(64));
        while let Some(v) = seq.next_element::<StrictValue>()? {
            out.push(v.0);
        }
        Ok(Value::Array(out))
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Value, A::Error> {
        let mut out = Map::new();
        while let Some(key) = map.next_key::<String>()? {
            if out.contains_key(&key) {
                return Err(de::Error::custom(format_args!("the key \"{key}\" is given twice")));
            }
            let v = map.next_value::<StrictValue>()?;
            out.insert(key, v.0);
        }
        Ok(Value::Object(out))
    }

    fn visit_bool<E: de::Error>(self, v: bool) -> Result<Value, E> {
        Ok(Value::Bool(v))
    }

    fn visit_i64<E: de::Error>(self, v: i64) -> Result<Value, E> {
        Ok(Value::from(v))
    }

    fn visit_u64<E: de::Error>(self, v: u64) -> Result<Value, E> {
        Ok(Value::from(v))
    }

    fn visit_f64<E: de::Error>(self, v: f64) -> Result<Value, E> {
        Ok(number(v))
    }

    fn visit_str<E: de::Error>(self, v: &str) -> Result<Value, E> {
        Ok(Value::String(v.to_string()))
    }

    fn visit_string<E: de::Error>(self, v: String) -> Result<Value, E> {
        Ok(Value::String(v))
    }

    fn visit_unit<E: de::Error>(self) -> Result<Value, E> {
        Ok(Value::Null)
    }

    fn visit_none<E: de::Error>(self) -> Result<Value, E> {
        Ok(Value::Null)
    }

    fn visit_some<D: Deserializer<'de>>(self, d: D) -> Result<Value, D::Error> {
        d.deserialize_any(self)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(s: &str) -> Result<JointsIn, serde_json::Error> {
        serde_json::from_str(s)
    }

    #[test]
    fn plain_arrays_stay_unboxed_and_the_rest_is_json() {
        assert_eq!(
            parse("[0, 1, 2, 3, 4, 5, 6.5]").unwrap(),
            JointsIn::Array([0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.5])
        );
        assert_eq!(parse("[0, 1]").unwrap(), JointsIn::Json(serde_json::json!([0.0, 1.0])));
        assert_eq!(
            parse("[0, 1, 2, 3, 4, 5, 6, 7]").unwrap(),
            JointsIn::Json(serde_json::json!([0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0]))
        );
        assert_eq!(parse("[0, \"x\"]").unwrap(), JointsIn::Json(serde_json::json!([0.0, "x"])));
        assert_eq!(parse("null").unwrap(), JointsIn::Json(Value::Null));
        assert_eq!(parse("{\"s0\": 1}").unwrap(), JointsIn::Json(serde_json::json!({"s0": 1})));
    }

    #[test]
    fn a_repeated_key_is_an_error() {
        let e = parse("{\"s0\": 1, \"s0\": 2}").unwrap_err();
        assert!(e.to_string().contains("given twice"), "{e}");
        assert!(parse("[{\"a\": 1, \"a\": 1}]").is_err());
    }
}
