//! Loading a mission folder: read each file, parse it with located values,
//! turn it into the [`model`](crate::model) and validate the whole folder.
//! Every problem found is reported, not just the first.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use marked_yaml::{LoaderOptions, Marker, Span, Spanned};
use serde::de::DeserializeOwned;

use crate::error::{ErrorKind, LoadError, LoadErrors};
use crate::map::{Map, Place, Room, Route, Wall};
use crate::model::{
    Alternative, Cost, FieldLocs, Limits, Loc, Mission, MissionFolder, Order, Pose, Robot,
    RobotState, Role, Skill, Task, TaskKind, Trigger,
};
use crate::raw::{
    Key, Params, RawAlternative, RawCost, RawMap, RawMission, RawPose, RawRobot, RawRobots,
    RawRole, RawSkills, RawTask, S,
};
use crate::validate;

/// Collects errors while one file is being converted.
pub(crate) struct Errors {
    pub list: Vec<LoadError>,
}

impl Errors {
    pub(crate) fn push(&mut self, loc: Loc, kind: ErrorKind) {
        self.list.push(LoadError { loc, kind });
    }
}

/// One file being converted: its name for locations.
#[derive(Clone)]
pub(crate) struct SourceFile {
    pub name: Arc<str>,
}

impl SourceFile {
    fn new(path: &Path) -> Self {
        Self {
            name: Arc::from(path.display().to_string()),
        }
    }

    /// The whole file (no line).
    pub(crate) fn whole(&self) -> Loc {
        Loc {
            file: self.name.clone(),
            line: 0,
            col: 0,
        }
    }

    fn marker(&self, marker: Option<&Marker>) -> Loc {
        match marker {
            Some(m) => Loc {
                file: self.name.clone(),
                line: m.line(),
                col: m.column(),
            },
            None => self.whole(),
        }
    }

    pub(crate) fn span(&self, span: &Span) -> Loc {
        self.marker(span.start())
    }

    pub(crate) fn at<T>(&self, value: &Spanned<T>) -> Loc {
        self.span(value.span())
    }
}

/// Loads and validates the mission folder `dir`.
///
/// Reads `mission.yaml`, `robots.yaml`, `skills.yaml`, `map.yaml` and every
/// `alternatives/*.yaml` (the folder may be absent). On failure, every problem
/// found is returned, each located at `file:line:col`.
pub fn load(dir: impl AsRef<Path>) -> Result<MissionFolder, LoadErrors> {
    let dir = dir.as_ref();
    let mut errors = Errors { list: Vec::new() };

    let map = parse_file::<RawMap>(&dir.join("map.yaml"), &mut errors)
        .map(|(raw, file)| convert_map(raw, &file, &mut errors));
    let skills = parse_file::<RawSkills>(&dir.join("skills.yaml"), &mut errors)
        .map(|(raw, file)| convert_skills(raw, &file, &mut errors));
    let robots = parse_file::<RawRobots>(&dir.join("robots.yaml"), &mut errors)
        .map(|(raw, file)| convert_robots(raw.robots, &file, &mut errors));
    let mission = parse_file::<RawMission>(&dir.join("mission.yaml"), &mut errors)
        .map(|(raw, file)| convert_mission(raw, &file, &mut errors));

    let mut alternatives = Vec::new();
    for path in alternative_files(dir, &mut errors) {
        if let Some(alt) = load_alternative_file(&path, &mut errors) {
            alternatives.push(alt);
        }
    }
    alternatives.sort_by(|a, b| a.name.cmp(&b.name));

    let (Some(map), Some(skills), Some(robots), Some(mission)) = (map, skills, robots, mission)
    else {
        return Err(finish(errors.list));
    };
    let folder = MissionFolder {
        dir: dir.to_path_buf(),
        mission,
        alternatives,
        robots,
        skills,
        map,
    };
    validate::folder(&folder, &mut errors);
    if errors.list.is_empty() {
        Ok(folder)
    } else {
        Err(finish(errors.list))
    }
}

