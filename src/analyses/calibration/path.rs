//! Scenario parameters addressed by the field path the validator prints in its errors
//! ([`crate::model::validate`]): `components[3].seat.seat_stiffness_n_m`,
//! `components[0].modal.modes[1].freq_hz`, `components[0].modal.modes[1].shape.hub[2]`,
//! `connections[4].stiffness[2]`.
//!
//! A path is a `.`-separated list of object keys, each optionally followed by `[i]` indices. The
//! validator names a component's kind after its index (`components[3].seat`); in the file the
//! kind is a `"kind"` tag beside the fields, so that segment is checked against the tag and
//! skipped. Mode shapes are maps from node name to a 6-vector, so `shape.<node>[k]` addresses an
//! entry. One resolver over the scenario's JSON value serves reading and writing.

use serde_json::Value;

use super::CalibrationError;

/// One step of a path.
#[derive(Clone, Debug, PartialEq)]
enum Segment {
    Key(String),
    Index(usize),
}

/// Splits `a.b[2][0].c` into segments, or says what is malformed.
fn segments(path: &str) -> Result<Vec<Segment>, String> {
    if path.is_empty() {
        return Err("empty path".to_owned());
    }
    let mut out = Vec::new();
    for part in path.split('.') {
        let (key, mut rest) = match part.find('[') {
            Some(i) => (&part[..i], &part[i..]),
            None => (part, ""),
        };
        if key.is_empty() {
            return Err(format!("empty field name in '{part}'"));
        }
        out.push(Segment::Key(key.to_owned()));
        while !rest.is_empty() {
            let close = rest
                .find(']')
                .filter(|_| rest.starts_with('['))
                .ok_or_else(|| format!("malformed index in '{part}'"))?;
            let index = rest[1..close]
                .parse::<usize>()
                .map_err(|_| format!("index '{}' in '{part}' is not a number", &rest[1..close]))?;
            out.push(Segment::Index(index));
            rest = &rest[close + 1..];
        }
    }
    Ok(out)
}

fn bad(path: &str, reason: impl Into<String>) -> CalibrationError {
    CalibrationError::Field {
        path: path.to_owned(),
        reason: reason.into(),
    }
}

/// Checks `path` against `root` and returns its segments without the validator's kind segments,
/// or an error naming the path and what is wrong (a field that does not exist, with the closest
/// name; an index out of range; a value that is not a number).
fn resolve(root: &Value, path: &str) -> Result<Vec<Segment>, CalibrationError> {
    let segs = segments(path).map_err(|r| bad(path, r))?;
    let mut here = root;
    let mut walked = String::new();
    let mut kept = Vec::with_capacity(segs.len());
    for seg in segs {
        match &seg {
            Segment::Index(i) => {
                let Value::Array(items) = here else {
                    return Err(bad(path, format!("'{walked}' is not a list")));
                };
                walked.push_str(&format!("[{i}]"));
                here = items.get(*i).ok_or_else(|| {
                    bad(
                        path,
                        format!(
                            "'{walked}' does not exist (the list has {} entries)",
                            items.len()
                        ),
                    )
                })?;
            }
            Segment::Key(k) => {
                let Value::Object(map) = here else {
                    return Err(bad(path, format!("'{walked}' has no field '{k}'")));
                };
                let tag = map.get("kind").and_then(Value::as_str);
                let prefix = if walked.is_empty() { "" } else { "." };
                let at_component = walked.starts_with("components[") && !walked.contains('.');
                if !map.contains_key(k) && at_component && tag.is_some() {
                    // The validator's kind segment (`components[3].seat`): checked, then skipped.
                    if tag != Some(k.as_str()) {
                        return Err(bad(
                            path,
                            format!("'{walked}' is a {}, not a {k}", tag.unwrap_or_default()),
                        ));
                    }
                    walked.push_str(&format!("{prefix}{k}"));
                    continue;
                }
                walked.push_str(&format!("{prefix}{k}"));
                here = match map.get(k) {
                    Some(v) => v,
                    None => {
                        let keys: Vec<&str> = map.keys().map(String::as_str).collect();
                        return Err(bad(path, missing(&walked, k, &keys)));
                    }
                };
            }
        }
        kept.push(seg);
    }
    if !here.is_number() {
        return Err(bad(
            path,
            format!("is not a number (it is {})", describe(here)),
        ));
    }
    Ok(kept)
}

