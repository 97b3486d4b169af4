//! `adaptask replay`: read an MCAP recording of a run (`adaptask run
//! --trace run.mcap`), say what it holds, and redraw the run from it.

use std::path::PathBuf;
use std::process::ExitCode;

use adaptask_trace::Recording;
use anyhow::Context;

/// Arguments of `adaptask replay`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The recording (`adaptask run … --trace run.mcap`).
    pub recording: PathBuf,
    /// Draw the run (SVG) here, as `adaptask run --svg` draws it.
    #[arg(long)]
    pub svg: Option<PathBuf>,
}

/// Runs `adaptask replay`.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    let recording = Recording::read(&args.recording)?;
    println!(
        "{}: {}, {} steps ({:.1} s simulated)",
        args.recording.display(),
        recording.mission.title,
        recording.end.step,
        recording.end.time_s
    );
    for (topic, channel) in &recording.channels {
        println!(
            "  {topic:<22} {:>7} messages  {} ({})",
            channel.messages, channel.schema, channel.message_encoding
        );
    }
    for d in &recording.decisions {
        println!(
            "decision at {:.2} s: {} → {}{}",
            d.time_s,
            d.task,
            d.choice.as_deref().unwrap_or("no applicable alternative"),
            if d.robot.is_empty() {
                String::new()
            } else {
                format!(" (by {})", d.robot)
            }
        );
    }
    if let Some(path) = &args.svg {
        std::fs::write(path, recording.svg())
            .with_context(|| format!("cannot write {}", path.display()))?;
        println!("picture: {}", path.display());
    }
    Ok(ExitCode::SUCCESS)
}
