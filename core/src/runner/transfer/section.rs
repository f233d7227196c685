//! A scenario section read through the rows of a configuration: its keys are the rows' names
//! without the section's (`[landing] hold` is the row `landing.hold`), an array key holds the
//! elements of the rows `<section>.<key>.<element>` (`[receiver] deck = [x, y, z]` the rows
//! `receiver.deck.x|y|z`), and each value is checked against its row's range. Unknown keys,
//! missing required keys and refused values are named with the file's line.

use crate::runner::error::ScenarioError;
use crate::table::{Kind, Row, Value};
use std::collections::BTreeMap;
use std::path::Path;

/// A section as the TOML parser gives it: each key and value with its place in the file.
pub type Section = BTreeMap<toml::Spanned<String>, toml::Spanned<toml::Value>>;

/// Where a section is read from, to name the line of a refusal.
#[derive(Debug, Clone, Copy)]
pub struct Source<'a> {
    /// The file.
    pub path: &'a Path,
    /// Its text.
    pub text: &'a str,
}

impl Source<'_> {
    /// The refusal `message`.
    pub fn invalid(&self, message: String) -> ScenarioError {
        ScenarioError::Invalid {
            path: self.path.to_path_buf(),
            message,
        }
    }

    /// The 1-based line of byte `offset`.
    pub fn line_of(&self, offset: usize) -> usize {
        1 + self.text.as_bytes()[..offset.min(self.text.len())]
            .iter()
            .filter(|&&b| b == b'\n')
            .count()
    }

    /// The line of the header `[name]` (1 when there is none: an inline table).
    fn header_line(&self, name: &str) -> usize {
        let header = format!("[{name}]");
        self.text
            .lines()
            .position(|l| l.trim() == header)
            .map_or(1, |i| i + 1)
    }
}

/// The section's key of `row` and, for an element of an array key, true.
fn key_of<'r, C>(name: &str, row: &'r Row<C>) -> (&'r str, bool) {
    let rest = row
        .name
        .strip_prefix(name)
        .and_then(|r| r.strip_prefix('.'))
        .unwrap_or(&row.name);
    match rest.split_once('.') {
        Some((key, _)) => (key, true),
        None => (rest, false),
    }
}

/// Reads section `[name]` into `defaults` through `rows`: the keys in `required` must be
/// given, the others keep their value in `defaults`; the keys in `other` are the caller's
/// (read apart) and let through.
pub fn read<C>(
    section: &Section,
    name: &str,
    rows: &[Row<C>],
    mut defaults: C,
    required: &[&str],
    other: &[&str],
    src: Source<'_>,
) -> Result<C, ScenarioError> {
    let mut known: Vec<&str> = Vec::new();
    for row in rows {
        let (key, _) = key_of(name, row);
        if !known.contains(&key) {
            known.push(key);
        }
    }
    known.extend_from_slice(other);
    for key in section.keys() {
        if !known.contains(&key.get_ref().as_str()) {
            return Err(src.invalid(format!(
                "line {}: [{name}] unknown key {} (known: {})",
                src.line_of(key.span().start),
                key.get_ref(),
                known.join(", ")
            )));
        }
    }
    if let Some(key) = required.iter().find(|k| !section.contains_key(**k)) {
        return Err(src.invalid(format!(
            "line {}: [{name}] missing key {key}",
            src.header_line(name)
        )));
    }
    for row in rows {
        let (key, element) = key_of(name, row);
        let Some(given) = section.get(key) else {
            continue;
        };
        let line = src.line_of(given.span().start);
        let refused = |what: String, rule: String| {
            src.invalid(format!("line {line}: [{name}] {what}: {rule}"))
        };
        let (what, value) = if element {
            let n = rows
                .iter()
                .filter(|r| key_of(name, r) == (key, true))
                .count();
            match given.get_ref() {
                toml::Value::Array(a) if a.len() == n => {
                    (format!("{key}[{}] = {}", row.at, a[row.at]), &a[row.at])
                }
                v => {
                    return Err(refused(
                        format!("{key} = {v}"),
                        format!("must be an array of {n} numbers"),
                    ))
                }
            }
        } else {
            let v = given.get_ref();
            (format!("{key} = {v}"), v)
        };
        let value = match (value, row.kind) {
            (toml::Value::Float(x), _) => row.value_from_f64(*x),
            (toml::Value::Integer(i), _) => row.value_from_f64(*i as f64),
            (toml::Value::Boolean(b), Kind::Boolean) => Ok(Value::Boolean(*b)),
            (toml::Value::String(s), Kind::String) => Ok(Value::String(s.clone())),
            (_, Kind::Boolean) => Err("must be true or false".into()),
            (_, Kind::String) => Err("must be a string".into()),
            _ => Err("must be a number".into()),
        }
        .map_err(|rule| refused(what.clone(), rule))?;
        row.set_checked(&mut defaults, value)
            .map_err(|e| refused(what, e.rule))?;
    }
    Ok(defaults)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::transfer::{Landing, Receiver};

    #[derive(serde::Deserialize)]
    struct File {
        receiver: Section,
        landing: Section,
    }

    fn read_both(text: &str) -> Result<(Receiver, Landing), String> {
        let f: File = toml::from_str(text).map_err(|e| e.to_string())?;
        let src = Source {
            path: Path::new("t.toml"),
            text,
        };
        let r = super::super::receiver_of(&f.receiver, src).map_err(|e| e.to_string())?;
        let l = super::super::landing_of(&f.landing, src).map_err(|e| e.to_string())?;
        Ok((r, l))
    }

    const TEXT: &str = "[receiver]\nnorth = 1\neast = 30.5\nheading = 0.25\ndeck = [0.5, -8, -3]\n\n[landing]\nheight = 2.0\nhold = 10\nlowering = 5.0\n";

    #[test]
    fn keys_are_the_rows_names_and_an_array_holds_the_elements() {
        let (r, l) = read_both(TEXT).unwrap();
        assert_eq!(
            (r.placement.north, r.placement.east, r.placement.heading),
            (1.0, 30.5, 0.25)
        );
        assert_eq!(r.deck, [0.5, -8.0, -3.0]);
        // spreader_above is not required: the default
        assert_eq!(
            (l.height, l.hold, l.lowering, l.spreader_above),
            (2.0, 10.0, 5.0, 4.0)
        );
    }

    #[test]
    fn refusals_name_the_line_the_section_and_the_key() {
        let e = read_both(&TEXT.replace("hold = 10", "hold = -1")).unwrap_err();
        assert!(
            e.contains("line 9: [landing] hold = -1: must be finite and at least 0"),
            "{e}"
        );
        let e = read_both(&TEXT.replace("[0.5, -8, -3]", "[0.5, -8]")).unwrap_err();
        assert!(
            e.contains("line 5: [receiver] deck") && e.contains("array of 3"),
            "{e}"
        );
        let e = read_both(&TEXT.replace("-8, -3]", "-8, true]")).unwrap_err();
        assert!(e.contains("deck[2] = true: must be a number"), "{e}");
        let e = read_both(&TEXT.replace("height = 2.0\n", "")).unwrap_err();
        assert!(e.contains("line 7: [landing] missing key height"), "{e}");
        let e = read_both(&TEXT.replace("north = 1", "nort = 1")).unwrap_err();
        assert!(
            e.contains("line 2: [receiver] unknown key nort (known: north"),
            "{e}"
        );
    }
}
