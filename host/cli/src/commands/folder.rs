//! Loading a mission folder and forming its coalition for the commands that
//! report problems to the user: errors go to stderr, the caller gets the exit code.

use std::path::Path;
use std::process::ExitCode;
use std::sync::Arc;

use adaptask_mission::{Coalition, LoadErrors, MissionFolder, form, load};
use adaptask_plugin_host::{HostConfig, PluginHost};
use adaptask_plugin_sdk::{BuildOptions, Lang};
use adaptask_run::MissionPlugins;

/// The mission folder at `dir`, or `Err(exit code)` after printing every
/// located error and their count.
pub fn load_or_report(dir: &Path) -> Result<MissionFolder, ExitCode> {
    load(dir).map_err(|errors| report(dir, &errors))
}

/// The coalition of `folder`, or `Err(exit code)` after printing why each role failed.
pub fn form_or_report(dir: &Path, folder: &MissionFolder) -> Result<Coalition, ExitCode> {
    form(folder).map_err(|err| {
        eprintln!("{}: {err}", dir.display());
        ExitCode::FAILURE
    })
}

/// The plugins of a run of the mission at `dir` — the shipped ones and the
/// folder's own, its projects built first when they are not current (one
/// progress line each on stderr) — or `Err(exit code)` after printing the
/// located errors.
pub fn plugins_or_report(dir: &Path) -> Result<Arc<MissionPlugins>, ExitCode> {
    MissionPlugins::load(dir, BuildOptions::default(), &mut |notice| {
        let usual = match notice.lang {
            Lang::Python => "; a Python build takes about 30–50 s",
            Lang::Rust => "",
        };
        eprintln!(
            "building the {} plugin `{}` in {} ({}{usual})",
            notice.lang.name(),
            notice.name,
            notice.dir.display(),
            notice.reason.describe()
        );
    })
    .map(Arc::new)
    .map_err(|errors| report(dir, &errors))
}

/// Checks every plugin `folder` names against `plugins` — it exists and
/// fits the world its use demands, the folder's own loaded in a plugin host
/// with the run's AOT cache — or `Err(exit code)` after printing the
/// located errors.
pub fn check_plugins_or_report(
    dir: &Path,
    folder: &MissionFolder,
    plugins: &MissionPlugins,
) -> Result<(), ExitCode> {
    let host = PluginHost::new(HostConfig {
        cache_dir: super::run::default_cache_dir(),
        ..HostConfig::default()
    })
    .map_err(|e| {
        eprintln!("plugin host: {e}");
        ExitCode::FAILURE
    })?;
    plugins
        .check(folder, &host)
        .map_err(|errors| report(dir, &errors))
}

fn report(dir: &Path, errors: &LoadErrors) -> ExitCode {
    eprintln!("{errors}");
    eprintln!("{} error(s) in {}", errors.0.len(), dir.display());
    ExitCode::FAILURE
}
