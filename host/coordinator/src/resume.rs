//! A [`Journal`] attached to a coordinator: with a journal opened to resume,
//! its deploys and retracts are applied to the mission before the coalition
//! is formed, all or nothing; from then on every accepted change, the
//! coalition and every decision are recorded.
//!
//! Decision (issue 17, first part): a resumed coordinator starts the
//! mission again from its start, with every alternative and plugin the
//! journal's deploys brought and without those it retracted. Robots that
//! are still running are not reconciled yet; the previous run's coalition
//! and decisions are named in the log and cleared from the journal.

use std::collections::{BTreeMap, BTreeSet};

use adaptask_mission::parse_alternative;

use crate::coordinator::{Coordinator, Stage};
use crate::error::CoordinatorError;
use crate::journal::{Journal, JournalChange, JournalState, JournaledDecision};

impl Coordinator {
    /// Keeps the mission state in `journal` from now on, first applying
    /// what it recovered if it was opened to resume. Only before the
    /// coalition is formed; on an error nothing changed.
    pub fn attach_journal(&mut self, mut journal: Journal) -> Result<(), CoordinatorError> {
        let Stage::Forming(folder) = &self.stage else {
            return Err(CoordinatorError::Resume(
                "a journal is attached before the coalition is formed".into(),
            ));
        };
        if let Some(state) = journal.take_recovered() {
            let mut folder = (**folder).clone();
            let mut catalog = self.catalog.clone();
            let mut brought = BTreeSet::new();
            let (deploys, retracts) = apply(&state, &mut folder, &mut catalog, &mut brought)
                .map_err(|reason| {
                    CoordinatorError::Resume(format!("{}: {reason}", journal.path().display()))
                })?;
            journal.clear_run().map_err(CoordinatorError::Journal)?;
            self.stage = Stage::Forming(Box::new(folder));
            self.catalog = catalog;
            self.deployed_plugins.extend(brought);
            self.info(
                None,
                format!(
                    "resumed from {}: {} and {} applied; the mission starts again from its start{}",
                    journal.path().display(),
                    count(deploys, "deploy"),
                    count(retracts, "retract"),
                    previous_run(&state)
                ),
            );
        }
        self.journal = Some(journal);
        Ok(())
    }

    /// Says that the run goes on without its default journal, and why.
    pub fn warn_no_journal(&mut self, error: &crate::journal::JournalError) {
        self.warn(
            None,
            format!(
                "no journal, a restart of the coordinator would lose the mission state: {error}"
            ),
        );
    }

    /// Records the coalition just formed (a failure is a warning: the
    /// mission goes on, and a resume would form it again anyway).
    pub(crate) fn journal_coalition(&mut self, roles: &BTreeMap<String, String>) {
        let Some(journal) = self.journal.as_mut() else {
            return;
        };
        if let Err(e) = journal.record_coalition(roles) {
            self.warn(None, format!("the coalition is not journaled: {e}"));
        }
    }

    /// Records the decision of `task`.
    pub(crate) fn journal_decision(&mut self, task: &str, decision: &JournaledDecision) {
        let Some(journal) = self.journal.as_mut() else {
            return;
        };
        if let Err(e) = journal.record_decision(task, decision) {
            self.warn(
                None,
                format!("the decision of `{task}` is not journaled: {e}"),
            );
        }
    }
}

/// Applies the journal's changes to `folder` and `catalog`; returns how
/// many deploys and retracts there were.
fn apply(
    state: &JournalState,
    folder: &mut adaptask_mission::MissionFolder,
    catalog: &mut crate::PluginCatalog,
    brought: &mut BTreeSet<String>,
) -> Result<(usize, usize), String> {
    let (mut deploys, mut retracts) = (0, 0);
    for (seq, (change, plugins)) in state.changes.iter().enumerate() {
        match change {
            JournalChange::Deploy { path, yaml, .. } => {
                for (name, bytes) in plugins {
                    let before = catalog.latest(name).map(|e| e.sha256.clone());
                    let entry = catalog.add(name, bytes.clone());
                    if before.as_deref() != Some(entry.sha256.as_str()) {
                        brought.insert(name.clone());
                    }
                }
                let alt = parse_alternative(path, yaml, folder).map_err(|errors| {
                    format!(
                        "change {seq}, the deploy of {path}, no longer fits the mission:\n{errors}"
                    )
                })?;
                match folder.alternatives.iter_mut().find(|a| a.name == alt.name) {
                    Some(old) => *old = alt,
                    None => {
                        folder.alternatives.push(alt);
                        folder.alternatives.sort_by(|a, b| a.name.cmp(&b.name));
                    }
                }
                deploys += 1;
            }
            JournalChange::Retract { alternative } => {
                let before = folder.alternatives.len();
                folder.alternatives.retain(|a| a.name != *alternative);
                if folder.alternatives.len() == before {
                    return Err(format!(
                        "change {seq} retracts `{alternative}`, which the mission does not have"
                    ));
                }
                retracts += 1;
            }
        }
    }
    Ok((deploys, retracts))
}

/// `1 deploy`, `2 deploys`.
fn count(n: usize, what: &str) -> String {
    format!("{n} {what}{}", if n == 1 { "" } else { "s" })
}

/// `; the previous run had formed …, decided …`, or nothing.
fn previous_run(state: &JournalState) -> String {
    let mut parts = Vec::new();
    if let Some(coalition) = &state.coalition {
        let roles: Vec<String> = coalition
            .iter()
            .map(|(role, robot)| format!("{role} → {robot}"))
            .collect();
        parts.push(format!("had formed {}", roles.join(", ")));
    }
    if !state.decisions.is_empty() {
        let decided: Vec<String> = state
            .decisions
            .iter()
            .map(|(task, d)| {
                format!(
                    "{task} → {}",
                    d.alternative
                        .as_deref()
                        .unwrap_or("no applicable alternative")
                )
            })
            .collect();
        parts.push(format!("decided {}", decided.join(", ")));
    }
    if parts.is_empty() {
        String::new()
    } else {
        format!("; the previous run {}", parts.join(" and "))
    }
}
