//! `experiment.yaml` → [`ExperimentSpec`]: the top level, the
//! observations, the description, the records and objects, the robots and
//! the paper's figures. The decisions and their rules are read in
//! `parse_rules`; people, factors and areas in `parse_people`.

use std::path::Path;

use adaptask_mission::MissionFolder;
use adaptask_sim_ipc::{HumanKind, HumanStatus};
use marked_yaml::Node;
use marked_yaml::types::MarkedMappingNode;

use super::parse_people::{Areas, read_areas, read_factors, read_people};
use super::parse_rules::read_decisions;
use super::yaml::{At, Located, Problem, Reader, is_null};
use super::{Choice, ExperimentSpec, Observation, PaperFigures, Reading, Rect, RobotStart};
use crate::table::Counts;

const TOP: &[&str] = &[
    "decisions",
    "observe",
    "description",
    "words",
    "areas",
    "people",
    "factors",
    "knowledge",
    "objects",
    "robots",
    "paper",
];

/// What the readers need of the mission folder.
pub(super) struct Ctx<'a> {
    pub folder: &'a MissionFolder,
    pub r: Reader,
    /// Every person id read, where, and in which part of the file.
    pub ids: Vec<SeenId>,
}

/// A person id as read.
pub(super) struct SeenId {
    pub id: String,
    pub at: At,
    /// `None`: `people`; else the factor's name.
    pub owner: Option<String>,
    /// The level within the factor.
    pub level: usize,
}

impl SeenId {
    fn owner_name(&self) -> String {
        match &self.owner {
            None => "`people`".into(),
            Some(f) => format!("factor `{f}`"),
        }
    }
}

impl Ctx<'_> {
    /// A problem naming `what` as unknown among `known`.
    pub(super) fn unknown<'k>(
        &mut self,
        at: At,
        what: &str,
        name: &str,
        known: impl IntoIterator<Item = &'k str>,
    ) {
        let known: Vec<&str> = known.into_iter().collect();
        let list = if known.is_empty() {
            "(none)".to_string()
        } else {
            known.join(", ")
        };
        self.r
            .problem(at, format!("unknown {what} `{name}` (known: {list})"));
    }

    /// `name` if it is a room of map.yaml.
    pub(super) fn room(&mut self, name: &Located) -> Option<Rect> {
        match self.folder.map.rooms.get(&name.text) {
            Some(room) => Some((room.min, room.max)),
            None => {
                let known: Vec<&str> = self.folder.map.rooms.keys().map(String::as_str).collect();
                self.unknown(name.at, "room of map.yaml", &name.text, known);
                None
            }
        }
    }

    /// The coordinates of `name`, a place of map.yaml.
    pub(super) fn place(&mut self, name: &Located) -> Option<[f64; 2]> {
        match self.folder.map.places.get(&name.text) {
            Some(p) => Some([p.x, p.y]),
            None => {
                let known: Vec<&str> = self.folder.map.places.keys().map(String::as_str).collect();
                self.unknown(name.at, "place of map.yaml", &name.text, known);
                None
            }
        }
    }

    /// `name` as a kind of person of the simulation.
    pub(super) fn kind(&mut self, name: &Located) -> Option<HumanKind> {
        let kind = HumanKind::parse(&name.text);
        if kind.is_none() {
            self.unknown(
                name.at,
                "kind of person",
                &name.text,
                HumanKind::ALL.iter().map(|k| k.as_str()),
            );
        }
        kind
    }
}

/// The mobilities a person may have, as the scenario format spells them.
pub(super) fn mobility(text: &str) -> Option<HumanStatus> {
    HumanStatus::parse(text).filter(|s| *s != HumanStatus::NotApplicable)
}

pub(super) fn mobility_names() -> impl Iterator<Item = &'static str> {
    HumanStatus::ALL
        .iter()
        .filter(|s| **s != HumanStatus::NotApplicable)
        .map(|s| s.as_str())
}

