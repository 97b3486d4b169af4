//! Turning the serde input layer ([`crate::raw`]) into the model, with the
//! checks that need only one file: task kinds, value ranges, enums, route
//! endpoints. Cross-file checks live in [`crate::validate`].

use std::collections::BTreeMap;

use marked_yaml::Span;

use crate::error::ErrorKind;
use crate::load::{Errors, SourceFile, join};
use crate::map::{Map, Place, Room, Route, Wall};
use crate::model::{
    Alternative, Cost, FieldLocs, Limits, Loc, Mission, Order, Pose, Reconcile, Robot,
    RobotLossPolicy, RobotState, Role, Skill, Task, TaskKind, Trigger,
};
use crate::raw::{
    Key, Params, RawAlternative, RawCost, RawMap, RawMission, RawPose, RawRobot, RawRobotLoss,
    RawRole, RawSkills, RawTask, S,
};

pub(crate) fn convert_map(raw: RawMap, file: &SourceFile, errors: &mut Errors) -> Map {
    let places: BTreeMap<String, Place> = raw
        .places
        .into_iter()
        .map(|(k, p)| (k.0.to_string(), Place { x: p.x, y: p.y }))
        .collect();
    let mut routes = Vec::new();
    for (i, pair) in raw.routes.unwrap_or_default().into_iter().enumerate() {
        let loc = pair.first().map_or_else(|| file.whole(), |p| file.at(p));
        if pair.len() != 2 {
            errors.push(
                loc,
                ErrorKind::Shape {
                    message: format!(
                        "route #{} has {} places; a route is a pair `[a, b]`",
                        i + 1,
                        pair.len()
                    ),
                },
            );
            continue;
        }
        let mut ok = true;
        for end in &pair {
            if !places.contains_key(end.as_str()) {
                ok = false;
                errors.push(
                    file.at(end),
                    ErrorKind::UnknownPlace {
                        place: end.to_string(),
                        known: join(places.keys()),
                    },
                );
            }
        }
        if ok {
            routes.push(Route {
                from: pair[0].to_string(),
                to: pair[1].to_string(),
            });
        }
    }
    let walls = raw
        .walls
        .unwrap_or_default()
        .into_iter()
        .map(|w| Wall {
            from: w.from,
            to: w.to,
        })
        .collect();
    let mut rooms = BTreeMap::new();
    for (key, r) in raw.rooms.unwrap_or_default() {
        // A room is the rectangle from its lower-left to its upper-right
        // corner; one with min ≥ max on an axis holds no point at all.
        if let Some(axis) = (0..2).find(|&a| r.min[a] >= r.max[a]) {
            let name = ["x", "y"][axis];
            errors.push(
                file.at(&key.0),
                ErrorKind::Shape {
                    message: format!(
                        "room `{}` is empty: its min {name} {} is not below its max {name} {}; `min` is the lower-left corner, `max` the upper-right",
                        key.0.as_str(),
                        r.min[axis],
                        r.max[axis]
                    ),
                },
            );
            continue;
        }
        rooms.insert(
            key.0.to_string(),
            Room {
                min: r.min,
                max: r.max,
            },
        );
    }
    let events = convert_events(raw.events.unwrap_or_default(), file, errors);
    let data = crate::world_data::convert(
        raw.objects,
        raw.actions,
        &places,
        &rooms,
        &events,
        file,
        errors,
    );
    Map {
        places,
        routes,
        events,
        walls,
        rooms,
        objects: data.objects,
        actions: data.actions,
    }
}

/// `events:` of map.yaml: kebab-case names, each listed once.
fn convert_events(raw: Vec<S>, file: &SourceFile, errors: &mut Errors) -> Vec<String> {
    let mut first: BTreeMap<&str, Loc> = BTreeMap::new();
    for event in &raw {
        if !is_kebab_case(event) {
            errors.push(
                file.at(event),
                ErrorKind::Invalid {
                    message: format!(
                        "event `{}` is not a kebab-case name; {KEBAB_CASE}",
                        event.as_str()
                    ),
                },
            );
        }
        if let Some(at) = first.get(event.as_str()) {
            errors.push(
                file.at(event),
                ErrorKind::Invalid {
                    message: format!(
                        "event `{}` is listed twice in `events:` (first at {at}); list each event once",
                        event.as_str()
                    ),
                },
            );
        } else {
            first.insert(event.as_str(), file.at(event));
        }
    }
    raw.iter().map(|e| e.to_string()).collect()
}

