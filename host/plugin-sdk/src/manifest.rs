//! `adaptask.toml`, the manifest of a plugin project: what
//! `adaptask plugin build` builds, in which language, for which world.
//!
//! ```toml
//! name = "my-trigger"     # the plugin's name: the component is build/<name>.wasm
//! world = "trigger"       # a world of the WIT package (`adaptask wit`)
//! lang = "python"         # rust | python
//! python_path = ["../lib"] # optional, Python only: more module folders
//! overrides = true         # optional: in a mission's plugins/, replaces the shipped plugin of this name
//! ```

use std::path::{Path, PathBuf};

use serde::Deserialize;

use crate::error::{Result, SdkError};

/// The manifest's file name.
pub const FILE: &str = "adaptask.toml";

/// The language a plugin is written in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Lang {
    /// A cargo crate built with `cargo build --target wasm32-wasip2 --release`.
    Rust,
    /// A componentize-py app.
    Python,
}

impl Lang {
    /// The lower-case name, as in the manifest and the templates folder.
    pub fn name(self) -> &'static str {
        match self {
            Lang::Rust => "rust",
            Lang::Python => "python",
        }
    }
}

impl std::str::FromStr for Lang {
    type Err = String;

    fn from_str(s: &str) -> std::result::Result<Self, String> {
        match s {
            "rust" => Ok(Lang::Rust),
            "python" => Ok(Lang::Python),
            other => Err(format!(
                "`{other}` is not a plugin language: use rust or python"
            )),
        }
    }
}

/// A plugin project's manifest.
#[derive(Debug, Clone, PartialEq, Eq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Manifest {
    /// The plugin's name (the component's file stem, which `deploy` uses).
    pub name: String,
    /// The world it targets.
    pub world: String,
    /// The language.
    pub lang: Lang,
    /// Python only: module folders besides the project's, relative to it.
    #[serde(default)]
    pub python_path: Vec<PathBuf>,
    /// In a mission folder's `plugins/`: this plugin replaces the shipped
    /// plugin of the same name (otherwise sharing a shipped name is an error).
    #[serde(default)]
    pub overrides: bool,
}

/// Reads `<dir>/adaptask.toml`; errors name `file:line:col`.
pub fn read(dir: &Path) -> Result<Manifest> {
    read_located(dir).map(|(manifest, _)| manifest)
}

/// [`read`], with the 1-based line and column of the `name` value.
pub fn read_located(dir: &Path) -> Result<(Manifest, (usize, usize))> {
    let path = dir.join(FILE);
    let text = std::fs::read_to_string(&path).map_err(|source| {
        SdkError::Invalid(format!(
            "cannot read {}: {source}; is {} a plugin project (`adaptask plugin new`)?",
            path.display(),
            dir.display()
        ))
    })?;
    let manifest: Manifest = toml::from_str(&text).map_err(|e| {
        let (line, col) = e
            .span()
            .map(|span| line_col(&text, span.start))
            .unwrap_or((1, 1));
        SdkError::Manifest {
            path: path.clone(),
            line,
            col,
            message: e.message().to_string(),
        }
    })?;
    let at_name = name_position(&text);
    if let Err(message) = check_name(&manifest.name) {
        return Err(SdkError::Manifest {
            path,
            line: at_name.0,
            col: at_name.1,
            message,
        });
    }
    Ok((manifest, at_name))
}

/// Line and column of the `name = …` value (the first non-blank after `=`).
fn name_position(text: &str) -> (usize, usize) {
    text.lines()
        .enumerate()
        .find_map(|(i, line)| {
            let rest = line.trim_start().strip_prefix("name")?;
            let rest = rest.trim_start().strip_prefix('=')?;
            let value_at = line.len() - rest.trim_start().len();
            Some((i + 1, line[..value_at].chars().count() + 1))
        })
        .unwrap_or((1, 1))
}

/// 1-based line and column of byte `offset` in `text`.
fn line_col(text: &str, offset: usize) -> (usize, usize) {
    let before = &text[..offset.min(text.len())];
    let line = before.matches('\n').count() + 1;
    let col = before.chars().rev().take_while(|&c| c != '\n').count() + 1;
    (line, col)
}

/// A plugin name: lower-case ASCII letters, digits and dashes, starting with
/// a letter, at most 64 characters (a cargo package name and a file stem).
pub fn check_name(name: &str) -> std::result::Result<(), String> {
    let ok = name.len() <= 64
        && name.starts_with(|c: char| c.is_ascii_lowercase())
        && name
            .chars()
            .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '-')
        && !name.ends_with('-');
    if !ok {
        return Err(format!(
            "`{name}` is not a plugin name: use lower-case letters, digits and dashes, starting with a letter (e.g. `my-trigger`)"
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<Manifest> {
        let dir = tempfile::tempdir().expect("temp dir");
        std::fs::write(dir.path().join(FILE), text).expect("write");
        read(dir.path())
    }

    #[test]
    fn a_manifest_reads() {
        let m = parse("name = \"my-trigger\"\nworld = \"trigger\"\nlang = \"python\"\n")
            .expect("valid");
        assert_eq!(m.name, "my-trigger");
        assert_eq!(m.lang, Lang::Python);
        assert!(m.python_path.is_empty());
        assert!(!m.overrides);
    }

    #[test]
    fn a_bad_name_is_located_at_the_name() {
        let error =
            parse("world = \"trigger\"\nname = \"My_T\"\nlang = \"rust\"\n").expect_err("bad name");
        let text = error.to_string();
        assert!(text.contains("adaptask.toml:2:8"), "{text}");
        assert!(text.contains("not a plugin name"), "{text}");
    }

    #[test]
    fn an_unknown_field_is_located() {
        let error = parse("name = \"a\"\nworld = \"trigger\"\nlang = \"rust\"\ncolour = 1\n")
            .expect_err("unknown field");
        let text = error.to_string();
        assert!(text.contains("adaptask.toml:4:1"), "{text}");
        assert!(text.contains("colour"), "{text}");
    }

    #[test]
    fn a_bad_language_is_named() {
        let error = parse("name = \"a\"\nworld = \"trigger\"\nlang = \"go\"\n").expect_err("go");
        assert!(error.to_string().contains(":3:8"), "{error}");
    }

    #[test]
    fn names_are_checked() {
        for good in ["my-trigger", "t2", "a"] {
            assert!(check_name(good).is_ok(), "{good}");
        }
        for bad in ["My", "1x", "a_b", "", "a-", "a/b"] {
            assert!(check_name(bad).is_err(), "{bad}");
        }
    }
}
