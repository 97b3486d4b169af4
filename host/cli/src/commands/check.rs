//! `adaptask check`: validate a mission folder, check how its runs start
//! (robots.yaml poses, every scenario: `adaptask_sim::check_starts`), form
//! the coalition, synthesize the plans and run the plan checks.

use std::path::PathBuf;
use std::process::ExitCode;

use adaptask_mission::{check_plans, synthesize};

/// Arguments of `adaptask check`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The mission folder (mission.yaml, alternatives/, robots.yaml, skills.yaml, map.yaml).
    pub dir: PathBuf,
}

/// Runs `adaptask check`: exit 0 with a one-line summary, or the located errors and exit 1.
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
    let starts = adaptask_sim::check_starts(&folder);
    if !starts.is_empty() {
        for err in &starts {
            eprintln!("{err}");
        }
        eprintln!("{} error(s) in {}", starts.len(), args.dir.display());
        return Ok(ExitCode::FAILURE);
    }
    let coalition = match super::folder::form_or_report(&args.dir, &folder) {
        Ok(coalition) => coalition,
        Err(code) => return Ok(code),
    };
    let plans = synthesize(&folder, &coalition);
    if let Err(err) = check_plans(&folder, &plans) {
        eprintln!("{}: {err}", args.dir.display());
        return Ok(ExitCode::FAILURE);
    }
    let mut tasks = 0;
    folder.mission.root.walk(&mut |t| {
        if t.role().is_some() {
            tasks += 1;
        }
    });
    let steps: usize = plans
        .robots
        .iter()
        .map(|r| r.main.len() + r.alternatives.values().map(Vec::len).sum::<usize>())
        .sum();
    let plural =
        |n: usize, one: &str, many: &str| format!("{n} {}", if n == 1 { one } else { many });
    let own = plugins.folder_plugins().len();
    println!(
        "ok: {} — {}, {}, {} filled by {}, {}{}; plan checks passed",
        folder.mission.name,
        plural(tasks, "leaf task", "leaf tasks"),
        plural(folder.alternatives.len(), "alternative", "alternatives"),
        plural(coalition.assignments.len(), "managed role", "managed roles"),
        plural(plans.robots.len(), "robot", "robots"),
        plural(steps, "plan step", "plan steps"),
        if own == 0 {
            String::new()
        } else {
            format!(", {} of its own", plural(own, "plugin", "plugins"))
        },
    );
    Ok(ExitCode::SUCCESS)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn dir(relative: &str) -> PathBuf {
        PathBuf::from(env!("CARGO_MANIFEST_DIR"))
            .join("../..")
            .join(relative)
    }

    #[test]
    fn a_good_mission_exits_zero_and_a_bad_one_non_zero() {
        let ok = run(Args {
            dir: dir("missions/food-delivery"),
        })
        .expect("runs");
        assert_eq!(ok, ExitCode::SUCCESS);
        let bad = run(Args {
            dir: dir("tests/bad-missions/many_errors"),
        })
        .expect("runs");
        assert_eq!(bad, ExitCode::FAILURE);
        let no_coalition = run(Args {
            dir: dir("tests/bad-missions/no_robot_for_carrier"),
        })
        .expect("runs");
        assert_eq!(no_coalition, ExitCode::FAILURE);
    }

    /// Copies `from` (files and subfolders) into `to`.
    fn copy_folder(from: &std::path::Path, to: &std::path::Path) {
        std::fs::create_dir_all(to).expect("creates the copy");
        for entry in std::fs::read_dir(from).expect("reads the folder") {
            let entry = entry.expect("reads an entry");
            let target = to.join(entry.file_name());
            if entry.file_type().expect("file type").is_dir() {
                copy_folder(&entry.path(), &target);
            } else {
                std::fs::copy(entry.path(), &target).expect("copies a file");
            }
        }
    }

    #[test]
    fn a_mission_naming_plugins_that_do_not_exist_is_refused() {
        let temp = tempfile::tempdir().expect("temp dir");
        let mission = temp.path().join("food-delivery");
        copy_folder(&dir("missions/food-delivery"), &mission);
        let skills = mission.join("skills.yaml");
        let text = std::fs::read_to_string(&skills).expect("reads skills.yaml");
        let renamed = text.replacen(
            "plugin: skill-unfold-bed-table",
            "plugin: skill-fold-origami",
            1,
        );
        assert_ne!(renamed, text, "skills.yaml names skill-unfold-bed-table");
        std::fs::write(&skills, renamed).expect("writes skills.yaml");

        let folder = adaptask_mission::load(&mission).expect("loads");
        let errors = adaptask_run::MissionPlugins::shipped()
            .check_names(&folder)
            .expect_err("a plugin is missing");
        let text = errors.to_string();
        assert!(
            text.contains("unknown plugin `skill-fold-origami`"),
            "{text}"
        );
        assert!(
            text.contains("skills.yaml:"),
            "located in skills.yaml: {text}"
        );
        assert_eq!(errors.0.len(), 1, "only the renamed plugin: {text}");
        let code = run(Args { dir: mission }).expect("runs");
        assert_eq!(code, ExitCode::FAILURE);
    }

    #[test]
    fn every_shipped_mission_names_only_existing_plugins() {
        for mission in [
            "food-delivery",
            "lab-sample-logistics",
            "medicine-logistics",
            "nursing-home-day",
            "vital-signs-monitoring",
            "welcoming-visitors",
        ] {
            let folder =
                adaptask_mission::load(dir(&format!("missions/{mission}"))).expect("loads");
            if let Err(errors) = adaptask_run::MissionPlugins::shipped().check_names(&folder) {
                panic!("{mission}: {errors}");
            }
        }
    }
}
