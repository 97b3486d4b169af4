//! Reading and parsing one YAML file of a mission folder or a scenario, with
//! bounded memory and located errors; the number checks every numeric field
//! uses (`#[serde(deserialize_with = ...)]`).
//!
//! - A file is read only when it is a regular file of at most
//!   [`MAX_FILE_BYTES`] (parsing costs a few dozen times the file's size in
//!   memory), as UTF-8 text (a byte-order mark is skipped).
//! - The pre-scan ([`crate::prescan`]) refuses, before anything recursive
//!   runs, nesting beyond the limits, a second document, anchors, aliases
//!   and tags.
//! - Scalars are never coerced: `"30"` is text, not a number, and `"true"`
//!   not a boolean.
//! - Every number is finite, and every coordinate within
//!   ±[`MAX_COORDINATE_M`] metres.

use std::io::Read as _;
use std::path::Path;
use std::sync::Arc;

use marked_yaml::{LoaderOptions, Marker, Spanned};
use serde::de::DeserializeOwned;
use serde::{Deserialize, Deserializer};

use crate::error::{ErrorKind, LoadError};
use crate::locate;
use crate::model::Loc;
use crate::prescan::{self, Problem};
use crate::{MAX_FLOW_DEPTH, MAX_TASK_DEPTH, MAX_YAML_DEPTH};

/// The largest file (mission-folder file or scenario) read, in bytes: 1 MiB.
/// The shipped files are under 10 KiB; parsing takes a few dozen times a
/// file's size in memory, so a file of this size stays under 100 MiB.
pub const MAX_FILE_BYTES: u64 = 1 << 20;

/// The largest coordinate, in metres from the origin, of a place, wall,
/// room, pose or point: a map fits in a square of 400 m × 400 m around the
/// origin, which the simulation covers with an occupancy grid of 0.1 m
/// cells (16 million cells, 16 MB per grid).
pub const MAX_COORDINATE_M: f64 = 200.0;

/// Reads the text of `path` (named `name` in errors): a regular file of at
/// most [`MAX_FILE_BYTES`], UTF-8 (a leading byte-order mark is dropped).
/// A pipe or a device is refused without being opened.
pub fn read(path: &Path, name: &str) -> Result<String, LoadError> {
    let whole = |kind| LoadError {
        loc: Loc {
            file: Arc::from(name),
            line: 0,
            col: 0,
        },
        kind,
    };
    let io = |err: std::io::Error| {
        whole(if err.kind() == std::io::ErrorKind::NotFound {
            ErrorKind::Read {
                reason: err.to_string(),
            }
        } else {
            ErrorKind::Unreadable {
                reason: err.to_string(),
            }
        })
    };
    let meta = std::fs::metadata(path).map_err(io)?;
    if !meta.is_file() {
        let what = if meta.is_dir() {
            "a directory"
        } else {
            "not a regular file (a pipe, socket or device)"
        };
        return Err(whole(ErrorKind::NotAFile { what: what.into() }));
    }
    if meta.len() > MAX_FILE_BYTES {
        return Err(whole(ErrorKind::TooLarge {
            bytes: meta.len(),
            limit: MAX_FILE_BYTES,
        }));
    }
    let mut bytes = Vec::new();
    std::fs::File::open(path)
        .and_then(|f| f.take(MAX_FILE_BYTES + 1).read_to_end(&mut bytes))
        .map_err(io)?;
    if bytes.len() as u64 > MAX_FILE_BYTES {
        return Err(whole(ErrorKind::TooLarge {
            bytes: bytes.len() as u64,
            limit: MAX_FILE_BYTES,
        }));
    }
    text_of(bytes, name)
}

/// The bytes as UTF-8 text without a byte-order mark, or where they are not.
fn text_of(mut bytes: Vec<u8>, name: &str) -> Result<String, LoadError> {
    if bytes.starts_with(b"\xEF\xBB\xBF") {
        bytes.drain(..3);
    }
    String::from_utf8(bytes).map_err(|err| {
        let valid = err.utf8_error().valid_up_to();
        let bytes = err.as_bytes();
        let before = String::from_utf8_lossy(&bytes[..valid]);
        let line = before.matches('\n').count() + 1;
        let col = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
        LoadError {
            loc: Loc {
                file: Arc::from(name),
                line,
                col,
            },
            kind: ErrorKind::NotUtf8 { byte: bytes[valid] },
        }
    })
}

