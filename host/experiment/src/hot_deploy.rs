//! `--hot-deploy A`: each case starts without alternative A, and A is
//! deployed through the coordinator's deploy path (`Coordinator::deploy`,
//! the call behind the control endpoint and `run --watch`) at a fixed
//! moment: the first step at which a robot has started a task of its main
//! plan. The request is what `adaptask deploy A.yaml --plugin <trigger>.wasm`
//! sends: the alternative file and its trigger plugin's component (shipped,
//! or the mission folder's own).

use std::path::Path;

use adaptask_coordinator::DeployRequest;
use adaptask_mission::MissionFolder;
use adaptask_robot::Happening;
use adaptask_run::{EmbeddedRun, MissionPlugins, RunError};

/// What happened to a case's hot deployment.
#[derive(Debug, Clone, PartialEq)]
pub struct DeployRecord {
    /// Simulated seconds at which the deploy was made.
    pub at_s: f64,
    /// Whether the coordinator accepted it.
    pub accepted: bool,
    /// Why it was refused.
    pub refusal: Option<String>,
}

/// The deploy request of alternative `name` of the mission `folder`: its
/// file and its trigger's component, taken from the mission's plugins
/// (shipped, or the folder's own: a component in `plugins/` or a plugin
/// project's build), as `adaptask deploy A.yaml --plugin` would send it.
pub fn deploy_request(
    folder: &MissionFolder,
    plugins: &MissionPlugins,
    name: &str,
) -> Result<DeployRequest, String> {
    let alt = folder
        .alternative(name)
        .ok_or_else(|| format!("--hot-deploy: no alternative `{name}`"))?;
    let path = Path::new(&*alt.loc.file).to_path_buf();
    let yaml = std::fs::read_to_string(&path)
        .map_err(|e| format!("--hot-deploy {name}: {}: {e}", path.display()))?;
    let plugin = alt.trigger.plugin.clone();
    let bytes = plugins.bytes(&plugin).ok_or_else(|| {
        format!(
            "--hot-deploy {name}: no plugin `{plugin}` among the shipped ones and the mission's plugins/"
        )
    })?;
    Ok(DeployRequest {
        path,
        yaml,
        plugins: vec![(plugin, bytes.to_vec())],
    })
}

/// Steps `run` to the deploy moment (the first `Started` of any robot) and
/// deploys `request`; `None` when the run ended or `watchdog` steps passed first.
pub fn deploy_when_under_way(
    run: &mut EmbeddedRun,
    request: &DeployRequest,
    watchdog: u64,
) -> Result<Option<DeployRecord>, RunError> {
    let under_way = |run: &EmbeddedRun| {
        run.robots()
            .iter()
            .flat_map(|r| r.happenings())
            .any(|h| matches!(h, Happening::Started { .. }))
    };
    while !under_way(run) {
        if run.outcome().is_some() || run.steps() >= watchdog {
            return Ok(None);
        }
        run.step()?;
    }
    let at_s = run.world().time();
    let result = run.coordinator().deploy(request.clone());
    Ok(Some(DeployRecord {
        at_s,
        accepted: result.is_ok(),
        refusal: result.err().map(|e| e.to_string()),
    }))
}