/// Reads the file; every problem found, in file order, on failure.
pub(super) fn parse(
    origin: &Path,
    text: &str,
    folder: &MissionFolder,
) -> Result<ExperimentSpec, Vec<Problem>> {
    let root = super::yaml::load(text).map_err(|p| vec![p])?;
    let mut cx = Ctx {
        folder,
        r: Reader::default(),
        ids: Vec::new(),
    };
    let top = cx.r.mapping(&root, "experiment.yaml", TOP);
    let Some(top) = top else {
        return Err(cx.r.problems);
    };
    let field = |name: &str| top.get(name);
    let areas = match field("areas") {
        Some(node) => read_areas(&mut cx, node),
        None => Areas::default(),
    };
    let people = field("people")
        .map(|n| read_people(&mut cx, n, &areas))
        .unwrap_or_default();
    let factors = field("factors")
        .map(|n| read_factors(&mut cx, n, &areas))
        .unwrap_or_default();
    let knowledge = field("knowledge")
        .map(|n| read_knowledge(&mut cx, n))
        .unwrap_or_default();
    let objects = field("objects")
        .map(|n| read_objects(&mut cx, n))
        .unwrap_or_default();
    let robots = read_robots(&mut cx, field("robots"));
    // The ids of everyone a case can have, for the observations and the records.
    let mut ids: Vec<(&str, bool)> = Vec::new();
    for person in people.iter().chain(
        factors
            .iter()
            .flat_map(|f| f.levels.values())
            .flat_map(|l| &l.people),
    ) {
        let has_mobility = person
            .mobility
            .values()
            .any(|m| *m != HumanStatus::NotApplicable);
        ids.push((&person.id, has_mobility));
    }
    check_ids(&mut cx);
    let observations = match field("observe") {
        Some(node) => read_observations(&mut cx, node, &ids),
        None => Vec::new(),
    };
    let decisions = match field("decisions") {
        Some(node) => read_decisions(&mut cx, node, &observations),
        None => {
            cx.r.problem(
                At::of(root.span()),
                "no `decisions`: name the adaptable task(s) whose choice the experiment checks, each with its `rules` (docs/experiment.md)",
            );
            Vec::new()
        }
    };
    let description =
        field("description").and_then(|n| read_description(&mut cx, n, &observations));
    let words = match field("words") {
        Some(node) => read_words(&mut cx, node, &observations),
        None => vec![Vec::new(); observations.len()],
    };
    let paper = field("paper").and_then(|n| read_paper(&mut cx, n));
    for (key, _) in knowledge.iter().chain(
        factors
            .iter()
            .flat_map(|f| f.levels.values())
            .flat_map(|l| &l.knowledge),
    ) {
        if let Some((id, _)) = ids
            .iter()
            .find(|(id, m)| *m && *key == format!("{id}.mobility"))
        {
            let at = find_key(top, "knowledge").unwrap_or_default();
            cx.r.problem(
                at,
                format!("knowledge `{key}` is also person `{id}`'s mobility; give it once (as the person's `mobility`)"),
            );
        }
    }
    if cx.r.problems.is_empty() {
        Ok(ExperimentSpec {
            path: origin.to_path_buf(),
            decisions,
            observations,
            description,
            words,
            people,
            factors,
            knowledge,
            objects,
            robots,
            paper,
        })
    } else {
        cx.r.problems.sort_by_key(|p| (p.line, p.col));
        Err(cx.r.problems)
    }
}

/// Where key `name` of `map` is.
fn find_key(map: &MarkedMappingNode, name: &str) -> Option<At> {
    map.keys()
        .find(|k| k.as_str() == name)
        .map(|k| At::of(k.span()))
}

/// A person id appears once among the fixed people, once per level, and
/// in at most one place of the file (the fixed people or one factor).
fn check_ids(cx: &mut Ctx<'_>) {
    let seen = std::mem::take(&mut cx.ids);
    for (i, a) in seen.iter().enumerate() {
        let clash = seen[..i].iter().find(|b| b.id == a.id);
        let Some(b) = clash else { continue };
        let message = if b.owner == a.owner && b.level == a.level {
            format!("person `{}` appears twice in {}", a.id, a.owner_name())
        } else if b.owner == a.owner {
            continue;
        } else {
            format!(
                "person `{}` of {} is also in {}: a case could have them twice; give each person one place in the file",
                a.id,
                a.owner_name(),
                b.owner_name()
            )
        };
        cx.r.problem(a.at, message);
    }
    cx.ids = seen;
}

