//! Cross-file validation of a parsed mission folder: names that must exist
//! (roles, skills, places, events, adaptable tasks), uniqueness, defaults,
//! how human tasks end (`done_when`), and reachability through the route
//! graph ([`reach`]).

mod reach;

use std::collections::{BTreeMap, HashMap};

use crate::convert::is_kebab_case;
use crate::error::ErrorKind;
use crate::load::{Errors, join};
use crate::model::{Alternative, Cost, Loc, MissionFolder, Pose, Role, Task, TaskKind};

use reach::{alternative_reachability, reachability, role_places_until};
pub(crate) use reach::{
    role_next_moves_after_adaptables, role_places_at_adaptables, role_places_before, start_place,
};

/// The robot id reserved for waits on the environment (human tasks).
pub const ENVIRONMENT: &str = "environment";

/// Validates a whole folder, pushing every problem found.
pub(crate) fn folder(folder: &MissionFolder, errors: &mut Errors) {
    let known_roles: BTreeMap<&str, &Role> = folder
        .mission
        .roles
        .iter()
        .map(|(k, v)| (k.as_str(), v))
        .collect();
    tree(folder, &folder.mission.root, &known_roles, false, errors);
    robots(folder, errors);
    let mut names: HashMap<&str, &Loc> = HashMap::new();
    let mut defaults: BTreeMap<&str, &Alternative> = BTreeMap::new();
    for alt in &folder.alternatives {
        if let Some(first) = names.insert(&alt.name, &alt.loc) {
            errors.push(
                alt.loc.clone(),
                ErrorKind::Invalid {
                    message: format!(
                        "duplicate alternative name `{}` (first declared at {first}); rename one",
                        alt.name
                    ),
                },
            );
        }
        alternative(folder, alt, None, errors);
        if alt.default {
            if let Some(first) = defaults.get(alt.refines.as_str()) {
                errors.push(
                    alt.field_locs.get("default", &alt.loc),
                    ErrorKind::TwoDefaults {
                        task: alt.refines.clone(),
                        first: first.name.clone(),
                        second: alt.name.clone(),
                    },
                );
            } else {
                defaults.insert(&alt.refines, alt);
            }
        }
    }
    reachability(folder, errors);
}

/// Validates one alternative against a folder it is being added to: the same
/// checks as for the folder's own alternatives, with a default conflict
/// checked against the folder's other alternatives of the same name-less kind.
pub(crate) fn alternative_in(folder: &MissionFolder, alt: &Alternative, errors: &mut Errors) {
    let mut roles = std::collections::HashSet::new();
    alt.root.walk(&mut |t| {
        if let Some(role) = t.role() {
            roles.insert(role);
        }
    });
    let (places, refined) = role_places_until(folder, &alt.refines, &roles);
    alternative(folder, alt, Some(refined), errors);
    if alt.default
        && let Some(other) = folder
            .alternatives
            .iter()
            .find(|o| o.default && o.refines == alt.refines && o.name != alt.name)
    {
        errors.push(
            alt.field_locs.get("default", &alt.loc),
            ErrorKind::TwoDefaults {
                task: alt.refines.clone(),
                first: other.name.clone(),
                second: alt.name.clone(),
            },
        );
    }
    let mut snapshots = HashMap::new();
    snapshots.insert(alt.refines.clone(), places);
    alternative_reachability(folder, alt, &snapshots, errors);
}

/// Checks one alternative; `refined` = whether its adaptable task exists, when already known.
fn alternative(
    folder: &MissionFolder,
    alt: &Alternative,
    refined: Option<bool>,
    errors: &mut Errors,
) {
    let refined = refined.unwrap_or_else(|| {
        let mut found = false;
        folder.mission.root.walk(&mut |t| {
            found |= t.name == alt.refines && matches!(t.kind, TaskKind::Adaptable { .. });
        });
        found
    });
    if !refined {
        let adaptables = adaptable_tasks(&folder.mission.root);
        errors.push(
            alt.field_locs.get("refines", &alt.loc),
            ErrorKind::UnknownAdaptable {
                alternative: alt.name.clone(),
                task: alt.refines.clone(),
                known: join(adaptables.iter().map(|t| &t.name)),
            },
        );
    }
    leaves_early(folder, alt, errors);
    let mut known_roles: BTreeMap<&str, &Role> = folder
        .mission
        .roles
        .iter()
        .map(|(k, v)| (k.as_str(), v))
        .collect();
    for (name, role) in &alt.roles {
        if let Some(main) = folder.mission.roles.get(name)
            && main.managed != role.managed
        {
            errors.push(
                role.loc.clone(),
                ErrorKind::Invalid {
                    message: format!(
                        "role `{name}` is `managed: {}` here but `managed: {}` in mission.yaml ({}); make them agree",
                        role.managed, main.managed, main.loc
                    ),
                },
            );
        }
        known_roles.insert(name, role);
    }
    for (i, skill) in alt.trigger.skills.iter().enumerate() {
        if !folder.skills.contains_key(skill) {
            errors.push(
                alt.field_locs.get(&format!("trigger.skills.{i}"), &alt.loc),
                ErrorKind::UnknownSkill {
                    skill: skill.clone(),
                    known: join(folder.skills.keys()),
                },
            );
        }
    }
    if let Some(room) = alt.trigger.params.get("room") {
        check_room(
            folder,
            room,
            alt.field_locs.get("trigger.params.room", &alt.loc),
            errors,
        );
    }
    tree(folder, &alt.root, &known_roles, true, errors);
}

