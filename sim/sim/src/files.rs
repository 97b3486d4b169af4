//! Reading YAML files of the simulation (scenarios) with located errors, and
//! start poses given as a place or coordinates.

use std::path::Path;

use adaptask_mission::map::Map;
use serde::Deserialize;

use crate::error::SimError;

/// Reads a file into a string.
pub(crate) fn read(path: &Path) -> Result<String, SimError> {
    std::fs::read_to_string(path).map_err(|source| SimError::Read {
        path: path.to_path_buf(),
        source,
    })
}

/// Parses YAML text (marked-yaml, the mission loader's YAML crate); errors
/// carry `line:column`, unknown fields included.
pub(crate) fn parse_yaml<T: serde::de::DeserializeOwned>(
    path: &Path,
    text: &str,
) -> Result<T, SimError> {
    let options = marked_yaml::LoaderOptions::default().error_on_duplicate_keys(true);
    marked_yaml::from_yaml_with_options::<T>(0, text, options).map_err(|err| {
        let message = match &err {
            marked_yaml::FromYamlError::ParseYaml(inner) => inner.to_string(),
            marked_yaml::FromYamlError::FromNode(inner) => match inner.start_mark() {
                Some(mark) => format!("{}:{}: {inner}", mark.line(), mark.column()),
                None => inner.to_string(),
            },
        };
        SimError::Yaml {
            path: path.to_path_buf(),
            message,
        }
    })
}

/// An error located at `span` of file `path`.
pub(crate) fn located(path: &Path, span: &marked_yaml::Span, message: String) -> SimError {
    let marker = span.start();
    SimError::Located {
        loc: adaptask_mission::model::Loc {
            file: path.display().to_string().into(),
            line: marker.map_or(0, |m| m.line()),
            col: marker.map_or(0, |m| m.column()),
        },
        message,
    }
}

/// A pose in a scenario file: a place or coordinates; empty in a scenario's
/// robot list means "the robots.yaml pose".
#[derive(Debug, Clone, Default, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct PoseSpec {
    /// A place of the map.
    #[serde(default)]
    pub place: Option<String>,
    /// x, metres.
    #[serde(default)]
    pub x: Option<f64>,
    /// y, metres.
    #[serde(default)]
    pub y: Option<f64>,
    /// Heading, radians (default 0).
    #[serde(default)]
    pub theta: Option<f64>,
}

impl PoseSpec {
    /// The pose, or `None` when it names neither a place nor coordinates.
    pub fn as_pose(&self) -> Option<&PoseSpec> {
        (self.place.is_some() || self.x.is_some() || self.y.is_some()).then_some(self)
    }

    /// Resolves to (x, y, theta) against the map; `what` names the owner in errors.
    pub(crate) fn resolve(&self, map: &Map, what: &str) -> Result<(f64, f64, f64), String> {
        let theta = self.theta.unwrap_or(0.0);
        match (&self.place, self.x, self.y) {
            (Some(place), None, None) => map
                .places
                .get(place)
                .map(|p| (p.x, p.y, theta))
                .ok_or_else(|| format!("{what}: unknown place `{place}`")),
            (None, Some(x), Some(y)) => Ok((x, y, theta)),
            _ => Err(format!("{what}: give either `place` or both `x` and `y`")),
        }
    }
}
