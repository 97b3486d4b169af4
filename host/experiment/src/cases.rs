//! A case: its scenario file, its conditions at the moment of the decision
//! and its expected alternative; `cases.csv`, the sidecar listing them.

use std::path::{Path, PathBuf};

use adaptask_mission::map::Map;
use adaptask_sim::HumanSpec;
use adaptask_sim_ipc::{HumanKind, HumanPosture, HumanStatus};

use crate::decision::{Company, DecisionTable, Mobility};
use crate::error::ExperimentError;

/// The sidecar file beside generated scenarios.
pub const CASES_CSV: &str = "cases.csv";

/// Who keeps the patient company (generation's choice).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Companion {
    /// Nobody.
    None,
    /// A visitor.
    Visitor,
    /// A nurse.
    Nurse,
}

impl Companion {
    /// The person's id and kind in the scenario file.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::None => "none",
            Self::Visitor => "visitor",
            Self::Nurse => "nurse",
        }
    }

    /// The simulator's kind of person, if any.
    pub fn kind(self) -> Option<HumanKind> {
        match self {
            Self::None => None,
            Self::Visitor => Some(HumanKind::Visitor),
            Self::Nurse => Some(HumanKind::Nurse),
        }
    }
}

/// One case of an experiment.
#[derive(Debug, Clone, PartialEq)]
pub struct CaseSpec {
    /// The scenario file's name (`case-001.yaml`).
    pub name: String,
    /// Where the scenario file is (empty before it is written).
    pub path: PathBuf,
    /// The patient's clinical state.
    pub mobility: Mobility,
    /// The patient's posture.
    pub posture: HumanPosture,
    /// Visitors and nurses in the room, by kind (`none`, `visitor`, `nurse+visitor`).
    pub companions: String,
    /// Whether the patient is alone.
    pub company: Company,
    /// The decision table's alternative.
    pub expected: String,
}

/// The companions among the kinds of people in the room (`none`,
/// `visitor`, `nurse+visitor`) and whether the patient has company.
fn company_of(in_room: impl Iterator<Item = HumanKind>) -> (String, Company) {
    let mut present: Vec<&str> = in_room
        .filter(|k| matches!(k, HumanKind::Visitor | HumanKind::Nurse))
        .map(|k| k.as_str())
        .collect();
    present.sort_unstable();
    present.dedup();
    if present.is_empty() {
        ("none".into(), Company::Alone)
    } else {
        (present.join("+"), Company::Accompanied)
    }
}

/// The header of `cases.csv`.
pub fn conditions_header() -> String {
    "case,mobility,posture,companions,company,expected".to_string()
}

impl CaseSpec {
    /// The conditions of a world's people and the decision table's answer
    /// (`None`: no patient, or no rule holds).
    pub fn from_world(
        name: String,
        map: &Map,
        table: &DecisionTable,
        humans: &[HumanSpec],
    ) -> Option<Self> {
        let patient = humans.iter().find(|h| h.id == table.patient)?;
        let mobility = match patient.status {
            HumanStatus::SelfSufficient => Mobility::SelfSufficient,
            HumanStatus::NeedsHelp => Mobility::NeedsHelp,
            HumanStatus::Bedridden => Mobility::Bedridden,
            _ => return None,
        };
        let room = map.rooms.get(&table.room)?;
        let (companions, company) = company_of(
            humans
                .iter()
                .filter(|h| room.contains(h.x, h.y))
                .map(|h| h.kind),
        );
        let expected = table.expect(mobility, company)?.to_string();
        Some(Self {
            name,
            path: PathBuf::new(),
            mobility,
            posture: patient.posture,
            companions,
            company,
            expected,
        })
    }

    /// The conditions of the scenario file at `path` (the world it builds,
    /// its people once every scheduled move is made: where they are when the
    /// carrier decides), with the decision table's answer.
    pub fn from_scenario(
        mission_dir: &Path,
        table: &DecisionTable,
        path: &Path,
    ) -> Result<Self, ExperimentError> {
        let (spec, _) =
            adaptask_sim::world_spec(mission_dir, path).map_err(|e| ExperimentError::Invalid {
                path: path.to_path_buf(),
                reason: e.to_string(),
            })?;
        let name = path
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        let people = adaptask_sim::settled_humans(&spec.humans);
        let mut case = Self::from_world(name, &spec.map, table, &people).ok_or_else(|| {
            ExperimentError::Invalid {
                path: path.to_path_buf(),
                reason: format!(
                    "no expected alternative: no person `{}` with a clinical state, or no rule of the decision table holds",
                    table.patient
                ),
            }
        })?;
        case.path = path.to_path_buf();
        Ok(case)
    }

    /// The expected alternative (`None`: none of the loaded alternatives
    /// is expected, so the right answer is "no applicable alternative").
    pub fn expected_alternative(&self) -> Option<&str> {
        (!self.expected.is_empty()).then_some(self.expected.as_str())
    }

    /// The case as the world is at the moment of the decision: `in_room`
    /// are the people perceived in the decision table's room then (with
    /// perfect sensing); company and the expected alternative (among the
    /// alternatives `loaded` then) follow from them. The clinical state is
    /// the scenario's.
    pub fn at_decision(
        &self,
        table: &DecisionTable,
        in_room: &[adaptask_sim::perception::PerceivedHuman],
        loaded: &dyn Fn(&str) -> bool,
    ) -> Self {
        let (companions, company) = company_of(in_room.iter().map(|h| h.kind));
        let mut case = self.clone();
        case.companions = companions;
        case.company = company;
        case.expected = table
            .expect_among(self.mobility, company, loaded)
            .unwrap_or_default()
            .to_string();
        case
    }

    /// One line of `cases.csv`.
    pub fn csv_conditions(&self) -> String {
        format!(
            "{},{},{},{},{},{}",
            self.name,
            self.mobility.as_str(),
            self.posture.as_str(),
            self.companions,
            self.company.as_str(),
            self.expected
        )
    }

    /// A one-line description (the scenario's `description`).
    pub fn describe(&self) -> String {
        let who = match self.companions.as_str() {
            "none" => "alone".to_string(),
            other => format!("with {} in the room", other.replace('+', " and ")),
        };
        format!(
            "{} inpatient {}, {who}",
            self.mobility.as_str(),
            self.posture.as_str()
        )
    }
}

/// The cases of a folder of scenario files (`*.yaml`, by name), each with
/// the conditions of its world and the decision table's alternative.
pub fn read_cases_dir(mission_dir: &Path, dir: &Path) -> Result<Vec<CaseSpec>, ExperimentError> {
    let table = DecisionTable::load(mission_dir)?;
    let files = adaptask_run::scenario_files(dir).map_err(|e| ExperimentError::Io {
        path: dir.to_path_buf(),
        reason: e.to_string(),
    })?;
    files
        .iter()
        .map(|p| CaseSpec::from_scenario(mission_dir, &table, p))
        .collect()
}
