//! `adaptask plugin check <file.wasm> [--world trigger|skill]`: checks a
//! plugin component against its world (imports and exports), makes a smoke
//! call under the default limits against the sample food-delivery world, and
//! explains every problem plainly. Exits non-zero on any failure.

use std::path::PathBuf;
use std::process::ExitCode;

use adaptask_plugin_host::memory::{self, MemoryKnowledge, MemoryWorld};
use adaptask_plugin_host::{HostConfig, NodeStatus, Plugin, PluginError, PluginHost, World};
use anyhow::Context as _;

/// Arguments of `adaptask plugin`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, clap::Subcommand)]
enum Command {
    /// Check a component against its world and make a smoke call under limits.
    Check(CheckArgs),
}

/// Arguments of `adaptask plugin check`.
#[derive(Debug, clap::Args)]
struct CheckArgs {
    /// The component file (`.wasm`, built for wasm32-wasip2).
    file: PathBuf,
    /// The world to check against (default: the world the exports match).
    #[arg(long)]
    world: Option<World>,
}

/// Runs `adaptask plugin`.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    match args.command {
        Command::Check(a) => check(a),
    }
}

fn check(args: CheckArgs) -> anyhow::Result<ExitCode> {
    let bytes = std::fs::read(&args.file)
        .with_context(|| format!("cannot read {}", args.file.display()))?;
    let name = args
        .file
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "plugin".into());
    let host = PluginHost::new(HostConfig::default())?;
    println!("checking {} ({} bytes)", args.file.display(), bytes.len());
    let plugin = match host.load(&name, &bytes, args.world) {
        Ok(p) => p,
        Err(e) => return Ok(fail(&e)),
    };
    println!(
        "  world: {} — imports and exports match adaptask:mission@0.1.0",
        plugin.world()
    );
    let limits = plugin.limits();
    println!(
        "  limits: {} fuel per call, {} MiB memory, {} KiB output",
        limits.fuel,
        limits.memory_bytes >> 20,
        limits.output_bytes >> 10
    );
    let smoke = match plugin.world() {
        World::Trigger => smoke_trigger(&plugin),
        World::Skill => smoke_skill(&plugin),
    };
    match smoke {
        Ok(()) => {
            println!("OK: `{name}` conforms to the {} world", plugin.world());
            Ok(ExitCode::SUCCESS)
        }
        Err(e) => Ok(fail(&e)),
    }
}

/// Evaluates the trigger for each patient mobility, alone in the room.
fn smoke_trigger(plugin: &std::sync::Arc<Plugin>) -> Result<(), PluginError> {
    let params = vec![
        ("patient".to_string(), "inpatient".to_string()),
        ("room".to_string(), "patient_room".to_string()),
    ];
    for mobility in ["self-sufficient", "needs-help", "bedridden"] {
        let (world, knowledge) = memory::food_delivery(mobility);
        let mut instance = plugin.instantiate_trigger(world.services(knowledge))?;
        let verdict = instance.evaluate(&params)?;
        println!(
            "  smoke call: evaluate(patient=inpatient, room=patient_room) with {mobility} patient alone → {verdict}"
        );
    }
    Ok(())
}

/// Starts the skill with sample parameters, ticks it while the sample world
/// settles, and halts it.
fn smoke_skill(plugin: &std::sync::Arc<Plugin>) -> Result<(), PluginError> {
    let (world, knowledge): (std::sync::Arc<MemoryWorld>, std::sync::Arc<MemoryKnowledge>) =
        memory::food_delivery("bedridden");
    let mut skill = plugin.instantiate_skill(world.services(knowledge))?;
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
    let mut status = skill.start(&params)?;
    let mut ticks = 0;
    while status == NodeStatus::Running && ticks < 5 {
        world.settle(0.1);
        status = skill.tick()?;
        ticks += 1;
    }
    skill.halt()?;
    println!("  smoke call: start, {ticks} tick(s), halt → {status:?}");
    Ok(())
}

/// Prints the problem and what to do about it; returns the failure exit code.
fn fail(error: &PluginError) -> ExitCode {
    println!("FAIL: {error}");
    println!("  {}", explain(error));
    ExitCode::FAILURE
}

fn explain(error: &PluginError) -> &'static str {
    match error {
        PluginError::NotAComponent { .. } => {
            "adaptask runs WebAssembly components: build the plugin with `cargo build --target wasm32-wasip2 --release` and pass the .wasm it produces."
        }
        PluginError::Compile { .. } => {
            "the file looks like a component but is invalid or truncated: rebuild it and make sure it was copied completely."
        }
        PluginError::WorldMismatch { .. } => {
            "the plugin was built against another world or package version: generate its bindings with wit-bindgen from wit/ of this adaptask (package adaptask:mission@0.1.0, world `trigger` or `skill`)."
        }
        PluginError::Trap { .. } => {
            "the plugin crashed during the smoke call (a panic or another trap); fix the guest code — a robot would see this call fail."
        }
        PluginError::DeadlineExceeded { .. } => {
            "the smoke call did not finish within its fuel budget: the plugin loops forever or does far too much work for one call."
        }
        PluginError::MemoryLimit { .. } => {
            "the plugin tried to grow its memory past its cap: it allocates without bound."
        }
        PluginError::OutputTooLarge { .. } => {
            "the plugin returned a string longer than the output limit; keep error messages short."
        }
        PluginError::TriggerFailed { .. } => {
            "the trigger returned err(...) in the sample world, where the clinical record (inpatient.mobility) and the room (patient_room) exist; a trigger must decide there."
        }
        PluginError::WrongKind { .. } => "pass --world matching the plugin's exports.",
        PluginError::UnknownPlugin(_)
        | PluginError::NothingToRollBack(_)
        | PluginError::Io(_)
        | PluginError::Runtime(_) => "the plugin runtime itself failed; see the message above.",
    }
}
