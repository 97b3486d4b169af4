//! Writing the imported mission as the YAML files of a mission folder.

use std::fmt::Write as _;

use super::ImportedFile;
use super::tree::{Mission, Task};

/// Name of the place every imported robot starts at.
const START_PLACE: &str = "home";
/// Radius (metres) of the circle the imported places are laid out on.
const LAYOUT_RADIUS_M: f64 = 10.0;

/// The four files of the folder, in a fixed order.
pub(super) fn folder(mission: &Mission, source: &str) -> Vec<ImportedFile> {
    vec![
        ImportedFile {
            path: "mission.yaml".into(),
            contents: mission_yaml(mission, source),
        },
        ImportedFile {
            path: "robots.yaml".into(),
            contents: robots_yaml(mission, source),
        },
        ImportedFile {
            path: "skills.yaml".into(),
            contents: skills_yaml(mission, source),
        },
        ImportedFile {
            path: "map.yaml".into(),
            contents: map_yaml(mission, source),
        },
    ]
}

fn header(out: &mut String, source: &str, what: &str) {
    let _ = writeln!(out, "# Imported by `adaptask import` from {source}.");
    let _ = writeln!(out, "# {what}");
}

fn mission_yaml(mission: &Mission, source: &str) -> String {
    let mut out = String::new();
    header(
        &mut out,
        source,
        "The flat iHTN JSON encodes no order: methods are sequential, in listed\n\
         # order, as MissionControl runs them; joint actions (several agents) are\n\
         # unordered methods with one task per agent. The JSON has no adaptable\n\
         # tasks: mark one with `adaptable: true` and add alternatives/ to adapt it.",
    );
    if !mission.agents_without_actions.is_empty() {
        let names: Vec<&str> = mission
            .agents_without_actions
            .iter()
            .map(String::as_str)
            .collect();
        let _ = writeln!(
            out,
            "# Agents named only on tasks or methods (no action, so no role): {}.",
            names.join(", ")
        );
    }
    let _ = writeln!(out, "name: {}", scalar(&mission.name));
    let _ = writeln!(
        out,
        "description: {}",
        quoted(&format!("Imported from {source}"))
    );
    out.push_str("\nroles:\n");
    for (name, role) in &mission.roles {
        let kind = if role.managed {
            "a managed role (robot)"
        } else {
            "a not-managed role (human or equipment)"
        };
        let _ = writeln!(out, "  {}:", scalar(name));
        let _ = writeln!(out, "    managed: {}", role.managed);
        let _ = writeln!(
            out,
            "    description: {}",
            quoted(&format!(
                "agent {} of the iHTN, imported as {kind}",
                role.agent
            ))
        );
    }
    out.push_str("\nroot:\n");
    task_yaml(&mut out, &mission.root, "  ", "  ");
    out
}

/// Writes `task` with `first` before its first line and `indent` before the others.
fn task_yaml(out: &mut String, task: &Task, first: &str, indent: &str) {
    match task {
        Task::Abstract {
            name,
            method,
            unordered,
            subtasks,
        } => {
            let _ = writeln!(out, "{first}task: {}", scalar(name));
            let _ = writeln!(out, "{indent}method: {}", scalar(method));
            let order = if *unordered {
                "unordered"
            } else {
                "sequential"
            };
            let _ = writeln!(out, "{indent}order: {order}");
            let _ = writeln!(out, "{indent}subtasks:");
            let child_first = format!("{indent}  - ");
            let child_indent = format!("{indent}    ");
            for sub in subtasks {
                task_yaml(out, sub, &child_first, &child_indent);
            }
        }
        Task::Leaf {
            name,
            role,
            skill,
            params,
            done_when,
        } => {
            let _ = writeln!(out, "{first}task: {}", scalar(name));
            let _ = writeln!(out, "{indent}role: {}", scalar(role));
            if let Some(skill) = skill {
                let _ = writeln!(out, "{indent}skill: {}", scalar(skill));
            }
            if !params.is_empty() {
                let pairs: Vec<String> = params
                    .iter()
                    .map(|(k, v)| format!("{}: {}", scalar(k), scalar(v)))
                    .collect();
                let _ = writeln!(out, "{indent}params: {{ {} }}", pairs.join(", "));
            }
            if let Some(event) = done_when {
                let _ = writeln!(
                    out,
                    "{indent}done_when: {event}   # derived from the task's name: rename it to the world event that says this human task is done"
                );
            }
        }
    }
}

