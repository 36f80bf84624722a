//! Serde helper for f64 fields that may be NaN ("not defined", e.g. the core packing fraction of a
//! bed too small to have a core): JSON has no NaN, so NaN is written as `null` and `null` is read
//! back as NaN. Use with `#[serde(with = "crate::nan_null")]`.

use serde::{Deserialize, Deserializer, Serializer};

/// Writes NaN as `null`, any other value as a number.
pub fn serialize<S: Serializer>(v: &f64, s: S) -> Result<S::Ok, S::Error> {
    if v.is_nan() { s.serialize_none() } else { s.serialize_some(v) }
}

/// Reads `null` as NaN.
pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
    Ok(Option::<f64>::deserialize(d)?.unwrap_or(f64::NAN))
}

#[cfg(test)]
mod tests {
    #[derive(serde::Serialize, serde::Deserialize)]
    struct T {
        #[serde(with = "super")]
        x: f64,
    }

    #[test]
    fn nan_round_trips_through_json_as_null() {
        let s = serde_json::to_string(&T { x: f64::NAN }).unwrap();
        assert_eq!(s, r#"{"x":null}"#);
        assert!(serde_json::from_str::<T>(&s).unwrap().x.is_nan());
        let s = serde_json::to_string(&T { x: 0.25 }).unwrap();
        assert_eq!(serde_json::from_str::<T>(&s).unwrap().x, 0.25);
    }
}