/// Parses one alternative file and validates it against an already loaded
/// folder (as if it were part of it), for deploying it into a running mission.
/// Other alternatives of the folder with the same name are ignored (an update).
pub fn load_alternative(
    path: impl AsRef<Path>,
    folder: &MissionFolder,
) -> Result<Alternative, LoadErrors> {
    let mut errors = Errors { list: Vec::new() };
    let Some(alt) = load_alternative_file(path.as_ref(), &mut errors) else {
        return Err(finish(errors.list));
    };
    validate::alternative_in(folder, &alt, &mut errors);
    if errors.list.is_empty() {
        Ok(alt)
    } else {
        Err(finish(errors.list))
    }
}

/// Parses an alternative from YAML text (named `name` in locations) and
/// validates it against `folder`.
pub fn parse_alternative(
    name: &str,
    text: &str,
    folder: &MissionFolder,
) -> Result<Alternative, LoadErrors> {
    let mut errors = Errors { list: Vec::new() };
    let file = SourceFile {
        name: Arc::from(name),
    };
    let Some(raw) = parse_text::<RawAlternative>(&file, text, &mut errors) else {
        return Err(finish(errors.list));
    };
    let alt = convert_alternative(raw, &file, &mut errors);
    validate::alternative_in(folder, &alt, &mut errors);
    if errors.list.is_empty() {
        Ok(alt)
    } else {
        Err(finish(errors.list))
    }
}

fn finish(mut list: Vec<LoadError>) -> LoadErrors {
    list.sort_by(|a, b| a.loc.cmp(&b.loc));
    list.dedup();
    LoadErrors(list)
}

fn load_alternative_file(path: &Path, errors: &mut Errors) -> Option<Alternative> {
    parse_file::<RawAlternative>(path, errors)
        .map(|(raw, file)| convert_alternative(raw, &file, errors))
}

fn alternative_files(dir: &Path, errors: &mut Errors) -> Vec<PathBuf> {
    let alt_dir = dir.join("alternatives");
    if !alt_dir.exists() {
        return Vec::new();
    }
    let entries = match std::fs::read_dir(&alt_dir) {
        Ok(entries) => entries,
        Err(err) => {
            errors.push(
                SourceFile::new(&alt_dir).whole(),
                ErrorKind::Read {
                    reason: err.to_string(),
                },
            );
            return Vec::new();
        }
    };
    let mut files: Vec<PathBuf> = entries
        .filter_map(Result::ok)
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|e| e == "yaml" || e == "yml"))
        .collect();
    files.sort();
    files
}

fn parse_file<T: DeserializeOwned>(path: &Path, errors: &mut Errors) -> Option<(T, SourceFile)> {
    let file = SourceFile::new(path);
    let text = match std::fs::read_to_string(path) {
        Ok(text) => text,
        Err(err) => {
            errors.push(
                file.whole(),
                ErrorKind::Read {
                    reason: err.to_string(),
                },
            );
            return None;
        }
    };
    parse_text(&file, &text, errors).map(|raw| (raw, file))
}

fn parse_text<T: DeserializeOwned>(
    file: &SourceFile,
    text: &str,
    errors: &mut Errors,
) -> Option<T> {
    let options = LoaderOptions::default().error_on_duplicate_keys(true);
    match marked_yaml::from_yaml_with_options::<T>(0, text, options) {
        Ok(raw) => Some(raw),
        Err(marked_yaml::FromYamlError::ParseYaml(err)) => {
            let (loc, kind) = syntax_error(file, &err);
            errors.push(loc, kind);
            None
        }
        Err(marked_yaml::FromYamlError::FromNode(err)) => {
            let mut loc = file.marker(err.start_mark().as_ref());
            if loc.line == 0 {
                // marked-yaml leaves some errors (unknown field / variant)
                // without a span: find the offending name in the document.
                let name = match &*err {
                    marked_yaml::Error::UnknownFieldError(field, _, _) => Some(field.clone()),
                    other => backticked(&other.to_string()),
                };
                if let (Some(name), Ok(node)) = (name, marked_yaml::parse_yaml(0, text))
                    && let Some(marker) = find_name(&node, &name)
                {
                    loc = file.marker(Some(&marker));
                }
            }
            let kind = match &*err {
                marked_yaml::Error::UnknownFieldError(field, expected, _) => {
                    ErrorKind::UnknownField {
                        field: field.clone(),
                        expected: expected.join(", "),
                    }
                }
                other => ErrorKind::Shape {
                    message: format!("{other}; see docs/mission-format.md for this file's format"),
                },
            };
            errors.push(loc, kind);
            None
        }
    }
}

