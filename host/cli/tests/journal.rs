//! `--state DIR` and `--resume` as a user runs them: a run killed (SIGKILL)
//! after a deploy was answered is resumed, and the deployed alternative is
//! there and chosen; a damaged journal and a missing one are refused with
//! the reason, before anything runs.

use std::path::PathBuf;

mod common;
use common::running::{Running, adaptask};
use common::{repo, text};

fn mission() -> PathBuf {
    repo().join("missions/food-delivery")
}

fn scenario() -> PathBuf {
    mission().join("scenarios/bedridden-alone.yaml")
}

#[test]
fn a_killed_run_resumes_with_the_deploy_it_answered() {
    let dir = tempfile::tempdir().expect("temp dir");
    let state = dir.path().join("state");
    let mut command = adaptask(dir.path());
    command
        .arg("run")
        .arg(mission())
        .args(["--without", "bed_table_service", "--speed", "10"])
        .arg("--scenario")
        .arg(scenario())
        .arg("--state")
        .arg(&state);
    let mut run = Running::start(command);
    run.wait_for("the coalition", |l| l.contains("coalition formed"));
    let out = adaptask(dir.path())
        .arg("deploy")
        .arg(mission().join("alternatives/bed_table_service.yaml"))
        .output()
        .expect("adaptask deploy");
    assert!(out.status.success(), "deploy: {}", text(&out));
    // Answered, so journaled: the coordinator may die now.
    run.child.kill().expect("SIGKILL");
    let (ok, _) = run.finish();
    assert!(!ok, "the killed run did not succeed");

    let out = adaptask(dir.path())
        .arg("run")
        .arg(mission())
        .args(["--without", "bed_table_service"])
        .arg("--scenario")
        .arg(scenario())
        .arg("--state")
        .arg(&state)
        .arg("--resume")
        .output()
        .expect("adaptask run --resume");
    let resumed = text(&out);
    assert!(out.status.success(), "{resumed}");
    assert!(
        resumed.contains("1 deploy and 0 retracts applied"),
        "{resumed}"
    );
    assert!(
        resumed.contains("deliver_meal → bed_table_service"),
        "the deployed alternative is chosen after the resume: {resumed}"
    );
}

#[test]
fn a_damaged_or_missing_journal_is_refused_before_anything_runs() {
    let dir = tempfile::tempdir().expect("temp dir");
    let state = dir.path().join("state");
    let resume = |state: &std::path::Path| {
        adaptask(dir.path())
            .arg("run")
            .arg(mission())
            .arg("--state")
            .arg(state)
            .arg("--resume")
            .output()
            .expect("adaptask run --resume")
    };
    let out = resume(&state);
    let said = text(&out);
    assert!(!out.status.success(), "{said}");
    assert!(said.contains("nothing to resume: no journal at"), "{said}");
    assert!(!said.contains("mission completed"), "{said}");

    std::fs::create_dir_all(&state).expect("state dir");
    std::fs::write(state.join("journal.redb"), b"not a journal at all").expect("write");
    let out = resume(&state);
    let said = text(&out);
    assert!(!out.status.success(), "{said}");
    assert!(said.contains("is damaged and was not applied"), "{said}");
    assert!(!said.contains("coalition formed"), "{said}");
}
