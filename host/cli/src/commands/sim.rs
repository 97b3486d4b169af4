//! `adaptask sim`: run a scenario of a mission folder, draw it as SVG and
//! write its trace as JSON lines.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use adaptask_sim::{GoalOutcome, GoalScript};
use anyhow::{Context, bail};

/// Arguments of `adaptask sim`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The mission folder (map.yaml, robots.yaml, ...).
    pub mission: PathBuf,
    /// The scenario file (seed, robots' poses, people, objects).
    #[arg(long)]
    pub scenario: PathBuf,
    /// How many steps to run at most (20 steps per simulated second).
    #[arg(long, default_value_t = 6000)]
    pub steps: u64,
    /// Where to write the picture (SVG).
    #[arg(long)]
    pub out: PathBuf,
    /// Where to write the trace (JSON lines); default: next to --out as `<name>.trace.jsonl`.
    #[arg(long)]
    pub trace: Option<PathBuf>,
    /// A navigation goal `robot=place`; repeat it, each robot's goals run in order.
    #[arg(long = "goal", value_name = "ROBOT=PLACE")]
    pub goals: Vec<String>,
    /// Seconds a robot waits at each reached goal (so people can load or take the meal).
    #[arg(long, default_value_t = 5.0)]
    pub dwell_s: f64,
    /// Keep running until --steps even after every goal is done.
    #[arg(long)]
    pub full: bool,
}

fn trace_path(args: &Args) -> PathBuf {
    if let Some(path) = &args.trace {
        return path.clone();
    }
    let stem = args
        .out
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "run".into());
    args.out.with_file_name(format!("{stem}.trace.jsonl"))
}

fn write(path: &Path, text: &str) -> anyhow::Result<()> {
    std::fs::write(path, text).with_context(|| format!("cannot write {}", path.display()))
}

/// Runs `adaptask sim`.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    let mut world = adaptask_sim::load_world(&args.mission, &args.scenario)?;
    let dwell_steps = (args.dwell_s.max(0.0) / world.dt()).round() as u64;
    let mut script = GoalScript::new(dwell_steps);
    for goal in &args.goals {
        let Some((robot, place)) = goal.split_once('=') else {
            bail!("--goal `{goal}`: expected ROBOT=PLACE, e.g. turtlebot1=kitchen");
        };
        if world.robot_index(robot).is_none() {
            let ids: Vec<&str> = world.robot_ids().collect();
            bail!(
                "--goal `{goal}`: no robot `{robot}` in the scenario (robots: {})",
                ids.join(", ")
            );
        }
        if !world.map().places.contains_key(place) {
            let places: Vec<&String> = world.map().places.keys().collect();
            bail!("--goal `{goal}`: no place `{place}` on the map (places: {places:?})");
        }
        script.push(robot, place);
    }
    for _ in 0..args.steps {
        script.tick(&mut world);
        if !args.full && !args.goals.is_empty() && script.finished() {
            break;
        }
        world.step();
    }
    let title = args
        .scenario
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    write(&args.out, &adaptask_sim::svg::render(&world, &title))?;
    let trace = trace_path(&args);
    write(&trace, world.trace_text())?;
    let mut failed = false;
    for (robot, outcome) in script.outcomes() {
        match outcome {
            GoalOutcome::Done => println!("{robot}: every goal reached"),
            GoalOutcome::Running => {
                println!("{robot}: goals still pending after {} steps", args.steps)
            }
            GoalOutcome::Failed { place, status } => {
                failed = true;
                println!("{robot}: goal {place} failed ({status})");
            }
        }
    }
    let objects: Vec<String> = world
        .data_objects()
        .into_iter()
        .map(|(name, state, holder)| match holder {
            "" => format!("{name} {state}"),
            holder => format!("{name} {state} ({holder})"),
        })
        .collect();
    println!(
        "{} steps ({:.1} simulated s); {}; picture {}; trace {}",
        world.step_count(),
        world.time(),
        if objects.is_empty() {
            "no objects".to_string()
        } else {
            objects.join(", ")
        },
        args.out.display(),
        trace.display()
    );
    Ok(if failed {
        ExitCode::FAILURE
    } else {
        ExitCode::SUCCESS
    })
}
