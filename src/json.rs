//! The file formats' JSON shapes, held as the formats write them: an object where a format says an object (serde's
//! derived structs would also take an array of the fields in order, so `"root": [0, 10, 0]` would load), and
//! exactly three numbers where it says a triple (an array of four read as three is "trailing characters", which
//! names nothing). Each is a `deserialize_with` helper; the parser's errors keep their line and column.

use std::collections::BTreeMap;
use std::fmt;
use std::marker::PhantomData;

use serde::de::{DeserializeSeed, Error, MapAccess, SeqAccess, Visitor};
use serde::{forward_to_deserialize_any, Deserialize, Deserializer};

/// A `T` (a derived struct) read from an object only.
pub fn object<'de, D: Deserializer<'de>, T: Deserialize<'de>>(d: D) -> Result<T, D::Error> {
    T::deserialize(ObjectOnly(d))
}

/// A list of `T`s, each read from an object only.
pub fn objects<'de, D: Deserializer<'de>, T: Deserialize<'de>>(d: D) -> Result<Vec<T>, D::Error> {
    struct List<T>(PhantomData<T>);
    impl<'de, T: Deserialize<'de>> Visitor<'de> for List<T> {
        type Value = Vec<T>;
        fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
            f.write_str("a list of objects")
        }
        fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Vec<T>, A::Error> {
            let mut out = Vec::new();
            while let Some(x) = seq.next_element_seed(ObjectSeed(PhantomData))? {
                out.push(x);
            }
            Ok(out)
        }
    }
    d.deserialize_seq(List(PhantomData))
}

/// Exactly three numbers.
pub fn three<'de, D: Deserializer<'de>>(d: D) -> Result<[f64; 3], D::Error> {
    let v = Vec::<f64>::deserialize(d)?;
    triple(&v).map_err(D::Error::custom)
}

/// Names mapped to exactly three numbers each.
pub fn three_by_name<'de, D: Deserializer<'de>>(d: D) -> Result<BTreeMap<String, [f64; 3]>, D::Error> {
    let raw = BTreeMap::<String, Vec<f64>>::deserialize(d)?;
    raw.into_iter()
        .map(|(name, v)| match triple(&v) {
            Ok(t) => Ok((name, t)),
            Err(e) => Err(D::Error::custom(format!("'{}': {e}", crate::text::printable(&name)))),
        })
        .collect()
}

fn triple(v: &[f64]) -> Result<[f64; 3], String> {
    let plural = if v.len() == 1 { "" } else { "s" };
    <[f64; 3]>::try_from(v).map_err(|_| format!("{} number{plural} where three are expected", v.len()))
}

struct ObjectSeed<T>(PhantomData<T>);

impl<'de, T: Deserialize<'de>> DeserializeSeed<'de> for ObjectSeed<T> {
    type Value = T;
    fn deserialize<D: Deserializer<'de>>(self, d: D) -> Result<T, D::Error> {
        object(d)
    }
}

/// A deserializer that reads a struct from a map alone.
struct ObjectOnly<D>(D);

impl<'de, D: Deserializer<'de>> Deserializer<'de> for ObjectOnly<D> {
    type Error = D::Error;

    fn deserialize_any<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, D::Error> {
        self.0.deserialize_any(visitor)
    }

    fn deserialize_struct<V: Visitor<'de>>(
        self,
        _name: &'static str,
        fields: &'static [&'static str],
        visitor: V,
    ) -> Result<V::Value, D::Error> {
        self.0.deserialize_map(Fields { visitor, fields })
    }

    forward_to_deserialize_any! {
        bool i8 i16 i32 i64 i128 u8 u16 u32 u64 u128 f32 f64 char str string bytes byte_buf option unit unit_struct
        newtype_struct seq tuple tuple_struct map enum identifier ignored_any
    }
}

/// A struct's visitor that says which object it expects.
struct Fields<V> {
    visitor: V,
    fields: &'static [&'static str],
}

impl<'de, V: Visitor<'de>> Visitor<'de> for Fields<V> {
    type Value = V::Value;
    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        write!(f, "an object {{{}}}", self.fields.join(", "))
    }
    fn visit_map<A: MapAccess<'de>>(self, map: A) -> Result<V::Value, A::Error> {
        self.visitor.visit_map(map)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Debug, Deserialize, PartialEq)]
    #[serde(deny_unknown_fields)]
    struct Point {
        x: f64,
        y: f64,
    }

    #[derive(Debug, Deserialize, PartialEq)]
    struct Shape {
        #[serde(deserialize_with = "object")]
        at: Point,
        #[serde(deserialize_with = "objects")]
        corners: Vec<Point>,
        #[serde(deserialize_with = "three")]
        colour: [f64; 3],
        #[serde(deserialize_with = "three_by_name")]
        named: BTreeMap<String, [f64; 3]>,
    }

    fn parse(text: &str) -> Result<Shape, String> {
        serde_json::from_str(text).map_err(|e| e.to_string())
    }

    #[test]
    fn objects_and_triples_load_as_written() {
        let s = parse(r#"{"at": {"x": 1, "y": 2}, "corners": [{"y": 4, "x": 3}], "colour": [1, 2, 3], "named": {"a": [4, 5, 6]}}"#)
            .unwrap();
        assert_eq!(s.at, Point { x: 1.0, y: 2.0 });
        assert_eq!(s.corners, vec![Point { x: 3.0, y: 4.0 }]);
        assert_eq!(s.named["a"], [4.0, 5.0, 6.0]);
    }

    #[test]
    fn arrays_for_objects_and_wrong_lengths_are_refused_by_name() {
        let e = parse(r#"{"at": [1, 2], "corners": [], "colour": [1, 2, 3], "named": {}}"#).unwrap_err();
        assert!(e.contains("expected an object {x, y}") && e.contains("line 1"), "{e}");
        let e =
            parse(r#"{"at": {"x": 1, "y": 2}, "corners": [[3, 4]], "colour": [1, 2, 3], "named": {}}"#).unwrap_err();
        assert!(e.contains("expected an object {x, y}"), "{e}");
        let e = parse(r#"{"at": {"x": 1, "y": 2}, "corners": [], "colour": [1, 2, 3, 4], "named": {}}"#).unwrap_err();
        assert!(e.contains("4 numbers where three are expected"), "{e}");
        let e =
            parse(r#"{"at": {"x": 1, "y": 2}, "corners": [], "colour": [1, 2, 3], "named": {"b": [1]}}"#).unwrap_err();
        assert!(e.contains("'b': 1 number where three are expected"), "{e}");
    }
}
