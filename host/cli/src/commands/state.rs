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
    /// Start from the journal: every deploy and retract it holds is applied.
    /// `adaptask run` then starts the mission again from its start (its
    /// robots restarted with it); `adaptask coordinator` asks the robots
    /// that kept running to rejoin and goes on where they are.
    #[arg(long)]
    pub resume: bool,
}

impl StateArgs {
    /// The coordinator's journal options; `robots_kept`: the robots run
    /// in processes of their own and outlive a coordinator's restart.
    pub fn options(&self, robots_kept: bool) -> JournalOptions {
        JournalOptions {
            dir: self.state.clone(),
            resume: self.resume,
            reconcile: self.resume && robots_kept,
        }
    }
}
