//! [`Journal`]: the coordinator's mission state on disk, in an embedded
//! ACID store ([redb](https://docs.rs/redb): copy-on-write B-trees,
//! checksummed pages, fsync on commit), so that a coordinator that stops
//! can be started again with `--resume`.
//!
//! What it holds (one file, [`JOURNAL_FILE`], in the state directory):
//!
//! - the mission's name (a journal resumes only its own mission);
//! - every accepted deploy and retract, in order, with the plugins given
//!   with a deploy by SHA-256, and those plugins' bytes, and (in the same
//!   commit) the plan revision each robot it updates is sent, so that a
//!   resumed coordinator can tell a robot that never got its update;
//! - the coalition once formed, and again whenever a role changes robot
//!   (role → robot, with the bid that won);
//! - every decision of an adaptable task with every trigger's answer;
//! - each coalition robot's last confirmed plan position and the plan
//!   revision it holds (committed without fsync: a crash may lose the
//!   newest, never the store's consistency; robots report them again).
//!
//! A deploy or retract is committed with [`Durability::Immediate`] before
//! it changes the running mission, so a deploy is answered only once it is
//! durable; a commit that fails refuses the deploy. Reading
//! ([`Journal::open`]) checks everything first (each record decodes, the
//! changes are numbered without a gap, every plugin's bytes are there and
//! hash to their SHA-256) and gives a [`JournalState`] only if all of it
//! holds: a damaged journal is refused with the reason, never half-applied.

use std::collections::BTreeMap;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::{Path, PathBuf};

use adaptask_protocol::TriggerAnswer;
use redb::{Database, Durability, ReadableDatabase, ReadableTable, TableDefinition};
use serde::{Deserialize, Serialize};

use crate::catalog::sha256_hex;

/// The journal's file name in its state directory.
pub const JOURNAL_FILE: &str = "journal.redb";

/// The format this build writes and reads (in the `meta` table).
const FORMAT: &str = "adaptask-journal/1";

const META: TableDefinition<'static, &str, &[u8]> = TableDefinition::new("meta");
const CHANGES: TableDefinition<'static, u64, &[u8]> = TableDefinition::new("changes");
const PLUGINS: TableDefinition<'static, &str, &[u8]> = TableDefinition::new("plugins");
const DECISIONS: TableDefinition<'static, &str, &[u8]> = TableDefinition::new("decisions");
const STATE: TableDefinition<'static, &str, &[u8]> = TableDefinition::new("state");
const POSITIONS: TableDefinition<'static, &str, &[u8]> = TableDefinition::new("positions");
/// The `state` key of the revisions journaled changes sent ([`JournalState::sent`]).
const SENT_KEY: &str = "sent";

/// Where the journal is and whether to resume from it.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct JournalOptions {
    /// The state directory (`--state DIR`, created if missing); `None`:
    /// the run's directory (next to its control socket).
    pub dir: Option<PathBuf>,
    /// Rebuild the mission state from the journal there (`--resume`);
    /// otherwise a new journal replaces any old one.
    pub resume: bool,
    /// With `resume`: the robots kept running while the coordinator was
    /// away (a coordinator service restarted, or restarted in process), so
    /// a mission whose coalition had formed goes on where they are: they
    /// are asked to rejoin. Otherwise the mission starts again from its
    /// start (its robots restarted with it).
    pub reconcile: bool,
}

impl JournalOptions {
    /// Whether a run goes on without its journal when it cannot be opened:
    /// only the default one (no `--state`, no `--resume`), with a warning.
    pub fn optional(&self) -> bool {
        self.dir.is_none() && !self.resume
    }
}

/// A plugin given with a deploy.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct JournaledPlugin {
    /// Its name (the file stem).
    pub name: String,
    /// The SHA-256 of its bytes (the `plugins` table's key).
    pub sha256: String,
}

