//! Cross-file validation of a parsed mission folder: names that must exist
//! (roles, skills, places, adaptable tasks), uniqueness, defaults, and
//! reachability through the route graph.

use std::collections::{BTreeMap, HashMap};

use crate::error::ErrorKind;
use crate::load::{Errors, join};
use crate::map::Map;
use crate::model::{Alternative, Cost, Loc, MissionFolder, Pose, Role, Task, TaskKind};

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

/// Where each of `roles` is when adaptable task `adaptable` is reached (its
/// last navigation target before it, depth-first); one walk that stops at
/// the adaptable task, no copies.
pub(crate) fn role_places_before(
    folder: &MissionFolder,
    adaptable: &str,
    roles: &std::collections::HashSet<&str>,
) -> HashMap<String, String> {
    role_places_until(folder, adaptable, roles).0
}

/// [`role_places_before`], and whether the adaptable task was found.
fn role_places_until(
    folder: &MissionFolder,
    adaptable: &str,
    roles: &std::collections::HashSet<&str>,
) -> (HashMap<String, String>, bool) {
    fn visit(
        folder: &MissionFolder,
        task: &Task,
        adaptable: &str,
        roles: &std::collections::HashSet<&str>,
        at: &mut HashMap<String, String>,
    ) -> bool {
        match &task.kind {
            TaskKind::Adaptable { .. } => task.name == adaptable,
            TaskKind::Abstract { subtasks, .. } => subtasks
                .iter()
                .any(|sub| visit(folder, sub, adaptable, roles, at)),
            TaskKind::Concrete { role, .. } => {
                if roles.contains(role.as_str())
                    && let Some(place) = folder.navigation_target(task)
                    && folder.map.places.contains_key(place)
                {
                    at.insert(role.clone(), place.to_string());
                }
                false
            }
        }
    }
    let mut at = HashMap::new();
    let found = visit(folder, &folder.mission.root, adaptable, roles, &mut at);
    (at, found)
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
            TaskKind::Concrete { skill, params, .. } => {
                concrete(folder, task, role_name, role, skill.as_deref(), params, errors);
            }
            TaskKind::Abstract { .. } => {}
        }
    });
}

