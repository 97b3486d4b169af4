//! `adaptask bench synthesis`: coalition formation and local-plan synthesis
//! on generated missions (see [`super::generate`]) of 10 / 100 / 1,000 /
//! 10,000 tasks with 10 / 100 / 1,000 robots (the full grid).
//!
//! Figures, all medians over several runs (fewer at the large sizes):
//!
//! - `coalition_<T>_tasks_<R>_robots_ms` — `form` (candidates, estimates, assignment);
//! - `synthesis_<T>_tasks_<R>_robots_ms` — full synthesis from scratch: `form`
//!   then `synthesize` (every robot's main plan and local adaptation plans);
//! - `plans_<T>_tasks_<R>_robots_ms` — `synthesize` alone, given the coalition;
//! - `synthesis_growth_exponent`, `coalition_growth_exponent` — least-squares
//!   slope of log(time) against log(tasks) at the largest robot count;
//! - `incremental_add_<T>_tasks_<R>_robots_ms` — incremental synthesis of one
//!   new alternative in the running largest mission (`RunningMission::add_alternative`
//!   on the parsed alternative: only the changed plans are synthesized);
//!   `incremental_deploy_..._ms` the whole hot deployment of its YAML text
//!   (parse, validate against the running folder, add), and
//!   `incremental_changed_plans_...` how many plans the addition changed;
//! - `coalition_cost_vs_greedy` — at the largest size, the total estimated
//!   time of the coalition `form` finds (optimal assignment) divided by that
//!   of the old cheapest-first greedy assignment (kept as a baseline only):
//!   1 when greedy happened to be optimal, below 1 by what it wasted.
//!
//! Parsing the generated YAML is not timed. Run it in release:
//! `cargo run --release -- bench synthesis`.

use std::time::Instant;

use anyhow::Context as _;

use super::Common;
use super::generate::{Spec, generate};
use super::report::Figure;

/// Task counts of the grid.
const TASKS: [usize; 4] = [10, 100, 1_000, 10_000];
/// Robot counts of the grid.
const ROBOTS: [usize; 3] = [10, 100, 1_000];

/// Arguments of `adaptask bench synthesis`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Options shared by every suite.
    #[command(flatten)]
    pub common: Common,
    /// Only sizes up to this many tasks (default: the whole grid up to 10,000).
    #[arg(long, default_value_t = 10_000)]
    pub max_tasks: usize,
    /// Seed of the mission generator.
    #[arg(long, default_value_t = 2024)]
    pub seed: u64,
}

/// Runs per size: more for small, fast sizes.
fn reps(tasks: usize) -> usize {
    match tasks {
        0..=100 => 21,
        101..=1_000 => 9,
        _ => 5,
    }
}

