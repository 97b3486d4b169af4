//! `adaptask plugin check <file.wasm> [--world trigger|skill] [--mission DIR
//! [--scenario F]]`: checks a plugin component against its world (package
//! version, imports and exports), makes smoke calls under the default limits
//! against the sample food-delivery world — or, with `--mission`, in that
//! mission's world with the contexts and params its run would use
//! ([`mission`]): a trigger evaluated for the alternatives that name it, a
//! skill run for the tasks whose skill it implements — and explains every
//! problem plainly. A skill whose run fails is flagged. Exits non-zero on
//! any failure.

pub(crate) mod mission;
pub(crate) mod sample;

use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::Arc;

use adaptask_plugin_host::{
    CallError, HostConfig, LoadError, Param, Plugin, PluginHost, PluginKind, SkillInstance, Status,
    TriggerContext, world,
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
    /// Build a plugin project, check it (in a mission's world with
    /// --mission), and print the component's path; exit 0 only when a
    /// checked component was published.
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
    /// Make the smoke calls in this mission folder's world: its map, the
    /// scenario's people and objects (as the scenario starts), the clinical
    /// records the run would send. A trigger is evaluated with the context
    /// and params of each alternative whose trigger names the plugin (the
    /// file's name without `.wasm`); if none does, in place of every
    /// alternative's trigger. A skill is run with the params of each task
    /// whose skill's descriptor names the plugin, by the robot of the task's
    /// role; if none does, in the sample world.
    #[arg(long, value_name = "DIR")]
    mission: Option<PathBuf>,
    /// The scenario of `--mission`, a file or a name of its `scenarios/`
    /// (default: the one `adaptask run` picks:
    /// `scenarios/default.yaml`, else the first `scenarios/*.yaml` by name;
    /// a mission without scenarios has its map alone).
    #[arg(long, value_name = "FILE", requires = "mission")]
    scenario: Option<PathBuf>,
    /// The plugin's name (default: the file's name without `.wasm`).
    #[arg(skip)]
    name: Option<String>,
}