fn describe(v: &Value) -> &'static str {
    match v {
        Value::Null => "null",
        Value::Bool(_) => "a boolean",
        Value::Number(_) => "a number",
        Value::String(_) => "text",
        Value::Array(_) => "a list",
        Value::Object(_) => "an object",
    }
}

/// The number at `path` in `root`.
pub fn get(root: &Value, path: &str) -> Result<f64, CalibrationError> {
    let segs = resolve(root, path)?;
    let mut here = root;
    for s in &segs {
        here = match s {
            Segment::Key(k) => &here[k.as_str()],
            Segment::Index(i) => &here[*i],
        };
    }
    here.as_f64()
        .ok_or_else(|| bad(path, "is not a finite number"))
}

/// Writes `value` at `path` in `root` (the path must exist and hold a number).
pub fn set(root: &mut Value, path: &str, value: f64) -> Result<(), CalibrationError> {
    let segs = resolve(root, path)?;
    let number = serde_json::Number::from_f64(value)
        .ok_or_else(|| bad(path, format!("cannot hold the non-finite value {value}")))?;
    let mut here = root;
    for s in &segs {
        here = match s {
            Segment::Key(k) => here
                .get_mut(k.as_str())
                .ok_or_else(|| bad(path, "changed while it was written"))?,
            Segment::Index(i) => here
                .get_mut(*i)
                .ok_or_else(|| bad(path, "changed while it was written"))?,
        };
    }
    *here = Value::Number(number);
    Ok(())
}

/// "does not exist" with the fields that do and the closest one.
fn missing(walked: &str, key: &str, names: &[&str]) -> String {
    let hint = crate::model::validate::closest(key, names)
        .map(|c| format!(" (did you mean '{c}'?)"))
        .unwrap_or_default();
    format!(
        "'{walked}' does not exist{hint}; the fields there are {}",
        names.join(", ")
    )
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use serde_json::json;

    fn scenario() -> Value {
        json!({"components": [
            {"name": "pilot", "kind": "seat", "seat_stiffness_n_m": 22600.0,
             "occupant": {"kind": "four_mass", "links_k_n_m": [1.0, 2.0, 3.0, 4.0]}},
            {"name": "airframe", "kind": "modal",
             "modes": [{"freq_hz": 7.0, "shape": {"hub": [0.0, 0.0, 0.5, 0.0, 0.0, 0.0]}}]}
        ], "title": "t"})
    }

    #[test]
    fn validator_paths_read_and_write_the_fields_they_name() {
        let mut v = scenario();
        assert_eq!(
            get(&v, "components[0].seat.seat_stiffness_n_m").unwrap(),
            22600.0
        );
        assert_eq!(
            get(&v, "components[0].seat.occupant.links_k_n_m[2]").unwrap(),
            3.0
        );
        assert_eq!(
            get(&v, "components[1].modal.modes[0].shape.hub[2]").unwrap(),
            0.5
        );
        // the kind segment may also be left out
        assert_eq!(get(&v, "components[1].modes[0].freq_hz").unwrap(), 7.0);
        set(&mut v, "components[1].modal.modes[0].shape.hub[2]", 1.5).unwrap();
        assert_eq!(
            v["components"][1]["modes"][0]["shape"]["hub"][2],
            json!(1.5)
        );
    }

    #[test]
    fn a_path_that_does_not_exist_or_is_not_a_number_is_refused_with_the_reason() {
        let v = scenario();
        let msg = |p: &str| get(&v, p).unwrap_err().to_string();
        let e = msg("components[0].seat.seat_stifness_n_m");
        assert!(e.contains("did you mean 'seat_stiffness_n_m'"), "{e}");
        assert!(
            e.starts_with("components[0].seat.seat_stifness_n_m: "),
            "{e}"
        );
        assert!(msg("components[5].seat.seat_mass_kg").contains("has 2 entries"));
        assert!(msg("components[0].beam.seat_stiffness_n_m").contains("is a seat, not a beam"));
        assert!(msg("components[0].seat.occupant").contains("not a number"));
        assert!(msg("title").contains("not a number (it is text)"));
        assert!(msg("components[0].seat.occupant.links_k_n_m[x]").contains("not a number"));
        assert!(msg("").contains("empty path"));
    }
}
