//! Building a [`World`] from a mission folder and a scenario file.

use std::path::Path;

use adaptask_sim_ipc::{HumanPosture, HumanStatus};

use adaptask_mission::MissionFolder;
use adaptask_mission::model::{Loc, Pose};

use crate::error::SimError;
use crate::files::{PoseSpec, located};
use crate::scenario::{self, InpatientState, Posture, Scenario};
use crate::start::{StartLocs, check_spec, robot_model};
use crate::world::{DEFAULT_DT, HumanSpec, RobotSpec, World, WorldSpec};

/// Reads `map.yaml` and `robots.yaml` of `mission_dir` and the scenario at
/// `scenario_path`, and returns the world spec ([`world_spec_in`] on the
/// loaded folder).
pub fn world_spec(
    mission_dir: &Path,
    scenario_path: &Path,
) -> Result<(WorldSpec, Scenario), SimError> {
    let folder = adaptask_mission::load(mission_dir).map_err(|errors| SimError::Mission {
        dir: mission_dir.to_path_buf(),
        message: errors.to_string(),
    })?;
    world_spec_in(&folder, scenario_path)
}

/// The world spec of the scenario at `scenario_path` on a loaded mission
/// folder. Every problem is located, in the scenario file when it gives
/// the item, in `robots.yaml` otherwise: a robot that is not in robots.yaml
/// or of an unknown model, an unknown place, a person's schedule, the
/// scenario's objects and `expect:`, and the start checks of
/// [`crate::start`] — a robot's start pose that runs into a wall, a person
/// or another robot is a [`SimError::StartPose`], a person's start position
/// in a wall a [`SimError::PersonStart`].
pub fn world_spec_in(
    folder: &MissionFolder,
    scenario_path: &Path,
) -> Result<(WorldSpec, Scenario), SimError> {
    let span = tracing::info_span!("world_setup", scenario = %scenario_path.display());
    let _entered = span.enter();
    let mut map = folder.map.clone();
    let entries = &folder.robots;
    let robots_file = folder.dir.join("robots.yaml");
    let scenario = scenario::load_scenario(scenario_path)?.scenario;
    let at = |span: &marked_yaml::Span, message: String| located(scenario_path, span, message);
    let scenario_file: std::sync::Arc<str> = scenario_path.display().to_string().into();
    let loc_of = |span: &marked_yaml::Span| {
        let marker = span.start();
        Loc {
            file: scenario_file.clone(),
            line: marker.map_or(0, |m| m.line()),
            col: marker.map_or(0, |m| m.column()),
        }
    };
    // Each robot with its pose override (if any) and where the scenario lists it.
    type Selected = (String, Option<PoseSpec>, Option<Loc>);
    let selected: Vec<Selected> = match &scenario.robots {
        Some(robots) => robots
            .iter()
            .map(|(id, pose)| {
                (
                    id.clone(),
                    pose.as_pose().cloned(),
                    Some(loc_of(pose.span())),
                )
            })
            .collect(),
        None => entries.iter().map(|e| (e.id.clone(), None, None)).collect(),
    };
    let mut robots = Vec::new();
    let mut locs = StartLocs::default();
    for (id, pose, listed) in selected {
        let Some(entry) = entries.iter().find(|e| e.id == id) else {
            let known: Vec<&str> = entries.iter().map(|e| e.id.as_str()).collect();
            return Err(SimError::Located {
                loc: listed.unwrap_or_else(|| Loc {
                    file: scenario_file.clone(),
                    line: 0,
                    col: 0,
                }),
                message: format!(
                    "robot `{id}` is not in {} (its robots: {}); list robots of robots.yaml",
                    robots_file.display(),
                    known.join(", ")
                ),
            });
        };
        let mut model = robot_model(entry)?;
        model.max_speed = entry.max_speed.min(model.max_speed).max(0.01);
        let (pose, loc) = match (pose, listed) {
            (Some(pose), Some(loc)) => (pose, loc),
            _ => {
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
            }
        };
        let (x, y, theta) = pose
            .resolve(&map, &format!("robot `{id}`"))
            .map_err(|message| SimError::Located {
                loc: loc.clone(),
                message,
            })?;
        robots.push(RobotSpec {
            id,
            model,
            x,
            y,
            theta,
        });
        locs.robots.push(loc);
    }
    let mut humans = Vec::new();
    for person in &scenario.people {
        let (x, y) = match (&person.position, &person.place) {
            (Some(p), _) => (p.x, p.y),
            (None, Some(place)) => {
                let p = map.places.get(place).ok_or_else(|| {
                    at(
                        person.span(),
                        format!(
                            "person `{}`: unknown place `{place}`; use a place of map.yaml ({})",
                            person.id,
                            map.places.keys().cloned().collect::<Vec<_>>().join(", ")
                        ),
                    )
                })?;
                (p.x, p.y)
            }
            (None, None) => {
                return Err(at(
                    person.span(),
                    format!("person `{}` has no position", person.id),
                ));
            }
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
        locs.people.push(loc_of(person.span()));
    }
    crate::scenario_data::apply_overrides(
        scenario_path,
        &scenario.objects.data,
        &mut map,
        &robots,
        &humans,
    )?;
    crate::scenario_data::check_map_holders(
        &folder.dir.join("map.yaml"),
        scenario_path,
        &map,
        &robots,
        &humans,
    )?;
    crate::scenario_data::check_expect(scenario_path, &scenario.expect, folder)?;
    let spec = WorldSpec {
        map,
        robots,
        humans,
        seed: scenario.seed,
        dt: DEFAULT_DT,
    };
    check_spec(&spec, &locs)?;
    tracing::debug!(
        robots = spec.robots.len(),
        people = spec.humans.len(),
        seed = scenario.seed,
        "world spec ready"
    );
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