/// What a kebab-case name is, for error messages.
const KEBAB_CASE: &str =
    "use lowercase letters, digits and single hyphens, starting with a letter (e.g. `meal-loaded`)";

/// `meal-loaded`, `sample-2-unloaded`: lowercase ASCII letters and digits in
/// words joined by single hyphens, starting with a letter.
pub(crate) fn is_kebab_case(name: &str) -> bool {
    name.starts_with(|c: char| c.is_ascii_lowercase())
        && name.split('-').all(|word| {
            !word.is_empty()
                && word
                    .chars()
                    .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit())
        })
}

pub(crate) fn convert_skills(
    raw: RawSkills,
    file: &SourceFile,
    errors: &mut Errors,
) -> BTreeMap<String, Skill> {
    let mut skills = BTreeMap::new();
    for (name, skill) in raw.skills {
        let cost = match skill.cost {
            RawCost::Navigation => Cost::Navigation,
            RawCost::ConstantS(s) => {
                if !(*s >= 0.0 && s.is_finite()) {
                    errors.push(
                        file.at(&s),
                        ErrorKind::Invalid {
                            message: format!(
                                "`constant_s` of skill `{}` must be a duration ≥ 0 seconds",
                                name.0.as_str()
                            ),
                        },
                    );
                }
                Cost::ConstantS(*s)
            }
        };
        if !(*skill.energy_per_s >= 0.0 && skill.energy_per_s.is_finite()) {
            errors.push(
                file.at(&skill.energy_per_s),
                ErrorKind::Invalid {
                    message: format!(
                        "`energy_per_s` of skill `{}` must be ≥ 0 (percent of battery per second)",
                        name.0.as_str()
                    ),
                },
            );
        }
        skills.insert(
            name.0.to_string(),
            Skill {
                plugin: skill.plugin.to_string(),
                cost,
                energy_per_s: *skill.energy_per_s,
                plugin_loc: file.at(&skill.plugin),
            },
        );
    }
    skills
}

pub(crate) fn convert_robots(
    raw: Vec<RawRobot>,
    file: &SourceFile,
    errors: &mut Errors,
) -> Vec<Robot> {
    raw.into_iter()
        .map(|r| convert_robot(r, file, errors))
        .collect()
}

fn convert_robot(raw: RawRobot, file: &SourceFile, errors: &mut Errors) -> Robot {
    let loc = file.at(&raw.id);
    let mut field_locs = FieldLocs::default();
    field_locs
        .0
        .insert("max_speed".into(), file.at(&raw.max_speed));
    field_locs.0.insert("battery".into(), file.at(&raw.battery));
    field_locs.0.insert("state".into(), file.at(&raw.state));
    field_locs.0.insert("model".into(), file.at(&raw.model));
    for (i, skill) in raw.skills.iter().enumerate() {
        field_locs.0.insert(format!("skills.{i}"), file.at(skill));
    }
    if !(*raw.max_speed > 0.0 && raw.max_speed.is_finite()) {
        errors.push(
            file.at(&raw.max_speed),
            ErrorKind::Invalid {
                message: format!("`max_speed` of robot `{}` must be > 0 m/s", raw.id.as_str()),
            },
        );
    }
    if !(0.0..=100.0).contains(&*raw.battery) {
        errors.push(
            file.at(&raw.battery),
            ErrorKind::Invalid {
                message: format!(
                    "`battery` of robot `{}` must be a percentage between 0 and 100",
                    raw.id.as_str()
                ),
            },
        );
    }
    let state = match raw.state.as_str() {
        "ready" => RobotState::Ready,
        "busy" => RobotState::Busy,
        "charging" => RobotState::Charging,
        "offline" => RobotState::Offline,
        other => {
            errors.push(
                file.at(&raw.state),
                ErrorKind::Invalid {
                    message: format!(
                        "unknown robot state `{other}`; use one of: ready, busy, charging, offline"
                    ),
                },
            );
            RobotState::Offline
        }
    };
    let pose = convert_pose(raw.pose, &raw.id, &loc, file, &mut field_locs, errors);
    Robot {
        id: raw.id.to_string(),
        model: raw.model.to_string(),
        max_speed: *raw.max_speed,
        skills: raw.skills.iter().map(|s| s.to_string()).collect(),
        battery: *raw.battery,
        pose,
        state,
        loc,
        field_locs,
    }
}

