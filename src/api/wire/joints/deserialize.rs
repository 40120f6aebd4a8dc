//! How a [`JointInput`] is read from a request: a plain array of seven numbers without a JSON
//! value per element (no allocation), both arms' plain arrays as numbers too, anything else as
//! JSON read strictly ([`strict`](super::strict)).

use std::fmt;

use serde::de::{self, Deserialize, Deserializer, MapAccess, SeqAccess, Visitor};
use serde_json::{Map, Value};

use super::strict::{Key, Walked, strict_rest};
use super::{ArmArrays, JointInput, arms_map, number};
use crate::model::N_JOINTS;

impl<'de> Deserialize<'de> for JointInput {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(JointsVisitor)
    }
}

struct JointsVisitor;

impl<'de> Visitor<'de> for JointsVisitor {
    type Value = JointInput;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a joint vector")
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<JointInput, A::Error> {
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
            None if n == N_JOINTS => JointInput::Array(plain),
            None => JointInput::Json(Value::Array(plain[..n].iter().map(|x| number(*x)).collect())),
            Some(o) => JointInput::Json(Value::Array(o)),
        })
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<JointInput, A::Error> {
        // Both arms' plain arrays, `{"left": [...], "right": [...]}`, are kept as numbers; at the
        // first entry of any other kind the object so far becomes JSON and the strict walk goes on.
        let (mut left, mut right) = (None, None);
        while let Some(Key(key)) = map.next_key::<Key<'de>>()? {
            let is_left = match &*key {
                "left" if left.is_none() && right.is_none() => true,
                "right" if right.is_none() => false,
                _ => return strict_rest(map, arms_map(&left, &right), Some(key)).map(JointInput::Json),
            };
            match map.next_value::<JointInput>()? {
                JointInput::Array(q) if is_left => left = Some(q),
                JointInput::Array(q) => right = Some(q),
                other => {
                    let mut seen = arms_map(&left, &right);
                    seen.insert(key.into_owned(), other.to_value().into_owned());
                    return strict_rest(map, seen, None).map(JointInput::Json);
                }
            }
        }
        Ok(match (left, right) {
            (None, None) => JointInput::Json(Value::Object(Map::new())),
            (left, right) => JointInput::Arms(Box::new(ArmArrays { left, right })),
        })
    }

    fn visit_bool<E: de::Error>(self, v: bool) -> Result<JointInput, E> {
        Ok(JointInput::Json(Value::Bool(v)))
    }

    fn visit_i64<E: de::Error>(self, v: i64) -> Result<JointInput, E> {
        Ok(JointInput::Json(Value::from(v)))
    }

    fn visit_u64<E: de::Error>(self, v: u64) -> Result<JointInput, E> {
        Ok(JointInput::Json(Value::from(v)))
    }

    fn visit_f64<E: de::Error>(self, v: f64) -> Result<JointInput, E> {
        Ok(JointInput::Json(number(v)))
    }

    fn visit_str<E: de::Error>(self, v: &str) -> Result<JointInput, E> {
        Ok(JointInput::Json(Value::String(v.to_string())))
    }

    fn visit_unit<E: de::Error>(self) -> Result<JointInput, E> {
        Ok(JointInput::Json(Value::Null))
    }

    fn visit_none<E: de::Error>(self) -> Result<JointInput, E> {
        Ok(JointInput::Json(Value::Null))
    }

    fn visit_some<D: Deserializer<'de>>(self, d: D) -> Result<JointInput, D::Error> {
        d.deserialize_any(self)
    }
}

/// An element of a joint array: a number (read without allocating), or anything else.
enum Element {
    Number(f64),
    Other(Value),
}

impl<'de> Deserialize<'de> for Element {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        // The strict walk builds a number without allocating; anything else stays as it came.
        let Walked(v) = Walked::<true>::deserialize(d)?;
        Ok(match v.unwrap_or(Value::Null) {
            Value::Number(n) => Element::Number(n.as_f64().unwrap_or(f64::NAN)),
            other => Element::Other(other),
        })
    }
}