/// One accepted change of the running mission.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(tag = "change", rename_all = "snake_case")]
pub enum JournalChange {
    /// An alternative added or updated.
    Deploy {
        /// The file it was deployed from (its errors are located there).
        path: String,
        /// Its text.
        yaml: String,
        /// The plugins given with it.
        plugins: Vec<JournaledPlugin>,
    },
    /// An alternative removed.
    Retract {
        /// Its name.
        alternative: String,
    },
}

/// A decided adaptable task.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct JournaledDecision {
    /// The robot that decided.
    pub robot: String,
    /// Its choice (`None`: no applicable alternative).
    pub alternative: Option<String>,
    /// Every trigger's answer.
    pub answers: Vec<TriggerAnswer>,
}

/// Plugins given with a deploy: (name, component bytes), in its order.
pub type NamedPlugins = Vec<(String, Vec<u8>)>;

/// How far a coalition robot had confirmed its plans.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct JournaledPosition {
    /// Its role.
    pub role: String,
    /// The steps it had taken.
    pub position: adaptask_protocol::PlanPosition,
    /// The plan revision it held.
    pub revision: u64,
}

/// Everything a journal holds, checked.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct JournalState {
    /// The mission it belongs to.
    pub mission: String,
    /// Accepted deploys and retracts, in order, each deploy with its
    /// plugins' bytes (name, bytes) in the order it gave them.
    pub changes: Vec<(JournalChange, NamedPlugins)>,
    /// The coalition formed, as it last stood, if it was.
    pub coalition: Option<adaptask_mission::Coalition>,
    /// Adaptable task → its decision.
    pub decisions: BTreeMap<String, JournaledDecision>,
    /// Robot → how far it had confirmed its plans.
    pub positions: BTreeMap<String, JournaledPosition>,
    /// Robot → the newest plan revision a journaled change sent it.
    pub sent: BTreeMap<String, u64>,
}

/// Why a journal cannot be opened, read or written.
#[derive(Debug, thiserror::Error)]
pub enum JournalError {
    /// The file cannot be created or opened.
    #[error("cannot open the journal {}: {reason}", .path.display())]
    Open {
        /// The journal file.
        path: PathBuf,
        /// Why.
        reason: String,
    },
    /// `--resume` and no journal.
    #[error(
        "nothing to resume: no journal at {} (a run keeps one there with --state {})",
        .path.display(), .path.parent().map(|p| p.display().to_string()).unwrap_or_default()
    )]
    Missing {
        /// Where it was looked for.
        path: PathBuf,
    },
    /// The journal is damaged: nothing of it was applied.
    #[error(
        "the journal {} is damaged and was not applied: {reason} (move it aside to start the mission afresh)",
        .path.display()
    )]
    Corrupt {
        /// The journal file.
        path: PathBuf,
        /// What is wrong.
        reason: String,
    },
    /// The journal is another mission's.
    #[error("the journal {} is mission `{journal}`'s, not `{mission}`'s", .path.display())]
    OtherMission {
        /// The journal file.
        path: PathBuf,
        /// Its mission.
        journal: String,
        /// The mission being run.
        mission: String,
    },
    /// A commit failed: what it recorded did not happen.
    #[error("cannot write the journal {}: {reason}", .path.display())]
    Write {
        /// The journal file.
        path: PathBuf,
        /// Why.
        reason: String,
    },
}

/// The journal of one mission, open for writing.
pub struct Journal {
    db: Store,
    path: PathBuf,
    next_change: u64,
    /// Robot → the newest plan revision a journaled change sent it.
    sent: BTreeMap<String, u64>,
    recovered: Option<JournalState>,
}

impl std::fmt::Debug for Journal {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Journal")
            .field("path", &self.path)
            .field("next_change", &self.next_change)
            .finish_non_exhaustive()
    }
}