/// A `room` parameter must name a room of map.yaml when the map declares rooms.
fn check_room(folder: &MissionFolder, room: &str, loc: Loc, errors: &mut Errors) {
    if !folder.map.rooms.is_empty() && !folder.map.rooms.contains_key(room) {
        errors.push(
            loc,
            ErrorKind::Invalid {
                message: format!(
                    "unknown room `{room}`; add it under `rooms:` in map.yaml or use one of: {}",
                    join(folder.map.rooms.keys())
                ),
            },
        );
    }
}

/// The adaptable tasks of a tree, in depth-first order.
pub(crate) fn adaptable_tasks(root: &Task) -> Vec<&Task> {
    let mut out = Vec::new();
    root.walk(&mut |t| {
        if matches!(t.kind, TaskKind::Adaptable { .. }) {
            out.push(t);
        }
    });
    out
}

fn tree(
    folder: &MissionFolder,
    root: &Task,
    roles: &BTreeMap<&str, &Role>,
    in_alternative: bool,
    errors: &mut Errors,
) {
    let mut seen: HashMap<&str, &Loc> = HashMap::new();
    root.walk(&mut |task| {
        if let Some(first) = seen.insert(&task.name, &task.loc) {
            errors.push(
                task.loc.clone(),
                ErrorKind::DuplicateTask {
                    name: task.name.clone(),
                    first: first.clone(),
                },
            );
        }
        let Some(role_name) = task.role() else {
            return;
        };
        if role_name.is_empty() {
            return; // already reported as a missing role
        }
        let role_loc = task.field_locs.get("role", &task.loc);
        let Some(role) = roles.get(role_name) else {
            errors.push(
                role_loc,
                ErrorKind::UnknownRole {
                    role: role_name.to_string(),
                    known: roles.keys().copied().collect::<Vec<_>>().join(", "),
                },
            );
            return;
        };
        match &task.kind {
            TaskKind::Adaptable { .. } => {
                if in_alternative {
                    errors.push(
                        task.loc.clone(),
                        ErrorKind::Invalid {
                            message: format!(
                                "adaptable task `{}` inside an alternative is not supported; make it a concrete or abstract task",
                                task.name
                            ),
                        },
                    );
                } else if !role.managed {
                    errors.push(
                        role_loc,
                        ErrorKind::Invalid {
                            message: format!(
                                "adaptable task `{}` belongs to role `{role_name}`, which is not managed; the role of an adaptable task must be played by a robot (it evaluates the triggers)",
                                task.name
                            ),
                        },
                    );
                }
            }
            TaskKind::Concrete {
                skill,
                params,
                done_when,
                timeout_s,
                ..
            } => {
                let leaf = Leaf {
                    task,
                    role_name,
                    role,
                    skill: skill.as_deref(),
                    done_when: done_when.as_deref(),
                    timeout_s: *timeout_s,
                };
                concrete(folder, &leaf, params, errors);
                completion(folder, &leaf, errors);
            }
            TaskKind::Abstract { .. } => {}
        }
    });
}

/// A concrete task with its role resolved.
struct Leaf<'a> {
    task: &'a Task,
    role_name: &'a str,
    role: &'a Role,
    skill: Option<&'a str>,
    done_when: Option<&'a str>,
    timeout_s: Option<f64>,
}

/// The skill and parameters of a concrete task.
fn concrete(
    folder: &MissionFolder,
    leaf: &Leaf<'_>,
    params: &BTreeMap<String, String>,
    errors: &mut Errors,
) {
    let Leaf {
        task,
        role_name,
        role,
        skill,
        done_when,
        ..
    } = *leaf;
    match (role.managed, skill) {
        (true, None) => errors.push(
            task.loc.clone(),
            ErrorKind::Shape {
                message: format!(
                    "task `{}` of managed role `{role_name}` needs `skill: <skill>` (skills: {})",
                    task.name,
                    join(folder.skills.keys())
                ),
            },
        ),
        (false, Some(_)) => errors.push(
            task.field_locs.get("skill", &task.loc),
            ErrorKind::Invalid {
                message: format!(
                    "task `{}` belongs to role `{role_name}`, which is not managed (a human): remove `skill`{}",
                    task.name,
                    if done_when.is_none() {
                        " and add `done_when: <event>`, the world event that says it is done"
                    } else {
                        ""
                    }
                ),
            },
        ),
        (true, Some(skill)) => match folder.skills.get(skill) {
            None => errors.push(
                task.field_locs.get("skill", &task.loc),
                ErrorKind::UnknownSkill {
                    skill: skill.to_string(),
                    known: join(folder.skills.keys()),
                },
            ),
            Some(descriptor) => {
                if descriptor.cost == Cost::Navigation && !params.contains_key("place") {
                    errors.push(
                        task.loc.clone(),
                        ErrorKind::Shape {
                            message: format!(
                                "task `{}` uses navigation skill `{skill}` and needs `params: {{ place: <place> }}`",
                                task.name
                            ),
                        },
                    );
                }
            }
        },
        (false, None) => {}
    }
    if let Some(room) = params.get("room") {
        check_room(
            folder,
            room,
            task.field_locs.get("params.room", &task.loc),
            errors,
        );
    }
    if let Some(place) = params.get("place")
        && !folder.map.places.contains_key(place)
    {
        errors.push(
            task.field_locs.get("params.place", &task.loc),
            ErrorKind::UnknownPlace {
                place: place.clone(),
                known: join(folder.map.places.keys()),
            },
        );
    }
}

