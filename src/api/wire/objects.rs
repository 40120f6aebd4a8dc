//! A request's objects are read from JSON objects only.
//!
//! serde's derive reads a struct from an array of its fields in order as well as from an object:
//! `"tolerance": [1e-3, 1e-2]` would be taken as position and orientation, `"target": [[x, y, z],
//! {…}, null, null]` as a pose. The schema says an object, and the order of a struct's fields is
//! no part of the contract. Each request struct derives with `#[serde(remote = "Self")]`, which
//! makes the derived code an inherent `deserialize` (and `serialize`), and `objects_only!` gives
//! it the trait impls: the derived code over [`ObjectOnly`], which refuses everything but an
//! object as the derived code would refuse a string ("invalid type: an array, expected an
//! object"). Inside an untagged enum the refusal passes to the next variant, as any type error
//! does.

use std::fmt;

use serde::de::{Deserializer, MapAccess, Visitor};

/// A deserializer whose structs are read from maps only; everything else is `D`'s own.
pub struct ObjectOnly<D>(pub D);

/// A struct's visitor that takes a map only (the derived one also takes a sequence).
struct MapOnly<V>(V);

impl<'de, V: Visitor<'de>> Visitor<'de> for MapOnly<V> {
    type Value = V::Value;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("an object")
    }

    fn visit_map<A: MapAccess<'de>>(self, map: A) -> Result<V::Value, A::Error> {
        self.0.visit_map(map)
    }
}

impl<'de, D: Deserializer<'de>> Deserializer<'de> for ObjectOnly<D> {
    type Error = D::Error;

    fn deserialize_any<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, D::Error> {
        self.0.deserialize_any(visitor)
    }

    fn deserialize_struct<V: Visitor<'de>>(
        self,
        name: &'static str,
        fields: &'static [&'static str],
        visitor: V,
    ) -> Result<V::Value, D::Error> {
        self.0.deserialize_struct(name, fields, MapOnly(visitor))
    }

    fn is_human_readable(&self) -> bool {
        self.0.is_human_readable()
    }

    serde::forward_to_deserialize_any! {
        bool i8 i16 i32 i64 i128 u8 u16 u32 u64 u128 f32 f64 char str string bytes byte_buf option
        unit unit_struct newtype_struct seq tuple tuple_struct map enum identifier ignored_any
    }
}

/// `Deserialize` (and, after `serialize:`, `Serialize`) for structs derived with
/// `#[serde(remote = "Self")]`: the derived code, reading objects only ([`ObjectOnly`]).
macro_rules! objects_only {
    ($($t:ty),* $(,)? $(; serialize: $($s:ty),* $(,)?)?) => {
        $(impl<'de> serde::Deserialize<'de> for $t {
            fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
                <$t>::deserialize($crate::api::wire::objects::ObjectOnly(deserializer))
            }
        })*
        $($(impl<'de> serde::Deserialize<'de> for $s {
            fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
                <$s>::deserialize($crate::api::wire::objects::ObjectOnly(deserializer))
            }
        }
        impl serde::Serialize for $s {
            fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
                <$s>::serialize(self, serializer)
            }
        })*)?
    };
}
pub(crate) use objects_only;

#[cfg(test)]
mod tests {
    use serde::{Deserialize, Serialize};

    #[derive(Debug, PartialEq, Deserialize)]
    #[serde(remote = "Self", deny_unknown_fields)]
    struct Tolerance {
        position: Option<f64>,
        orientation: Option<f64>,
    }

    #[derive(Debug, PartialEq, Serialize, Deserialize)]
    #[serde(remote = "Self")]
    struct Point {
        x: f64,
    }

    #[derive(Debug, PartialEq, Deserialize)]
    #[serde(untagged)]
    enum PointOrPair {
        Point(Point),
        Pair([f64; 2]),
    }

    objects_only!(Tolerance; serialize: Point);

    #[test]
    fn structs_come_from_objects_only() {
        let t: Tolerance = serde_json::from_str(r#"{"position": 0.001}"#).unwrap();
        assert_eq!(t, Tolerance { position: Some(0.001), orientation: None });
        let e = serde_json::from_str::<Tolerance>("[0.001, 0.01]").unwrap_err().to_string();
        assert!(e.starts_with("invalid type: sequence, expected an object"), "{e}");
        let e = serde_json::from_str::<Tolerance>(r#"{"pos": 1}"#).unwrap_err().to_string();
        assert!(e.starts_with("unknown field `pos`"), "{e}");
        let e = serde_json::from_value::<Point>(serde_json::json!([1.0])).unwrap_err().to_string();
        assert!(e.starts_with("invalid type: sequence, expected an object"), "{e}");
        // Serialize is the derived one; an untagged enum passes the array on to its next variant.
        assert_eq!(serde_json::to_string(&Point { x: 1.0 }).unwrap(), r#"{"x":1.0}"#);
        let p: PointOrPair = serde_json::from_str("[1.0, 2.0]").unwrap();
        assert_eq!(p, PointOrPair::Pair([1.0, 2.0]));
        let p: PointOrPair = serde_json::from_str(r#"{"x": 3.0}"#).unwrap();
        assert_eq!(p, PointOrPair::Point(Point { x: 3.0 }));
    }
}
