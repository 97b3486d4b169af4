//! The people of `experiment.yaml` (`people`, the factors' levels), where
//! they are put (`at`, `areas`) and when they come and go.

use adaptask_sim_ipc::{HumanPosture, HumanStatus};
use marked_yaml::Node;

use super::parse::{Ctx, SeenId, mobility, mobility_names, read_knowledge, read_objects};
use super::yaml::{At, Located};
use super::{Choice, Factor, Level, Move, PersonSpec, Rect, Spot};

/// The named areas of the file.
#[derive(Debug, Default)]
pub(super) struct Areas(Vec<(String, Rect)>);

const PERSON: &[&str] = &[
    "id",
    "kind",
    "mobility",
    "at",
    "moves_at_s",
    "comes",
    "goes",
    "walks_to",
];
const SPOT: &[&str] = &[
    "weight",
    "area",
    "position",
    "place",
    "posture",
    "free",
    "clear_of_places",
    "reachable_from",
];

pub(super) fn read_areas(cx: &mut Ctx<'_>, node: &Node) -> Areas {
    let mut out = Areas::default();
    let Some(map) = cx.r.any_mapping(node, "`areas` (name: area)") else {
        return out;
    };
    for (key, value) in map.iter() {
        let name = key.as_str();
        let what = format!("area `{name}`");
        let Some(fields) = cx.r.mapping(value, &what, &["min", "max", "room", "inset"]) else {
            continue;
        };
        let rect = match (fields.get("room"), fields.get("min"), fields.get("max")) {
            (Some(room), None, None) => {
                let inset = match fields.get("inset") {
                    Some(n) => match cx.r.number(n, &format!("{what}'s `inset`")) {
                        Some(v) if v >= 0.0 => v,
                        Some(_) => {
                            cx.r.problem(
                                At::of(n.span()),
                                format!("{what}: `inset` is 0 or more metres"),
                            );
                            continue;
                        }
                        None => continue,
                    },
                    None => 0.0,
                };
                let Some(room) = cx.r.name(room, &format!("{what}'s room")) else {
                    continue;
                };
                let Some((min, max)) = cx.room(&room) else {
                    continue;
                };
                let rect = (
                    [min[0] + inset, min[1] + inset],
                    [max[0] - inset, max[1] - inset],
                );
                if rect.0[0] > rect.1[0] || rect.0[1] > rect.1[1] {
                    cx.r.problem(
                        At::of(value.span()),
                        format!(
                            "{what}: an inset of {inset} m leaves nothing of room `{}`",
                            room.text
                        ),
                    );
                    continue;
                }
                rect
            }
            (None, Some(min), Some(max)) if fields.get("inset").is_none() => {
                let (Some(min), Some(max)) = (
                    cx.r.pair(min, &format!("{what}'s `min`")),
                    cx.r.pair(max, &format!("{what}'s `max`")),
                ) else {
                    continue;
                };
                if min.0 > max.0 || min.1 > max.1 {
                    cx.r.problem(
                        At::of(value.span()),
                        format!("{what}: `min` must be below and left of `max`"),
                    );
                    continue;
                }
                ([min.0, min.1], [max.0, max.1])
            }
            _ => {
                cx.r.problem(
                    At::of(value.span()),
                    format!("{what}: give `{{ min: [x, y], max: [x, y] }}` or `{{ room: <room>, inset: <m> }}`"),
                );
                continue;
            }
        };
        let centre = [(rect.0[0] + rect.1[0]) / 2.0, (rect.0[1] + rect.1[1]) / 2.0];
        if !cx
            .folder
            .map
            .rooms
            .values()
            .any(|r| r.contains(centre[0], centre[1]))
        {
            cx.r.problem(
                At::of(value.span()),
                format!("{what} lies outside every room of map.yaml: nobody could be put there"),
            );
            continue;
        }
        out.0.push((name.to_string(), rect));
    }
    out
}

pub(super) fn read_people(cx: &mut Ctx<'_>, node: &Node, areas: &Areas) -> Vec<PersonSpec> {
    read_person_list(cx, node, areas, None, 0)
}

