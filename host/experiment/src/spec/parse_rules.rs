//! `experiment.yaml`'s `decisions`: each adaptable task's rules, their
//! `when` matches against the observations, and the expected alternatives,
//! checked against the mission's alternatives and the values each
//! observation can read.

use std::collections::BTreeSet;

use adaptask_sim_ipc::HumanPosture;
use marked_yaml::Node;

use super::parse::{Ctx, mobility, mobility_names, object_states};
use super::yaml::{At, Located};
use super::{ABSENT, Decision, Expect, Match, NONE, Observation, Reading, Rule};

pub(super) fn read_decisions(
    cx: &mut Ctx<'_>,
    node: &Node,
    observations: &[Observation],
) -> Vec<Decision> {
    let Some(items) = cx.r.sequence(node, "`decisions`") else {
        return Vec::new();
    };
    if items.is_empty() {
        cx.r.problem(
            At::of(node.span()),
            "`decisions` is empty: name at least one adaptable task",
        );
    }
    let tasks = adaptask_run::decide_early::adaptable_tasks(cx.folder);
    let mut seen = BTreeSet::new();
    let mut out = Vec::new();
    for item in items.iter() {
        let Some(map) = cx.r.mapping(item, "a decision", &["task", "rules"]) else {
            continue;
        };
        let Some(task) = map.get("task").and_then(|n| cx.r.name(n, "`task`")) else {
            cx.r.problem(
                At::of(item.span()),
                "a decision needs `task: <adaptable task>`",
            );
            continue;
        };
        if !tasks.iter().any(|(t, _)| *t == task.text) {
            cx.unknown(
                task.at,
                "adaptable task",
                &task.text,
                tasks.iter().map(|(t, _)| t.as_str()),
            );
            continue;
        }
        if !seen.insert(task.text.clone()) {
            cx.r.problem(
                task.at,
                format!(
                    "task `{}` has two decisions; give its rules once",
                    task.text
                ),
            );
        }
        let (alternatives, _) = adaptask_mission::synthesis::selection(cx.folder, &task.text);
        let rules = match map.get("rules") {
            Some(node) => read_rules(cx, node, &task.text, &alternatives, observations),
            None => {
                cx.r.problem(task.at, format!("decision `{}` has no `rules`", task.text));
                Vec::new()
            }
        };
        out.push(Decision {
            task: task.text,
            rules,
        });
    }
    out
}

fn read_rules(
    cx: &mut Ctx<'_>,
    node: &Node,
    task: &str,
    alternatives: &[String],
    observations: &[Observation],
) -> Vec<Rule> {
    let Some(items) = cx.r.sequence(node, "`rules`") else {
        return Vec::new();
    };
    if items.is_empty() {
        cx.r.problem(At::of(node.span()), format!("`rules` of `{task}` is empty"));
    }
    let mut out = Vec::new();
    for item in items.iter() {
        let Some(map) = cx.r.mapping(item, "a rule", &["when", "expect"]) else {
            continue;
        };
        let when = match map.get("when") {
            Some(node) => read_when(cx, node, observations),
            None => Vec::new(),
        };
        let Some(expect_node) = map.get("expect") else {
            cx.r.problem(
                At::of(item.span()),
                format!("a rule needs `expect`: an alternative of `{task}`, a list of them in order of preference, or `none`"),
            );
            continue;
        };
        let Some(names) = cx.r.names(expect_node, "`expect`") else {
            continue;
        };
        let expect = if names.len() == 1 && names[0].text == "none" {
            Expect::Nothing
        } else {
            let mut ok = true;
            for name in &names {
                if !alternatives.contains(&name.text) {
                    ok = false;
                    cx.r.problem(
                        name.at,
                        format!(
                            "`{}` is not an alternative of `{task}` (its alternatives: {}; or `none`)",
                            name.text,
                            alternatives.join(", ")
                        ),
                    );
                }
            }
            if !ok {
                continue;
            }
            Expect::Alternatives(names.into_iter().map(|n| n.text).collect())
        };
        out.push(Rule { when, expect });
    }
    out
}

fn read_when(cx: &mut Ctx<'_>, node: &Node, observations: &[Observation]) -> Vec<(usize, Match)> {
    let Some(map) = cx.r.any_mapping(node, "`when` (observation: value)") else {
        return Vec::new();
    };
    let mut out = Vec::new();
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
        if let Some(m) = read_match(cx, value, &observations[i]) {
            out.push((i, m));
        }
    }
    out
}

