//! Building a [`World`] from a mission folder and a scenario file.

use std::path::Path;

use adaptask_sim_ipc::{HumanPosture, HumanStatus};

use crate::error::{BadStartPose, SimError};
use adaptask_mission::model::{Loc, Pose};

use crate::files::PoseSpec;
use crate::model::RobotModel;
use crate::scenario::{self, InpatientState, Posture, Scenario};
use crate::world::{DEFAULT_DT, HumanSpec, RobotSpec, World, WorldSpec};

/// Reads `map.yaml` and `robots.yaml` of `mission_dir` and the scenario at
/// `scenario_path`, and returns the world spec.
///
/// A robot start pose that runs into a wall, a person or another robot is a
/// [`SimError::StartPose`] located at the pose: in the scenario file when the
/// scenario gives it, in `robots.yaml` otherwise.
pub fn world_spec(
    mission_dir: &Path,
    scenario_path: &Path,
) -> Result<(WorldSpec, Scenario), SimError> {
    let span = tracing::info_span!("world_setup", scenario = %scenario_path.display());
    let _entered = span.enter();
    let folder = adaptask_mission::load(mission_dir).map_err(|errors| SimError::Mission {
        dir: mission_dir.to_path_buf(),
        message: errors.to_string(),
    })?;
    let mut map = folder.map.clone();
    let entries = &folder.robots;
    let robots_file = mission_dir.join("robots.yaml");
    let scenario = scenario::load_scenario(scenario_path)?.scenario;
    let invalid = |message: String| SimError::invalid(scenario_path, message);
    let scenario_file: std::sync::Arc<str> = scenario_path.display().to_string().into();
    let selected: Vec<(String, Option<(PoseSpec, Loc)>)> = match &scenario.robots {
        Some(robots) => robots
            .iter()
            .map(|(id, pose)| {
                let marker = pose.span().start();
                let loc = Loc {
                    file: scenario_file.clone(),
                    line: marker.map_or(0, |m| m.line()),
                    col: marker.map_or(0, |m| m.column()),
                };
                (id.clone(), pose.as_pose().map(|p| (p.clone(), loc)))
            })
            .collect(),
        None => entries.iter().map(|e| (e.id.clone(), None)).collect(),
    };
    let mut robots = Vec::new();
    let mut pose_locs = Vec::new();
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
        let (pose, loc) = pose.unwrap_or_else(|| {
            let loc = entry.field_locs.get("pose", &entry.loc);
            let pose = match &entry.pose {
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
            };
            (pose, loc)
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
        pose_locs.push(loc);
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
            kind: person.kind.human_kind(),
            // An inpatient's `state`, or anybody's `mobility`: the record's `<id>.mobility`.
            status: match person.state.or(person.mobility.as_deref().copied()) {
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
            schedule: crate::schedule::resolve(scenario_path, &person.id, &person.schedule, &map)?,
        });
    }
    crate::scenario_data::apply_overrides(
        scenario_path,
        &scenario.objects.data,
        &mut map,
        &robots,
        &humans,
    )?;
    crate::scenario_data::check_map_holders(
        &mission_dir.join("map.yaml"),
        scenario_path,
        &map,
        &robots,
        &humans,
    )?;
    crate::scenario_data::check_expect(scenario_path, &scenario.expect, &folder)?;
    let present: Vec<HumanSpec> = humans
        .iter()
        .filter(|h| !crate::schedule::enters_later(&h.schedule))
        .cloned()
        .collect();
    if let Some((i, obstacle)) = crate::placement::first_bad_start_pose(&map, &present, &robots) {
        let r = &robots[i];
        return Err(SimError::StartPose(Box::new(BadStartPose {
            loc: pose_locs.get(i).cloned(),
            robot: r.id.clone(),
            x: r.x,
            y: r.y,
            radius: r.model.radius,
            obstacle,
        })));
    }
    tracing::debug!(
        robots = robots.len(),
        people = humans.len(),
        seed = scenario.seed,
        "world spec ready"
    );
    let spec = WorldSpec {
        map,
        robots,
        humans,
        seed: scenario.seed,
        dt: DEFAULT_DT,
    };
    Ok((spec, scenario))
}

/// Builds the world of a mission folder and scenario, recording its trace.
pub fn load_world(mission_dir: &Path, scenario_path: &Path) -> Result<World, SimError> {
    let (spec, scenario) = world_spec(mission_dir, scenario_path)?;
    let mut world = World::new(spec)?;
    world.set_knowledge(scenario.facts());
    let label = scenario_path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    world.record_trace(&label, scenario.seed);
    Ok(world)
}
