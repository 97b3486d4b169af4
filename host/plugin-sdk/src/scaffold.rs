//! `adaptask plugin new`: a plugin project outside the repository, from the
//! embedded templates (`plugins/templates/`) and the embedded WIT.
//!
//! Template layout: files at the top of `plugins/templates/` go into every
//! project, `<lang>/<file>` into every project of that language,
//! `<lang>/<kind>/…` (kind `trigger` or `skill`) into projects of that kind.
//! A `.tmpl` suffix is dropped and `gitignore` becomes `.gitignore`. The
//! template variables `{{name}}`, `{{crate}}`, `{{world}}`, `{{lang}}`,
//! `{{package}}` and `{{wit_bindgen}}` are replaced.

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::error::{Result, SdkError};

use super::embedded;
use super::manifest::{self, Lang};
use super::python;

/// The kind of plugin a world of the embedded WIT defines (`trigger` or
/// `skill`), named after the core worlds.
pub fn kind_of(world: &str) -> Result<&'static str> {
    let known = embedded::worlds();
    if !known.contains(&world) {
        return Err(SdkError::Invalid(format!(
            "`{world}` is not a world of {}: use one of {}",
            embedded::package(),
            known.join(", ")
        )));
    }
    for kind in ["trigger", "skill"] {
        if world == kind || world.ends_with(&format!("-{kind}")) {
            return Ok(kind);
        }
    }
    Err(SdkError::Invalid(format!(
        "the world `{world}` is neither a trigger nor a skill world"
    )))
}

/// The path a template file takes in a project of `lang` and `kind`, if it belongs there.
fn project_path(template: &str, lang: &str, kind: &str) -> Option<String> {
    let parts: Vec<&str> = template.split('/').collect();
    let inner = match parts.as_slice() {
        [_] => template,
        [l, _] if *l == lang => template.split_once('/')?.1,
        [l, k, ..] if *l == lang && *k == kind => template.splitn(3, '/').nth(2)?,
        _ => return None,
    };
    let inner = inner.strip_suffix(".tmpl").unwrap_or(inner);
    Some(match inner.rsplit_once('/') {
        Some((dir, "gitignore")) => format!("{dir}/.gitignore"),
        None if inner == "gitignore" => ".gitignore".to_string(),
        _ => inner.to_string(),
    })
}

/// Writes a new project `name` for `world` in `lang` into `out`; returns the
/// file the user edits.
pub fn scaffold(
    name: &str,
    world: &str,
    lang: Lang,
    out: &Path,
    tools_dir: Option<&Path>,
) -> Result<PathBuf> {
    manifest::check_name(name).map_err(SdkError::Invalid)?;
    let kind = kind_of(world)?;
    if out.exists()
        && std::fs::read_dir(out)
            .map_err(SdkError::io("read", out))?
            .next()
            .is_some()
    {
        return Err(SdkError::Invalid(format!(
            "{} exists and is not empty: choose another --out",
            out.display()
        )));
    }
    let vars = [
        ("{{name}}", name.to_string()),
        ("{{crate}}", name.replace('-', "_")),
        ("{{world}}", world.to_string()),
        ("{{lang}}", lang.name().to_string()),
        ("{{package}}", embedded::package().to_string()),
        (
            "{{wit_bindgen}}",
            embedded::WIT_BINDGEN_DEPENDENCY.to_string(),
        ),
    ];
    let mut wrote_any = false;
    for (template, text) in embedded::TEMPLATE_FILES {
        let Some(relative) = project_path(template, lang.name(), kind) else {
            continue;
        };
        let mut text = text.to_string();
        for (var, value) in &vars {
            text = text.replace(var, value);
        }
        let path = out.join(&relative);
        if let Some(parent) = path.parent() {
            std::fs::create_dir_all(parent).map_err(SdkError::io("create", parent))?;
        }
        std::fs::write(&path, text).map_err(SdkError::io("write", &path))?;
        wrote_any |= relative != "adaptask.toml";
    }
    if !wrote_any {
        return Err(SdkError::Invalid(format!(
            "this adaptask has no {} {kind} template",
            lang.name()
        )));
    }
    embedded::write_wit(&out.join("wit"))?;
    match lang {
        Lang::Rust => Ok(out.join("src/lib.rs")),
        Lang::Python => {
            bindings(out, world, tools_dir)?;
            Ok(out.join(if kind == "skill" {
                "skill_run.py"
            } else {
                "app.py"
            }))
        }
    }
}

