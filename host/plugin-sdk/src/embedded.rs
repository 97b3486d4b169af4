//! What the binary carries for out-of-tree plugins: the WIT package it
//! speaks (every file of `wit/`) and the project templates
//! (`plugins/templates/`), embedded at build time by this crate's `build.rs`.

use std::path::{Path, PathBuf};

use crate::error::{Result, SdkError};

mod generated {
    include!(concat!(env!("OUT_DIR"), "/embedded.rs"));
}

pub use generated::{TEMPLATE_FILES, WIT_BINDGEN_DEPENDENCY, WIT_FILES};

/// The package the embedded WIT declares, e.g. `adaptask:mission@0.2.0`.
pub fn package() -> &'static str {
    WIT_FILES
        .iter()
        .flat_map(|(_, text)| text.lines())
        .find_map(|line| {
            line.trim()
                .strip_prefix("package ")
                .and_then(|rest| rest.strip_suffix(';'))
        })
        .unwrap_or("adaptask:mission")
}

/// The worlds the embedded WIT declares, in file order.
pub fn worlds() -> Vec<&'static str> {
    WIT_FILES
        .iter()
        .flat_map(|(_, text)| text.lines())
        .filter_map(|line| {
            line.trim()
                .strip_prefix("world ")
                .and_then(|rest| rest.strip_suffix('{'))
                .map(str::trim)
        })
        .collect()
}

/// Writes the WIT package into `dir` (created if needed); returns the files written.
pub fn write_wit(dir: &Path) -> Result<Vec<PathBuf>> {
    std::fs::create_dir_all(dir).map_err(SdkError::io("create", dir))?;
    let mut written = Vec::new();
    for (name, text) in WIT_FILES {
        let path = dir.join(name);
        std::fs::write(&path, text).map_err(SdkError::io("write", &path))?;
        written.push(path);
    }
    Ok(written)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_embedded_wit_is_the_repository_s() {
        let wit = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../wit");
        let mut on_disk: Vec<String> = std::fs::read_dir(&wit)
            .expect("wit/")
            .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
            .filter(|n| n.ends_with(".wit"))
            .collect();
        on_disk.sort();
        let embedded: Vec<String> = WIT_FILES.iter().map(|(n, _)| n.to_string()).collect();
        assert_eq!(embedded, on_disk);
        for (name, text) in WIT_FILES {
            assert_eq!(
                std::fs::read_to_string(wit.join(name)).expect("wit file"),
                *text
            );
        }
    }

    #[test]
    fn the_package_and_worlds_are_read_from_the_wit() {
        assert!(package().starts_with("adaptask:mission@"), "{}", package());
        let worlds = worlds();
        assert!(
            worlds.contains(&"trigger") && worlds.contains(&"skill"),
            "{worlds:?}"
        );
    }
}