/// Parses YAML `text` of the file `name` into `T`; `format` names the
/// document of the file's format (`docs/mission-format.md`) in errors about
/// its shape.
pub fn parse<T: DeserializeOwned>(name: &str, text: &str, format: &str) -> Result<T, LoadError> {
    let at = |line: usize, col: usize| Loc {
        file: Arc::from(name),
        line,
        col,
    };
    // Before anything that recurses per level of nesting (the YAML loader,
    // serde, the conversion) or expands aliases.
    if let Some(found) = prescan::scan(text) {
        let kind = match found.what {
            Problem::Tasks { task } => ErrorKind::TaskTooDeep {
                task,
                limit: MAX_TASK_DEPTH,
            },
            Problem::Yaml => ErrorKind::YamlTooDeep {
                limit: MAX_YAML_DEPTH,
            },
            Problem::Flow => ErrorKind::FlowTooDeep {
                limit: MAX_FLOW_DEPTH,
            },
            Problem::SecondDocument => ErrorKind::SecondDocument,
            Problem::Anchor => ErrorKind::Anchor,
            Problem::Tag(tag) => ErrorKind::Tag { tag },
        };
        let loc = at(found.line, found.col);
        tracing::debug!(%loc, "refused by the pre-scan; not parsed");
        return Err(LoadError { loc, kind });
    }
    let options = LoaderOptions::default()
        .error_on_duplicate_keys(true)
        .prevent_coercion(true);
    let marker_loc = |marker: Option<&Marker>| match marker {
        Some(m) => at(m.line(), m.column()),
        None => at(0, 0),
    };
    match marked_yaml::from_yaml_with_options::<T>(0, text, options) {
        Ok(raw) => Ok(raw),
        Err(marked_yaml::FromYamlError::ParseYaml(err)) => {
            let (marker, kind) = syntax_error(&err);
            Err(LoadError {
                loc: marker_loc(marker.as_ref()),
                kind,
            })
        }
        Err(marked_yaml::FromYamlError::FromNode(err)) => {
            let marker = locate::error_marker(text, &err);
            let kind = match &*err {
                marked_yaml::Error::UnknownFieldError(field, expected, _) => {
                    ErrorKind::UnknownField {
                        field: field.clone(),
                        expected: expected.join(", "),
                    }
                }
                other => {
                    let found = marker.and_then(|m| locate::scalar_at(text, m));
                    ErrorKind::Shape {
                        message: format!(
                            "{}; see {format} for this file's format",
                            describe(other, found.as_deref())
                        ),
                    }
                }
            };
            Err(LoadError {
                loc: marker_loc(marker.as_ref()),
                kind,
            })
        }
    }
}

/// A deserialization error in words: a value of the wrong type names the
/// value written and what to write instead.
fn describe(err: &marked_yaml::Error, found: Option<&str>) -> String {
    let text = err.to_string();
    let written = found.map_or_else(String::new, |f| format!("`{f}` "));
    match err {
        marked_yaml::Error::FloatParseFailure(..) => {
            format!("{written}is not a number; write a number such as `1.5`")
        }
        marked_yaml::Error::IntegerParseFailure(e, _) => match e.kind() {
            std::num::IntErrorKind::PosOverflow | std::num::IntErrorKind::NegOverflow => {
                format!("{written}is out of range for this whole number")
            }
            _ => format!("{written}is not a whole number; write one such as `3`"),
        },
        marked_yaml::Error::NotBoolean(_) => {
            format!("{written}is not a boolean; write `true` or `false` (without quotes)")
        }
        _ if text.starts_with("invalid type: string") => {
            let expected = text.rsplit("expected ").next().unwrap_or_default();
            let number = [
                "i64",
                "u64",
                "f64",
                "i32",
                "u32",
                "a number",
                "a finite number",
            ]
            .iter()
            .any(|t| expected.starts_with(t));
            if number || expected.starts_with("a boolean") {
                format!(
                    "{written}is quoted, so it is text, but {} is expected here: remove the quotes",
                    if number {
                        "a number"
                    } else {
                        "`true` or `false`"
                    }
                )
            } else {
                text
            }
        }
        _ => text,
    }
}