/// `payload` stored under `key`: the SHA-256 of both, then the payload.
/// redb checks its pages' structure, not every value's bytes; the seal
/// makes a changed byte in a key or a value a refusal, not a wrong state.
fn seal(key: &[u8], payload: &[u8]) -> Vec<u8> {
    let mut sealed = digest(key, payload).to_vec();
    sealed.extend_from_slice(payload);
    sealed
}

/// The payload of a value [`seal`] made under `key`, if intact.
fn unseal<'a>(key: &[u8], value: &'a [u8], what: &str) -> Result<&'a [u8], String> {
    match value.split_at_checked(32) {
        Some((seal, payload)) if seal == digest(key, payload) => Ok(payload),
        _ => Err(format!("{what} does not match its checksum")),
    }
}

fn digest(key: &[u8], payload: &[u8]) -> [u8; 32] {
    use sha2::{Digest, Sha256};
    let mut hasher = Sha256::new();
    hasher.update((key.len() as u64).to_le_bytes());
    hasher.update(key);
    hasher.update(payload);
    hasher.finalize().into()
}

/// The open redb database, closed under `catch_unwind`: redb writes its
/// allocator state when it closes, and panics on some damaged files.
struct Store(Option<Database>);

impl Store {
    fn get(&self) -> &Database {
        self.0
            .as_ref()
            .expect("the database is open until the store drops")
    }
}

impl Drop for Store {
    fn drop(&mut self) {
        let Some(db) = self.0.take() else {
            return;
        };
        if std::thread::panicking() {
            // A second panic while unwinding would abort the process.
            std::mem::forget(db);
            return;
        }
        if catch_unwind(AssertUnwindSafe(move || drop(db))).is_err() {
            tracing::warn!("the journal could not be closed cleanly (it is damaged)");
        }
    }
}

/// Runs a redb call, turning a panic inside it into an error: a damaged
/// file must fail its own open, never the coordinator.
fn guarded<T>(what: impl FnOnce() -> Result<T, String>) -> Result<T, String> {
    catch_unwind(AssertUnwindSafe(what)).unwrap_or_else(|panic| {
        let text = panic
            .downcast_ref::<String>()
            .cloned()
            .or_else(|| panic.downcast_ref::<&str>().map(|s| s.to_string()))
            .unwrap_or_else(|| "the store panicked".to_string());
        Err(text)
    })
}

impl Journal {
    /// Opens the journal `options` name for `mission`: with `resume`, the
    /// existing one, read and checked ([`Journal::recovered`]); otherwise a
    /// new, empty one (an old file there is replaced).
    pub fn open_with(options: &JournalOptions, mission: &str) -> Result<Self, JournalError> {
        let dir = match &options.dir {
            Some(dir) => dir.clone(),
            None => crate::control::rundir::run_dir(mission).map_err(|e| JournalError::Open {
                path: PathBuf::from(JOURNAL_FILE),
                reason: e.to_string(),
            })?,
        };
        let path = dir.join(JOURNAL_FILE);
        let open_error = |reason: String| JournalError::Open {
            path: path.clone(),
            reason,
        };
        match &options.dir {
            Some(dir) => std::fs::create_dir_all(dir).map_err(|e| open_error(e.to_string()))?,
            None => crate::control::rundir::create_private_dir(&dir)
                .map_err(|e| open_error(e.to_string()))?,
        }
        if options.resume {
            return Self::open(&path, mission);
        }
        // An old journal is reused as a file (redb locks it, so a journal
        // another run holds is refused rather than replaced) and emptied.
        let db = match Database::create(&path) {
            Ok(db) => db,
            Err(redb::DatabaseError::DatabaseAlreadyOpen) => {
                return Err(open_error("another run holds it".into()));
            }
            Err(_) => {
                // Not a journal this build can open: start a new file.
                std::fs::remove_file(&path)
                    .map_err(|e| open_error(format!("cannot replace the old file: {e}")))?;
                Database::create(&path).map_err(|e| open_error(e.to_string()))?
            }
        };
        let mut journal = Self {
            db: Store(Some(db)),
            path,
            next_change: 0,
            sent: BTreeMap::new(),
            recovered: None,
        };
        journal.commit(Durability::Immediate, |txn| {
            txn.delete_table(CHANGES)?;
            txn.delete_table(PLUGINS)?;
            txn.delete_table(DECISIONS)?;
            txn.delete_table(STATE)?;
            txn.delete_table(POSITIONS)?;
            txn.delete_table(META)?;
            let mut meta = txn.open_table(META)?;
            for (key, value) in [("format", FORMAT), ("mission", mission)] {
                meta.insert(key, seal(key.as_bytes(), value.as_bytes()).as_slice())?;
            }
            drop(meta);
            // Every table exists from the start, so a reader finds them all.
            txn.open_table(CHANGES)?;
            txn.open_table(PLUGINS)?;
            txn.open_table(DECISIONS)?;
            txn.open_table(STATE)?;
            txn.open_table(POSITIONS)?;
            Ok(())
        })?;
        Ok(journal)
    }

