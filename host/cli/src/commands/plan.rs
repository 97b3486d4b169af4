//! `adaptask plan`: form the coalition and print every robot's local plans.

use std::path::PathBuf;
use std::process::ExitCode;

use adaptask_mission::coalition::Coalition;
use adaptask_mission::{Plans, synthesize};

/// Arguments of `adaptask plan`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The mission folder (mission.yaml, alternatives/, robots.yaml, skills.yaml, map.yaml).
    pub dir: PathBuf,
    /// Print one JSON object `{"coalition": {role: robot}, "robots": [...]}` instead of text.
    #[arg(long)]
    pub json: bool,
}

/// Runs `adaptask plan`.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    let folder = match super::folder::load_or_report(&args.dir) {
        Ok(folder) => folder,
        Err(code) => return Ok(code),
    };
    let plugins = match super::folder::plugins_or_report(&args.dir) {
        Ok(plugins) => plugins,
        Err(code) => return Ok(code),
    };
    if let Err(code) = super::folder::check_plugins_or_report(&args.dir, &folder, &plugins) {
        return Ok(code);
    }
    let coalition = match super::folder::form_or_report(&args.dir, &folder) {
        Ok(coalition) => coalition,
        Err(code) => return Ok(code),
    };
    let plans = synthesize(&folder, &coalition);
    if args.json {
        println!("{}", serde_json::to_string(&plans)?);
    } else {
        print!("{}", render(&folder.mission.name, &coalition, &plans));
    }
    Ok(ExitCode::SUCCESS)
}

/// The readable form: the coalition with the winning bids, then each robot's plans.
fn render(mission: &str, coalition: &Coalition, plans: &Plans) -> String {
    use std::fmt::Write;
    let mut out = String::new();
    let _ = writeln!(out, "mission {mission}");
    let _ = writeln!(out, "coalition:");
    for (role, a) in &coalition.assignments {
        let _ = writeln!(
            out,
            "  {role:<20} {:<14} est. {:.1} s, {:.2} % battery (ends at {:.1} %), {} viable",
            a.robot, a.estimate.time_s, a.estimate.energy_pct, a.estimate.end_battery_pct, a.viable
        );
    }
    for robot in &plans.robots {
        let _ = writeln!(out, "\n{} ({}) main:", robot.robot, robot.role);
        for (i, step) in robot.main.iter().enumerate() {
            let _ = writeln!(out, "  {:>3}. {step}", i + 1);
        }
        for (name, steps) in &robot.alternatives {
            let _ = writeln!(out, "{} ({}) alternative {name}:", robot.robot, robot.role);
            for (i, step) in steps.iter().enumerate() {
                let _ = writeln!(out, "  {:>3}. {step}", i + 1);
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use adaptask_mission::{form, load};

    #[test]
    fn json_is_one_object_with_the_public_shape_and_text_names_the_bids() {
        let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../missions/food-delivery");
        let folder = load(&dir).expect("loads");
        let coalition = form(&folder).expect("coalition");
        let plans = synthesize(&folder, &coalition);
        let text = serde_json::to_string(&plans).expect("serializes");
        let value: serde_json::Value = serde_json::from_str(&text).expect("one JSON value");
        let object = value.as_object().expect("an object");
        assert_eq!(object.keys().collect::<Vec<_>>(), ["coalition", "robots"]);
        for robot in value["robots"].as_array().expect("robots") {
            for key in ["robot", "role", "main", "alternatives"] {
                assert!(robot.get(key).is_some(), "robot entry lacks {key}");
            }
            for step in robot["main"].as_array().expect("main") {
                assert!(step["kind"].is_string() && step["name"].is_string());
            }
        }
        let readable = render(&folder.mission.name, &coalition, &plans);
        assert!(
            readable.contains("carrier              turtlebot1     est. "),
            "{readable}"
        );
        assert!(
            readable.contains(
                "turtlebot2 (assistant_robot) main:\n    1. adaptation-wait deliver_meal"
            ),
            "{readable}"
        );
    }
}