/// Runs `adaptask plugin`.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    match args.command {
        Command::Check(a) => check(a),
        Command::New(a) => super::plugin_sdk::new(a),
        Command::Build(a) => super::plugin_sdk::build(a, |request| {
            check(CheckArgs {
                file: request.file,
                world: request.world,
                mission: request.mission,
                scenario: request.scenario,
                name: Some(request.name),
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
    /// A skill's run failed in the sample world, for a reason that names no
    /// parameter.
    SkillFailed(String),
    /// A skill's runs failed in a mission's world: for each, the task (and
    /// its alternative) and the reason.
    MissionSkillFailed(Vec<(String, String)>),
}

fn check(args: CheckArgs) -> anyhow::Result<ExitCode> {
    let bytes = std::fs::read(&args.file)
        .with_context(|| format!("cannot read {}", args.file.display()))?;
    let mission = match &args.mission {
        Some(dir) => Some(mission::MissionWorld::load(dir, args.scenario.as_deref())?),
        None => None,
    };
    let name = args.name.clone().unwrap_or_else(|| {
        args.file
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_else(|| "plugin".into())
    });
    // The run's AOT cache: a checked component then loads without compiling.
    let host = PluginHost::new(HostConfig {
        cache_dir: super::run::default_cache_dir(),
        ..HostConfig::default()
    })?;
    match &args.name {
        // `plugin build`: the file is the staged build, not yet published.
        Some(name) => println!("checking the new build of `{name}` ({} bytes)", bytes.len()),
        None => println!("checking {} ({} bytes)", args.file.display(), bytes.len()),
    }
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
        (PluginKind::Skill, Some(world)) => smoke_skill_in(&plugin, &name, world),
        (PluginKind::Skill, None) => smoke_skill(&plugin),
    };
    match smoke {
        Ok(Smoke::Passed) => {
            println!("OK: `{name}` conforms to the {} world", plugin.kind());
            Ok(ExitCode::SUCCESS)
        }
        Ok(Smoke::Inconclusive(why)) => {
            println!("warning: {why}");
            println!(
                "OK: `{name}` conforms to the {} world and its limits; its answers were not checked: check it with --mission DIR of a mission that uses it",
                plugin.kind()
            );
            Ok(ExitCode::SUCCESS)
        }
        Err(e) => Ok(fail(&e)),
    }
}

/// How the smoke calls went, when nothing failed.
enum Smoke {
    /// Every call answered.
    Passed,
    /// The calls ran within the limits, but in a world or with params that
    /// are not the plugin's own (the sample world, another plugin's
    /// alternatives), where an `err` or a failed run says nothing: why.
    Inconclusive(String),
}

/// Evaluates the trigger for each patient mobility, alone in the room. An
/// `err` that names a parameter is inconclusive (the trigger's params are
/// another mission's, see [`names_a_parameter`]); any other `err`, a trap or
/// a limit is a failure.
fn smoke_trigger(plugin: &Arc<Plugin>) -> Result<Smoke, Problem> {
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
    let mut erred = None;
    for mobility in ["self-sufficient", "needs-help", "bedridden"] {
        let (world, knowledge) = sample::food_delivery(mobility);
        let mut instance = plugin
            .instantiate_trigger(world.services(knowledge))
            .map_err(Problem::Call)?;
        let answer = match instance.evaluate(&ctx) {
            Ok(verdict) => format!("{} ({})", verdict.holds, verdict.reason),
            Err(e @ CallError::TriggerFailed { .. }) => {
                let CallError::TriggerFailed { reason, .. } = &e else {
                    unreachable!()
                };
                let answer = format!("err({reason})");
                erred.get_or_insert(e);
                answer
            }
            Err(e) => return Err(Problem::Call(e)),
        };
        println!(
            "  smoke call: evaluate(patient=inpatient, room=patient_room) with {mobility} patient alone → {answer}"
        );
    }
    match erred {
        None => Ok(Smoke::Passed),
        Some(CallError::TriggerFailed { reason, .. }) if names_a_parameter(&reason) => {
            Ok(Smoke::Inconclusive(format!(
                "the trigger answered err({reason}) in the sample food-delivery world (params patient=inpatient, room=patient_room): its params are another mission's"
            )))
        }
        Some(e) => Err(Problem::Call(e)),
    }
}

/// Whether a plugin's error names a parameter (`missing parameter `object``,
/// the convention of the templates and the shipped plugins): then the sample
/// world's params are not the plugin's own, and its answers there say
/// nothing about it.
fn names_a_parameter(reason: &str) -> bool {
    reason.to_lowercase().contains("parameter")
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
) -> Result<Smoke, Problem> {
    print_world(world);
    let calls = world.trigger_calls(name);
    if calls.is_empty() {
        println!(
            "  no smoke call: mission `{}` has no alternatives, so no trigger is evaluated in its run",
            world.folder.mission.name
        );
        return Ok(Smoke::Passed);
    }
    let own = calls[0].own;
    if !own {
        println!(
            "  no alternative of mission `{}` names `{name}` as its trigger: it is called in place of each alternative's trigger",
            world.folder.mission.name
        );
    }
    let mut first_error = None;
    for call in &calls {
        let ctx = &call.context;
        let result = plugin
            .instantiate_trigger(world.services(&ctx.robot))
            .and_then(|mut instance| instance.evaluate(ctx));
        let answer = match &result {
            Ok(verdict) => format!("{} ({})", verdict.holds, verdict.reason),
            Err(e) => format!("error: {e}"),
        };
        println!(
            "  smoke call: evaluate({}) for alternative `{}` of `{}`, robot `{}` → {answer}",
            show_params(&ctx.params),
            ctx.alternative,
            ctx.adaptable_task,
            ctx.robot,
        );
        if let Err(e) = result {
            first_error.get_or_insert(e);
        }
    }
    match first_error {
        Some(CallError::TriggerFailed { reason, .. }) if !own => Ok(Smoke::Inconclusive(format!(
            "the trigger answered err({reason}) with the params of other plugins' alternatives: no alternative of mission `{}` names `{name}`",
            world.folder.mission.name
        ))),
        Some(e) => Err(Problem::MissionCall(e)),
        None => Ok(Smoke::Passed),
    }
}

/// Prints the mission's world and its knowledge.
fn print_world(world: &mission::MissionWorld) {
    println!("  smoke world: {}", world.describe());
    let knowledge = world.knowledge();
    if knowledge.is_empty() {
        println!("  knowledge: no facts");
    } else {
        let facts: Vec<String> = knowledge.iter().map(|(k, v)| format!("{k}={v}")).collect();
        println!("  knowledge: {}", facts.join(", "));
    }
}

/// `k=v, k=v`.
fn show_params(params: &[Param]) -> String {
    let params: Vec<String> = params.iter().map(|(k, v)| format!("{k}={v}")).collect();
    params.join(", ")
}

/// The sample parameters of a skill's smoke run (food delivery's).
const SAMPLE_PARAMS: [(&str, &str); 5] = [
    ("place", "patient_room_door"),
    ("object", "meal"),
    ("role", "assistant_robot"),
    ("action", "pick"),
    ("until", "loaded"),
];

/// How many times a smoke run is ticked at most.
const SMOKE_TICKS: u32 = 6;

/// Starts a run of `skill` with `params` and ticks it up to
/// [`SMOKE_TICKS`] times while it runs, calling `between` before every tick
/// after the first; halts it if it still runs. (ticks, last status).
fn smoke_run(
    skill: &mut SkillInstance,
    params: &[Param],
    mut between: impl FnMut(),
) -> Result<(u32, Status), CallError> {
    let run = skill.start(params)?;
    let mut status = skill.tick(run)?;
    let mut ticks = 1;
    while status == Status::Running && ticks < SMOKE_TICKS {
        between();
        status = skill.tick(run)?;
        ticks += 1;
    }
    if status == Status::Running {
        skill.halt(run)?;
    }
    Ok((ticks, status))
}

/// Starts a run with sample parameters, ticks it while the sample world
/// settles, and halts it; a run that fails for a reason that names a
/// parameter is inconclusive (the sample params are food delivery's), any
/// other failure, a trap or a limit is a failure.
fn smoke_skill(plugin: &Arc<Plugin>) -> Result<Smoke, Problem> {
    let (world, knowledge) = sample::food_delivery("bedridden");
    let mut skill = plugin
        .instantiate_skill(world.services(knowledge))
        .map_err(Problem::Call)?;
    let params: Vec<Param> = SAMPLE_PARAMS
        .iter()
        .map(|(n, v)| (n.to_string(), v.to_string()))
        .collect();
    let (ticks, status) =
        smoke_run(&mut skill, &params, || world.settle(0.1)).map_err(Problem::Call)?;
    println!("  smoke call: run, {ticks} tick(s) → {status:?}");
    match status {
        Status::Failure(reason) if names_a_parameter(&reason) => Ok(Smoke::Inconclusive(format!(
            "the skill's run failed in the sample food-delivery world ({}): {reason}",
            show_params(&params)
        ))),
        Status::Failure(reason) => Err(Problem::SkillFailed(reason)),
        _ => Ok(Smoke::Passed),
    }
}

/// Runs the skill where the mission's run would: once per task whose
/// skill's descriptor names `name`, with the task's params and the reserved
/// `skill`, as the robot of the task's role, in the mission's world (which
/// does not move: the run is ticked a few times and halted if it still
/// runs). Prints every call; the runs that fail (or the first call error)
/// are the problem. A mission that does not use the plugin: the sample
/// world's call.
fn smoke_skill_in(
    plugin: &Arc<Plugin>,
    name: &str,
    world: &mission::MissionWorld,
) -> Result<Smoke, Problem> {
    print_world(world);
    let calls = world.skill_calls(name);
    if calls.is_empty() {
        println!(
            "  no task of mission `{}` runs a skill whose plugin is `{name}` (skills.yaml): its run is smoke-tested in the sample world",
            world.folder.mission.name
        );
        return smoke_skill(plugin);
    }
    let mut failed = Vec::new();
    let mut first_error = None;
    for call in &calls {
        let result = plugin
            .instantiate_skill(world.services(&call.robot))
            .and_then(|mut skill| smoke_run(&mut skill, &call.params, || {}));
        let of = match &call.alternative {
            Some(alternative) => format!(" (alternative `{alternative}`)"),
            None => String::new(),
        };
        let answer = match &result {
            Ok((ticks, Status::Running)) => format!("{ticks} tick(s) → Running, halted"),
            Ok((ticks, status)) => format!("{ticks} tick(s) → {status:?}"),
            Err(e) => format!("error: {e}"),
        };
        println!(
            "  smoke call: {}{of} run({}) as `{}`, {answer}",
            call.task,
            show_params(&call.params),
            call.robot,
        );
        match result {
            Ok((_, Status::Failure(reason))) => {
                failed.push((format!("task `{}`{of}", call.task), reason))
            }
            Ok(_) => {}
            Err(e) => {
                first_error.get_or_insert(e);
            }
        }
    }
    if let Some(e) = first_error {
        return Err(Problem::Call(e));
    }
    if failed.is_empty() {
        Ok(Smoke::Passed)
    } else {
        Err(Problem::MissionSkillFailed(failed))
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
        Problem::MissionSkillFailed(failed) => {
            let runs: Vec<String> = failed
                .iter()
                .map(|(task, reason)| format!("{task}: {reason}"))
                .collect();
            println!(
                "FAIL: the skill's run failed in the mission's world for {}",
                runs.join("; ")
            )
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
            "the trigger returned err(...) in the sample world, where the clinical record (inpatient.mobility) and the room (patient_room) exist; a food-delivery trigger must decide there. Another mission's trigger may need its own params and world: check it with --mission DIR of a mission whose alternative names it."
        }
        Problem::Call(CallError::WrongKind { .. }) => "pass --world matching the plugin's exports.",
        Problem::Call(CallError::UnknownPlugin(_) | CallError::NoRun { .. }) => {
            "the plugin runtime itself failed; see the message above."
        }
        Problem::SkillFailed(_) => {
            "with the sample parameters (place=patient_room_door, object=meal, role=assistant_robot, action=pick, until=loaded) the run should not fail; a robot would see its task fail. Check the reason above; the sample parameters may not suit this skill; check it with --mission DIR of a mission that uses it."
        }
        Problem::MissionSkillFailed(_) => {
            "the run failed with the params the mission gives the task, as the robot of its role, in the world as the scenario starts (the check does not move it: commands are answered at once and stay under way); the robot would see that task fail. Check the task's params and the scenario's people, objects and knowledge."
        }
    }
}