    /// Opens the journal file at `path` for `mission` and reads it; it is
    /// refused, untouched, if anything in it is wrong.
    pub fn open(path: &Path, mission: &str) -> Result<Self, JournalError> {
        if !path.exists() {
            return Err(JournalError::Missing {
                path: path.to_path_buf(),
            });
        }
        let corrupt = |reason: String| JournalError::Corrupt {
            path: path.to_path_buf(),
            reason,
        };
        let db = guarded(|| Database::open(path).map_err(|e| e.to_string())).map_err(corrupt)?;
        let db = Store(Some(db));
        let state = guarded(|| read_state(db.get())).map_err(corrupt)?;
        if state.mission != mission {
            return Err(JournalError::OtherMission {
                path: path.to_path_buf(),
                journal: state.mission,
                mission: mission.to_string(),
            });
        }
        Ok(Self {
            db,
            path: path.to_path_buf(),
            next_change: state.changes.len() as u64,
            sent: state.sent.clone(),
            recovered: Some(state),
        })
    }

    /// The journal file.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// What was read when it was opened to resume (`None`: a new journal).
    pub fn recovered(&self) -> Option<&JournalState> {
        self.recovered.as_ref()
    }

    /// Takes what was read when it was opened to resume.
    pub fn take_recovered(&mut self) -> Option<JournalState> {
        self.recovered.take()
    }

    /// Records an accepted change, durably, with the bytes of the plugins
    /// it gave (`name`, bytes). When this returns, the change survives a
    /// crash; when it fails, nothing of it was recorded.
    pub fn record_change(
        &mut self,
        change: &JournalChange,
        plugins: &[(String, Vec<u8>)],
    ) -> Result<(), JournalError> {
        self.record_change_sent(change, plugins, &BTreeMap::new())
    }

    /// [`Self::record_change`], with the plan revision (`robot` → revision)
    /// the change is about to send each robot it updates, in the same
    /// commit: after a crash, a robot that rejoins below it missed the update.
    pub fn record_change_sent(
        &mut self,
        change: &JournalChange,
        plugins: &[(String, Vec<u8>)],
        revisions: &BTreeMap<String, u64>,
    ) -> Result<(), JournalError> {
        let seq = self.next_change;
        let record = serde_json::to_vec(change).map_err(|e| self.write_error(e.to_string()))?;
        let record = seal(&seq.to_be_bytes(), &record);
        let mut sent = self.sent.clone();
        for (robot, revision) in revisions {
            let newest = sent.entry(robot.clone()).or_default();
            *newest = (*newest).max(*revision);
        }
        let sent_value = serde_json::to_vec(&sent).map_err(|e| self.write_error(e.to_string()))?;
        let sent_value = seal(SENT_KEY.as_bytes(), &sent_value);
        self.commit(Durability::Immediate, |txn| {
            let mut stored = txn.open_table(PLUGINS)?;
            for (_, bytes) in plugins {
                let sha = sha256_hex(bytes);
                stored.insert(sha.as_str(), bytes.as_slice())?;
            }
            drop(stored);
            txn.open_table(CHANGES)?.insert(seq, record.as_slice())?;
            if !revisions.is_empty() {
                txn.open_table(STATE)?
                    .insert(SENT_KEY, sent_value.as_slice())?;
            }
            Ok(())
        })?;
        self.next_change += 1;
        self.sent = sent;
        Ok(())
    }

