//! The one duplicate-key walker: a JSON document read strictly (a key given twice in an object
//! is an error), building the JSON of a [`JointInput`](super::JointInput) that is not a plain
//! array, or building nothing ([`NoDuplicateKeys`], the check of a whole request body).

use std::borrow::Cow;
use std::fmt;

use serde::de::{self, Deserialize, Deserializer, MapAccess, SeqAccess, Visitor};
use serde_json::{Map, Value};

use super::number;

/// Walks a JSON document and fails on the first object that repeats a key, building nothing
/// (`serde::de::IgnoredAny` with a duplicate check); a batch of plain arrays costs no allocation.
pub struct NoDuplicateKeys;

impl<'de> Deserialize<'de> for NoDuplicateKeys {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(Strict::<false>).map(|_| NoDuplicateKeys)
    }
}

/// The one duplicate-key walker: with `BUILD` it also builds the `Value` (a [`JointInput`]'s JSON),
/// without it only checks ([`NoDuplicateKeys`]).
struct Strict<const BUILD: bool>;

/// The rest of a joint object read strictly into JSON: `out` holds the entries read so far,
/// `pending` a key read whose value comes next.
pub(super) fn strict_rest<'de, A: MapAccess<'de>>(
    mut map: A,
    out: Map<String, Value>,
    pending: Option<Cow<'de, str>>,
) -> Result<Value, A::Error> {
    let keys = out.keys().map(|k| Cow::Owned(k.clone())).collect();
    strict_entries::<A, true>(&mut map, keys, out, pending).map(Value::Object)
}

/// The strict walk of an object's entries from where it stands: `few` holds the keys read so
/// far and `out` their values (when building), `pending` a key read whose value comes next. A
/// key given twice is an error.
fn strict_entries<'de, A: MapAccess<'de>, const BUILD: bool>(
    map: &mut A,
    mut few: Vec<Cow<'de, str>>,
    mut out: Map<String, Value>,
    mut pending: Option<Cow<'de, str>>,
) -> Result<Map<String, Value>, A::Error> {
    // A short list for the usual small objects, a set for large ones (no quadratic cost).
    let mut many: std::collections::HashSet<Cow<'de, str>> = std::collections::HashSet::new();
    loop {
        let k = match pending.take() {
            Some(k) => k,
            None => match map.next_key::<Key<'de>>()? {
                Some(Key(k)) => k,
                None => return Ok(out),
            },
        };
        let repeated = if many.is_empty() && few.len() < 16 {
            let r = few.contains(&k);
            few.push(k.clone());
            r
        } else {
            many.extend(few.drain(..));
            !many.insert(k.clone())
        };
        if repeated {
            return Err(de::Error::custom(format_args!("the key \"{k}\" is given twice")));
        }
        let Walked(v) = map.next_value::<Walked<BUILD>>()?;
        if let Some(v) = v {
            out.insert(k.into_owned(), v);
        }
    }
}

/// A value of the walk: the built value, or nothing when not building.
pub(super) struct Walked<const BUILD: bool>(pub(super) Option<Value>);

impl<'de, const BUILD: bool> Deserialize<'de> for Walked<BUILD> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(Strict::<BUILD>).map(Walked)
    }
}

/// An object key, borrowed from the body when it has no escapes.
pub(super) struct Key<'de>(pub(super) Cow<'de, str>);

impl<'de> Deserialize<'de> for Key<'de> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = Key<'de>;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a key")
            }
            fn visit_borrowed_str<E: de::Error>(self, v: &'de str) -> Result<Key<'de>, E> {
                Ok(Key(Cow::Borrowed(v)))
            }
            fn visit_str<E: de::Error>(self, v: &str) -> Result<Key<'de>, E> {
                Ok(Key(Cow::Owned(v.to_string())))
            }
            fn visit_string<E: de::Error>(self, v: String) -> Result<Key<'de>, E> {
                Ok(Key(Cow::Owned(v)))
            }
        }
        d.deserialize_str(V)
    }
}

impl<'de, const BUILD: bool> Visitor<'de> for Strict<BUILD> {
    type Value = Option<Value>;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("any JSON value")
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Option<Value>, A::Error> {
        let mut out = Vec::with_capacity(if BUILD { seq.size_hint().unwrap_or(0).min(64) } else { 0 });
        while let Some(Walked(v)) = seq.next_element::<Walked<BUILD>>()? {
            out.extend(v);
        }
        Ok(BUILD.then_some(Value::Array(out)))
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Option<Value>, A::Error> {
        let out = strict_entries::<A, BUILD>(&mut map, Vec::new(), Map::new(), None)?;
        Ok(BUILD.then_some(Value::Object(out)))
    }

    fn visit_bool<E: de::Error>(self, v: bool) -> Result<Option<Value>, E> {
        Ok(BUILD.then_some(Value::Bool(v)))
    }

    fn visit_i64<E: de::Error>(self, v: i64) -> Result<Option<Value>, E> {
        Ok(BUILD.then(|| Value::from(v)))
    }

    fn visit_u64<E: de::Error>(self, v: u64) -> Result<Option<Value>, E> {
        Ok(BUILD.then(|| Value::from(v)))
    }

    fn visit_f64<E: de::Error>(self, v: f64) -> Result<Option<Value>, E> {
        Ok(BUILD.then(|| number(v)))
    }

    fn visit_str<E: de::Error>(self, v: &str) -> Result<Option<Value>, E> {
        Ok(BUILD.then(|| Value::String(v.to_string())))
    }

    fn visit_string<E: de::Error>(self, v: String) -> Result<Option<Value>, E> {
        Ok(BUILD.then_some(Value::String(v)))
    }

    fn visit_unit<E: de::Error>(self) -> Result<Option<Value>, E> {
        Ok(BUILD.then_some(Value::Null))
    }

    fn visit_none<E: de::Error>(self) -> Result<Option<Value>, E> {
        Ok(BUILD.then_some(Value::Null))
    }

    fn visit_some<D: Deserializer<'de>>(self, d: D) -> Result<Option<Value>, D::Error> {
        d.deserialize_any(self)
    }
}