/// Measures the suite and returns its figures.
pub fn run(args: Args) -> anyhow::Result<Vec<Figure>> {
    let mut figures = Vec::new();
    let mut coalition_points = Vec::new();
    let mut synthesis_points = Vec::new();
    let tasks_grid: Vec<usize> = TASKS
        .iter()
        .copied()
        .filter(|&t| t <= args.max_tasks)
        .collect();
    anyhow::ensure!(
        !tasks_grid.is_empty(),
        "--max-tasks {} is below the smallest size (10)",
        args.max_tasks
    );
    let largest_robots = ROBOTS[ROBOTS.len() - 1];
    let largest_tasks = tasks_grid[tasks_grid.len() - 1];
    for &tasks in &tasks_grid {
        for &robots in &ROBOTS {
            let spec = Spec {
                tasks,
                robots,
                seed: args.seed,
            };
            let folder = load_generated(spec)?;
            let n = reps(tasks);
            let coalition_ms = median_ms(n, || adaptask_mission::form(&folder).map(|_| ()))?;
            let coalition = adaptask_mission::form(&folder)
                .map_err(|err| anyhow::anyhow!("{err}"))
                .context("generated mission has no coalition")?;
            let plans_ms = median_ms(n, || {
                let plans = adaptask_mission::synthesize(&folder, &coalition);
                std::hint::black_box(&plans);
                Ok::<(), std::convert::Infallible>(())
            })?;
            let synthesis_ms = median_ms(n, || {
                let coalition = adaptask_mission::form(&folder)?;
                let plans = adaptask_mission::synthesize(&folder, &coalition);
                std::hint::black_box(&plans);
                Ok::<(), adaptask_mission::CoalitionError>(())
            })?;
            figures.push(Figure::new(
                format!("coalition_{tasks}_tasks_{robots}_robots_ms"),
                coalition_ms,
                "ms",
            ));
            figures.push(Figure::new(
                format!("synthesis_{tasks}_tasks_{robots}_robots_ms"),
                synthesis_ms,
                "ms",
            ));
            figures.push(Figure::new(
                format!("plans_{tasks}_tasks_{robots}_robots_ms"),
                plans_ms,
                "ms",
            ));
            if robots == largest_robots {
                coalition_points.push((tasks as f64, coalition_ms));
                synthesis_points.push((tasks as f64, synthesis_ms));
            }
            if tasks == largest_tasks && robots == largest_robots {
                figures.push(Figure::new(
                    "coalition_cost_vs_greedy",
                    cost_vs_greedy(&folder, &coalition)?,
                    "x",
                ));
                figures.extend(incremental(spec, &folder, &coalition)?);
            }
            tracing::info!(tasks, robots, coalition_ms, synthesis_ms, "measured");
        }
    }
    if let Some(slope) = log_log_slope(&synthesis_points) {
        figures.push(Figure::new("synthesis_growth_exponent", slope, "x"));
    }
    if let Some(slope) = log_log_slope(&coalition_points) {
        figures.push(Figure::new("coalition_growth_exponent", slope, "x"));
    }
    Ok(figures)
}

/// One new alternative added to the running mission of `spec`:
/// `incremental_add_*` times the addition of the parsed alternative (only the
/// changed plans are synthesized); `incremental_deploy_*` also parses and
/// validates its YAML against the running folder. Each run starts from a
/// fresh copy of the running mission (copying is not timed).
fn incremental(
    spec: Spec,
    folder: &adaptask_mission::MissionFolder,
    coalition: &adaptask_mission::Coalition,
) -> anyhow::Result<Vec<Figure>> {
    use adaptask_mission::incremental::RunningMission;
    let (name, text) = generate(spec).extra_alternative;
    let running = RunningMission::new(folder.clone(), coalition.clone());
    let n = 2 * reps(spec.tasks) + 1;
    let mut deploy = Vec::with_capacity(n);
    let mut add_only = Vec::with_capacity(n);
    let mut changed = 0;
    for _ in 0..n {
        let mut fresh = running.clone();
        let start = Instant::now();
        let alt = adaptask_mission::parse_alternative(&name, &text, fresh.folder())
            .map_err(|errors| anyhow::anyhow!("{errors}"))?;
        let update = fresh
            .add_alternative(alt)
            .map_err(|err| anyhow::anyhow!("{err}"))?;
        deploy.push(start.elapsed().as_secs_f64() * 1e3);
        changed = update.changes.len();

        let mut fresh = running.clone();
        let alt = adaptask_mission::parse_alternative(&name, &text, fresh.folder())
            .map_err(|errors| anyhow::anyhow!("{errors}"))?;
        let start = Instant::now();
        let update = fresh
            .add_alternative(alt)
            .map_err(|err| anyhow::anyhow!("{err}"))?;
        add_only.push(start.elapsed().as_secs_f64() * 1e3);
        std::hint::black_box(update);
    }
    let (tasks, robots) = (spec.tasks, spec.robots);
    Ok(vec![
        Figure::new(
            format!("incremental_add_{tasks}_tasks_{robots}_robots_ms"),
            median(&mut add_only),
            "ms",
        ),
        Figure::new(
            format!("incremental_deploy_{tasks}_tasks_{robots}_robots_ms"),
            median(&mut deploy),
            "ms",
        ),
        Figure::new(
            format!("incremental_changed_plans_{tasks}_tasks_{robots}_robots"),
            changed as f64,
            "plans",
        ),
    ])
}

