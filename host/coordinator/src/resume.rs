//! A [`Journal`] attached to a coordinator: with a journal opened to resume,
//! its deploys and retracts are applied to the mission before the coalition
//! is formed, all or nothing; from then on every accepted change, the
//! coalition and every decision are recorded.
//!
//! Decision (issue 17): a resumed coordinator has every alternative and
//! plugin the journal's deploys brought and none it retracted. When its
//! robots restarted with it (`adaptask run --resume`) the mission starts
//! again from its start: the previous run's coalition, decisions and robots'
//! positions are named in the log and cleared from the journal. When they
//! kept running (`JournalOptions::reconcile`: `adaptask coordinator
//! --resume`, a restart in process) and the coalition had formed, the
//! mission goes on where they are (`rejoin`).

use std::collections::BTreeSet;

use adaptask_mission::parse_alternative;

use crate::coordinator::{Coordinator, Stage};
use crate::error::CoordinatorError;
use crate::journal::{Journal, JournalChange, JournalState, JournaledDecision};

impl Coordinator {
    /// Keeps the mission state in `journal` from now on, first applying
    /// what it recovered if it was opened to resume. Only before the
    /// coalition is formed; on an error nothing changed.
    pub fn attach_journal(&mut self, journal: Journal) -> Result<(), CoordinatorError> {
        self.attach_journal_with(journal, false)
    }

    /// Like [`Coordinator::attach_journal`]; with `reconcile`, a journal
    /// whose coalition had formed resumes the mission where its robots are,
    /// asking them to rejoin (they kept running while the coordinator was
    /// away).
    pub fn attach_journal_with(
        &mut self,
        mut journal: Journal,
        reconcile: bool,
    ) -> Result<(), CoordinatorError> {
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
            let summary = format!(
                "resumed from {}: {} and {} applied",
                journal.path().display(),
                count(deploys, "deploy"),
                count(retracts, "retract"),
            );
            if let Some(coalition) = state.coalition.clone().filter(|_| reconcile) {
                self.catalog = catalog;
                self.deployed_plugins.extend(brought);
                self.resume_running(folder, coalition, &state);
                let roles: Vec<String> = self
                    .journaled_roles
                    .iter()
                    .map(|(role, robot)| format!("{role} → {robot}"))
                    .collect();
                self.info(
                    None,
                    format!(
                        "{summary}; the mission goes on with {}: its robots are asked to rejoin",
                        roles.join(", ")
                    ),
                );
                self.journal = Some(journal);
                return Ok(());
            }
            journal.clear_run().map_err(CoordinatorError::Journal)?;
            self.stage = Stage::Forming(Box::new(folder));
            self.catalog = catalog;
            self.deployed_plugins.extend(brought);
            self.info(
                None,
                format!(
                    "{summary}; the mission starts again from its start{}",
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

    /// Records the coalition when it formed or a role changed robot since
    /// it was last recorded (a failure is a warning: the mission goes on).
    pub(crate) fn journal_coalition(&mut self) {
        let (Some(journal), Stage::Running(running)) = (self.journal.as_mut(), &self.stage) else {
            return;
        };
        if running.plans().coalition == self.journaled_roles {
            return;
        }
        self.journaled_roles = running.plans().coalition.clone();
        if let Err(e) = journal.record_coalition(running.coalition()) {
            self.warn(None, format!("the coalition is not journaled: {e}"));
        }
    }

    /// Records how far `robot` (playing `role`, holding plans `revision`)
    /// has confirmed its plans.
    pub(crate) fn journal_position(
        &mut self,
        robot: &str,
        role: String,
        position: &adaptask_protocol::PlanPosition,
        revision: u64,
    ) {
        let Some(journal) = self.journal.as_mut() else {
            return;
        };
        let record = crate::journal::JournaledPosition {
            role,
            position: position.clone(),
            revision,
        };
        if let Err(e) = journal.record_position(robot, &record) {
            self.warn(Some(robot), format!("its position is not journaled: {e}"));
        }
    }

    /// Keeps the decision of `task`, journaled first (if there is a journal).
    pub(crate) fn record_decision(&mut self, task: &str, decision: JournaledDecision) {
        if let Some(journal) = self.journal.as_mut()
            && let Err(e) = journal.record_decision(task, &decision)
        {
            self.warn(
                None,
                format!("the decision of `{task}` is not journaled: {e}"),
            );
        }
        self.decisions.insert(task.to_string(), decision);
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
            .roles()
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
    if !state.positions.is_empty() {
        let stood: Vec<String> = state
            .positions
            .iter()
            .map(|(robot, p)| {
                let within = p
                    .position
                    .within
                    .as_ref()
                    .map(|w| format!(", {} of {}", w.next, w.alternative))
                    .unwrap_or_default();
                format!(
                    "{robot} after {} main steps{within} (plans r{})",
                    p.position.main, p.revision
                )
            })
            .collect();
        parts.push(format!("had confirmed {}", stood.join(", ")));
    }
    if parts.is_empty() {
        String::new()
    } else {
        format!("; the previous run {}", parts.join(" and "))
    }
}
