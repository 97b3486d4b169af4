//! Scenario files (`missions/<m>/scenarios/*.yaml`): seed, robots and their
//! start poses, people and their states, objects, facts of the records and
//! what the run must choose. See `docs/scenario-format.md`.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use marked_yaml::Spanned;
use serde::Deserialize;

use adaptask_mission::yaml;
use adaptask_sim_ipc::HumanKind;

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
    /// People in the world, each located (for errors about the person).
    #[serde(default)]
    pub people: Vec<Spanned<PersonSpec>>,
    /// Object states.
    #[serde(default)]
    pub objects: ObjectsSpec,
    /// Facts of the hospital's records (`resident.conditions: diabetes`),
    /// which join the clinical records every robot is sent; each value
    /// located, for errors.
    #[serde(default)]
    pub knowledge: BTreeMap<String, Spanned<String>>,
    /// What the run must choose at each adaptable task named: an
    /// alternative, or no applicable one (`none`); each located, for errors.
    #[serde(default)]
    pub expect: BTreeMap<String, Spanned<Expected>>,
}

/// What a scenario expects the run to choose at an adaptable task.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Expected {
    /// This alternative.
    Alternative(String),
    /// No applicable alternative (`none`): no trigger holds and there is no default.
    NoAlternative,
}

impl Expected {
    /// The alternative's name (`None` for no applicable alternative).
    pub fn alternative(&self) -> Option<&str> {
        match self {
            Self::Alternative(name) => Some(name),
            Self::NoAlternative => None,
        }
    }
}

impl<'de> Deserialize<'de> for Expected {
    fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let name = String::deserialize(deserializer)?;
        Ok(match name.as_str() {
            "none" => Self::NoAlternative,
            _ => Self::Alternative(name),
        })
    }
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
    /// Authorised laboratory personnel.
    Technician,
    /// A resident of a nursing home.
    Resident,
    /// A caregiver of a nursing home.
    Caregiver,
    /// A receptionist.
    Receptionist,
    /// The professional managing the hospital entrance.
    EntranceManager,
    /// The healthcare operator in a ward who receives a person.
    HealthcareOperator,
    /// A pharmacist.
    Pharmacist,
}

impl PersonKind {
    /// The simulation's kind of person.
    pub fn human_kind(self) -> HumanKind {
        match self {
            Self::Inpatient => HumanKind::Inpatient,
            Self::Visitor => HumanKind::Visitor,
            Self::Nurse => HumanKind::Nurse,
            Self::KitchenAssistant => HumanKind::KitchenAssistant,
            Self::Technician => HumanKind::Technician,
            Self::Resident => HumanKind::Resident,
            Self::Caregiver => HumanKind::Caregiver,
            Self::Receptionist => HumanKind::Receptionist,
            Self::EntranceManager => HumanKind::EntranceManager,
            Self::HealthcareOperator => HumanKind::HealthcareOperator,
            Self::Pharmacist => HumanKind::Pharmacist,
        }
    }
}

/// How a scenario file gives a person's mobility (the record
/// `<id>.mobility`): the field's name and whether the person must have one.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct MobilityField {
    /// `state` or `mobility`.
    pub name: &'static str,
    /// Whether a person of the kind must give it.
    pub required: bool,
}

/// The field that carries the mobility of a person of `kind` in a scenario
/// file: an inpatient's required `state`, anybody else's optional `mobility`.
pub fn mobility_field(kind: HumanKind) -> MobilityField {
    if kind == HumanKind::Inpatient {
        MobilityField {
            name: "state",
            required: true,
        }
    } else {
        MobilityField {
            name: "mobility",
            required: false,
        }
    }
}

/// The inpatient's clinical state, and any person's `mobility`.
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
    #[serde(deserialize_with = "yaml::coordinate")]
    pub x: f64,
    /// y, metres.
    #[serde(deserialize_with = "yaml::coordinate")]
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
    /// Mobility of a person who is not an inpatient (a resident, a visitor):
    /// the clinical record's `<id>.mobility`, as `state` is an inpatient's.
    #[serde(default)]
    pub mobility: Option<Spanned<InpatientState>>,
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