fn robots_yaml(mission: &Mission, source: &str) -> String {
    let mut out = String::new();
    header(
        &mut out,
        source,
        "One robot per managed role, with exactly the skills of that role. The JSON\n\
         # has no inventory: model, speed, battery, pose and state are defaults.",
    );
    out.push_str("robots:\n");
    for (name, role) in mission.roles.iter().filter(|(_, r)| r.managed) {
        let skills: Vec<String> = role.skills.iter().map(|s| scalar(s)).collect();
        let _ = writeln!(out, "  - id: {}", scalar(name));
        let _ = writeln!(out, "    model: imported          # default");
        let _ = writeln!(out, "    max_speed: 0.5           # default, m/s");
        let _ = writeln!(out, "    skills: [{}]", skills.join(", "));
        let _ = writeln!(out, "    battery: 100             # default, percent");
        let _ = writeln!(out, "    pose: {{ place: {START_PLACE} }}   # default");
        let _ = writeln!(out, "    state: ready");
    }
    out
}

fn skills_yaml(mission: &Mission, source: &str) -> String {
    let mut out = String::new();
    header(
        &mut out,
        source,
        "One skill per action name. Plugins are named after the skill; costs and\n\
         # energy are defaults (motion to a place: navigation cost).",
    );
    out.push_str("skills:\n");
    for (name, skill) in &mission.skills {
        let plugin = format!("skill-{}", name.replace('_', "-"));
        let _ = writeln!(out, "  {}:    # action `{}`", scalar(name), skill.action);
        let _ = writeln!(out, "    plugin: {plugin}");
        if skill.navigation {
            out.push_str("    cost: navigation\n");
            out.push_str("    energy_per_s: 0.02        # default, percent per second\n");
        } else {
            out.push_str("    cost: { constant_s: 10 }  # default\n");
            out.push_str("    energy_per_s: 0.01        # default, percent per second\n");
        }
    }
    out
}

fn map_yaml(mission: &Mission, source: &str) -> String {
    let mut out = String::new();
    header(
        &mut out,
        source,
        "Places are the iHTN's locations plus the robots' start place. The JSON has\n\
         # no coordinates or routes: the places sit on a circle around the start\n\
         # place (defaults), each with one route to it.",
    );
    out.push_str("places:\n");
    let _ = writeln!(
        out,
        "  {START_PLACE}: {{ x: 0.0, y: 0.0 }}   # default start place"
    );
    let others: Vec<(&String, &String)> = mission
        .places
        .iter()
        .filter(|(name, _)| name.as_str() != START_PLACE)
        .collect();
    let count = others.len().max(1) as f64;
    for (index, (name, original)) in others.iter().enumerate() {
        let angle = std::f64::consts::TAU * index as f64 / count;
        let x = (LAYOUT_RADIUS_M * angle.cos() * 100.0).round() / 100.0;
        let y = (LAYOUT_RADIUS_M * angle.sin() * 100.0).round() / 100.0;
        let _ = writeln!(
            out,
            "  {}: {{ x: {x:?}, y: {y:?} }}   # default; location `{original}`",
            scalar(name)
        );
    }
    if others.is_empty() {
        out.push_str("\nroutes: []\n");
    } else {
        out.push_str("\nroutes:\n");
        for (name, _) in &others {
            let _ = writeln!(out, "  - [{START_PLACE}, {}]", scalar(name));
        }
    }
    if !mission.events.is_empty() {
        out.push_str(
            "\n# The JSON names no events: each human task is done on an event derived\n\
             # from its name, `<task>-done`; rename them to the events your world reports.\n\
             events:\n",
        );
        for event in &mission.events {
            let _ = writeln!(out, "  - {event}");
        }
    }
    out
}

/// A sanitized identifier, quoted when YAML would read it as something else.
fn scalar(value: &str) -> String {
    const RESERVED: [&str; 11] = [
        "true", "false", "null", "yes", "no", "on", "off", "y", "n", "~", "",
    ];
    let plain = value
        .chars()
        .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-')
        && value.starts_with(|c: char| c.is_ascii_alphabetic());
    if plain && !RESERVED.contains(&value) {
        value.to_owned()
    } else {
        quoted(value)
    }
}

/// A double-quoted YAML string.
fn quoted(value: &str) -> String {
    let mut out = String::with_capacity(value.len() + 2);
    out.push('"');
    for c in value.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reserved_words_and_odd_text_are_quoted() {
        assert_eq!(scalar("kitchen"), "kitchen");
        assert_eq!(scalar("yes"), "\"yes\"");
        assert_eq!(scalar("n_2"), "n_2");
        assert_eq!(scalar("a b"), "\"a b\"");
        assert_eq!(quoted("say \"hi\""), "\"say \\\"hi\\\"\"");
    }
}
