//! Scenario files (`missions/<m>/scenarios/*.yaml`): seed, robots and their
//! start poses, people and their states, objects. See `docs/scenario-format.md`.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use marked_yaml::Spanned;
use serde::Deserialize;

use crate::error::SimError;
use crate::files::{self, PoseSpec};
use crate::schedule::MoveSpec;

/// A parsed scenario file.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    /// Seed of every random choice in the run.
    pub seed: u64,
    /// Free text.
    #[serde(default)]
    pub description: Option<String>,
    /// Robots present (ids of robots.yaml) with optional start-pose overrides
    /// (located, for errors about the pose); absent = every robot of
    /// robots.yaml at its own pose.
    #[serde(default)]
    pub robots: Option<BTreeMap<String, Spanned<PoseSpec>>>,
    /// People in the world.
    #[serde(default)]
    pub people: Vec<PersonSpec>,
    /// Object states.
    #[serde(default)]
    pub objects: ObjectsSpec,
}

/// What kind of person.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum PersonKind {
    /// The patient.
    Inpatient,
    /// A visitor.
    Visitor,
    /// A nurse.
    Nurse,
    /// Kitchen staff.
    KitchenAssistant,
}

/// The inpatient's clinical state.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
pub enum InpatientState {
    /// Eats alone.
    SelfSufficient,
    /// Needs help.
    NeedsHelp,
    /// Cannot leave the bed.
    Bedridden,
}

/// Where a person is.
#[derive(Debug, Clone, Copy, Default, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
pub enum Posture {
    /// Standing (default).
    #[default]
    Standing,
    /// In bed.
    InBed,
    /// By the table.
    ByTable,
}

/// A point.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Point {
    /// x, metres.
    pub x: f64,
    /// y, metres.
    pub y: f64,
}

/// A person.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PersonSpec {
    /// Unique id, e.g. `inpatient`.
    pub id: String,
    /// Kind.
    pub kind: PersonKind,
    /// Clinical state (inpatients only, required for them).
    #[serde(default)]
    pub state: Option<InpatientState>,
    /// Posture.
    #[serde(default)]
    pub posture: Posture,
    /// Position (or `place`).
    #[serde(default)]
    pub position: Option<Point>,
    /// A place of the map (or `position`).
    #[serde(default)]
    pub place: Option<String>,
    /// Timed moves: entering, walking, leaving (see `docs/scenario-format.md`).
    #[serde(default)]
    pub schedule: Vec<Spanned<MoveSpec>>,
}

/// The meal's start state.
#[derive(Debug, Clone, Default, Deserialize, PartialEq)]
#[serde(rename_all = "kebab-case")]
pub enum MealSpec {
    /// In the kitchen (default).
    #[default]
    InKitchen,
    /// On the tray of this robot.
    OnTray(String),
    /// On the patient table.
    OnTable,
    /// On the (unfolded) bed table.
    OnBedTable,
}

/// The bed table's start state.
#[derive(Debug, Clone, Copy, Default, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
pub enum BedTableSpec {
    /// Folded away (default).
    #[default]
    Folded,
    /// Unfolded over the bed.
    Unfolded,
}

/// Object states.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ObjectsSpec {
    /// The meal.
    #[serde(default)]
    pub meal: MealSpec,
    /// The bed table.
    #[serde(default)]
    pub bed_table: BedTableSpec,
}

/// A scenario with the path it came from (for error messages).
#[derive(Debug, Clone)]
pub struct ScenarioFile {
    /// Where it was read from.
    pub path: PathBuf,
    /// Its content.
    pub scenario: Scenario,
}

/// Parses a scenario file; unknown fields and bad values are errors with line:column.
pub fn load_scenario(path: &Path) -> Result<ScenarioFile, SimError> {
    let scenario: Scenario = files::parse_yaml(path, &files::read(path)?)?;
    check(path, &scenario)?;
    Ok(ScenarioFile {
        path: path.to_path_buf(),
        scenario,
    })
}

/// Parses scenario text (`origin` names it in errors).
pub fn parse_scenario(origin: &Path, text: &str) -> Result<Scenario, SimError> {
    let scenario: Scenario = files::parse_yaml(origin, text)?;
    check(origin, &scenario)?;
    Ok(scenario)
}

fn check(path: &Path, scenario: &Scenario) -> Result<(), SimError> {
    let mut seen = std::collections::BTreeSet::new();
    for person in &scenario.people {
        if !seen.insert(person.id.as_str()) {
            return Err(SimError::invalid(
                path,
                format!("person `{}` appears twice", person.id),
            ));
        }
        match (person.kind, person.state) {
            (PersonKind::Inpatient, None) => {
                return Err(SimError::invalid(
                    path,
                    format!(
                        "person `{}`: an inpatient needs `state` (self-sufficient, needs-help or bedridden)",
                        person.id
                    ),
                ));
            }
            (PersonKind::Inpatient, Some(_)) | (_, None) => {}
            (_, Some(_)) => {
                return Err(SimError::invalid(
                    path,
                    format!("person `{}`: only an inpatient has a `state`", person.id),
                ));
            }
        }
        if person.position.is_some() == person.place.is_some() {
            return Err(SimError::invalid(
                path,
                format!(
                    "person `{}`: give exactly one of `position` and `place`",
                    person.id
                ),
            ));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unknown_field_is_reported_with_its_line() {
        let text =
            "seed: 1\npeople:\n  - id: a\n    kind: visitor\n    place: home\n    colour: red\n";
        let err = parse_scenario(Path::new("s.yaml"), text).expect_err("unknown field");
        let message = err.to_string();
        assert!(message.contains("colour"), "{message}");
        assert!(message.contains('6'), "line number missing: {message}");
    }

    #[test]
    fn inpatient_needs_a_state() {
        let text = "seed: 1\npeople:\n  - id: p\n    kind: inpatient\n    place: home\n";
        let err = parse_scenario(Path::new("s.yaml"), text).expect_err("no state");
        assert!(err.to_string().contains("needs `state`"));
    }

    #[test]
    fn meal_on_tray_parses() {
        let text = "seed: 3\nobjects:\n  meal: { on-tray: turtlebot1 }\n  bed_table: unfolded\n";
        let s = parse_scenario(Path::new("s.yaml"), text).expect("valid");
        assert_eq!(s.objects.meal, MealSpec::OnTray("turtlebot1".into()));
        assert_eq!(s.objects.bed_table, BedTableSpec::Unfolded);
    }
}