/// `componentize-py bindings`: the Python modules of the world, for editors
/// and type checkers (the build generates its own).
fn bindings(out: &Path, world: &str, tools_dir: Option<&Path>) -> Result<()> {
    let exe = python::componentize_py(tools_dir)?;
    python::run(
        Command::new(&exe)
            .current_dir(out)
            .args(["-d", "wit", "-w", world, "bindings", "."]),
        "componentize-py could not generate the bindings",
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn template_files_land_by_language_and_kind() {
        assert_eq!(
            project_path("adaptask.toml.tmpl", "rust", "trigger").as_deref(),
            Some("adaptask.toml")
        );
        assert_eq!(
            project_path("rust/gitignore.tmpl", "rust", "skill").as_deref(),
            Some(".gitignore")
        );
        assert_eq!(
            project_path("rust/trigger/src/lib.rs.tmpl", "rust", "trigger").as_deref(),
            Some("src/lib.rs")
        );
        assert_eq!(
            project_path("rust/trigger/src/lib.rs.tmpl", "rust", "skill"),
            None
        );
        assert_eq!(
            project_path("python/trigger/app.py.tmpl", "rust", "trigger"),
            None
        );
    }

    #[test]
    fn every_language_and_kind_has_a_template() {
        for lang in ["rust", "python"] {
            for kind in ["trigger", "skill"] {
                let files: Vec<String> = embedded::TEMPLATE_FILES
                    .iter()
                    .filter_map(|(t, _)| project_path(t, lang, kind))
                    .collect();
                assert!(
                    files.iter().any(|f| f == "README.md"),
                    "{lang} {kind}: {files:?}"
                );
                let source = if lang == "rust" {
                    "src/lib.rs"
                } else {
                    "app.py"
                };
                assert!(
                    files.iter().any(|f| f == source),
                    "{lang} {kind}: {files:?}"
                );
            }
        }
    }

    #[test]
    fn a_rust_project_is_written_with_the_wit_and_no_template_variable_left() {
        let dir = tempfile::tempdir().expect("temp dir");
        let out = dir.path().join("my-trigger");
        let edit = scaffold("my-trigger", "trigger", Lang::Rust, &out, None).expect("scaffold");
        assert_eq!(edit, out.join("src/lib.rs"));
        for file in ["Cargo.toml", "README.md", "adaptask.toml", ".gitignore"] {
            let text = std::fs::read_to_string(out.join(file)).expect(file);
            assert!(!text.contains("{{"), "{file}: {text}");
        }
        let manifest = manifest::read(&out).expect("manifest");
        assert_eq!(
            (manifest.name.as_str(), manifest.world.as_str()),
            ("my-trigger", "trigger")
        );
        assert_eq!(manifest.lang, Lang::Rust);
        assert!(out.join("wit").join(embedded::WIT_FILES[0].0).is_file());
        let error = scaffold("my-trigger", "trigger", Lang::Rust, &out, None)
            .expect_err("not into a full folder");
        assert!(error.to_string().contains("not empty"), "{error}");
    }

    #[test]
    fn bad_names_and_worlds_are_refused() {
        let dir = tempfile::tempdir().expect("temp dir");
        let error =
            scaffold("My_Trigger", "trigger", Lang::Rust, dir.path(), None).expect_err("bad name");
        assert!(error.to_string().contains("not a plugin name"), "{error}");
        let error = scaffold("t", "planner", Lang::Rust, dir.path(), None).expect_err("bad world");
        assert!(error.to_string().contains("not a world"), "{error}");
    }
}