fn read_match(cx: &mut Ctx<'_>, node: &Node, observation: &Observation) -> Option<Match> {
    let what = format!("the value of `{}`", observation.name);
    let (m, values) = match node {
        Node::Mapping(_) => {
            let ops = ["is", "not", "lists", "lists_none_of"];
            let map = cx.r.mapping(node, &what, &ops)?;
            if map.len() != 1 {
                cx.r.problem(
                    At::of(node.span()),
                    format!("{what}: give one of {}", ops.join(", ")),
                );
                return None;
            }
            let (op, value) = map.iter().next()?;
            let values = cx.r.strings(value, &what)?;
            let texts: Vec<String> = values.iter().map(|v| v.text.clone()).collect();
            let m = match op.as_str() {
                "is" => Match::Is(texts),
                "not" => Match::Not(texts),
                "lists" => Match::Lists(texts),
                _ => Match::ListsNone(texts),
            };
            if matches!(m, Match::Lists(_) | Match::ListsNone(_))
                && !matches!(observation.reading, Reading::Fact(_))
            {
                cx.r.problem(
                    At::of(op.span()),
                    format!(
                        "`{}` reads a fact's comma-separated list; `{}` is not a `fact`",
                        op.as_str(),
                        observation.name
                    ),
                );
                return None;
            }
            (m, values)
        }
        _ => {
            let values = cx.r.strings(node, &what)?;
            (
                Match::Is(values.iter().map(|v| v.text.clone()).collect()),
                values,
            )
        }
    };
    if matches!(m, Match::Is(_) | Match::Not(_)) {
        for value in &values {
            check_value(cx, value, observation);
        }
    }
    Some(m)
}

/// A value a rule compares an observation with is one it can read.
fn check_value(cx: &mut Ctx<'_>, value: &Located, observation: &Observation) {
    let name = &observation.name;
    let v = value.text.as_str();
    let bad = |cx: &mut Ctx<'_>, known: Vec<String>| {
        cx.r.problem(
            value.at,
            format!(
                "`{name}` never reads `{v}`; it reads one of: {}",
                known.join(", ")
            ),
        );
    };
    match &observation.reading {
        Reading::MobilityOf(_) => {
            if v != ABSENT && mobility(v).is_none() {
                let mut known: Vec<String> = mobility_names().map(String::from).collect();
                known.push(ABSENT.into());
                bad(cx, known);
            }
        }
        Reading::PostureOf(_) => {
            if v != ABSENT && HumanPosture::parse(v).is_none() {
                let mut known: Vec<String> = HumanPosture::ALL
                    .iter()
                    .map(|p| p.as_str().to_string())
                    .collect();
                known.push(ABSENT.into());
                bad(cx, known);
            }
        }
        Reading::RoomOf(_) => {
            if v != ABSENT && v != NONE && !cx.folder.map.rooms.contains_key(v) {
                let mut known: Vec<String> = cx.folder.map.rooms.keys().cloned().collect();
                known.push(NONE.into());
                known.push(ABSENT.into());
                bad(cx, known);
            }
        }
        Reading::KindsIn { kinds, .. } => {
            if v == NONE {
                return;
            }
            let parts: Vec<&str> = v.split('+').collect();
            let mut sorted = parts.clone();
            sorted.sort_unstable();
            sorted.dedup();
            let known = parts.iter().all(|p| kinds.iter().any(|k| k.as_str() == *p));
            if !known {
                let mut names: Vec<String> = kinds.iter().map(|k| k.as_str().to_string()).collect();
                names.push(NONE.into());
                cx.r.problem(
                    value.at,
                    format!(
                        "`{name}` reads the kinds among {} in the room joined by `+`, or `none`; `{v}` is not one",
                        names.join(", ")
                    ),
                );
            } else if sorted != parts {
                cx.r.problem(
                    value.at,
                    format!(
                        "`{name}` lists kinds sorted by name and once each: write `{}`",
                        sorted.join("+")
                    ),
                );
            }
        }
        Reading::CountIn { .. } => {
            if v.parse::<u32>().is_err() {
                cx.r.problem(
                    value.at,
                    format!("`{name}` reads a number of people, not `{v}`"),
                );
            }
        }
        Reading::AnyoneIn { yes, no, .. } => {
            if v != yes && v != no {
                bad(cx, vec![yes.clone(), no.clone()]);
            }
        }
        Reading::Object(object) => {
            let states = object_states(cx.folder, object);
            if !states.iter().any(|s| s == v) {
                bad(cx, states);
            }
        }
        Reading::Fact(_) => {}
    }
}