/// Total estimated time of `coalition` divided by that of the greedy baseline's.
fn cost_vs_greedy(
    folder: &adaptask_mission::MissionFolder,
    coalition: &adaptask_mission::Coalition,
) -> anyhow::Result<f64> {
    let greedy = adaptask_mission::coalition::form_greedy_baseline_for_bench(folder)
        .map_err(|err| anyhow::anyhow!("{err}"))
        .context("greedy baseline found no coalition")?;
    let total = |c: &adaptask_mission::Coalition| {
        c.assignments
            .values()
            .map(|a| a.estimate.time_s)
            .sum::<f64>()
    };
    let greedy_total = total(&greedy);
    anyhow::ensure!(greedy_total > 0.0, "greedy coalition costs nothing");
    Ok(total(coalition) / greedy_total)
}

/// Generates `spec` into a temporary folder, loads it and removes the folder.
fn load_generated(spec: Spec) -> anyhow::Result<adaptask_mission::MissionFolder> {
    let generated = generate(spec);
    let dir = std::env::temp_dir().join(format!(
        "adaptask-bench-{}-{}-{}",
        spec.tasks,
        spec.robots,
        std::process::id()
    ));
    generated.write(&dir)?;
    let loaded = adaptask_mission::load(&dir);
    let _ = std::fs::remove_dir_all(&dir);
    loaded
        .map_err(|errors| anyhow::anyhow!("{errors}"))
        .with_context(|| {
            format!(
                "generated mission {} tasks / {} robots does not load",
                spec.tasks, spec.robots
            )
        })
}

/// Median wall time of `n` runs of `f`, in milliseconds.
fn median_ms<E: std::fmt::Display>(
    n: usize,
    mut f: impl FnMut() -> Result<(), E>,
) -> anyhow::Result<f64> {
    let mut times = Vec::with_capacity(n);
    for _ in 0..n.max(1) {
        let start = Instant::now();
        f().map_err(|err| anyhow::anyhow!("{err}"))?;
        times.push(start.elapsed().as_secs_f64() * 1e3);
    }
    Ok(median(&mut times))
}

fn median(values: &mut [f64]) -> f64 {
    values.sort_by(f64::total_cmp);
    let mid = values.len() / 2;
    if values.len() % 2 == 1 {
        values[mid]
    } else {
        (values[mid - 1] + values[mid]) / 2.0
    }
}

/// Least-squares slope of ln(y) against ln(x); `None` below two points.
fn log_log_slope(points: &[(f64, f64)]) -> Option<f64> {
    let logs: Vec<(f64, f64)> = points
        .iter()
        .filter(|(x, y)| *x > 0.0 && *y > 0.0)
        .map(|(x, y)| (x.ln(), y.ln()))
        .collect();
    if logs.len() < 2 {
        return None;
    }
    let n = logs.len() as f64;
    let mean_x = logs.iter().map(|(x, _)| x).sum::<f64>() / n;
    let mean_y = logs.iter().map(|(_, y)| y).sum::<f64>() / n;
    let sxx: f64 = logs.iter().map(|(x, _)| (x - mean_x).powi(2)).sum();
    let sxy: f64 = logs.iter().map(|(x, y)| (x - mean_x) * (y - mean_y)).sum();
    (sxx > 0.0).then(|| sxy / sxx)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slope_of_a_power_law_is_its_exponent() {
        let points: Vec<(f64, f64)> = [10.0, 100.0, 1000.0]
            .iter()
            .map(|&x: &f64| (x, 3.0 * x.powf(1.5)))
            .collect();
        let slope = log_log_slope(&points).expect("three points");
        assert!((slope - 1.5).abs() < 1e-9, "{slope}");
        assert_eq!(log_log_slope(&points[..1]), None);
    }

    #[test]
    fn median_of_odd_and_even_counts() {
        assert_eq!(median(&mut [3.0, 1.0, 2.0]), 2.0);
        assert_eq!(median(&mut [4.0, 1.0, 2.0, 3.0]), 2.5);
    }
}
