//! Reading YAML files of the simulation (scenarios) with located errors, and
//! start poses given as a place or coordinates.

use std::path::Path;

use adaptask_mission::map::Map;
use adaptask_mission::{ErrorKind, LoadError, yaml};
use serde::Deserialize;

use crate::error::SimError;

/// Reads and parses a YAML file of the simulation as the mission loader
/// reads its own ([`yaml::read`], [`yaml::parse`]): bounded size, UTF-8, one
/// document, no coercion, located errors.
pub(crate) fn load_yaml<T: serde::de::DeserializeOwned>(path: &Path) -> Result<T, SimError> {
    let name = path.display().to_string();
    let text = yaml::read(path, &name).map_err(load_error)?;
    parse_yaml(path, &text)
}

/// Parses YAML text named by `path`; errors carry `file:line:col`.
pub(crate) fn parse_yaml<T: serde::de::DeserializeOwned>(
    path: &Path,
    text: &str,
) -> Result<T, SimError> {
    yaml::parse(&path.display().to_string(), text, FORMAT_DOC).map_err(load_error)
}

/// The document of the scenario format, named in shape errors.
const FORMAT_DOC: &str = "docs/scenario-format.md";

/// A located error of the mission loader's YAML layer as the simulation's.
fn load_error(err: LoadError) -> SimError {
    let message = match err.kind {
        // Without the mission loader's hint about the folder's four files.
        ErrorKind::Read { reason } => format!("cannot read the file ({reason})"),
        other => other.to_string(),
    };
    SimError::Located {
        loc: err.loc,
        message,
    }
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
    #[serde(default, deserialize_with = "yaml::coordinate_opt")]
    pub x: Option<f64>,
    /// y, metres.
    #[serde(default, deserialize_with = "yaml::coordinate_opt")]
    pub y: Option<f64>,
    /// Heading, radians (default 0).
    #[serde(default, deserialize_with = "yaml::finite_opt")]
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
