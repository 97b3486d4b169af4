//! `adaptask plugin check <file.wasm> [--world trigger|skill] [--mission DIR
//! [--scenario F]]`: checks a plugin component against its world (package
//! version, imports and exports), makes smoke calls under the default limits
//! against the sample food-delivery world — or, with `--mission`, a trigger
//! is called in that mission's world with the contexts and params its run
//! would use ([`mission`]) — and explains every problem plainly. A skill
//! whose run fails is flagged. Exits non-zero on any failure.

pub(crate) mod mission;
pub(crate) mod sample;

use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::Arc;

use adaptask_plugin_host::{
    CallError, HostConfig, LoadError, Plugin, PluginHost, PluginKind, Status, TriggerContext, world,
};
use anyhow::Context as _;

/// Arguments of `adaptask plugin`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, clap::Subcommand)]
enum Command {
    /// Check a component against its world and make smoke calls under limits
    /// (in the sample world, or with --mission in a mission's world).
    Check(CheckArgs),
    /// Scaffold a plugin project (Rust or Python) outside the repository.
    New(super::plugin_sdk::NewArgs),
    /// Build a plugin project, check it, and print the component's path.
    Build(super::plugin_sdk::BuildArgs),
}

/// Arguments of `adaptask plugin check`.
#[derive(Debug, clap::Args)]
struct CheckArgs {
    /// The component file (`.wasm`, built for wasm32-wasip2).
    file: PathBuf,
    /// The world to check against (default: the world the exports match).
    #[arg(long)]
    world: Option<PluginKind>,
    /// Make a trigger's smoke calls in this mission folder's world: its map,
    /// the scenario's people and objects (as the scenario starts), the
    /// clinical records the run would send, and the context and params of
    /// each alternative whose trigger names the plugin (the file's name
    /// without `.wasm`); if none does, the plugin is called in place of every
    /// alternative's trigger. Skills are still run in the sample world.
    #[arg(long, value_name = "DIR")]
    mission: Option<PathBuf>,
    /// The scenario of `--mission` (default: the one `adaptask run` picks:
    /// `scenarios/default.yaml`, else the first `scenarios/*.yaml` by name;
    /// a mission without scenarios has its map alone).
    #[arg(long, value_name = "FILE", requires = "mission")]
    scenario: Option<PathBuf>,
}

/// Runs `adaptask plugin`.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    match args.command {
        Command::Check(a) => check(a),
        Command::New(a) => super::plugin_sdk::new(a),
        Command::Build(a) => super::plugin_sdk::build(a, |file, world| {
            check(CheckArgs {
                file,
                world,
                mission: None,
                scenario: None,
            })
        }),
    }
}

/// Why a check failed.
enum Problem {
    Load(LoadError),
    Call(CallError),
    /// A trigger call failed in a mission's world.
    MissionCall(CallError),
    /// A skill's run failed in the sample world.
    SkillFailed(String),
}

fn check(args: CheckArgs) -> anyhow::Result<ExitCode> {
    let bytes = std::fs::read(&args.file)
        .with_context(|| format!("cannot read {}", args.file.display()))?;
    let mission = match &args.mission {
        Some(dir) => Some(mission::MissionWorld::load(dir, args.scenario.as_deref())?),
        None => None,
    };
    let name = args
        .file
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "plugin".into());
    // The run's AOT cache: a checked component then loads without compiling.
    let host = PluginHost::new(HostConfig {
        cache_dir: super::run::default_cache_dir(),
        ..HostConfig::default()
    })?;
    println!("checking {} ({} bytes)", args.file.display(), bytes.len());
    let plugin = match host.load(&name, &bytes, args.world) {
        Ok(p) => p,
        Err(e) => return Ok(fail(&Problem::Load(e))),
    };
    println!(
        "  world: {} — imports and exports match {}@{}",
        plugin.kind(),
        world::PACKAGE,
        world::VERSION
    );
    let limits = plugin.limits();
    println!(
        "  limits: {} fuel per call, {} MiB memory, {} KiB output",
        limits.fuel,
        limits.memory_bytes >> 20,
        limits.output_bytes >> 10
    );
    let smoke = match (plugin.kind(), &mission) {
        (PluginKind::Trigger, Some(world)) => smoke_trigger_in(&plugin, &name, world),
        (PluginKind::Trigger, None) => smoke_trigger(&plugin),
        (PluginKind::Skill, world) => {
            if world.is_some() {
                println!(
                    "  note: --mission makes a trigger's smoke calls; a skill's run is smoke-tested in the sample world"
                );
            }
            smoke_skill(&plugin)
        }
    };
    match smoke {
        Ok(()) => {
            println!("OK: `{name}` conforms to the {} world", plugin.kind());
            Ok(ExitCode::SUCCESS)
        }
        Err(e) => Ok(fail(&e)),
    }
}