/// Every state object `name` can be in: its start state, its `states`,
/// and the actions' `from` and `to` on it.
pub(super) fn object_states(folder: &MissionFolder, name: &str) -> Vec<String> {
    let mut states: Vec<String> = Vec::new();
    let mut add = |s: &String| {
        if !states.contains(s) {
            states.push(s.clone());
        }
    };
    if let Some(object) = folder.map.objects.get(name) {
        add(&object.state);
        object.states.iter().for_each(&mut add);
    }
    for action in folder.map.actions.iter().filter(|a| a.object == name) {
        action.from.iter().for_each(&mut add);
        if let Some(to) = &action.to {
            add(to);
        }
    }
    states
}

const READINGS: &[&str] = &[
    "mobility_of",
    "posture_of",
    "room_of",
    "kinds_in",
    "count_in",
    "anyone_in",
    "fact",
    "object",
];

fn read_observations(cx: &mut Ctx<'_>, node: &Node, ids: &[(&str, bool)]) -> Vec<Observation> {
    let Some(map) = cx.r.any_mapping(node, "`observe` (name: what it reads)") else {
        return Vec::new();
    };
    let mut out = Vec::new();
    for (key, value) in map.iter() {
        let name = key.as_str().to_string();
        let at = At::of(key.span());
        if name.is_empty()
            || name.contains([',', '{', '}', '"'])
            || name.chars().any(char::is_whitespace)
        {
            cx.r.problem(at, format!("observation name `{name}` must be a name without spaces, commas or braces (it is a CSV column)"));
            continue;
        }
        let mut allowed: Vec<&str> = READINGS.to_vec();
        allowed.extend(["kinds", "yes", "no"]);
        let what = format!("observation `{name}`");
        let Some(fields) = cx.r.mapping(value, &what, &allowed) else {
            continue;
        };
        let given: Vec<&str> = READINGS
            .iter()
            .copied()
            .filter(|r| fields.get(*r).is_some())
            .collect();
        let [reading] = given.as_slice() else {
            cx.r.problem(
                At::of(value.span()),
                format!("{what}: give exactly one of {}", READINGS.join(", ")),
            );
            continue;
        };
        let arg = &fields[*reading];
        let person = |cx: &mut Ctx<'_>| -> Option<String> {
            let id = cx.r.name(arg, &format!("{what}'s person"))?;
            if !ids.is_empty() && !ids.iter().any(|(i, _)| *i == id.text) {
                cx.unknown(id.at, "person", &id.text, ids.iter().map(|(i, _)| *i));
                return None;
            }
            Some(id.text)
        };
        let kinds = |cx: &mut Ctx<'_>| -> Option<Vec<HumanKind>> {
            match fields.get("kinds") {
                None => Some(HumanKind::ALL.to_vec()),
                Some(node) => {
                    let names = cx.r.names(node, &format!("{what}'s `kinds`"))?;
                    let kinds: Vec<HumanKind> = names.iter().filter_map(|n| cx.kind(n)).collect();
                    (kinds.len() == names.len()).then_some(kinds)
                }
            }
        };
        let extra_ok = match *reading {
            "kinds_in" | "count_in" => fields.get("yes").is_none() && fields.get("no").is_none(),
            "anyone_in" => true,
            _ => {
                fields.get("kinds").is_none()
                    && fields.get("yes").is_none()
                    && fields.get("no").is_none()
            }
        };
        if !extra_ok {
            cx.r.problem(
                At::of(value.span()),
                format!("{what}: `kinds` goes with kinds_in, count_in and anyone_in; `yes` and `no` with anyone_in"),
            );
            continue;
        }
        let room = |cx: &mut Ctx<'_>| -> Option<String> {
            let room = cx.r.name(arg, &format!("{what}'s room"))?;
            cx.room(&room)?;
            Some(room.text)
        };
        let reading = match *reading {
            "mobility_of" => person(cx).map(Reading::MobilityOf),
            "posture_of" => person(cx).map(Reading::PostureOf),
            "room_of" => person(cx).map(Reading::RoomOf),
            "kinds_in" => room(cx)
                .zip(kinds(cx))
                .map(|(room, kinds)| Reading::KindsIn { room, kinds }),
            "count_in" => room(cx)
                .zip(kinds(cx))
                .map(|(room, kinds)| Reading::CountIn { room, kinds }),
            "anyone_in" => {
                let label = |cx: &mut Ctx<'_>, key: &str, default: &str| match fields.get(key) {
                    None => Some(default.to_string()),
                    Some(n) => cx.r.string(n, &format!("{what}'s `{key}`")).map(|l| l.text),
                };
                let yes = label(cx, "yes", "yes");
                let no = label(cx, "no", "no");
                match (room(cx), kinds(cx), yes, no) {
                    (Some(room), Some(kinds), Some(yes), Some(no)) if yes != no => {
                        Some(Reading::AnyoneIn {
                            room,
                            kinds,
                            yes,
                            no,
                        })
                    }
                    (Some(_), Some(_), Some(_), Some(_)) => {
                        cx.r.problem(
                            At::of(value.span()),
                            format!("{what}: `yes` and `no` must differ"),
                        );
                        None
                    }
                    _ => None,
                }
            }
            "fact" => {
                cx.r.name(arg, &format!("{what}'s fact"))
                    .map(|k| Reading::Fact(k.text))
            }
            _ => {
                let object = cx.r.name(arg, &format!("{what}'s object"));
                object.and_then(|o| match cx.folder.map.objects.get(&o.text) {
                    Some(obj) if obj.per_robot => {
                        cx.r.problem(
                            o.at,
                            format!(
                                "object `{}` has one instance per robot; observe a shared object",
                                o.text
                            ),
                        );
                        None
                    }
                    Some(_) => Some(Reading::Object(o.text)),
                    None => {
                        let known: Vec<&str> =
                            cx.folder.map.objects.keys().map(String::as_str).collect();
                        cx.unknown(o.at, "object of map.yaml", &o.text, known);
                        None
                    }
                })
            }
        };
        if let Some(reading) = reading {
            out.push(Observation { name, reading });
        }
    }
    out
}