fn convert_pose(
    raw: RawPose,
    id: &S,
    loc: &Loc,
    file: &SourceFile,
    field_locs: &mut FieldLocs,
    errors: &mut Errors,
) -> Pose {
    match (raw.place, raw.x, raw.y, raw.theta) {
        (Some(place), None, None, None) => {
            field_locs.0.insert("pose".into(), file.at(&place));
            Pose::Place {
                place: place.to_string(),
            }
        }
        (None, Some(x), Some(y), theta) => {
            field_locs.0.insert("pose".into(), file.at(&x));
            Pose::Coordinates {
                x: *x,
                y: *y,
                theta: theta.map_or(0.0, |t| *t),
            }
        }
        _ => {
            errors.push(
                loc.clone(),
                ErrorKind::Shape {
                    message: format!(
                        "robot `{}` needs `pose: {{ place: <place> }}` or `pose: {{ x: <m>, y: <m>, theta: <rad> }}`",
                        id.as_str()
                    ),
                },
            );
            Pose::Coordinates {
                x: 0.0,
                y: 0.0,
                theta: 0.0,
            }
        }
    }
}

fn convert_roles(raw: BTreeMap<Key, RawRole>, file: &SourceFile) -> BTreeMap<String, Role> {
    raw.into_iter()
        .map(|(name, role)| {
            (
                name.0.to_string(),
                Role {
                    managed: *role.managed,
                    description: role.description.map(|d| d.to_string()),
                    loc: file.at(&name.0),
                },
            )
        })
        .collect()
}

pub(crate) fn convert_mission(raw: RawMission, file: &SourceFile, errors: &mut Errors) -> Mission {
    let mut limits = Limits::default();
    if let Some(l) = raw.limits {
        if let Some(t) = &l.time_bound_s
            && (**t <= 0.0 || t.is_nan())
        {
            errors.push(
                file.at(t),
                ErrorKind::Invalid {
                    message: "`time_bound_s` must be > 0 seconds".into(),
                },
            );
        }
        if let Some(b) = &l.min_battery_pct
            && !(0.0..=100.0).contains(&**b)
        {
            errors.push(
                file.at(b),
                ErrorKind::Invalid {
                    message: "`min_battery_pct` must be a percentage between 0 and 100".into(),
                },
            );
        }
        limits.time_bound_s = l.time_bound_s.map(|t| *t);
        limits.min_battery_pct = l.min_battery_pct.map(|b| *b);
    }
    let on_robot_loss = raw
        .on_robot_loss
        .as_ref()
        .map(|block| convert_robot_loss(block, file, errors));
    Mission {
        name: raw.name.to_string(),
        description: raw.description.map(|d| d.to_string()),
        limits,
        on_robot_loss,
        roles: convert_roles(raw.roles, file),
        root: convert_task(raw.root, file, errors),
    }
}

/// `on_robot_loss:`: `lost_after_s` positive (present and finite, checked
/// when parsed), `replace` true and `reconcile` keep-replacement by default.
fn convert_robot_loss(
    block: &RawRobotLoss,
    file: &SourceFile,
    errors: &mut Errors,
) -> RobotLossPolicy {
    let lost_after_s = &block.lost_after_s;
    if !(**lost_after_s > 0.0 && lost_after_s.is_finite()) {
        errors.push(
            file.at(lost_after_s),
            ErrorKind::Invalid {
                message: format!(
                    "`lost_after_s: {}` must be a positive number of seconds (how long a coalition robot may stay silent before it is lost)",
                    **lost_after_s
                ),
            },
        );
    }
    let reconcile = match &block.reconcile {
        None => Reconcile::KeepReplacement,
        Some(r) => match r.as_str() {
            "keep-replacement" => Reconcile::KeepReplacement,
            "keep-original" => Reconcile::KeepOriginal,
            other => {
                errors.push(
                    file.at(r),
                    ErrorKind::Invalid {
                        message: format!(
                            "unknown `reconcile: {other}`; use `keep-replacement` (the replacement keeps the role) or `keep-original` (the returning robot takes it back)"
                        ),
                    },
                );
                Reconcile::KeepReplacement
            }
        },
    };
    RobotLossPolicy {
        lost_after_s: **lost_after_s,
        replace: block.replace.as_ref().is_none_or(|r| **r),
        reconcile,
    }
}