    /// Records the coalition as it stands now, durably.
    pub fn record_coalition(
        &mut self,
        coalition: &adaptask_mission::Coalition,
    ) -> Result<(), JournalError> {
        let value = serde_json::to_vec(coalition).map_err(|e| self.write_error(e.to_string()))?;
        let value = seal(b"coalition", &value);
        self.commit(Durability::Immediate, |txn| {
            txn.open_table(STATE)?
                .insert("coalition", value.as_slice())?;
            Ok(())
        })
    }

    /// Records the decision of adaptable task `task`, durably.
    pub fn record_decision(
        &mut self,
        task: &str,
        decision: &JournaledDecision,
    ) -> Result<(), JournalError> {
        let value = serde_json::to_vec(decision).map_err(|e| self.write_error(e.to_string()))?;
        let value = seal(task.as_bytes(), &value);
        self.commit(Durability::Immediate, |txn| {
            txn.open_table(DECISIONS)?.insert(task, value.as_slice())?;
            Ok(())
        })
    }

    /// Records how far `robot` has confirmed its plans, without fsync.
    pub fn record_position(
        &mut self,
        robot: &str,
        position: &JournaledPosition,
    ) -> Result<(), JournalError> {
        let value = serde_json::to_vec(position).map_err(|e| self.write_error(e.to_string()))?;
        let value = seal(robot.as_bytes(), &value);
        self.commit(Durability::None, |txn| {
            txn.open_table(POSITIONS)?.insert(robot, value.as_slice())?;
            Ok(())
        })
    }

    /// Forgets the previous run's coalition, decisions and positions (a
    /// resumed mission forms and decides again), durably.
    pub fn clear_run(&mut self) -> Result<(), JournalError> {
        self.commit(Durability::Immediate, |txn| {
            txn.open_table(STATE)?.remove("coalition")?;
            txn.open_table(STATE)?.remove(SENT_KEY)?;
            txn.open_table(DECISIONS)?.retain(|_, _| false)?;
            txn.open_table(POSITIONS)?.retain(|_, _| false)?;
            Ok(())
        })?;
        self.sent.clear();
        Ok(())
    }

    fn write_error(&self, reason: String) -> JournalError {
        JournalError::Write {
            path: self.path.clone(),
            reason,
        }
    }

    /// One write transaction: `fill` and a commit at `durability`.
    fn commit(
        &mut self,
        durability: Durability,
        fill: impl FnOnce(&redb::WriteTransaction) -> Result<(), redb::Error>,
    ) -> Result<(), JournalError> {
        let done = guarded(|| {
            let mut txn = self.db.get().begin_write().map_err(|e| e.to_string())?;
            txn.set_durability(durability).map_err(|e| e.to_string())?;
            fill(&txn).map_err(|e| e.to_string())?;
            txn.commit().map_err(|e| e.to_string())
        });
        done.map_err(|reason| self.write_error(reason))
    }
}

