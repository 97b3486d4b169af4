//! Loading a mission folder: read each file, parse it with located values,
//! turn it into the [`model`](crate::model) and validate the whole folder.
//! Every problem found is reported, not just the first.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use marked_yaml::{Marker, Span, Spanned};
use serde::de::DeserializeOwned;

use crate::convert::{
    convert_alternative, convert_map, convert_mission, convert_robots, convert_skills,
};
use crate::error::{ErrorKind, LoadError, LoadErrors};
use crate::model::{Alternative, Loc, MissionFolder};
use crate::raw::{RawAlternative, RawMap, RawMission, RawRobots, RawSkills};
use crate::validate;

pub use crate::prescan::{MAX_FLOW_DEPTH, MAX_TASK_DEPTH, MAX_YAML_DEPTH};

/// Collects errors while one file is being converted.
pub(crate) struct Errors {
    pub list: Vec<LoadError>,
}

impl Errors {
    pub(crate) fn push(&mut self, loc: Loc, kind: ErrorKind) {
        self.list.push(LoadError { loc, kind });
    }
}

/// One file being converted: its name for locations.
#[derive(Clone)]
pub(crate) struct SourceFile {
    pub name: Arc<str>,
}

impl SourceFile {
    fn new(path: &Path) -> Self {
        Self {
            name: Arc::from(path.display().to_string()),
        }
    }

    /// The whole file (no line).
    pub(crate) fn whole(&self) -> Loc {
        Loc {
            file: self.name.clone(),
            line: 0,
            col: 0,
        }
    }

    fn marker(&self, marker: Option<&Marker>) -> Loc {
        match marker {
            Some(m) => Loc {
                file: self.name.clone(),
                line: m.line(),
                col: m.column(),
            },
            None => self.whole(),
        }
    }

    pub(crate) fn span(&self, span: &Span) -> Loc {
        self.marker(span.start())
    }

    pub(crate) fn at<T>(&self, value: &Spanned<T>) -> Loc {
        self.span(value.span())
    }
}

/// Loads and validates the mission folder `dir`.
///
/// Reads `mission.yaml`, `robots.yaml`, `skills.yaml`, `map.yaml` and every
/// `alternatives/*.yaml` (the folder may be absent). On failure, every problem
/// found is returned, each located at `file:line:col`.
pub fn load(dir: impl AsRef<Path>) -> Result<MissionFolder, LoadErrors> {
    let dir = dir.as_ref();
    let _span = tracing::info_span!("load_mission", dir = %dir.display()).entered();
    let mut errors = Errors { list: Vec::new() };

    let map = parse_file::<RawMap>(&dir.join("map.yaml"), &mut errors)
        .map(|(raw, file)| convert_map(raw, &file, &mut errors));
    let skills = parse_file::<RawSkills>(&dir.join("skills.yaml"), &mut errors)
        .map(|(raw, file)| convert_skills(raw, &file, &mut errors));
    let robots = parse_file::<RawRobots>(&dir.join("robots.yaml"), &mut errors)
        .map(|(raw, file)| convert_robots(raw.robots, &file, &mut errors));
    let mission = parse_file::<RawMission>(&dir.join("mission.yaml"), &mut errors)
        .map(|(raw, file)| convert_mission(raw, &file, &mut errors));

    let mut alternatives = Vec::new();
    for path in alternative_files(dir, &mut errors) {
        if let Some(alt) = load_alternative_file(&path, &mut errors) {
            alternatives.push(alt);
        }
    }
    alternatives.sort_by(|a, b| a.name.cmp(&b.name));

    let (Some(map), Some(skills), Some(robots), Some(mission)) = (map, skills, robots, mission)
    else {
        return Err(rejected(errors.list));
    };
    let folder = MissionFolder {
        dir: dir.to_path_buf(),
        mission,
        alternatives,
        robots,
        skills,
        map,
    };
    validate::folder(&folder, &mut errors);
    if errors.list.is_empty() {
        let mut tasks = 0;
        folder.mission.root.walk(&mut |_| tasks += 1);
        tracing::debug!(
            mission = %folder.mission.name,
            tasks,
            alternatives = folder.alternatives.len(),
            robots = folder.robots.len(),
            "mission folder loaded"
        );
        Ok(folder)
    } else {
        Err(rejected(errors.list))
    }
}

