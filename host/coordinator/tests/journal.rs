//! The coordinator's journal (redb): what it keeps, that a deploy is
//! journaled before it is answered and a refused one is not, that a resumed
//! coordinator has every deploy and retract, and that a damaged journal
//! (truncated anywhere, or a byte changed) is refused or read as a prefix of
//! what was committed — never half-applied, never a panic.

mod common;

use std::collections::BTreeMap;
use std::path::Path;

use adaptask_coordinator::journal::{
    JournalChange, JournaledDecision, JournaledPlugin, JournaledPosition,
};
use adaptask_coordinator::{
    DeployError, Journal, JournalError, JournalOptions, JournalState, sha256_hex,
};
use adaptask_protocol::{TriggerAnswer, TriggerOutcome};
use common::{ROBOTS, Run, catalog_without, deploy_request, food_delivery};

const MISSION: &str = "food-delivery";
const BED_TABLE: &str = "missions/food-delivery/alternatives/bed_table_service.yaml";
const BED_TABLE_PLUGINS: [&str; 2] = ["trigger-bedridden-alone", "skill-unfold-bed-table"];

fn options(dir: &Path, resume: bool) -> JournalOptions {
    JournalOptions {
        dir: Some(dir.to_path_buf()),
        resume,
        reconcile: false,
    }
}

fn a_deploy(n: u8) -> (JournalChange, Vec<(String, Vec<u8>)>) {
    let bytes = vec![n; 64 + n as usize];
    let change = JournalChange::Deploy {
        path: format!("alternatives/a{n}.yaml"),
        yaml: format!("name: a{n}\n"),
        plugins: vec![JournaledPlugin {
            name: format!("p{n}"),
            sha256: sha256_hex(&bytes),
        }],
    };
    (change, vec![(format!("p{n}"), bytes)])
}

fn decision() -> JournaledDecision {
    JournaledDecision {
        robot: "turtlebot1".into(),
        alternative: Some("bed_table_service".into()),
        answers: vec![TriggerAnswer {
            alternative: "bed_table_service".into(),
            outcome: TriggerOutcome::Holds,
            reason: "inpatient bedridden".into(),
        }],
    }
}

/// A journal with `n` deploys, a retract (with the revision it sends a
/// robot), a coalition, a decision and two positions of a robot;
/// returns what each commit made the whole journal hold, in order.
fn written(dir: &Path, n: u8) -> Vec<JournalState> {
    let mut journal = Journal::open_with(&options(dir, false), MISSION).expect("a new journal");
    let mut state = JournalState {
        mission: MISSION.into(),
        ..JournalState::default()
    };
    let mut states = vec![state.clone()];
    for i in 0..n {
        let (change, plugins) = a_deploy(i);
        journal.record_change(&change, &plugins).expect("recorded");
        state.changes.push((change, plugins));
        states.push(state.clone());
    }
    let retract = JournalChange::Retract {
        alternative: "a0".into(),
    };
    // The retract sends turtlebot1 its plan revision 3, in the same commit.
    let sent = BTreeMap::from([("turtlebot1".to_string(), 3)]);
    journal
        .record_change_sent(&retract, &[], &sent)
        .expect("recorded");
    state.changes.push((retract, Vec::new()));
    state.sent = sent;
    states.push(state.clone());
    let coalition = adaptask_mission::Coalition {
        assignments: BTreeMap::from([(
            "carrier_robot".to_string(),
            adaptask_mission::coalition::Assignment {
                robot: "turtlebot1".into(),
                estimate: adaptask_mission::estimate::Estimate {
                    time_s: 41.5,
                    energy_pct: 3.25,
                    end_battery_pct: 96.75,
                },
                viable: 2,
            },
        )]),
    };
    journal.record_coalition(&coalition).expect("recorded");
    state.coalition = Some(coalition);
    states.push(state.clone());
    journal
        .record_decision("deliver_meal", &decision())
        .expect("recorded");
    state.decisions.insert("deliver_meal".into(), decision());
    states.push(state.clone());
    for main in [3, 4] {
        let position = JournaledPosition {
            role: "carrier".into(),
            position: adaptask_protocol::PlanPosition { main, within: None },
            revision: 2,
        };
        journal
            .record_position("turtlebot1", &position)
            .expect("recorded");
        state.positions.insert("turtlebot1".into(), position);
        states.push(state.clone());
    }
    states
}