fn syntax_error(err: &marked_yaml::LoadError) -> (Option<Marker>, ErrorKind) {
    use marked_yaml::LoadError as E;
    let marker = match err {
        E::TopLevelMustBeMapping(m)
        | E::TopLevelMustBeSequence(m)
        | E::UnexpectedAnchor(m)
        | E::MappingKeyMustBeScalar(m)
        | E::UnexpectedTag(m)
        | E::ScanError(m, _) => Some(*m),
        E::DuplicateKey(inner) => inner.key.span().start().copied(),
    };
    let text = err.to_string();
    let message = match &marker {
        Some(m) => text
            .strip_prefix(&format!("{m}: "))
            .unwrap_or(&text)
            .to_string(),
        None => text,
    };
    let message = match err {
        E::TopLevelMustBeMapping(_) => format!(
            "{message}: the file must be a mapping of fields (`name: value` lines) at the top"
        ),
        E::MappingKeyMustBeScalar(_) => {
            format!("{message}: a field's name is plain text, not a list or mapping")
        }
        E::ScanError(..) if message.contains("cannot start any token") => format!(
            "{message} (a tab? YAML indents with spaces only; or quote a value starting with `@`, `` ` `` or `%`)"
        ),
        _ => message,
    };
    (marker, ErrorKind::Syntax { message })
}

/// What a number that is not finite is, for errors.
fn not_finite(value: f64) -> String {
    let what = if value.is_nan() {
        "not a number (NaN)"
    } else {
        "infinite, or too large to be one (it overflows to infinity)"
    };
    format!("the number is {what}; write a finite number")
}

/// Checks that `value` is finite.
fn finite_value<E: serde::de::Error>(value: f64) -> Result<f64, E> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(E::custom(not_finite(value)))
    }
}

/// Checks that `value` is a finite coordinate within ±[`MAX_COORDINATE_M`].
fn coordinate_value<E: serde::de::Error>(value: f64) -> Result<f64, E> {
    let value = finite_value(value)?;
    if value.abs() > MAX_COORDINATE_M {
        return Err(E::custom(format!(
            "coordinate {value} m lies beyond ±{MAX_COORDINATE_M} m, the extent of a map; move it closer to the origin"
        )));
    }
    Ok(value)
}

/// A finite number (`deserialize_with`).
pub fn finite<'de, D: Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
    finite_value(f64::deserialize(d)?)
}

/// An optional finite number (`deserialize_with`, with `default`).
pub fn finite_opt<'de, D: Deserializer<'de>>(d: D) -> Result<Option<f64>, D::Error> {
    Option::<f64>::deserialize(d)?.map(finite_value).transpose()
}

/// A located finite number (`deserialize_with`).
pub fn finite_spanned<'de, D: Deserializer<'de>>(d: D) -> Result<Spanned<f64>, D::Error> {
    let value = Spanned::<f64>::deserialize(d)?;
    finite_value::<D::Error>(*value)?;
    Ok(value)
}

/// An optional located finite number (`deserialize_with`, with `default`).
pub fn finite_spanned_opt<'de, D: Deserializer<'de>>(
    d: D,
) -> Result<Option<Spanned<f64>>, D::Error> {
    let value = Option::<Spanned<f64>>::deserialize(d)?;
    if let Some(v) = &value {
        finite_value::<D::Error>(**v)?;
    }
    Ok(value)
}

/// A coordinate, metres (`deserialize_with`).
pub fn coordinate<'de, D: Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
    coordinate_value(f64::deserialize(d)?)
}

/// An optional coordinate (`deserialize_with`, with `default`).
pub fn coordinate_opt<'de, D: Deserializer<'de>>(d: D) -> Result<Option<f64>, D::Error> {
    Option::<f64>::deserialize(d)?
        .map(coordinate_value)
        .transpose()
}