fn read_person_list(
    cx: &mut Ctx<'_>,
    node: &Node,
    areas: &Areas,
    owner: Option<&str>,
    level: usize,
) -> Vec<PersonSpec> {
    let Some(items) = cx.r.sequence(node, "`people`") else {
        return Vec::new();
    };
    let mut out = Vec::new();
    for item in items.iter() {
        if let Some(person) = read_person(cx, item, areas, owner, level) {
            out.push(person);
        }
    }
    out
}

fn read_person(
    cx: &mut Ctx<'_>,
    node: &Node,
    areas: &Areas,
    owner: Option<&str>,
    level: usize,
) -> Option<PersonSpec> {
    let map = cx.r.mapping(node, "a person", PERSON)?;
    let id = match map.get("id") {
        Some(n) => cx.r.name(n, "a person's `id`"),
        None => {
            cx.r.problem(
                At::of(node.span()),
                "a person needs an `id` (the scenario's)",
            );
            None
        }
    };
    let kind = match map.get("kind") {
        Some(n) => cx.r.name(n, "`kind`").and_then(|k| cx.kind(&k)),
        None => {
            cx.r.problem(At::of(node.span()), "a person needs a `kind`");
            None
        }
    };
    let id = id?;
    cx.ids.push(SeenId {
        id: id.text.clone(),
        at: id.at,
        owner: owner.map(str::to_string),
        level,
    });
    let what = format!("person `{}`", id.text);
    let mobility = match map.get("mobility") {
        None => Some(Choice::fixed(HumanStatus::NotApplicable)),
        Some(n) => read_named_choice(
            cx,
            n,
            &format!("{what}'s mobility"),
            &|t| match t {
                "~" | "null" => Some(HumanStatus::NotApplicable),
                t => mobility(t),
            },
            &|| mobility_names().chain(["~ (not on record)"]).collect(),
        ),
    };
    if let (Some(kind), Some(m)) = (kind, &mobility) {
        let field = adaptask_sim::mobility_field(kind);
        if field.required
            && m.options
                .iter()
                .any(|(w, s)| *w > 0 && *s == HumanStatus::NotApplicable)
        {
            cx.r.problem(
                id.at,
                format!(
                    "{what}: {} {} needs a `mobility` ({})",
                    if kind.as_str().starts_with(['a', 'e', 'i', 'o', 'u']) {
                        "an"
                    } else {
                        "a"
                    },
                    kind.as_str(),
                    mobility_names().collect::<Vec<_>>().join(", ")
                ),
            );
        }
    }
    let spot = match map.get("at") {
        Some(n) => read_spots(cx, n, areas, &what),
        None => {
            cx.r.problem(
                id.at,
                format!("{what} needs `at`: where they are (an area, a position or a place)"),
            );
            None
        }
    };
    let moves_at_s = match map.get("moves_at_s") {
        Some(n) => match cx.r.range(n, &format!("{what}'s `moves_at_s`")) {
            Some((a, b)) if a >= 0.0 => Some(Some((a, b))),
            Some(_) => {
                cx.r.problem(
                    At::of(n.span()),
                    format!("{what}: `moves_at_s` starts at 0 s or later"),
                );
                None
            }
            None => None,
        },
        None => Some(None),
    };
    let moves: Vec<&str> = ["comes", "goes", "walks_to"]
        .into_iter()
        .filter(|k| map.get(*k).is_some())
        .collect();
    let the_move = match moves.as_slice() {
        [] => Some(None),
        [key] => {
            let target = read_point(cx, &map[*key], &format!("{what}'s `{key}`"));
            target.map(|p| {
                Some(match *key {
                    "comes" => Move::Comes(p),
                    "goes" => Move::Goes(p),
                    _ => Move::WalksTo(p),
                })
            })
        }
        _ => {
            cx.r.problem(
                id.at,
                format!(
                    "{what}: give one of `comes`, `goes` and `walks_to`, not {}",
                    moves.join(" and ")
                ),
            );
            return None;
        }
    };
    if matches!(the_move, Some(Some(_))) && matches!(moves_at_s, Some(None)) {
        cx.r.problem(
            id.at,
            format!("{what} moves: give `moves_at_s: [earliest, latest]`, the window their move starts in"),
        );
        return None;
    }
    Some(PersonSpec {
        id: id.text,
        kind: kind?,
        mobility: mobility?,
        spot: spot?,
        moves_at_s: moves_at_s?,
        moves: the_move?,
    })
}