pub(crate) fn convert_alternative(
    raw: RawAlternative,
    file: &SourceFile,
    errors: &mut Errors,
) -> Alternative {
    let mut field_locs = FieldLocs::default();
    field_locs.0.insert("refines".into(), file.at(&raw.refines));
    field_locs
        .0
        .insert("priority".into(), file.at(&raw.priority));
    if let Some(d) = &raw.default {
        field_locs.0.insert("default".into(), file.at(d));
    }
    field_locs
        .0
        .insert("trigger.plugin".into(), file.at(&raw.trigger.plugin));
    let leaves_early = raw.leaves_early.unwrap_or_default();
    for (i, role) in leaves_early.iter().enumerate() {
        field_locs
            .0
            .insert(format!("leaves_early.{i}"), file.at(role));
    }
    let skills = raw.trigger.skills.unwrap_or_default();
    let mut trigger_locs = FieldLocs::default();
    for (i, s) in skills.iter().enumerate() {
        field_locs
            .0
            .insert(format!("trigger.skills.{i}"), file.at(s));
    }
    Alternative {
        name: raw.name.to_string(),
        refines: raw.refines.to_string(),
        priority: *raw.priority,
        default: raw.default.is_some_and(|d| *d),
        trigger: Trigger {
            plugin: raw.trigger.plugin.to_string(),
            params: convert_params(raw.trigger.params, file, &mut trigger_locs),
            skills: skills.iter().map(|s| s.to_string()).collect(),
        },
        leaves_early: leaves_early.iter().map(|r| r.to_string()).collect(),
        roles: convert_roles(raw.roles, file),
        root: convert_task(raw.root, file, errors),
        loc: file.at(&raw.name),
        field_locs: {
            for (key, loc) in trigger_locs.0 {
                field_locs.0.insert(format!("trigger.{key}"), loc);
            }
            field_locs
        },
    }
}

fn convert_params(
    raw: Option<Params>,
    file: &SourceFile,
    field_locs: &mut FieldLocs,
) -> BTreeMap<String, String> {
    raw.unwrap_or_default()
        .into_iter()
        .map(|(k, v)| {
            field_locs
                .0
                .insert(format!("params.{}", k.0.as_str()), file.at(&v));
            (k.0.to_string(), v.to_string())
        })
        .collect()
}

fn forbid(
    errors: &mut Errors,
    file: &SourceFile,
    task: &S,
    kind: &str,
    field: &str,
    present: Option<&Span>,
) {
    if let Some(span) = present {
        errors.push(
            file.span(span),
            ErrorKind::Invalid {
                message: format!(
                    "{kind} task `{}` cannot have `{field}`; remove it (see docs/mission-format.md, task kinds)",
                    task.as_str()
                ),
            },
        );
    }
}

