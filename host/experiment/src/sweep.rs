//! `--sensing-noise P1,P2,…`: the same cases at several sensing-noise
//! levels, one [`ExperimentTable`] per level, and the selection accuracy
//! against the noise.

use std::fmt::Write as _;
use std::path::Path;

use crate::cases::CaseSpec;
use crate::chart::AccuracyPoint;
use crate::error::ExperimentError;
use crate::experiment::{ExperimentOptions, run_cases};
use crate::spec::ExperimentSpec;
use crate::table::ExperimentTable;

/// One table per sensing-noise level, in the order asked.
#[derive(Debug, Clone, PartialEq)]
pub struct NoiseSweep {
    /// The tables, one per level.
    pub tables: Vec<ExperimentTable>,
}

/// Runs `cases` once per level of `noise` (each checked to be in 0..=1).
pub fn run_noise_sweep(
    mission_dir: &Path,
    cases: &[CaseSpec],
    options: &ExperimentOptions,
    noise: &[f64],
) -> Result<NoiseSweep, ExperimentError> {
    let folder = crate::load_folder(mission_dir)?;
    let spec = ExperimentSpec::load(mission_dir, &folder)?;
    sweep_cases(mission_dir, &folder, &spec, cases, options, noise)
}

/// [`run_noise_sweep`] for a loaded folder and experiment.
pub fn sweep_cases(
    mission_dir: &Path,
    folder: &adaptask_mission::MissionFolder,
    spec: &ExperimentSpec,
    cases: &[CaseSpec],
    options: &ExperimentOptions,
    noise: &[f64],
) -> Result<NoiseSweep, ExperimentError> {
    let tables = noise
        .iter()
        .map(|&p| {
            let options = ExperimentOptions {
                sensing_noise: p,
                ..options.clone()
            };
            run_cases(mission_dir, folder, spec, cases, &options)
        })
        .collect::<Result<_, _>>()?;
    Ok(NoiseSweep { tables })
}

impl NoiseSweep {
    /// Correct selections over decided cases, per level.
    pub fn accuracy(&self) -> Vec<AccuracyPoint> {
        self.tables
            .iter()
            .map(|t| {
                let c = t.counts();
                let decided = c.adaptation_successes + c.adaptation_failures;
                AccuracyPoint {
                    noise: t.sensing_noise,
                    correct: c.adaptation_successes,
                    decided,
                }
            })
            .collect()
    }

    /// One line per level: accuracy, completions, wall time.
    pub fn render(&self) -> String {
        let mut out = String::from("selection accuracy against sensing noise\n");
        let _ = writeln!(
            out,
            "{:>8} {:>8} {:>8} {:>9} {:>10} {:>8}",
            "P", "correct", "decided", "accuracy", "completed", "wall s"
        );
        for (t, a) in self.tables.iter().zip(self.accuracy()) {
            let _ = writeln!(
                out,
                "{:>8} {:>8} {:>8} {:>8.1}% {:>10} {:>8.2}",
                a.noise,
                a.correct,
                a.decided,
                100.0 * a.fraction(),
                t.counts().completed,
                t.wall.as_secs_f64()
            );
        }
        out
    }

    /// Every level's per-case rows under one header.
    pub fn csv(&self) -> String {
        let mut out = self
            .tables
            .first()
            .map(ExperimentTable::csv_header)
            .unwrap_or_default();
        for t in &self.tables {
            out.push_str(&t.csv_rows());
        }
        out
    }
}