/// The scenario's `objects:`: overrides of map.yaml's objects by name.
#[derive(Debug, Clone, Default)]
pub struct ObjectsSpec {
    /// Overrides of map.yaml's objects, by name, each located.
    pub data: BTreeMap<String, Spanned<ObjectOverride>>,
}

/// A data object's start as a scenario sets it: `lab_status: arm-busy`
/// (a state) or `sample: { state: with-nurse, holder: nurse_1 }`.
#[derive(Debug, Clone, Default, PartialEq, Eq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ObjectOverride {
    /// The state it starts in (absent: map.yaml's).
    #[serde(default)]
    pub state: Option<String>,
    /// Who or what holds it: a robot or person of the scenario, or a place
    /// (absent: map.yaml's).
    #[serde(default)]
    pub holder: Option<String>,
}

impl<'de> Deserialize<'de> for ObjectsSpec {
    fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct Entries;
        impl<'de> serde::de::Visitor<'de> for Entries {
            type Value = ObjectsSpec;
            fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str("a mapping of objects to their states")
            }
            fn visit_map<A: serde::de::MapAccess<'de>>(
                self,
                mut map: A,
            ) -> Result<ObjectsSpec, A::Error> {
                let mut out = ObjectsSpec::default();
                while let Some(key) = map.next_key::<String>()? {
                    let entry: Spanned<Override> = map.next_value()?;
                    let span = *entry.span();
                    out.data.insert(key, Spanned::new(span, entry.0.clone()));
                }
                Ok(out)
            }
        }
        deserializer.deserialize_map(Entries)
    }
}

/// [`ObjectOverride`] written as a state alone or in full.
#[derive(Debug, Clone)]
struct Override(ObjectOverride);

impl<'de> Deserialize<'de> for Override {
    fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct Entry;
        impl<'de> serde::de::Visitor<'de> for Entry {
            type Value = Override;
            fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str("a state, or `{ state, holder }`")
            }
            fn visit_str<E: serde::de::Error>(self, v: &str) -> Result<Override, E> {
                Ok(Override(ObjectOverride {
                    state: Some(v.to_string()),
                    holder: None,
                }))
            }
            fn visit_map<A: serde::de::MapAccess<'de>>(
                self,
                mut map: A,
            ) -> Result<Override, A::Error> {
                let mut out = ObjectOverride::default();
                while let Some(key) = map.next_key::<String>()? {
                    let value: String = map.next_value()?;
                    match key.as_str() {
                        "state" => out.state = Some(value),
                        "holder" => out.holder = Some(value),
                        // `{ <state>: <holder> }`: an older scenario form.
                        state if state.contains('-') => {
                            return Err(serde::de::Error::custom(format!(
                                "`{{ {state}: {value} }}` is not an object's start; write `{{ state: {state}, holder: {value} }}`"
                            )));
                        }
                        other => {
                            return Err(serde::de::Error::unknown_field(
                                other,
                                &["state", "holder"],
                            ));
                        }
                    }
                }
                Ok(Override(out))
            }
        }
        deserializer.deserialize_any(Entry)
    }
}

/// A scenario with the path it came from (for error messages).
#[derive(Debug, Clone)]
pub struct ScenarioFile {
    /// Where it was read from.
    pub path: PathBuf,
    /// Its content.
    pub scenario: Scenario,
}

/// Parses a scenario file; unknown fields and bad values are errors with
/// `file:line:col` (the file is read as the mission loader reads its files:
/// at most [`yaml::MAX_FILE_BYTES`], UTF-8, one document).
pub fn load_scenario(path: &Path) -> Result<ScenarioFile, SimError> {
    let scenario: Scenario = files::load_yaml(path)?;
    check(path, &scenario)?;
    Ok(ScenarioFile {
        path: path.to_path_buf(),
        scenario,
    })
}

/// Parses scenario text (`origin` names it in errors), as [`load_scenario`] parses a file.
pub fn parse_scenario(origin: &Path, text: &str) -> Result<Scenario, SimError> {
    let scenario: Scenario = files::parse_yaml(origin, text)?;
    check(origin, &scenario)?;
    Ok(scenario)
}