/// Evaluates the trigger for each patient mobility, alone in the room.
fn smoke_trigger(plugin: &Arc<Plugin>) -> Result<(), Problem> {
    let ctx = TriggerContext {
        mission: "food-delivery".into(),
        adaptable_task: "deliver_meal".into(),
        alternative: "sample".into(),
        robot: "carrier-1".into(),
        params: vec![
            ("patient".to_string(), "inpatient".to_string()),
            ("room".to_string(), "patient_room".to_string()),
        ],
    };
    for mobility in ["self-sufficient", "needs-help", "bedridden"] {
        let (world, knowledge) = sample::food_delivery(mobility);
        let mut instance = plugin
            .instantiate_trigger(world.services(knowledge))
            .map_err(Problem::Call)?;
        let verdict = instance.evaluate(&ctx).map_err(Problem::Call)?;
        println!(
            "  smoke call: evaluate(patient=inpatient, room=patient_room) with {mobility} patient alone → {} ({})",
            verdict.holds, verdict.reason
        );
    }
    Ok(())
}

/// Evaluates the trigger where the mission's run would: once per
/// alternative whose trigger names `name` (else in place of every
/// alternative's trigger), with the alternative's context and params, in the
/// mission's world. Prints every call's verdict and reason (or error); the
/// first error is the problem.
fn smoke_trigger_in(
    plugin: &Arc<Plugin>,
    name: &str,
    world: &mission::MissionWorld,
) -> Result<(), Problem> {
    println!("  smoke world: {}", world.describe());
    let knowledge = world.knowledge();
    if knowledge.is_empty() {
        println!("  knowledge: no facts");
    } else {
        let facts: Vec<String> = knowledge.iter().map(|(k, v)| format!("{k}={v}")).collect();
        println!("  knowledge: {}", facts.join(", "));
    }
    let calls = world.trigger_calls(name);
    if calls.is_empty() {
        println!(
            "  no smoke call: mission `{}` has no alternatives, so no trigger is evaluated in its run",
            world.folder.mission.name
        );
        return Ok(());
    }
    if !calls[0].own {
        println!(
            "  no alternative of mission `{}` names `{name}` as its trigger: it is called in place of each alternative's trigger",
            world.folder.mission.name
        );
    }
    let mut first_error = None;
    for call in &calls {
        let ctx = &call.context;
        let params: Vec<String> = ctx.params.iter().map(|(k, v)| format!("{k}={v}")).collect();
        let result = plugin
            .instantiate_trigger(world.services(&ctx.robot))
            .and_then(|mut instance| instance.evaluate(ctx));
        let answer = match &result {
            Ok(verdict) => format!("{} ({})", verdict.holds, verdict.reason),
            Err(e) => format!("error: {e}"),
        };
        println!(
            "  smoke call: evaluate({}) for alternative `{}` of `{}`, robot `{}` → {answer}",
            params.join(", "),
            ctx.alternative,
            ctx.adaptable_task,
            ctx.robot,
        );
        if let Err(e) = result {
            first_error.get_or_insert(e);
        }
    }
    match first_error {
        Some(e) => Err(Problem::MissionCall(e)),
        None => Ok(()),
    }
}

