//! What the run tests share.
#![allow(dead_code)]

use std::path::Path;

use adaptask_robot::Happening;
use adaptask_run::EmbeddedRun;

/// Whether `robot` started task `task`.
pub fn started(run: &EmbeddedRun, robot: &str, task: &str) -> bool {
    run.robots().iter().any(|r| {
        r.id() == robot
            && r.happenings()
                .iter()
                .any(|h| matches!(h, Happening::Started { task: t, .. } if t == task))
    })
}

/// Copies the folder `from` (files and subfolders) to `to`.
pub fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).expect("mkdir");
    for entry in std::fs::read_dir(from).expect("read dir") {
        let entry = entry.expect("entry");
        let target = to.join(entry.file_name());
        if entry.file_type().expect("type").is_dir() {
            copy_dir(&entry.path(), &target);
        } else {
            std::fs::copy(entry.path(), &target).expect("copy");
        }
    }
}
