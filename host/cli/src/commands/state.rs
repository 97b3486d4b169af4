//! `--state DIR` and `--resume`: where the coordinator journals the mission
//! state (deploys and retracts with their plugins, the coalition, the
//! decisions), and whether it starts from that journal.

use std::path::PathBuf;

use adaptask_coordinator::JournalOptions;

/// The journal flags of `adaptask run` and `adaptask coordinator`.
#[derive(Debug, Clone, clap::Args)]
pub struct StateArgs {
    /// Keep the mission state's journal in this directory (default: the
    /// run's directory, beside its control socket).
    #[arg(long, value_name = "DIR")]
    pub state: Option<PathBuf>,
    /// Start from the journal: every deploy and retract it holds is applied
    /// before the coalition is formed, and the mission starts again from
    /// its start with them.
    #[arg(long)]
    pub resume: bool,
}

impl StateArgs {
    /// The coordinator's journal options.
    pub fn options(&self) -> JournalOptions {
        JournalOptions {
            dir: self.state.clone(),
            resume: self.resume,
        }
    }
}
