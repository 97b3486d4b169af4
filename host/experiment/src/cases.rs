//! A case: its scenario file, what its observations read and the
//! alternative each decision expects; `cases.csv`, the sidecar listing them.

use std::path::{Path, PathBuf};

use crate::error::ExperimentError;
use crate::expect::Expected;
use crate::observe::View;
use crate::spec::ExperimentSpec;

/// The sidecar file beside generated scenarios.
pub const CASES_CSV: &str = "cases.csv";

/// One case of an experiment.
#[derive(Debug, Clone, PartialEq)]
pub struct CaseSpec {
    /// The scenario file's name (`case-001.yaml`).
    pub name: String,
    /// Where the scenario file is.
    pub path: PathBuf,
    /// The observations' values, in the experiment's order: before a run,
    /// those of the scenario's world once every move is made; in a run's
    /// result, those at the first decision.
    pub observed: Vec<String>,
    /// Per decision of the experiment, the expected outcome.
    pub expected: Vec<Expected>,
}

/// The expected outcome of every decision of `spec` when the observations
/// read `values` and the mission has the alternatives `loaded` accepts.
pub fn expectations(
    spec: &ExperimentSpec,
    values: &[String],
    loaded: &dyn Fn(&str) -> bool,
) -> Vec<Expected> {
    spec.decisions
        .iter()
        .map(|d| match d.expect(values, loaded) {
            Some(name) => Expected::Alternative(name),
            None => Expected::None,
        })
        .collect()
}

/// A CSV field, quoted when it needs to be.
pub(crate) fn quote(field: &str) -> String {
    if field.contains([',', '"', '\n']) {
        format!("\"{}\"", field.replace('"', "\"\""))
    } else {
        field.to_string()
    }
}

/// The expectation columns' headings: `expected` for one decision,
/// `expected <task>` for each of several.
pub(crate) fn expected_headings(spec: &ExperimentSpec, word: &str) -> Vec<String> {
    match spec.decisions.as_slice() {
        [_] => vec![word.to_string()],
        many => many.iter().map(|d| format!("{word} {}", d.task)).collect(),
    }
}

/// The header of `cases.csv`: the case, the observations, the expectations.
pub fn conditions_header(spec: &ExperimentSpec) -> String {
    let mut fields = vec!["case".to_string()];
    fields.extend(spec.observations.iter().map(|o| quote(&o.name)));
    fields.extend(expected_headings(spec, "expected"));
    fields.join(",")
}

impl CaseSpec {
    /// The case of a scenario whose world (once every move is made) is `view`.
    pub fn from_view(
        name: String,
        path: PathBuf,
        spec: &ExperimentSpec,
        map: &adaptask_mission::map::Map,
        view: &View,
    ) -> Self {
        let observed = view.read_all(map, &spec.observations);
        let expected = expectations(spec, &observed, &|_| true);
        Self {
            name,
            path,
            observed,
            expected,
        }
    }

    /// The conditions of the scenario file at `path` (the world it builds,
    /// its people once every scheduled move is made) and its expectations.
    pub fn from_scenario(
        mission_dir: &Path,
        spec: &ExperimentSpec,
        path: &Path,
    ) -> Result<Self, ExperimentError> {
        let (world, scenario) =
            adaptask_sim::world_spec(mission_dir, path).map_err(|e| ExperimentError::Invalid {
                path: path.to_path_buf(),
                reason: e.to_string(),
            })?;
        let name = path
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        let view = View::settled(
            &world.humans,
            View::objects_of(&world.map),
            &scenario.facts(),
        );
        Ok(Self::from_view(
            name,
            path.to_path_buf(),
            spec,
            &world.map,
            &view,
        ))
    }

    /// The expected outcome of decision `i`.
    pub fn expected_alternative(&self, i: usize) -> Option<&str> {
        self.expected.get(i).and_then(Expected::alternative)
    }

    /// The case as the world is at the moment of its decisions: `observed`
    /// there, and each decision's expectation among the alternatives
    /// `loaded` then (`moments[i]`: the observations at decision `i`, if it
    /// was reached; a decision not reached keeps the values before the run).
    pub fn at_decisions(
        &self,
        spec: &ExperimentSpec,
        moments: &[Option<Vec<String>>],
        loaded: &dyn Fn(&str) -> bool,
    ) -> Self {
        let mut case = self.clone();
        if let Some(first) = moments.iter().flatten().next() {
            case.observed = first.clone();
        }
        case.expected = spec
            .decisions
            .iter()
            .enumerate()
            .map(|(i, d)| {
                let values = moments
                    .get(i)
                    .and_then(Option::as_ref)
                    .unwrap_or(&self.observed);
                match d.expect(values, loaded) {
                    Some(name) => Expected::Alternative(name),
                    None => Expected::None,
                }
            })
            .collect();
        case
    }

    /// One line of `cases.csv`.
    pub fn csv_conditions(&self) -> String {
        let mut fields = vec![quote(&self.name)];
        fields.extend(self.observed.iter().map(|v| quote(v)));
        fields.extend(self.expected.iter().map(|e| quote(&e.to_string())));
        fields.join(",")
    }

    /// A one-line description (the scenario's `description`): the
    /// experiment's template with each `{observation}` replaced by its
    /// words for the value (or the value), else `name value, …`.
    pub fn describe(&self, spec: &ExperimentSpec) -> String {
        let word = |i: usize| -> String {
            let value = self.observed.get(i).map_or("", String::as_str);
            spec.words
                .get(i)
                .and_then(|w| w.iter().find(|(v, _)| v == value))
                .map_or_else(|| value.to_string(), |(_, t)| t.clone())
        };
        match &spec.description {
            Some(template) => {
                let mut out = String::new();
                let mut rest = template.as_str();
                while let Some(open) = rest.find('{') {
                    out.push_str(&rest[..open]);
                    let Some(len) = rest[open..].find('}') else {
                        break;
                    };
                    let name = &rest[open + 1..open + len];
                    match spec.observation(name) {
                        Some(i) => out.push_str(&word(i)),
                        None => out.push_str(&rest[open..=open + len]),
                    }
                    rest = &rest[open + len + 1..];
                }
                out.push_str(rest);
                out
            }
            None => spec
                .observations
                .iter()
                .enumerate()
                .map(|(i, o)| format!("{} {}", o.name, word(i)))
                .collect::<Vec<_>>()
                .join(", "),
        }
    }
}

/// The cases of a folder of scenario files (`*.yaml`, by name), each with
/// the observations of its world and its expectations.
pub fn read_cases_dir(mission_dir: &Path, dir: &Path) -> Result<Vec<CaseSpec>, ExperimentError> {
    let folder = crate::load_folder(mission_dir)?;
    let spec = ExperimentSpec::load(mission_dir, &folder)?;
    read_scenarios(mission_dir, &spec, dir, None)
}

/// [`read_cases_dir`] for a loaded experiment, on `workers` threads
/// (`None`: one per core).
pub fn read_scenarios(
    mission_dir: &Path,
    spec: &ExperimentSpec,
    dir: &Path,
    workers: Option<usize>,
) -> Result<Vec<CaseSpec>, ExperimentError> {
    let files = adaptask_run::scenario_files(dir).map_err(|e| ExperimentError::Io {
        path: dir.to_path_buf(),
        reason: e.to_string(),
    })?;
    crate::workers::map(workers, files.len(), |i| {
        CaseSpec::from_scenario(mission_dir, spec, &files[i])
    })
}