fn check(path: &Path, scenario: &Scenario) -> Result<(), SimError> {
    let mut seen: BTreeMap<&str, &Spanned<PersonSpec>> = BTreeMap::new();
    for person in &scenario.people {
        let at = |message: String| files::located(path, person.span(), message);
        if let Some(first) = seen.insert(person.id.as_str(), person) {
            return Err(at(format!(
                "person `{}` appears twice (first at line {}); give each person their own id",
                person.id,
                first.span().start().map_or(0, |m| m.line())
            )));
        }
        if person.id.is_empty() {
            return Err(at("a person's `id` is empty; give them a name".into()));
        }
        match (person.kind, person.state) {
            (PersonKind::Inpatient, None) => {
                return Err(at(format!(
                    "person `{}`: an inpatient needs `state` (self-sufficient, needs-help or bedridden)",
                    person.id
                )));
            }
            (PersonKind::Inpatient, Some(_)) | (_, None) => {}
            (_, Some(_)) => {
                return Err(at(format!(
                    "person `{}`: only an inpatient has a `state`; give anybody else a `mobility`",
                    person.id
                )));
            }
        }
        if let Some(mobility) = &person.mobility
            && person.kind == PersonKind::Inpatient
        {
            return Err(files::located(
                path,
                mobility.span(),
                format!(
                    "person `{}`: an inpatient's mobility is its `state`; remove `mobility`",
                    person.id
                ),
            ));
        }
        if person.position.is_some() == person.place.is_some() {
            return Err(at(format!(
                "person `{}`: give exactly one of `position` and `place`",
                person.id
            )));
        }
    }
    for (key, value) in &scenario.knowledge {
        if key.is_empty() || key.chars().any(char::is_whitespace) {
            return Err(files::located(
                path,
                value.span(),
                format!(
                    "knowledge key `{key}` is not a key; write `<subject>.<fact>` without spaces (e.g. `resident.conditions`)"
                ),
            ));
        }
        let from_person = scenario.people.iter().find(|p| {
            (p.state.is_some() || p.mobility.is_some()) && *key == format!("{}.mobility", p.id)
        });
        if let Some(person) = from_person {
            return Err(files::located(
                path,
                value.span(),
                format!(
                    "knowledge `{key}` is also given by person `{}`'s {}; give it once",
                    person.id,
                    if person.state.is_some() {
                        "`state`"
                    } else {
                        "`mobility`"
                    }
                ),
            ));
        }
    }
    for (task, expected) in &scenario.expect {
        if expected.alternative() == Some("") {
            return Err(files::located(
                path,
                expected.span(),
                format!("`expect` for `{task}`: name an alternative, or `none`"),
            ));
        }
    }
    Ok(())
}

impl Scenario {
    /// The facts of `knowledge:`, as the robots are sent them.
    pub fn facts(&self) -> BTreeMap<String, String> {
        self.knowledge
            .iter()
            .map(|(k, v)| (k.clone(), v.to_string()))
            .collect()
    }

    /// The alternative the run must choose at `task`: `Some(None)` for no
    /// applicable alternative, `None` when the scenario does not say.
    pub fn expected(&self, task: &str) -> Option<Option<&str>> {
        self.expect.get(task).map(|e| e.alternative())
    }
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
    fn an_object_on_a_robot_parses_and_the_old_meal_form_says_what_to_write() {
        let text = "seed: 3\nobjects:\n  meal: { state: on-tray, holder: turtlebot1 }\n  bed_table: unfolded\n";
        let s = parse_scenario(Path::new("s.yaml"), text).expect("parses");
        let meal = &*s.objects.data["meal"];
        assert_eq!(
            (meal.state.as_deref(), meal.holder.as_deref()),
            (Some("on-tray"), Some("turtlebot1"))
        );
        assert_eq!(
            s.objects.data["bed_table"].state.as_deref(),
            Some("unfolded")
        );
        let old = "seed: 3\nobjects:\n  meal: { on-tray: turtlebot1 }\n";
        let err = parse_scenario(Path::new("s.yaml"), old).expect_err("the old form");
        assert!(
            err.to_string()
                .contains("write `{ state: on-tray, holder: turtlebot1 }`"),
            "{err}"
        );
    }
}