fn resumed(dir: &Path) -> Result<JournalState, JournalError> {
    Journal::open_with(&options(dir, true), MISSION)
        .map(|mut j| j.take_recovered().expect("a resumed journal recovers"))
}

#[test]
fn a_journal_gives_back_every_change_the_coalition_and_the_decisions() {
    let dir = tempfile::tempdir().expect("tempdir");
    let states = written(dir.path(), 3);
    assert_eq!(
        resumed(dir.path()).expect("resumed"),
        *states.last().expect("a last commit")
    );
}

#[test]
fn a_new_journal_replaces_the_old_one_and_resume_needs_one_of_this_mission() {
    let dir = tempfile::tempdir().expect("tempdir");
    match resumed(dir.path()) {
        Err(e @ JournalError::Missing { .. }) => {
            assert!(e.to_string().contains("nothing to resume"), "{e}")
        }
        other => panic!("resumed without a journal: {other:?}"),
    }
    written(dir.path(), 2);
    drop(Journal::open_with(&options(dir.path(), false), MISSION).expect("a new journal"));
    let fresh = resumed(dir.path()).expect("resumed");
    assert!(
        fresh.changes.is_empty() && fresh.coalition.is_none(),
        "{fresh:?}"
    );
    let other = Journal::open_with(&options(dir.path(), true), "lab-samples");
    match other {
        Err(e @ JournalError::OtherMission { .. }) => {
            assert!(
                e.to_string()
                    .contains("`food-delivery`'s, not `lab-samples`'s"),
                "{e}"
            )
        }
        other => panic!("another mission's journal was taken: {other:?}"),
    }
}

#[test]
fn a_journal_another_run_holds_is_refused_not_replaced() {
    let dir = tempfile::tempdir().expect("tempdir");
    let _held = Journal::open_with(&options(dir.path(), false), MISSION).expect("a new journal");
    match Journal::open_with(&options(dir.path(), false), MISSION) {
        Err(e @ JournalError::Open { .. }) => {
            assert!(e.to_string().contains("another run holds it"), "{e}")
        }
        other => panic!("a held journal was opened twice: {other:?}"),
    }
}

/// Whether `state` is what one of the commits left.
fn is_a_commit(state: &JournalState, states: &[JournalState]) -> bool {
    states.iter().any(|s| s == state)
}

#[test]
fn a_truncated_journal_is_refused_or_reads_as_an_earlier_commit() {
    let dir = tempfile::tempdir().expect("tempdir");
    let states = written(dir.path(), 3);
    let path = dir.path().join(adaptask_coordinator::journal::JOURNAL_FILE);
    let whole = std::fs::read(&path).expect("the journal");
    let cut = tempfile::tempdir().expect("tempdir");
    let cut_path = cut.path().join(adaptask_coordinator::journal::JOURNAL_FILE);
    let (mut refused, mut read) = (0, 0);
    // Every byte boundary of the last 8 KiB (where the last commits' pages
    // and the header's slots are), every 61st before that.
    let tail = whole.len().saturating_sub(8192);
    let lengths = (0..tail).step_by(61).chain(tail..whole.len());
    for len in lengths {
        std::fs::write(&cut_path, &whole[..len]).expect("a truncated copy");
        match resumed(cut.path()) {
            Ok(state) => {
                assert!(is_a_commit(&state, &states), "cut at {len}: {state:?}");
                read += 1;
            }
            Err(JournalError::Corrupt { reason, .. }) => {
                assert!(!reason.is_empty());
                refused += 1;
            }
            Err(other) => panic!("cut at {len}: {other}"),
        }
    }
    assert!(refused > 0, "no truncation was refused");
    eprintln!(
        "{} bytes: {refused} truncations refused, {read} read",
        whole.len()
    );
}