/// A place of the map (its name) or a point `{ x, y }`.
fn read_point(cx: &mut Ctx<'_>, node: &Node, what: &str) -> Option<[f64; 2]> {
    match node {
        Node::Mapping(_) => {
            let fields = cx.r.mapping(node, what, &["x", "y"])?;
            let x = fields.get("x").and_then(|v| cx.r.number(v, "`x`"));
            let y = fields.get("y").and_then(|v| cx.r.number(v, "`y`"));
            match (x, y) {
                (Some(x), Some(y)) => {
                    if !cx.folder.map.rooms.is_empty()
                        && !cx.folder.map.rooms.values().any(|r| r.contains(x, y))
                    {
                        cx.r.problem(
                            At::of(node.span()),
                            format!("{what}: ({x}, {y}) lies outside every room of map.yaml"),
                        );
                        return None;
                    }
                    Some([x, y])
                }
                _ => {
                    cx.r.problem(At::of(node.span()), format!("{what} needs `x` and `y`"));
                    None
                }
            }
        }
        _ => {
            let name = cx.r.name(node, what)?;
            cx.place(&name)
        }
    }
}

/// One name (fixed) or `{ name: weight, … }`, each name parsed by `parse`.
fn read_named_choice<T: Clone>(
    cx: &mut Ctx<'_>,
    node: &Node,
    what: &str,
    parse: &dyn Fn(&str) -> Option<T>,
    known: &dyn Fn() -> Vec<&'static str>,
) -> Option<Choice<T>> {
    let one = |cx: &mut Ctx<'_>, name: &Located| -> Option<T> {
        let value = parse(&name.text);
        if value.is_none() {
            cx.unknown(name.at, what, &name.text, known());
        }
        value
    };
    match node {
        Node::Mapping(map) => {
            let mut options = Vec::new();
            let mut ok = true;
            for (key, weight) in map.iter() {
                let name = Located {
                    text: key.as_str().to_string(),
                    at: At::of(key.span()),
                };
                let value = one(cx, &name);
                let w =
                    cx.r.weight(weight, &format!("the weight of {what} `{}`", name.text));
                match (value, w) {
                    (Some(v), Some(w)) => options.push((w, v)),
                    _ => ok = false,
                }
            }
            if ok && options.iter().all(|(w, _)| *w == 0) {
                cx.r.problem(
                    At::of(node.span()),
                    format!("{what}: give one a weight above 0"),
                );
                return None;
            }
            ok.then_some(Choice { options })
        }
        _ => {
            let name = cx.r.name(node, what)?;
            one(cx, &name).map(Choice::fixed)
        }
    }
}

/// `at:` one spot, or a list of spots each with a `weight`.
fn read_spots(cx: &mut Ctx<'_>, node: &Node, areas: &Areas, who: &str) -> Option<Choice<Spot>> {
    match node {
        Node::Sequence(items) => {
            if items.is_empty() {
                cx.r.problem(
                    At::of(node.span()),
                    format!("{who}'s `at` is an empty list"),
                );
                return None;
            }
            let mut options = Vec::new();
            let mut ok = true;
            for item in items.iter() {
                let weight = item.as_mapping().and_then(|m| m.get("weight"));
                let Some(weight) = weight else {
                    cx.r.problem(
                        At::of(item.span()),
                        format!("{who}: each spot of a list of spots needs a `weight`"),
                    );
                    ok = false;
                    continue;
                };
                let w = cx.r.weight(weight, "a spot's `weight`");
                match (w, read_spot(cx, item, areas, who)) {
                    (Some(w), Some(spot)) => options.push((w, spot)),
                    _ => ok = false,
                }
            }
            if ok && options.iter().all(|(w, _)| *w == 0) {
                cx.r.problem(
                    At::of(node.span()),
                    format!("{who}: give one spot a weight above 0"),
                );
                return None;
            }
            ok.then_some(Choice { options })
        }
        _ => {
            if let Some(w) = node.as_mapping().and_then(|m| m.get("weight")) {
                cx.r.problem(
                    At::of(w.span()),
                    format!("{who}: a single spot has no `weight` (a list of spots has)"),
                );
                return None;
            }
            read_spot(cx, node, areas, who).map(Choice::fixed)
        }
    }
}