fn read_description(cx: &mut Ctx<'_>, node: &Node, observations: &[Observation]) -> Option<String> {
    let text = cx.r.string(node, "`description`")?;
    let mut rest = text.text.as_str();
    while let Some(open) = rest.find('{') {
        let Some(len) = rest[open..].find('}') else {
            cx.r.problem(text.at, "`description`: a `{` without its `}`");
            return None;
        };
        let name = &rest[open + 1..open + len];
        if !observations.iter().any(|o| o.name == name) {
            cx.unknown(
                text.at,
                "observation in `description`",
                name,
                observations.iter().map(|o| o.name.as_str()),
            );
        }
        rest = &rest[open + len + 1..];
    }
    Some(text.text)
}

fn read_words(
    cx: &mut Ctx<'_>,
    node: &Node,
    observations: &[Observation],
) -> Vec<Vec<(String, String)>> {
    let mut out = vec![Vec::new(); observations.len()];
    let Some(map) =
        cx.r.any_mapping(node, "`words` (observation: { value: text })")
    else {
        return out;
    };
    for (key, value) in map.iter() {
        let Some(i) = observations.iter().position(|o| o.name == key.as_str()) else {
            cx.unknown(
                At::of(key.span()),
                "observation",
                key.as_str(),
                observations.iter().map(|o| o.name.as_str()),
            );
            continue;
        };
        let Some(words) =
            cx.r.any_mapping(value, &format!("`words` of `{}`", key.as_str()))
        else {
            continue;
        };
        for (v, text) in words.iter() {
            if let Some(text) = cx.r.string(text, "a word") {
                out[i].push((v.as_str().to_string(), text.text));
            }
        }
    }
    out
}

/// A value → weight mapping, or one value; `null_ok`: `~` is a value (none).
pub(super) fn read_scalar_choice(
    cx: &mut Ctx<'_>,
    node: &Node,
    what: &str,
) -> Option<Choice<Option<String>>> {
    match node {
        Node::Scalar(s) => Some(Choice::fixed((!is_null(s)).then(|| s.as_str().to_string()))),
        Node::Mapping(map) => {
            let mut options = Vec::new();
            for (value, weight) in map.iter() {
                let w = cx.r.weight(
                    weight,
                    &format!("the weight of {what} `{}`", value.as_str()),
                )?;
                options.push((w, (!is_null(value)).then(|| value.as_str().to_string())));
            }
            if options.iter().all(|(w, _)| *w == 0) {
                cx.r.problem(
                    At::of(node.span()),
                    format!("{what}: give at least one a weight above 0"),
                );
                return None;
            }
            Some(Choice { options })
        }
        Node::Sequence(_) => {
            cx.r.problem(
                At::of(node.span()),
                format!("{what} must be one value or `{{ value: weight, … }}`"),
            );
            None
        }
    }
}