fn concrete(
    folder: &MissionFolder,
    task: &Task,
    role_name: &str,
    role: &Role,
    skill: Option<&str>,
    params: &BTreeMap<String, String>,
    errors: &mut Errors,
) {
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
                    "task `{}` belongs to role `{role_name}`, which is not managed (a human): remove `skill`",
                    task.name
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

/// Connected components of the route graph (union-find over place names).
pub(crate) struct Components {
    index: HashMap<String, usize>,
    parent: Vec<usize>,
}

impl Components {
    pub(crate) fn new(map: &Map) -> Self {
        let index: HashMap<String, usize> = map
            .places
            .keys()
            .enumerate()
            .map(|(i, n)| (n.clone(), i))
            .collect();
        let mut c = Components {
            parent: (0..index.len()).collect(),
            index,
        };
        for route in &map.routes {
            if let (Some(&a), Some(&b)) = (c.index.get(&route.from), c.index.get(&route.to)) {
                let (ra, rb) = (c.root(a), c.root(b));
                c.parent[ra] = rb;
            }
        }
        c
    }

    fn root(&mut self, mut i: usize) -> usize {
        while self.parent[i] != i {
            self.parent[i] = self.parent[self.parent[i]];
            i = self.parent[i];
        }
        i
    }

    /// Whether two places are connected (false when either is unknown).
    pub(crate) fn connected(&mut self, a: &str, b: &str) -> bool {
        match (self.index.get(a).copied(), self.index.get(b).copied()) {
            (Some(a), Some(b)) => self.root(a) == self.root(b),
            _ => false,
        }
    }
}

/// The place a robot starts from: its named place, or the place nearest to its coordinates.
pub(crate) fn start_place<'a>(map: &'a Map, pose: &'a Pose) -> Option<&'a str> {
    match pose {
        Pose::Place { place } => Some(place),
        Pose::Coordinates { x, y, .. } => map
            .places
            .iter()
            .min_by(|a, b| {
                let da = (a.1.x - x).powi(2) + (a.1.y - y).powi(2);
                let db = (b.1.x - x).powi(2) + (b.1.y - y).powi(2);
                da.total_cmp(&db)
            })
            .map(|(name, _)| name.as_str()),
    }
}

/// For each adaptable task of the mission: where each role is when it is
/// reached (its last navigation target before it, in depth-first order).
pub(crate) fn role_places_at_adaptables(
    folder: &MissionFolder,
) -> HashMap<String, HashMap<String, String>> {
    let mut at: HashMap<String, String> = HashMap::new();
    let mut snapshots = HashMap::new();
    folder.mission.root.walk(&mut |task| {
        if matches!(task.kind, TaskKind::Adaptable { .. }) {
            snapshots.insert(task.name.clone(), at.clone());
        } else if let (Some(role), Some(place)) = (task.role(), folder.navigation_target(task))
            && folder.map.places.contains_key(place)
        {
            at.insert(role.to_string(), place.to_string());
        }
    });
    snapshots
}

fn reachability(folder: &MissionFolder, errors: &mut Errors) {
    let mut components = Components::new(&folder.map);
    check_tree_routes(
        folder,
        &folder.mission.root,
        &HashMap::new(),
        &mut components,
        errors,
    );
    let snapshots = role_places_at_adaptables(folder);
    for alt in &folder.alternatives {
        alternative_reachability(folder, alt, &snapshots, errors);
    }
}

fn alternative_reachability(
    folder: &MissionFolder,
    alt: &Alternative,
    snapshots: &HashMap<String, HashMap<String, String>>,
    errors: &mut Errors,
) {
    let mut components = Components::new(&folder.map);
    let empty = HashMap::new();
    let from = snapshots.get(&alt.refines).unwrap_or(&empty);
    check_tree_routes(folder, &alt.root, from, &mut components, errors);
}

/// Checks that every navigation target of each role is connected to where
/// the role comes from: its previous target, the place it has at the start
/// of the tree (`from`), or — for its first move — some robot's position.
fn check_tree_routes(
    folder: &MissionFolder,
    root: &Task,
    from: &HashMap<String, String>,
    components: &mut Components,
    errors: &mut Errors,
) {
    let mut at: HashMap<String, String> = from.clone();
    // Robot positions, computed at the first move that needs them.
    let mut robot_starts: Option<Vec<&str>> = None;
    root.walk(&mut |task| {
        let (Some(role), Some(place)) = (task.role(), folder.navigation_target(task)) else {
            return;
        };
        if !folder.map.places.contains_key(place) {
            return; // reported as an unknown place
        }
        let loc = task.field_locs.get("params.place", &task.loc);
        match at.get(role) {
            Some(previous) => {
                if !components.connected(previous, place) {
                    errors.push(
                        loc,
                        ErrorKind::Unreachable {
                            place: place.to_string(),
                            from: format!("`{previous}`, where role `{role}` is before task `{}`", task.name),
                        },
                    );
                }
            }
            None => {
                let starts = robot_starts.get_or_insert_with(|| {
                    folder
                        .robots
                        .iter()
                        .filter_map(|r| start_place(&folder.map, &r.pose))
                        .collect()
                });
                if !starts.is_empty() && !starts.iter().any(|s| components.connected(s, place)) {
                    errors.push(
                        loc,
                        ErrorKind::Unreachable {
                            place: place.to_string(),
                            from: format!(
                                "the position of any robot (role `{role}` goes there first, in task `{}`)",
                                task.name
                            ),
                        },
                    );
                }
            }
        }
        at.insert(role.to_string(), place.to_string());
    });
}