/// Starts a run with sample parameters, ticks it while the sample world
/// settles, and halts it; a run that fails is a problem.
fn smoke_skill(plugin: &Arc<Plugin>) -> Result<(), Problem> {
    let (world, knowledge) = sample::food_delivery("bedridden");
    let mut skill = plugin
        .instantiate_skill(world.services(knowledge))
        .map_err(Problem::Call)?;
    let params: Vec<(String, String)> = [
        ("place", "patient_room_door"),
        ("object", "meal"),
        ("role", "assistant_robot"),
        ("action", "pick"),
        ("until", "loaded"),
    ]
    .iter()
    .map(|(n, v)| (n.to_string(), v.to_string()))
    .collect();
    let run = skill.start(&params).map_err(Problem::Call)?;
    let mut status = skill.tick(run).map_err(Problem::Call)?;
    let mut ticks = 1;
    while status == Status::Running && ticks < 6 {
        world.settle(0.1);
        status = skill.tick(run).map_err(Problem::Call)?;
        ticks += 1;
    }
    if status == Status::Running {
        skill.halt(run).map_err(Problem::Call)?;
    }
    println!("  smoke call: run, {ticks} tick(s) → {status:?}");
    match status {
        Status::Failure(reason) => Err(Problem::SkillFailed(reason)),
        _ => Ok(()),
    }
}

/// Prints the problem and what to do about it; returns the failure exit code.
fn fail(problem: &Problem) -> ExitCode {
    match problem {
        Problem::Load(e) => println!("FAIL: {e}"),
        Problem::Call(e) | Problem::MissionCall(e) => println!("FAIL: {e}"),
        Problem::SkillFailed(reason) => {
            println!("FAIL: the skill's run failed in the sample world: {reason}")
        }
    }
    println!("  {}", explain(problem));
    ExitCode::FAILURE
}

fn explain(problem: &Problem) -> &'static str {
    match problem {
        Problem::MissionCall(CallError::TriggerFailed { .. }) => {
            "the trigger returned err(...) in the mission's world, where its run would evaluate it: check that the alternative's params name a room of the map and people or facts the scenario has (the run would count the alternative as not applicable)."
        }
        Problem::MissionCall(e) => explain(&Problem::Call(e.clone())),
        Problem::Load(LoadError::NotAComponent { .. }) => {
            "adaptask runs WebAssembly components: build the plugin with `cargo build --target wasm32-wasip2 --release` and pass the .wasm it produces."
        }
        Problem::Load(LoadError::InitialMemory { .. }) => {
            "the component declares more initial linear memory than a plugin may have: link it with a smaller initial memory (e.g. drop `--initial-memory`) and allocate as it runs."
        }
        Problem::Load(LoadError::Compile { .. }) => {
            "the file looks like a component but is invalid or truncated: rebuild it and make sure it was copied completely."
        }
        Problem::Load(LoadError::Version { .. }) => {
            "the plugin was built for another version of the package: regenerate its bindings from `adaptask wit` (or wit/) of this adaptask and rebuild it."
        }
        Problem::Load(LoadError::WorldMismatch { .. }) => {
            "the plugin does not fit its world: generate its bindings with wit-bindgen from wit/ of this adaptask (world `trigger`, `skill`, `hospital-trigger` or `hospital-skill`); triggers may only read."
        }
        Problem::Load(LoadError::LimitTooLarge { .. }) => {
            "ask for a memory cap no larger than the host maximum."
        }
        Problem::Call(CallError::Trap { .. }) => {
            "the plugin crashed during the smoke call (a panic or another trap); fix the guest code — a robot would see this call fail."
        }
        Problem::Call(CallError::DeadlineExceeded { .. }) => {
            "the smoke call did not finish within its fuel budget: the plugin loops forever or does far too much work for one call."
        }
        Problem::Call(CallError::MemoryLimit { .. }) => {
            "the plugin tried to grow its memory past its cap: it allocates without bound."
        }
        Problem::Call(CallError::OutputTooLarge { .. }) => {
            "the plugin returned a string longer than the output limit; keep reasons and error messages short."
        }
        Problem::Call(CallError::TriggerFailed { .. }) => {
            "the trigger returned err(...) in the sample world, where the clinical record (inpatient.mobility) and the room (patient_room) exist; a trigger must decide there."
        }
        Problem::Call(CallError::WrongKind { .. }) => "pass --world matching the plugin's exports.",
        Problem::Call(CallError::UnknownPlugin(_) | CallError::NoRun { .. }) => {
            "the plugin runtime itself failed; see the message above."
        }
        Problem::SkillFailed(_) => {
            "with the sample parameters (place=patient_room_door, object=meal, role=assistant_robot, action=pick, until=loaded) the run should not fail; a robot would see its task fail. Check the reason above."
        }
    }
}
