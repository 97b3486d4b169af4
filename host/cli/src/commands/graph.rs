//! `adaptask graph`: Graphviz DOT of a mission's iHTN, drawn like the paper's
//! figures (render with `adaptask graph missions/food-delivery | dot -Tpng -o ihtn.png`),
//! or with `--plans` of the robots' local plans.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::Context as _;

/// Arguments of `adaptask graph`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The mission folder.
    pub dir: PathBuf,
    /// Draw the local plans (one cluster per robot) instead of the iHTN.
    #[arg(long)]
    pub plans: bool,
    /// Write the DOT text to this file instead of stdout.
    #[arg(long, short)]
    pub out: Option<PathBuf>,
}

/// Runs `adaptask graph`.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    let folder = adaptask_mission::load(&args.dir)
        .map_err(|errors| anyhow::anyhow!("{errors}"))
        .with_context(|| format!("cannot load mission folder {}", args.dir.display()))?;
    let text = if args.plans {
        let coalition =
            adaptask_mission::form(&folder).context("cannot form a coalition to draw plans for")?;
        let plans = adaptask_mission::synthesize(&folder, &coalition);
        adaptask_mission::dot::plans::plans(&folder, &plans)
    } else {
        adaptask_mission::dot::ihtn(&folder)
    };
    match &args.out {
        Some(path) => std::fs::write(path, &text)
            .with_context(|| format!("cannot write {}", path.display()))?,
        None => print!("{text}"),
    }
    Ok(ExitCode::SUCCESS)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn draw(plans: bool) -> String {
        let dir =
            std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../missions/food-delivery");
        let out =
            std::env::temp_dir().join(format!("adaptask-graph-{plans}-{}.dot", std::process::id()));
        run(Args {
            dir,
            plans,
            out: Some(out.clone()),
        })
        .expect("draws");
        let text = std::fs::read_to_string(&out).expect("written");
        let _ = std::fs::remove_file(&out);
        text
    }

    #[test]
    fn writes_well_formed_ihtn_and_plan_drawings() {
        let ihtn = draw(false);
        adaptask_mission::dot::lint::check(&ihtn).expect("iHTN DOT is well formed");
        assert!(ihtn.contains("cluster_alt_tray_handover"));
        let plans = draw(true);
        adaptask_mission::dot::lint::check(&plans).expect("plans DOT is well formed");
        assert!(plans.contains("cluster_robot_turtlebot1"));
    }

    #[test]
    fn missing_folder_is_a_clear_error() {
        let err = run(Args {
            dir: "no/such/mission".into(),
            plans: false,
            out: None,
        })
        .expect_err("no folder");
        assert!(format!("{err:#}").contains("no/such/mission"), "{err:#}");
    }
}
