//! The checks a world's start must pass — as many robots and people as the
//! world state carries, names that fit it, and free start places
//! ([`crate::placement`]) — made once, here, for `run` ([`World::new`],
//! [`crate::world_spec`]) and for `check` ([`check_starts`]); located in the
//! files when the spec came from them.
//!
//! [`World::new`]: crate::World::new

use std::path::{Path, PathBuf};

use adaptask_mission::MissionFolder;
use adaptask_mission::model::{Loc, Pose};
use adaptask_sim_ipc::{HumanPosture, MAX_HUMANS, MAX_ROBOTS, Name};

use crate::error::{BadPersonStart, BadStartPose, SimError};
use crate::model::RobotModel;
use crate::placement::{BadStart, Reach, first_bad_start, start_pose_obstacle};
use crate::world::{HUMAN_RADIUS, RobotSpec, WorldSpec};

/// Where each robot's pose and each person of a spec were given (by index;
/// missing or `None`: built in code, unlocated).
#[derive(Debug, Clone, Default)]
pub(crate) struct StartLocs {
    /// The robots' poses.
    pub robots: Vec<Loc>,
    /// The people's entries.
    pub people: Vec<Loc>,
}

/// Checks the start of `spec`: capacity, names, where everyone starts.
pub(crate) fn check_spec(spec: &WorldSpec, locs: &StartLocs) -> Result<(), SimError> {
    if spec.robots.len() > MAX_ROBOTS {
        return Err(SimError::Capacity {
            what: "robots",
            count: spec.robots.len(),
            max: MAX_ROBOTS,
        });
    }
    if spec.humans.len() > MAX_HUMANS {
        return Err(SimError::Capacity {
            what: "people",
            count: spec.humans.len(),
            max: MAX_HUMANS,
        });
    }
    let robots = spec.robots.iter().map(|r| &r.id).zip(locs_of(&locs.robots));
    let people = spec.humans.iter().map(|h| &h.id).zip(locs_of(&locs.people));
    for (id, loc) in robots.chain(people) {
        if Name::new(id).is_none() {
            return Err(match loc {
                Some(loc) => SimError::Located {
                    loc: loc.clone(),
                    message: format!(
                        "`{id}` is {} bytes long; the simulation carries names of at most 31 bytes, shorten it",
                        id.len()
                    ),
                },
                None => SimError::NameTooLong(id.clone()),
            });
        }
    }
    match first_bad_start(&spec.map, &spec.humans, &spec.robots) {
        None => Ok(()),
        Some(BadStart::Robot(i, obstacle)) => {
            let r = &spec.robots[i];
            Err(SimError::StartPose(Box::new(BadStartPose {
                loc: locs.robots.get(i).cloned(),
                robot: r.id.clone(),
                x: r.x,
                y: r.y,
                radius: r.model.radius,
                obstacle,
            })))
        }
        Some(BadStart::Person(i, obstacle)) => {
            let h = &spec.humans[i];
            Err(SimError::PersonStart(Box::new(BadPersonStart {
                loc: locs.people.get(i).cloned(),
                person: h.id.clone(),
                posture: match h.posture {
                    HumanPosture::Standing => "standing",
                    HumanPosture::InBed => "in bed",
                    HumanPosture::ByTable => "by the table",
                },
                x: h.x,
                y: h.y,
                radius: HUMAN_RADIUS,
                obstacle,
            })))
        }
    }
}

/// Each location, then `None` for ever.
fn locs_of(locs: &[Loc]) -> impl Iterator<Item = Option<&Loc>> {
    locs.iter().map(Some).chain(std::iter::repeat(None))
}

/// Everything `run` would refuse about how a mission folder's runs start,
/// for `adaptask check`: every robot of robots.yaml (a known model, its pose
/// free of the walls, inside a room and not enclosed; which robots stand
/// beside which is the scenarios' part), then every scenario of
/// `scenarios/` built as the run builds it ([`crate::world_spec`]: its
/// robots, people, objects and expectations, the start places of everyone).
/// One error per robot and per scenario at most, each located.
pub fn check_starts(folder: &MissionFolder) -> Vec<SimError> {
    let _span = tracing::info_span!("check_starts", dir = %folder.dir.display()).entered();
    let mut errors = Vec::new();
    let mut reach = Reach::new(&folder.map);
    for robot in &folder.robots {
        if let Err(err) = robots_yaml_pose(folder, robot, &mut reach) {
            errors.push(err);
        }
    }
    match scenario_files(&folder.dir.join("scenarios")) {
        Ok(files) => {
            for path in files {
                if let Err(err) = crate::setup::world_spec_in(folder, &path) {
                    errors.push(err);
                }
            }
        }
        Err(source) if source.kind() == std::io::ErrorKind::NotFound => {}
        Err(source) => errors.push(SimError::Invalid {
            path: folder.dir.join("scenarios"),
            message: format!("cannot list the scenarios: {source}"),
        }),
    }
    tracing::debug!(errors = errors.len(), "start checks done");
    errors
}

/// A robot of robots.yaml alone at its own pose.
fn robots_yaml_pose(
    folder: &MissionFolder,
    robot: &adaptask_mission::model::Robot,
    reach: &mut Reach<'_>,
) -> Result<(), SimError> {
    let model = robot_model(robot)?;
    let loc = robot.field_locs.get("pose", &robot.loc);
    let (x, y, theta) = match &robot.pose {
        Pose::Place { place } => match folder.map.places.get(place) {
            Some(p) => (p.x, p.y, 0.0),
            None => return Ok(()), // the mission loader reports an unknown place
        },
        Pose::Coordinates { x, y, theta } => (*x, *y, *theta),
    };
    let spec = RobotSpec {
        id: robot.id.clone(),
        model,
        x,
        y,
        theta,
    };
    let obstacle = start_pose_obstacle(&folder.map, &[], &[], &spec).or_else(|| {
        reach
            .encloses([x, y], model.radius)
            .then_some(crate::Obstacle::Enclosed)
    });
    match obstacle {
        None => Ok(()),
        Some(obstacle) => Err(SimError::StartPose(Box::new(BadStartPose {
            loc: Some(loc),
            robot: robot.id.clone(),
            x,
            y,
            radius: model.radius,
            obstacle,
        }))),
    }
}

/// The simulation's model of a robot of robots.yaml, or an error located at its `model`.
pub(crate) fn robot_model(robot: &adaptask_mission::model::Robot) -> Result<RobotModel, SimError> {
    RobotModel::named(&robot.model).ok_or_else(|| SimError::Located {
        loc: robot.field_locs.get("model", &robot.loc),
        message: format!(
            "robot `{}`: unknown model `{}`; the simulation has `burger` and `waffle` (TurtleBot3)",
            robot.id, robot.model
        ),
    })
}

/// The scenario files of a folder (`*.yaml`), sorted by name: the
/// scenarios a run may be given by default, and `check` checks.
pub fn scenario_files(dir: &Path) -> std::io::Result<Vec<PathBuf>> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)?
        .filter_map(Result::ok)
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|e| e == "yaml"))
        .collect();
    files.sort();
    Ok(files)
}