pub(super) fn read_knowledge(
    cx: &mut Ctx<'_>,
    node: &Node,
) -> Vec<(String, Choice<Option<String>>)> {
    let Some(map) = cx.r.any_mapping(node, "`knowledge` (fact: value)") else {
        return Vec::new();
    };
    let mut out = Vec::new();
    for (key, value) in map.iter() {
        let k = key.as_str();
        if k.is_empty() || k.chars().any(char::is_whitespace) {
            cx.r.problem(
                At::of(key.span()),
                format!(
                    "knowledge key `{k}` is not a key; write `<subject>.<fact>` without spaces"
                ),
            );
            continue;
        }
        if let Some(choice) = read_scalar_choice(cx, value, &format!("fact `{k}`")) {
            out.push((k.to_string(), choice));
        }
    }
    out
}

pub(super) fn read_objects(cx: &mut Ctx<'_>, node: &Node) -> Vec<(String, Choice<String>)> {
    let Some(map) = cx.r.any_mapping(node, "`objects` (object: state)") else {
        return Vec::new();
    };
    let mut out = Vec::new();
    for (key, value) in map.iter() {
        let name = key.as_str();
        if !cx.folder.map.objects.contains_key(name) {
            let known: Vec<&str> = cx.folder.map.objects.keys().map(String::as_str).collect();
            cx.unknown(At::of(key.span()), "object of map.yaml", name, known);
            continue;
        }
        let Some(choice) = read_scalar_choice(cx, value, &format!("the state of `{name}`")) else {
            continue;
        };
        let states = object_states(cx.folder, name);
        let mut ok = true;
        let mut options = Vec::new();
        for (w, state) in choice.options {
            match state {
                Some(s) if states.contains(&s) => options.push((w, s)),
                other => {
                    ok = false;
                    cx.r.problem(
                        At::of(value.span()),
                        format!(
                            "object `{name}` has no state `{}` (its states: {})",
                            other.as_deref().unwrap_or("~"),
                            states.join(", ")
                        ),
                    );
                }
            }
        }
        if ok {
            out.push((name.to_string(), Choice { options }));
        }
    }
    out
}

fn read_robots(cx: &mut Ctx<'_>, node: Option<&Node>) -> Vec<(String, RobotStart)> {
    let mut starts: Vec<(String, RobotStart)> = cx
        .folder
        .robots
        .iter()
        .map(|r| (r.id.clone(), RobotStart::Fixed))
        .collect();
    let Some(node) = node else {
        return starts;
    };
    let Some(map) = cx.r.any_mapping(node, "`robots` (robot: where it starts)") else {
        return starts;
    };
    let all_rooms: Vec<(Rect, f64)> = cx
        .folder
        .map
        .rooms
        .values()
        .map(|r| {
            (
                (r.min, r.max),
                (r.max[0] - r.min[0]) * (r.max[1] - r.min[1]),
            )
        })
        .collect();
    for (key, value) in map.iter() {
        let id = key.as_str();
        let Some(slot) = starts.iter().position(|(r, _)| r == id) else {
            let known: Vec<&str> = cx.folder.robots.iter().map(|r| r.id.as_str()).collect();
            cx.unknown(At::of(key.span()), "robot of robots.yaml", id, known);
            continue;
        };
        let what = format!("the start of robot `{id}`");
        let start = match value {
            Node::Scalar(s) if s.as_str() == "anywhere" => {
                Some(RobotStart::Rooms(all_rooms.clone()))
            }
            Node::Scalar(s) if s.as_str() == "fixed" => Some(RobotStart::Fixed),
            Node::Scalar(s) if s.as_str() == "absent" => Some(RobotStart::Absent),
            Node::Mapping(_) => {
                let Some(fields) = cx.r.mapping(value, &what, &["rooms"]) else {
                    continue;
                };
                let Some(rooms) = fields.get("rooms") else {
                    cx.r.problem(At::of(value.span()), format!("{what}: give `rooms`"));
                    continue;
                };
                read_robot_rooms(cx, rooms, &what).map(RobotStart::Rooms)
            }
            _ => {
                cx.r.problem(
                    At::of(value.span()),
                    format!("{what} must be `anywhere`, `fixed` (its robots.yaml pose), `absent` (not in the cases) or `{{ rooms: [...] }}`"),
                );
                None
            }
        };
        if let Some(start) = start {
            starts[slot].1 = start;
        }
    }
    starts
}

