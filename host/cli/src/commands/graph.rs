//! `adaptask graph`: Graphviz DOT of a mission's iHTN, drawn like the paper's
//! figures (render with `adaptask graph missions/food-delivery | dot -Tpng -o ihtn.png`),
//! or with `--plans` of the robots' local plans; `--svg` draws it as SVG
//! without Graphviz ([`super::graph_svg`]).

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
    /// Write the drawing to this file instead of stdout.
    #[arg(long, short)]
    pub out: Option<PathBuf>,
    /// Draw SVG (laid out by layout-rs, no Graphviz needed) instead of DOT.
    #[arg(long)]
    pub svg: bool,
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
    let text = if args.svg {
        super::graph_svg::svg(&text)?
    } else {
        text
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
        draw_as(plans, false)
    }

    fn draw_as(plans: bool, svg: bool) -> String {
        let dir =
            std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../missions/food-delivery");
        let out = std::env::temp_dir().join(format!(
            "adaptask-graph-{plans}-{svg}-{}.dot",
            std::process::id()
        ));
        run(Args {
            dir,
            plans,
            out: Some(out.clone()),
            svg,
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
    fn draws_the_ihtn_and_the_plans_as_svg() {
        let ihtn = draw_as(false, true);
        assert!(ihtn.contains("<svg"), "{ihtn}");
        for label in [
            "meal_delivery",
            "deliver_meal",
            "bed_table_service",
            "m_delivery",
        ] {
            assert!(ihtn.contains(label), "the iHTN drawing names {label}");
        }
        let plans = draw_as(true, true);
        assert!(plans.contains("<svg"), "{plans}");
        assert!(
            plans.contains("turtlebot2"),
            "the plans drawing names the robots"
        );
    }

    #[test]
    fn missing_folder_is_a_clear_error() {
        let err = run(Args {
            dir: "no/such/mission".into(),
            plans: false,
            out: None,
            svg: false,
        })
        .expect_err("no folder");
        assert!(format!("{err:#}").contains("no/such/mission"), "{err:#}");
    }
}
