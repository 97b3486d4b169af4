//! Reachability through the route graph: where each role is before a task
//! (its previous navigation target), connectivity of the routes
//! ([`RouteLengths::connected`]),
//! and the check that every navigation target can be reached.

use std::collections::{HashMap, HashSet};

use crate::error::ErrorKind;
use crate::load::Errors;
use crate::map::Map;
use crate::model::{Alternative, MissionFolder, Pose, Task, TaskKind};
use crate::routes::RouteLengths;

/// Where each of `roles` is when adaptable task `adaptable` is reached (its
/// last navigation target before it, depth-first); one walk that stops at
/// the adaptable task, no copies.
pub(crate) fn role_places_before(
    folder: &MissionFolder,
    adaptable: &str,
    roles: &HashSet<&str>,
) -> HashMap<String, String> {
    role_places_until(folder, adaptable, roles).0
}

/// [`role_places_before`], and whether the adaptable task was found.
pub(super) fn role_places_until(
    folder: &MissionFolder,
    adaptable: &str,
    roles: &HashSet<&str>,
) -> (HashMap<String, String>, bool) {
    fn visit(
        folder: &MissionFolder,
        task: &Task,
        adaptable: &str,
        roles: &HashSet<&str>,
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

/// For each adaptable task of the mission: each role's first navigation task
/// after it in the main tree (depth-first order), the leg an alternative's
/// end place changes. One walk.
pub(crate) fn role_next_moves_after_adaptables(
    folder: &MissionFolder,
) -> HashMap<String, HashMap<String, &Task>> {
    let mut seen: Vec<&str> = Vec::new();
    // Per role: how many of `seen` already have its next move.
    let mut resolved: HashMap<&str, usize> = HashMap::new();
    let mut out: HashMap<String, HashMap<String, &Task>> = HashMap::new();
    folder.mission.root.walk(&mut |task| {
        if matches!(task.kind, TaskKind::Adaptable { .. }) {
            seen.push(task.name.as_str());
        } else if let (Some(role), Some(place)) = (task.role(), folder.navigation_target(task))
            && folder.map.places.contains_key(place)
        {
            let done = resolved.entry(role).or_insert(0);
            for adaptable in &seen[*done..] {
                out.entry((*adaptable).to_string())
                    .or_default()
                    .insert(role.to_string(), task);
            }
            *done = seen.len();
        }
    });
    out
}

pub(super) fn reachability(folder: &MissionFolder, errors: &mut Errors) {
    let components = RouteLengths::new(&folder.map);
    check_tree_routes(
        folder,
        &folder.mission.root,
        &HashMap::new(),
        &components,
        errors,
    );
    let snapshots = role_places_at_adaptables(folder);
    for alt in &folder.alternatives {
        alternative_reachability(folder, alt, &snapshots, errors);
    }
}

pub(super) fn alternative_reachability(
    folder: &MissionFolder,
    alt: &Alternative,
    snapshots: &HashMap<String, HashMap<String, String>>,
    errors: &mut Errors,
) {
    let components = RouteLengths::new(&folder.map);
    let empty = HashMap::new();
    let from = snapshots.get(&alt.refines).unwrap_or(&empty);
    check_tree_routes(folder, &alt.root, from, &components, errors);
}

/// Checks that every navigation target of each role is connected to where
/// the role comes from: its previous target, the place it has at the start
/// of the tree (`from`), or — for its first move — some robot's position.
fn check_tree_routes(
    folder: &MissionFolder,
    root: &Task,
    from: &HashMap<String, String>,
    components: &RouteLengths,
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