/// The first `quoted` name of a message.
fn backticked(message: &str) -> Option<String> {
    let start = message.find('`')? + 1;
    let len = message[start..].find('`')?;
    Some(message[start..start + len].to_string())
}

/// The first mapping key or scalar equal to `name`, in document order.
fn find_name(node: &marked_yaml::Node, name: &str) -> Option<Marker> {
    match node {
        marked_yaml::Node::Scalar(s) => (s.as_str() == name)
            .then(|| s.span().start().copied())
            .flatten(),
        marked_yaml::Node::Sequence(items) => items.iter().find_map(|n| find_name(n, name)),
        marked_yaml::Node::Mapping(map) => map.iter().find_map(|(k, v)| {
            if k.as_str() == name {
                k.span().start().copied()
            } else {
                find_name(v, name)
            }
        }),
    }
}

fn syntax_error(file: &SourceFile, err: &marked_yaml::LoadError) -> (Loc, ErrorKind) {
    use marked_yaml::LoadError as E;
    let marker = match err {
        E::TopLevelMustBeMapping(m)
        | E::TopLevelMustBeSequence(m)
        | E::UnexpectedAnchor(m)
        | E::MappingKeyMustBeScalar(m)
        | E::UnexpectedTag(m)
        | E::ScanError(m, _) => Some(*m),
        E::DuplicateKey(inner) => inner.key.span().start().copied(),
    };
    let text = err.to_string();
    let message = match &marker {
        Some(m) => text
            .strip_prefix(&format!("{m}: "))
            .unwrap_or(&text)
            .to_string(),
        None => text,
    };
    (file.marker(marker.as_ref()), ErrorKind::Syntax { message })
}

fn convert_map(raw: RawMap, file: &SourceFile, errors: &mut Errors) -> Map {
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
    let rooms = raw
        .rooms
        .unwrap_or_default()
        .into_iter()
        .map(|(k, r)| {
            (
                k.0.to_string(),
                Room {
                    min: r.min,
                    max: r.max,
                },
            )
        })
        .collect();
    Map {
        places,
        routes,
        walls,
        rooms,
    }
}

fn convert_skills(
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
            },
        );
    }
    skills
}

fn convert_robots(raw: Vec<RawRobot>, file: &SourceFile, errors: &mut Errors) -> Vec<Robot> {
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

fn convert_mission(raw: RawMission, file: &SourceFile, errors: &mut Errors) -> Mission {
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
    Mission {
        name: raw.name.to_string(),
        description: raw.description.map(|d| d.to_string()),
        limits,
        roles: convert_roles(raw.roles, file),
        root: convert_task(raw.root, file, errors),
    }
}

fn convert_alternative(raw: RawAlternative, file: &SourceFile, errors: &mut Errors) -> Alternative {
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
    ] {
        if let Some(v) = value {
            field_locs.0.insert(field.into(), file.at(v));
        }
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
        TaskKind::Concrete {
            role,
            skill: raw.skill.as_ref().map(|s| s.to_string()),
            params: convert_params(raw.params, file, &mut field_locs),
        }
    };
    Task {
        name: raw.task.to_string(),
        kind,
        loc,
        field_locs,
    }
}

/// Comma-separated names, or `(none)`.
pub(crate) fn join<'a>(names: impl IntoIterator<Item = &'a String>) -> String {
    let list: Vec<&str> = names.into_iter().map(String::as_str).collect();
    if list.is_empty() {
        "(none)".into()
    } else {
        list.join(", ")
    }
}