fn read_spot(cx: &mut Ctx<'_>, node: &Node, areas: &Areas, who: &str) -> Option<Spot> {
    let what = format!("{who}'s spot");
    let map = cx.r.mapping(node, &what, SPOT)?;
    let flag = |cx: &mut Ctx<'_>, key: &str| -> Option<bool> {
        match map.get(key) {
            None => Some(true),
            Some(n) => cx.r.boolean(n, &format!("{what}'s `{key}`")),
        }
    };
    let free = flag(cx, "free");
    let clear_of_places = flag(cx, "clear_of_places");
    let posture = match map.get("posture") {
        None => Some(Choice::fixed(HumanPosture::Standing)),
        Some(n) => read_named_choice(
            cx,
            n,
            &format!("{who}'s posture"),
            &HumanPosture::parse,
            &|| HumanPosture::ALL.iter().map(|p| p.as_str()).collect(),
        ),
    };
    let reachable_from = match map.get("reachable_from") {
        None => Some(None),
        Some(n) => {
            cx.r.name(n, &format!("{what}'s `reachable_from`"))
                .and_then(|p| cx.place(&p))
                .map(Some)
        }
    };
    if free == Some(false) {
        // `free: false` makes none of the other checks: asking for one is a mistake.
        for key in ["clear_of_places", "reachable_from"] {
            if let Some(n) = map.get(key) {
                cx.r.problem(
                    At::of(n.span()),
                    format!(
                        "{what}: `{key}` is not checked with `free: false`; drop one of the two"
                    ),
                );
            }
        }
    }
    let given: Vec<&str> = ["area", "position", "place"]
        .into_iter()
        .filter(|k| map.get(*k).is_some())
        .collect();
    let area = match given.as_slice() {
        ["area"] => read_area_choice(cx, &map["area"], areas, &what),
        ["position"] => {
            let n = &map["position"];
            let fields =
                cx.r.mapping(n, &format!("{what}'s `position`"), &["x", "y"])?;
            let x = fields.get("x").and_then(|v| cx.r.number(v, "`x`"));
            let y = fields.get("y").and_then(|v| cx.r.number(v, "`y`"));
            match (x, y) {
                (Some(x), Some(y)) => Some(Choice::fixed(([x, y], [x, y]))),
                _ => {
                    cx.r.problem(
                        At::of(n.span()),
                        format!("{what}: `position` needs `x` and `y`"),
                    );
                    None
                }
            }
        }
        ["place"] => {
            let name = cx.r.name(&map["place"], &format!("{what}'s `place`"))?;
            cx.place(&name).map(|p| Choice::fixed((p, p)))
        }
        _ => {
            cx.r.problem(
                At::of(node.span()),
                format!("{what}: give exactly one of `area` (a name of `areas`, or `{{ name: weight }}`), `position: {{ x, y }}` and `place`"),
            );
            None
        }
    };
    Some(Spot {
        posture: posture?,
        area: area?,
        free: free?,
        clear_of_places: clear_of_places?,
        reachable_from: reachable_from?,
    })
}