/// Parses one alternative file and validates it against an already loaded
/// folder (as if it were part of it), for deploying it into a running mission.
/// Other alternatives of the folder with the same name are ignored (an update).
pub fn load_alternative(
    path: impl AsRef<Path>,
    folder: &MissionFolder,
) -> Result<Alternative, LoadErrors> {
    let path = path.as_ref();
    let _span = tracing::info_span!("load_alternative", file = %path.display()).entered();
    let mut errors = Errors { list: Vec::new() };
    let Some(alt) = load_alternative_file(path, &mut errors) else {
        return Err(rejected(errors.list));
    };
    validate::alternative_in(folder, &alt, &mut errors);
    alternative_result(alt, errors)
}

/// Parses an alternative from YAML text (named `name` in locations) and
/// validates it against `folder`.
pub fn parse_alternative(
    name: &str,
    text: &str,
    folder: &MissionFolder,
) -> Result<Alternative, LoadErrors> {
    let _span = tracing::info_span!("load_alternative", file = name).entered();
    let mut errors = Errors { list: Vec::new() };
    let file = SourceFile {
        name: Arc::from(name),
    };
    let Some(raw) = parse_text::<RawAlternative>(&file, text, &mut errors) else {
        return Err(rejected(errors.list));
    };
    let alt = convert_alternative(raw, &file, &mut errors);
    validate::alternative_in(folder, &alt, &mut errors);
    alternative_result(alt, errors)
}

fn alternative_result(alt: Alternative, errors: Errors) -> Result<Alternative, LoadErrors> {
    if errors.list.is_empty() {
        tracing::debug!(alternative = %alt.name, refines = %alt.refines, "alternative loaded");
        Ok(alt)
    } else {
        Err(rejected(errors.list))
    }
}

/// The errors in file order, each once.
fn rejected(mut list: Vec<LoadError>) -> LoadErrors {
    list.sort_by(|a, b| a.loc.cmp(&b.loc));
    list.dedup();
    tracing::debug!(errors = list.len(), "rejected");
    LoadErrors(list)
}

fn load_alternative_file(path: &Path, errors: &mut Errors) -> Option<Alternative> {
    parse_file::<RawAlternative>(path, errors)
        .map(|(raw, file)| convert_alternative(raw, &file, errors))
}

fn alternative_files(dir: &Path, errors: &mut Errors) -> Vec<PathBuf> {
    let alt_dir = dir.join("alternatives");
    if !alt_dir.exists() {
        return Vec::new();
    }
    let entries = match std::fs::read_dir(&alt_dir) {
        Ok(entries) => entries,
        Err(err) => {
            errors.push(
                SourceFile::new(&alt_dir).whole(),
                ErrorKind::Read {
                    reason: err.to_string(),
                },
            );
            return Vec::new();
        }
    };
    let mut files: Vec<PathBuf> = entries
        .filter_map(Result::ok)
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|e| e == "yaml" || e == "yml"))
        .collect();
    files.sort();
    files
}

fn parse_file<T: DeserializeOwned>(path: &Path, errors: &mut Errors) -> Option<(T, SourceFile)> {
    let file = SourceFile::new(path);
    match crate::yaml::read(path, &file.name) {
        Ok(text) => parse_text(&file, &text, errors).map(|raw| (raw, file)),
        Err(err) => {
            errors.list.push(err);
            None
        }
    }
}

fn parse_text<T: DeserializeOwned>(
    file: &SourceFile,
    text: &str,
    errors: &mut Errors,
) -> Option<T> {
    match crate::yaml::parse(&file.name, text, FORMAT_DOC) {
        Ok(raw) => Some(raw),
        Err(err) => {
            errors.list.push(err);
            None
        }
    }
}

/// The document of the mission-folder format, named in shape errors.
const FORMAT_DOC: &str = "docs/mission-format.md";

/// Comma-separated names, or `(none)`.
pub(crate) fn join<'a>(names: impl IntoIterator<Item = &'a String>) -> String {
    let list: Vec<&str> = names.into_iter().map(String::as_str).collect();
    if list.is_empty() {
        "(none)".into()
    } else {
        list.join(", ")
    }
}