#[test]
fn a_journal_with_a_changed_byte_is_refused_or_reads_as_a_commit() {
    let dir = tempfile::tempdir().expect("tempdir");
    let states = written(dir.path(), 3);
    let path = dir.path().join(adaptask_coordinator::journal::JOURNAL_FILE);
    let whole = std::fs::read(&path).expect("the journal");
    let copy = tempfile::tempdir().expect("tempdir");
    let copy_path = copy
        .path()
        .join(adaptask_coordinator::journal::JOURNAL_FILE);
    let mut refused = 0;
    for at in (0..whole.len()).step_by(97) {
        let mut bytes = whole.clone();
        bytes[at] ^= 0x5a;
        std::fs::write(&copy_path, &bytes).expect("a changed copy");
        match resumed(copy.path()) {
            Ok(state) => assert!(is_a_commit(&state, &states), "byte {at}: {state:?}"),
            Err(JournalError::Corrupt { .. }) => refused += 1,
            Err(other) => panic!("byte {at}: {other}"),
        }
    }
    assert!(refused > 0, "no change was refused");
}

/// The mission without bed_table_service and its plugins, journaled in `dir`.
fn journaled_run(dir: &Path, resume: bool) -> Run {
    let without = ["bed_table_service"];
    let mut run = Run::new(
        food_delivery(&without),
        catalog_without(&BED_TABLE_PLUGINS),
        &ROBOTS,
    );
    let journal = Journal::open_with(&options(dir, resume), MISSION).expect("the journal");
    run.coordinator
        .attach_journal(journal)
        .expect("the journal applies");
    run
}

fn form(run: &mut Run) {
    for id in ROBOTS {
        run.hello(id);
    }
    run.tick();
    run.assignments();
}

#[test]
fn a_resumed_coordinator_has_every_deploy_and_plans_with_it() {
    let dir = tempfile::tempdir().expect("tempdir");
    let mut run = journaled_run(dir.path(), false);
    form(&mut run);
    run.coordinator
        .deploy(deploy_request(BED_TABLE, &BED_TABLE_PLUGINS))
        .expect("deployed");
    // Answered, so durable: another process could resume now.
    let state = resumed_while_held(dir.path());
    assert_eq!(state.changes.len(), 1);
    assert!(state.coalition.is_some());
    drop(run);

    let mut again = journaled_run(dir.path(), true);
    assert!(
        again
            .coordinator
            .folder()
            .alternative("bed_table_service")
            .is_some(),
        "the deployed alternative is back"
    );
    for plugin in BED_TABLE_PLUGINS {
        assert!(
            again.coordinator.catalog().latest(plugin).is_some(),
            "{plugin} is back in the catalog"
        );
    }
    let log: Vec<String> = again
        .coordinator
        .log()
        .iter()
        .map(|l| l.text.clone())
        .collect();
    assert!(
        log.iter()
            .any(|l| l.contains("1 deploy and 0 retracts applied") && l.contains("had formed")),
        "{log:?}"
    );
    form(&mut again);
    let plans = again.coordinator.plans().expect("plans");
    assert!(
        plans
            .robots
            .iter()
            .any(|r| r.alternatives.contains_key("bed_table_service")),
        "the resumed mission's plans have the deployed alternative"
    );
}

/// What a second reader sees of a journal a coordinator holds: a copy of
/// its file, resumed.
fn resumed_while_held(dir: &Path) -> JournalState {
    let copy = tempfile::tempdir().expect("tempdir");
    let name = adaptask_coordinator::journal::JOURNAL_FILE;
    std::fs::copy(dir.join(name), copy.path().join(name)).expect("a copy");
    resumed(copy.path()).expect("the copy resumes")
}

#[test]
fn a_refused_deploy_is_not_journaled_and_a_retract_is() {
    let dir = tempfile::tempdir().expect("tempdir");
    let mut run = journaled_run(dir.path(), false);
    form(&mut run);
    let refused = run.coordinator.deploy(deploy_request(BED_TABLE, &[]));
    assert!(
        matches!(refused, Err(DeployError::MissingPlugin { .. })),
        "{refused:?}"
    );
    assert!(resumed_while_held(dir.path()).changes.is_empty());
    run.coordinator
        .retract("assistant_places_meal")
        .expect("retracted");
    drop(run);
    let again = journaled_run(dir.path(), true);
    assert!(
        again
            .coordinator
            .folder()
            .alternative("assistant_places_meal")
            .is_none(),
        "the retracted alternative stays retracted"
    );
}
