//! Loading a mission folder and forming its coalition for the commands that
//! report problems to the user: errors go to stderr, the caller gets the exit code.

use std::path::Path;
use std::process::ExitCode;

use adaptask_mission::{Coalition, MissionFolder, form, load};

/// The mission folder at `dir`, or `Err(exit code)` after printing every
/// located error and their count.
pub fn load_or_report(dir: &Path) -> Result<MissionFolder, ExitCode> {
    load(dir).map_err(|errors| {
        eprintln!("{errors}");
        eprintln!("{} error(s) in {}", errors.0.len(), dir.display());
        ExitCode::FAILURE
    })
}

/// The coalition of `folder`, or `Err(exit code)` after printing why each role failed.
pub fn form_or_report(dir: &Path, folder: &MissionFolder) -> Result<Coalition, ExitCode> {
    form(folder).map_err(|err| {
        eprintln!("{}: {err}", dir.display());
        ExitCode::FAILURE
    })
}
