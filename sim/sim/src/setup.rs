//! Building a [`World`] from a mission folder and a scenario file.

use std::path::Path;

use adaptask_sim_ipc::{HumanKind, HumanPosture, HumanStatus};

use crate::error::SimError;
use adaptask_mission::model::Pose;

use crate::files::PoseSpec;
use crate::model::RobotModel;
use crate::scenario::{
    self, BedTableSpec, InpatientState, MealSpec, PersonKind, Posture, Scenario,
};
use crate::world::{DEFAULT_DT, HumanSpec, Meal, RobotSpec, World, WorldSpec};

/// Reads `map.yaml` and `robots.yaml` of `mission_dir` and the scenario at
/// `scenario_path`, and returns the world spec.
pub fn world_spec(
    mission_dir: &Path,
    scenario_path: &Path,
) -> Result<(WorldSpec, Scenario), SimError> {
    let folder = adaptask_mission::load(mission_dir).map_err(|errors| SimError::Mission {
        dir: mission_dir.to_path_buf(),
        message: errors.to_string(),
    })?;
    let map = folder.map;
    let entries = folder.robots;
    let robots_file = mission_dir.join("robots.yaml");
    let scenario = scenario::load_scenario(scenario_path)?.scenario;
    let invalid = |message: String| SimError::invalid(scenario_path, message);
    let selected: Vec<(String, Option<PoseSpec>)> = match &scenario.robots {
        Some(robots) => robots
            .iter()
            .map(|(id, pose)| (id.clone(), pose.as_pose().cloned()))
            .collect(),
        None => entries.iter().map(|e| (e.id.clone(), None)).collect(),
    };
    let mut robots = Vec::new();
    for (id, pose) in selected {
        let entry = entries
            .iter()
            .find(|e| e.id == id)
            .ok_or_else(|| invalid(format!("robot `{id}` is not in {}", robots_file.display())))?;
        let mut model = RobotModel::named(&entry.model).ok_or_else(|| {
            SimError::invalid(
                &robots_file,
                format!(
                    "robot `{id}`: unknown model `{}` (burger or waffle)",
                    entry.model
                ),
            )
        })?;
        model.max_speed = entry.max_speed.min(model.max_speed).max(0.01);
        let pose = pose.unwrap_or_else(|| match &entry.pose {
            Pose::Place { place } => PoseSpec {
                place: Some(place.clone()),
                x: None,
                y: None,
                theta: None,
            },
            Pose::Coordinates { x, y, theta } => PoseSpec {
                place: None,
                x: Some(*x),
                y: Some(*y),
                theta: Some(*theta),
            },
        });
        let (x, y, theta) = pose
            .resolve(&map, &format!("robot `{id}`"))
            .map_err(invalid)?;
        robots.push(RobotSpec {
            id,
            model,
            x,
            y,
            theta,
        });
    }
    let mut humans = Vec::new();
    for person in &scenario.people {
        let (x, y) = match (&person.position, &person.place) {
            (Some(p), _) => (p.x, p.y),
            (None, Some(place)) => {
                let p = map.places.get(place).ok_or_else(|| {
                    invalid(format!("person `{}`: unknown place `{place}`", person.id))
                })?;
                (p.x, p.y)
            }
            (None, None) => return Err(invalid(format!("person `{}` has no position", person.id))),
        };
        humans.push(HumanSpec {
            id: person.id.clone(),
            kind: match person.kind {
                PersonKind::Inpatient => HumanKind::Inpatient,
                PersonKind::Visitor => HumanKind::Visitor,
                PersonKind::Nurse => HumanKind::Nurse,
                PersonKind::KitchenAssistant => HumanKind::KitchenAssistant,
            },
            status: match person.state {
                None => HumanStatus::NotApplicable,
                Some(InpatientState::SelfSufficient) => HumanStatus::SelfSufficient,
                Some(InpatientState::NeedsHelp) => HumanStatus::NeedsHelp,
                Some(InpatientState::Bedridden) => HumanStatus::Bedridden,
            },
            posture: match person.posture {
                Posture::Standing => HumanPosture::Standing,
                Posture::InBed => HumanPosture::InBed,
                Posture::ByTable => HumanPosture::ByTable,
            },
            x,
            y,
        });
    }
    let meal = match &scenario.objects.meal {
        MealSpec::InKitchen => Meal::InKitchen,
        MealSpec::OnTable => Meal::OnTable,
        MealSpec::OnBedTable => Meal::OnBedTable,
        MealSpec::OnTray(robot) => {
            Meal::OnTray(robots.iter().position(|r| &r.id == robot).ok_or_else(|| {
                invalid(format!(
                    "meal on the tray of `{robot}`, which is not in the scenario"
                ))
            })?)
        }
    };
    let spec = WorldSpec {
        map,
        robots,
        humans,
        meal,
        bed_table_unfolded: scenario.objects.bed_table == BedTableSpec::Unfolded,
        seed: scenario.seed,
        dt: DEFAULT_DT,
    };
    Ok((spec, scenario))
}

/// Builds the world of a mission folder and scenario, recording its trace.
pub fn load_world(mission_dir: &Path, scenario_path: &Path) -> Result<World, SimError> {
    let (spec, scenario) = world_spec(mission_dir, scenario_path)?;
    let mut world = World::new(spec)?;
    let label = scenario_path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    world.record_trace(&label, scenario.seed);
    Ok(world)
}