fn read_robot_rooms(cx: &mut Ctx<'_>, node: &Node, what: &str) -> Option<Vec<(Rect, f64)>> {
    let mut out = Vec::new();
    match node {
        Node::Mapping(map) => {
            for (room, weight) in map.iter() {
                let name = Located {
                    text: room.as_str().to_string(),
                    at: At::of(room.span()),
                };
                let rect = cx.room(&name);
                let w =
                    cx.r.number(weight, &format!("{what}: the weight of `{}`", name.text));
                match (rect, w) {
                    (Some(rect), Some(w)) if w >= 0.0 => out.push((rect, w)),
                    (_, Some(_)) => {
                        cx.r.problem(
                            At::of(weight.span()),
                            format!("{what}: a weight is 0 or more"),
                        );
                        return None;
                    }
                    _ => return None,
                }
            }
        }
        _ => {
            let names = cx.r.names(node, &format!("{what}'s rooms"))?;
            for name in &names {
                let (min, max) = cx.room(name)?;
                out.push(((min, max), (max[0] - min[0]) * (max[1] - min[1])));
            }
        }
    }
    if out.iter().all(|(_, w)| *w <= 0.0) {
        cx.r.problem(
            At::of(node.span()),
            format!("{what}: no room with a weight above 0"),
        );
        return None;
    }
    Some(out)
}

fn read_paper(cx: &mut Ctx<'_>, node: &Node) -> Option<PaperFigures> {
    const COUNTS: [&str; 6] = [
        "total",
        "completed",
        "failures_before",
        "failures_after",
        "adaptation_successes",
        "adaptation_failures",
    ];
    let mut allowed = vec!["label"];
    allowed.extend(COUNTS);
    let map = cx.r.mapping(node, "`paper`", &allowed)?;
    let label = match map.get("label") {
        Some(n) => cx.r.string(n, "`paper`'s `label`")?.text,
        None => "paper".to_string(),
    };
    let mut values = [0usize; 6];
    let mut ok = true;
    for (i, key) in COUNTS.iter().enumerate() {
        match map.get(*key) {
            Some(n) => match n.as_scalar().and_then(|s| s.as_usize()) {
                Some(v) => values[i] = v,
                None => {
                    ok = false;
                    cx.r.problem(
                        At::of(n.span()),
                        format!("`paper`'s `{key}` must be a whole number"),
                    );
                }
            },
            None => {
                ok = false;
                cx.r.problem(
                    At::of(node.span()),
                    format!("`paper` needs `{key}` (all of: {})", COUNTS.join(", ")),
                );
            }
        }
    }
    if !ok {
        return None;
    }
    let counts = Counts {
        total: values[0],
        completed: values[1],
        failures_before: values[2],
        failures_after: values[3],
        adaptation_successes: values[4],
        adaptation_failures: values[5],
    };
    if counts.completed + counts.failures_before + counts.failures_after != counts.total {
        cx.r.problem(
            At::of(node.span()),
            format!(
                "`paper`: completed + failures_before + failures_after is {}, not the total {}",
                counts.completed + counts.failures_before + counts.failures_after,
                counts.total
            ),
        );
        return None;
    }
    if counts.adaptation_successes + counts.adaptation_failures + counts.failures_before
        != counts.total
    {
        cx.r.problem(
            At::of(node.span()),
            format!(
                "`paper`: adaptation_successes + adaptation_failures + failures_before is {}, not the total {} (every case that got past the decision chose right or wrong)",
                counts.adaptation_successes + counts.adaptation_failures + counts.failures_before,
                counts.total
            ),
        );
        return None;
    }
    Some(PaperFigures { label, counts })
}