fn read_area_choice(
    cx: &mut Ctx<'_>,
    node: &Node,
    areas: &Areas,
    what: &str,
) -> Option<Choice<Rect>> {
    let lookup = |cx: &mut Ctx<'_>, name: &Located| -> Option<Rect> {
        let found = areas
            .0
            .iter()
            .find(|(n, _)| *n == name.text)
            .map(|(_, r)| *r);
        if found.is_none() {
            cx.unknown(
                name.at,
                "area",
                &name.text,
                areas.0.iter().map(|(n, _)| n.as_str()),
            );
        }
        found
    };
    match node {
        Node::Mapping(map) => {
            let mut options = Vec::new();
            let mut ok = true;
            for (key, weight) in map.iter() {
                let name = Located {
                    text: key.as_str().to_string(),
                    at: At::of(key.span()),
                };
                let rect = lookup(cx, &name);
                let w = cx.r.weight(
                    weight,
                    &format!("{what}: the weight of area `{}`", name.text),
                );
                match (rect, w) {
                    (Some(r), Some(w)) => options.push((w, r)),
                    _ => ok = false,
                }
            }
            if ok && options.iter().all(|(w, _)| *w == 0) {
                cx.r.problem(
                    At::of(node.span()),
                    format!("{what}: give one area a weight above 0"),
                );
                return None;
            }
            ok.then_some(Choice { options })
        }
        _ => {
            let name = cx.r.name(node, &format!("{what}'s `area`"))?;
            lookup(cx, &name).map(Choice::fixed)
        }
    }
}

pub(super) fn read_factors(cx: &mut Ctx<'_>, node: &Node, areas: &Areas) -> Vec<Factor> {
    let Some(items) = cx.r.sequence(node, "`factors`") else {
        return Vec::new();
    };
    let mut out = Vec::new();
    for (i, item) in items.iter().enumerate() {
        let Some(map) = cx.r.mapping(item, "a factor", &["name", "levels"]) else {
            continue;
        };
        let name = match map.get("name") {
            Some(n) => match cx.r.name(n, "a factor's `name`") {
                Some(name) => name.text,
                None => continue,
            },
            None => format!("{}", i + 1),
        };
        if out.iter().any(|f: &Factor| f.name == name) {
            cx.r.problem(
                At::of(item.span()),
                format!("two factors are named `{name}`"),
            );
        }
        let Some(levels) = map.get("levels") else {
            cx.r.problem(
                At::of(item.span()),
                format!("factor `{name}` needs `levels`: a list of {{ weight, people, knowledge, objects }}"),
            );
            continue;
        };
        let Some(level_items) =
            cx.r.sequence(levels, &format!("factor `{name}`'s `levels`"))
        else {
            continue;
        };
        let mut options = Vec::new();
        let mut ok = true;
        for (l, level) in level_items.iter().enumerate() {
            let what = format!("a level of factor `{name}`");
            let Some(fields) =
                cx.r.mapping(level, &what, &["weight", "people", "knowledge", "objects"])
            else {
                ok = false;
                continue;
            };
            let weight = match fields.get("weight") {
                Some(n) => cx.r.weight(n, &format!("{what}: `weight`")),
                None => {
                    cx.r.problem(At::of(level.span()), format!("{what} needs a `weight`"));
                    None
                }
            };
            let people = fields
                .get("people")
                .map(|n| read_person_list(cx, n, areas, Some(&name), l))
                .unwrap_or_default();
            let knowledge = fields
                .get("knowledge")
                .map(|n| read_knowledge(cx, n))
                .unwrap_or_default();
            let objects = fields
                .get("objects")
                .map(|n| read_objects(cx, n))
                .unwrap_or_default();
            match weight {
                Some(w) => options.push((
                    w,
                    Level {
                        people,
                        knowledge,
                        objects,
                    },
                )),
                None => ok = false,
            }
        }
        if ok && options.iter().all(|(w, _)| *w == 0) {
            cx.r.problem(
                At::of(levels.span()),
                format!("factor `{name}`: give one level a weight above 0"),
            );
            continue;
        }
        if ok {
            out.push(Factor {
                name,
                levels: Choice { options },
            });
        }
    }
    out
}