/// A located coordinate (`deserialize_with`).
pub fn coordinate_spanned<'de, D: Deserializer<'de>>(d: D) -> Result<Spanned<f64>, D::Error> {
    let value = Spanned::<f64>::deserialize(d)?;
    coordinate_value::<D::Error>(*value)?;
    Ok(value)
}

/// An optional located coordinate (`deserialize_with`, with `default`).
pub fn coordinate_spanned_opt<'de, D: Deserializer<'de>>(
    d: D,
) -> Result<Option<Spanned<f64>>, D::Error> {
    let value = Option::<Spanned<f64>>::deserialize(d)?;
    if let Some(v) = &value {
        coordinate_value::<D::Error>(**v)?;
    }
    Ok(value)
}

/// A point `[x, y]` of two coordinates (`deserialize_with`).
pub fn point<'de, D: Deserializer<'de>>(d: D) -> Result<[f64; 2], D::Error> {
    let [x, y] = <[f64; 2]>::deserialize(d)?;
    Ok([coordinate_value(x)?, coordinate_value(y)?])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Debug, Deserialize)]
    #[serde(deny_unknown_fields)]
    struct Doc {
        #[serde(deserialize_with = "coordinate")]
        x: f64,
        #[serde(default, deserialize_with = "finite_spanned_opt")]
        t: Option<Spanned<f64>>,
        #[allow(dead_code)]
        n: Option<i64>,
        #[allow(dead_code)]
        flag: Option<bool>,
    }

    fn error(text: &str) -> String {
        parse::<Doc>("f.yaml", text, "docs/x.md")
            .expect_err("refused")
            .to_string()
    }

    #[test]
    fn numbers_that_overflow_or_are_not_numbers_are_refused_where_written() {
        let e = error("x: 1\nt: -1e999\n");
        assert!(e.starts_with("f.yaml:2:4: the number is infinite"), "{e}");
        let e = error("x: 1\nt: nan\n");
        assert!(
            e.starts_with("f.yaml:2:4: the number is not a number (NaN)"),
            "{e}"
        );
        let e = error("x: 1e6\n");
        assert!(
            e.starts_with("f.yaml:1:4: coordinate 1000000 m lies beyond ±200 m"),
            "{e}"
        );
        let e = error("x: .inf\n");
        assert!(e.starts_with("f.yaml:1:4: `.inf` is not a number"), "{e}");
        let doc: Doc = parse("f.yaml", "x: -2.5\nt: 3\n", "docs/x.md").expect("parses");
        assert_eq!((doc.x, doc.t.map(|t| *t)), (-2.5, Some(3.0)));
    }

    #[test]
    fn quoted_numbers_and_booleans_are_text() {
        let e = error("x: \"30\"\n");
        assert!(
            e.starts_with("f.yaml:1:4: `30` is quoted, so it is text, but a number"),
            "{e}"
        );
        let e = error("x: 1\nn: '3'\n");
        assert!(e.starts_with("f.yaml:2:4: `3` is quoted"), "{e}");
        let e = error("x: 1\nflag: \"true\"\n");
        assert!(e.contains("`true` or `false`"), "{e}");
    }

    #[test]
    fn a_second_document_anchors_and_tags_are_refused() {
        let e = error("x: 1\n---\nx: 2\n");
        assert!(e.starts_with("f.yaml:2:1: a second YAML document"), "{e}");
        let e = error("x: &a 1\n");
        assert!(e.starts_with("f.yaml:1:4: YAML anchors"), "{e}");
        let e = error("x: !!float 1\n");
        assert!(e.starts_with("f.yaml:1:4: YAML tags"), "{e}");
    }

    #[test]
    fn text_must_be_utf8_and_a_bom_is_skipped() {
        let e = text_of(b"a: 1\nb: \xff\n".to_vec(), "f.yaml").expect_err("not UTF-8");
        assert_eq!((e.loc.line, e.loc.col), (2, 4));
        assert!(e.to_string().contains("byte 0xff"), "{e}");
        assert_eq!(
            text_of(b"\xEF\xBB\xBFa: 1\n".to_vec(), "f.yaml").expect("text"),
            "a: 1\n"
        );
    }
}