/// How a concrete task ends: a robot's by its skill, a human's by the world
/// event `done_when`, which must be one of map.yaml's `events` when the map
/// declares them. (Its kebab-case form is checked with the file; a name that
/// is not kebab-case is not looked up again.) `timeout_s`, how long robots
/// wait for that event, belongs to human tasks only.
fn completion(folder: &MissionFolder, leaf: &Leaf<'_>, errors: &mut Errors) {
    let task = leaf.task;
    if leaf.role.managed && leaf.timeout_s.is_some() {
        errors.push(
            task.field_locs.get("timeout_s", &task.loc),
            ErrorKind::Invalid {
                message: format!(
                    "task `{}` belongs to managed role `{}`: `timeout_s` bounds how long robots wait for a human task's `done_when` event, so it does not apply; remove it",
                    task.name, leaf.role_name
                ),
            },
        );
    }
    match (leaf.role.managed, leaf.done_when) {
        (true, Some(_)) => errors.push(
            task.field_locs.get("done_when", &task.loc),
            ErrorKind::Invalid {
                message: format!(
                    "task `{}` belongs to managed role `{}`: its robot finishes it by its skill, so `done_when` does not apply; remove it",
                    task.name, leaf.role_name
                ),
            },
        ),
        (false, None) if leaf.skill.is_none() => errors.push(
            task.loc.clone(),
            ErrorKind::MissingDoneWhen {
                task: task.name.clone(),
                role: leaf.role_name.to_string(),
            },
        ),
        (false, Some(event))
            if is_kebab_case(event)
                && !folder.map.events.is_empty()
                && !folder.map.events.iter().any(|e| e == event) =>
        {
            errors.push(
                task.field_locs.get("done_when", &task.loc),
                ErrorKind::UnknownEvent {
                    event: event.to_string(),
                    known: folder.map.events.join(", "),
                },
            );
        }
        _ => {}
    }
}

fn robots(folder: &MissionFolder, errors: &mut Errors) {
    let mut ids: HashMap<&str, &Loc> = HashMap::new();
    for robot in &folder.robots {
        if let Some(first) = ids.insert(&robot.id, &robot.loc) {
            errors.push(
                robot.loc.clone(),
                ErrorKind::Invalid {
                    message: format!(
                        "duplicate robot id `{}` (first at {first}); ids must be unique",
                        robot.id
                    ),
                },
            );
        }
        if robot.id == ENVIRONMENT {
            errors.push(
                robot.loc.clone(),
                ErrorKind::Invalid {
                    message: format!("robot id `{ENVIRONMENT}` is reserved for waits on human tasks; rename the robot"),
                },
            );
        }
        for (i, skill) in robot.skills.iter().enumerate() {
            if !folder.skills.contains_key(skill) {
                errors.push(
                    robot.field_locs.get(&format!("skills.{i}"), &robot.loc),
                    ErrorKind::UnknownSkill {
                        skill: skill.clone(),
                        known: join(folder.skills.keys()),
                    },
                );
            }
        }
        if let Pose::Place { place } = &robot.pose
            && !folder.map.places.contains_key(place)
        {
            errors.push(
                robot.field_locs.get("pose", &robot.loc),
                ErrorKind::UnknownPlace {
                    place: place.clone(),
                    known: join(folder.map.places.keys()),
                },
            );
        }
    }
}

/// Checks that `leaves_early` names only the refined adaptable task's role,
/// the one role that waits at the alternative's end.
fn leaves_early(folder: &MissionFolder, alt: &Alternative, errors: &mut Errors) {
    let mut adaptable_role = None;
    folder.mission.root.walk(&mut |t| {
        if t.name == alt.refines
            && let TaskKind::Adaptable { role } = &t.kind
        {
            adaptable_role = Some(role.as_str());
        }
    });
    let Some(adaptable_role) = adaptable_role else {
        return; // reported as an unknown adaptable task
    };
    for (i, role) in alt.leaves_early.iter().enumerate() {
        if role != adaptable_role {
            errors.push(
                alt.field_locs.get(&format!("leaves_early.{i}"), &alt.loc),
                ErrorKind::LeavesEarlyNotAdaptableRole {
                    alternative: alt.name.clone(),
                    role: role.clone(),
                    waiting: format!(
                        "`{adaptable_role}` (the role of adaptable task `{}`)",
                        alt.refines
                    ),
                },
            );
        }
    }
}