/// Reads and checks every table.
fn read_state(db: &Database) -> Result<JournalState, String> {
    let txn = db.begin_read().map_err(|e| e.to_string())?;
    let table = |e: redb::TableError| format!("a table cannot be read: {e}");
    let meta = txn.open_table(META).map_err(table)?;
    let text = |key: &str| -> Result<String, String> {
        let value = meta
            .get(key)
            .map_err(|e| e.to_string())?
            .ok_or_else(|| format!("it names no {key}"))?;
        let payload = unseal(key.as_bytes(), value.value(), key)?;
        String::from_utf8(payload.to_vec()).map_err(|_| format!("its {key} is not text"))
    };
    let format = text("format")?;
    if format != FORMAT {
        return Err(format!("format `{format}`, this build reads `{FORMAT}`"));
    }
    let mission = text("mission")?;
    let plugins = txn.open_table(PLUGINS).map_err(table)?;
    let mut changes = Vec::new();
    for (expected, row) in txn
        .open_table(CHANGES)
        .map_err(table)?
        .iter()
        .map_err(|e| e.to_string())?
        .enumerate()
    {
        let (seq, record) = row.map_err(|e| e.to_string())?;
        let seq = seq.value();
        if seq != expected as u64 {
            return Err(format!("change {expected} is missing (the next is {seq})"));
        }
        let payload = unseal(&seq.to_be_bytes(), record.value(), &format!("change {seq}"))?;
        let change: JournalChange = serde_json::from_slice(payload)
            .map_err(|e| format!("change {seq} cannot be read: {e}"))?;
        let mut bytes = Vec::new();
        if let JournalChange::Deploy { plugins: given, .. } = &change {
            for plugin in given {
                let stored = plugins
                    .get(plugin.sha256.as_str())
                    .map_err(|e| e.to_string())?
                    .ok_or_else(|| {
                        format!(
                            "change {seq}: plugin `{}` ({}) is not stored",
                            plugin.name, plugin.sha256
                        )
                    })?
                    .value()
                    .to_vec();
                if sha256_hex(&stored) != plugin.sha256 {
                    return Err(format!(
                        "change {seq}: plugin `{}`'s bytes do not hash to {}",
                        plugin.name, plugin.sha256
                    ));
                }
                bytes.push((plugin.name.clone(), stored));
            }
        }
        changes.push((change, bytes));
    }
    let state = txn.open_table(STATE).map_err(table)?;
    let coalition = match state.get("coalition").map_err(|e| e.to_string())? {
        Some(value) => Some(
            serde_json::from_slice(unseal(b"coalition", value.value(), "the coalition")?)
                .map_err(|e| format!("the coalition cannot be read: {e}"))?,
        ),
        None => None,
    };
    let sent = match state.get(SENT_KEY).map_err(|e| e.to_string())? {
        Some(value) => serde_json::from_slice(unseal(
            SENT_KEY.as_bytes(),
            value.value(),
            "the revisions sent",
        )?)
        .map_err(|e| format!("the revisions sent cannot be read: {e}"))?,
        None => BTreeMap::new(),
    };
    let mut decisions = BTreeMap::new();
    for row in txn
        .open_table(DECISIONS)
        .map_err(table)?
        .iter()
        .map_err(|e| e.to_string())?
    {
        let (task, value) = row.map_err(|e| e.to_string())?;
        let task = task.value().to_string();
        let what = format!("the decision of `{task}`");
        let decision = serde_json::from_slice(unseal(task.as_bytes(), value.value(), &what)?)
            .map_err(|e| format!("the decision of `{task}` cannot be read: {e}"))?;
        decisions.insert(task, decision);
    }
    let mut positions = BTreeMap::new();
    for row in txn
        .open_table(POSITIONS)
        .map_err(table)?
        .iter()
        .map_err(|e| e.to_string())?
    {
        let (robot, value) = row.map_err(|e| e.to_string())?;
        let robot = robot.value().to_string();
        let what = format!("the position of `{robot}`");
        let position = serde_json::from_slice(unseal(robot.as_bytes(), value.value(), &what)?)
            .map_err(|e| format!("{what} cannot be read: {e}"))?;
        positions.insert(robot, position);
    }
    Ok(JournalState {
        mission,
        changes,
        coalition,
        decisions,
        positions,
        sent,
    })
}
