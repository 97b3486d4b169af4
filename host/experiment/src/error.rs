//! [`ExperimentError`].

use std::path::PathBuf;

use crate::spec::Problem;

/// What can go wrong generating or running an experiment.
#[derive(Debug, thiserror::Error)]
pub enum ExperimentError {
    /// A file could not be read or written.
    #[error("{}: {reason}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// Why.
        reason: String,
    },
    /// A file is malformed.
    #[error("{}: {reason}", path.display())]
    Invalid {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        reason: String,
    },
    /// The mission folder does not load or lacks what generation needs.
    #[error("mission {}: {reason}", dir.display())]
    Mission {
        /// The mission folder.
        dir: PathBuf,
        /// What is wrong.
        reason: String,
    },
    /// The mission folder has no `experiment.yaml`.
    #[error(
        "{} has no experiment.yaml, which `adaptask experiment` and `adaptask scenarios` read: it says what varies from case to case and which alternative each case expects. Write {}: `decisions` (each adaptable task with its `rules`: `when` observations read values, `expect` an alternative), `observe` (what the rules read of the world at the moment of the decision) and the factors to vary (`people`, `factors`, `knowledge`, `objects`, `robots`). See docs/experiment.md (\"experiment.yaml\"); missions/food-delivery/experiment.yaml is an example",
        dir.display(),
        dir.join(crate::spec::EXPERIMENT_FILE).display()
    )]
    NoExperimentFile {
        /// The mission folder.
        dir: PathBuf,
    },
    /// `experiment.yaml` has problems, each located.
    #[error("{}", render_problems(path, problems))]
    ExperimentFile {
        /// The file.
        path: PathBuf,
        /// Every problem found, in file order.
        problems: Vec<Problem>,
    },
    /// No free start pose was found.
    #[error("case {case}: no free spot found for {what} after {tries} tries")]
    NoFreeSpot {
        /// The case number.
        case: usize,
        /// What was being placed.
        what: String,
        /// How many tries.
        tries: usize,
    },
    /// A run could not be set up or stepped.
    #[error("case {case}: {reason}")]
    Run {
        /// The case file name.
        case: String,
        /// Why.
        reason: String,
    },
}

/// `file:line:col: message`, one problem a line.
fn render_problems(path: &std::path::Path, problems: &[Problem]) -> String {
    problems
        .iter()
        .map(|p| {
            if p.line == 0 {
                format!("{}: {}", path.display(), p.message)
            } else {
                format!("{}:{}:{}: {}", path.display(), p.line, p.col, p.message)
            }
        })
        .collect::<Vec<_>>()
        .join("\n")
}