fn convert_task(raw: RawTask, file: &SourceFile, errors: &mut Errors) -> Task {
    let loc = file.at(&raw.task);
    let mut field_locs = FieldLocs::default();
    for (field, value) in [
        ("role", &raw.role),
        ("skill", &raw.skill),
        ("method", &raw.method),
        ("order", &raw.order),
        ("done_when", &raw.done_when),
    ] {
        if let Some(v) = value {
            field_locs.0.insert(field.into(), file.at(v));
        }
    }
    if let Some(t) = &raw.timeout_s {
        field_locs.0.insert("timeout_s".into(), file.at(t));
    }
    let is_abstract = raw.method.is_some() || raw.order.is_some() || raw.subtasks.is_some();
    let is_adaptable = raw.adaptable.as_ref().is_some_and(|a| **a);
    let kind = if is_abstract {
        forbid(
            errors,
            file,
            &raw.task,
            "abstract",
            "role",
            raw.role.as_ref().map(|r| r.span()),
        );
        forbid(
            errors,
            file,
            &raw.task,
            "abstract",
            "skill",
            raw.skill.as_ref().map(|r| r.span()),
        );
        forbid(
            errors,
            file,
            &raw.task,
            "abstract",
            "params",
            raw.params
                .as_ref()
                .and_then(|p| p.keys().next())
                .map(|k| k.0.span()),
        );
        forbid(
            errors,
            file,
            &raw.task,
            "abstract",
            "adaptable",
            raw.adaptable.as_ref().map(|r| r.span()),
        );
        forbid(
            errors,
            file,
            &raw.task,
            "abstract",
            "done_when",
            raw.done_when.as_ref().map(|r| r.span()),
        );
        forbid(
            errors,
            file,
            &raw.task,
            "abstract",
            "timeout_s",
            raw.timeout_s.as_ref().map(|r| r.span()),
        );
        let method = match &raw.method {
            Some(m) => m.to_string(),
            None => {
                errors.push(
                    loc.clone(),
                    ErrorKind::Shape {
                        message: format!(
                            "abstract task `{}` needs `method: <name>`",
                            raw.task.as_str()
                        ),
                    },
                );
                String::new()
            }
        };
        let order = match raw.order.as_ref().map(|o| o.as_str()) {
            Some("sequential") => Order::Sequential,
            Some("unordered") => Order::Unordered,
            Some(other) => {
                errors.push(
                    field_locs.get("order", &loc),
                    ErrorKind::Invalid {
                        message: format!(
                            "unknown order `{other}`; use `sequential` or `unordered`"
                        ),
                    },
                );
                Order::Sequential
            }
            None => {
                errors.push(
                    loc.clone(),
                    ErrorKind::Shape {
                        message: format!(
                            "abstract task `{}` needs `order: sequential` or `order: unordered`",
                            raw.task.as_str()
                        ),
                    },
                );
                Order::Sequential
            }
        };
        let subtasks: Vec<Task> = raw
            .subtasks
            .unwrap_or_default()
            .into_iter()
            .map(|t| convert_task(t, file, errors))
            .collect();
        if subtasks.is_empty() {
            errors.push(
                field_locs.get("method", &loc),
                ErrorKind::EmptyMethod {
                    method: method.clone(),
                    task: raw.task.to_string(),
                },
            );
        }
        TaskKind::Abstract {
            method,
            order,
            subtasks,
        }
    } else if is_adaptable {
        forbid(
            errors,
            file,
            &raw.task,
            "adaptable",
            "skill",
            raw.skill.as_ref().map(|r| r.span()),
        );
        forbid(
            errors,
            file,
            &raw.task,
            "adaptable",
            "params",
            raw.params
                .as_ref()
                .and_then(|p| p.keys().next())
                .map(|k| k.0.span()),
        );
        forbid(
            errors,
            file,
            &raw.task,
            "adaptable",
            "done_when",
            raw.done_when.as_ref().map(|r| r.span()),
        );
        forbid(
            errors,
            file,
            &raw.task,
            "adaptable",
            "timeout_s",
            raw.timeout_s.as_ref().map(|r| r.span()),
        );
        match &raw.role {
            Some(role) => TaskKind::Adaptable {
                role: role.to_string(),
            },
            None => {
                errors.push(
                    loc.clone(),
                    ErrorKind::AdaptableWithoutRole {
                        task: raw.task.to_string(),
                    },
                );
                TaskKind::Adaptable {
                    role: String::new(),
                }
            }
        }
    } else {
        let role = match &raw.role {
            Some(role) => role.to_string(),
            None => {
                errors.push(
                    loc.clone(),
                    ErrorKind::Shape {
                        message: format!(
                            "task `{}` is neither abstract (`method`, `order`, `subtasks`), concrete (`role`, `skill`, `params`) nor adaptable (`role`, `adaptable: true`); add the missing fields",
                            raw.task.as_str()
                        ),
                    },
                );
                String::new()
            }
        };
        if let Some(event) = &raw.done_when
            && !is_kebab_case(event)
        {
            errors.push(
                file.at(event),
                ErrorKind::Invalid {
                    message: format!(
                        "`done_when: {}` of task `{}` is not a kebab-case event name; {KEBAB_CASE}",
                        event.as_str(),
                        raw.task.as_str()
                    ),
                },
            );
        }
        if let Some(t) = &raw.timeout_s
            && !(**t > 0.0 && t.is_finite())
        {
            errors.push(
                file.at(t),
                ErrorKind::Invalid {
                    message: format!(
                        "`timeout_s: {}` of task `{}` must be a positive number of seconds (how long a robot waits for the task's `done_when` event before it fails the task); give one, or remove it to wait as long as the mission runs",
                        **t,
                        raw.task.as_str()
                    ),
                },
            );
        }
        TaskKind::Concrete {
            role,
            skill: raw.skill.as_ref().map(|s| s.to_string()),
            params: convert_params(raw.params, file, &mut field_locs),
            done_when: raw.done_when.as_ref().map(|e| e.to_string()),
            timeout_s: raw.timeout_s.as_ref().map(|t| **t),
        }
    };
    Task {
        name: raw.task.to_string(),
        kind,
        loc,
        field_locs,
    }
}

#[cfg(test)]
mod tests {
    use super::is_kebab_case;

    #[test]
    fn kebab_case_is_lowercase_words_joined_by_single_hyphens() {
        for good in ["meal-loaded", "sample-2-taken", "done", "a1"] {
            assert!(is_kebab_case(good), "{good}");
        }
        for bad in [
            "",
            "Meal-loaded",
            "meal_loaded",
            "meal--loaded",
            "-meal",
            "meal-",
            "2-meals",
            "meal loaded",
        ] {
            assert!(!is_kebab_case(bad), "{bad}");
        }
    }
}
