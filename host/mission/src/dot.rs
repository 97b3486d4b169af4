//! Graphviz DOT drawings of a mission, in the style of the paper's figures.
//!
//! - [`ihtn`] draws the task network: tasks are ellipses labelled with their
//!   name and role (adaptable tasks dashed, tasks of not-managed roles grey),
//!   sequential methods diamonds and unordered methods parallelograms (both
//!   labelled with the method name; a sequential method's edges are numbered),
//!   and each alternative a dashed cluster attached to its adaptable task by a
//!   dashed edge labelled with the trigger plugin.
//! - [`plans`] draws local plans: one cluster per robot holding the chain of
//!   its main plan, one sub-cluster per local adaptation plan, and dotted
//!   send → wait edges between robots.
//!
//! The output is plain text; [`lint`] checks its structure (balanced braces,
//! declared edge endpoints, escaped quotes) without Graphviz.
//!
//! # Layout
//!
//! - `dot.rs` — the iHTN drawing and the shared quoting helpers.
//! - [`plans`] — the local-plan drawing.
//! - [`lint`] — structural checks of DOT text.

pub mod lint;
pub mod plans;

use std::fmt::Write as _;

use crate::model::{Alternative, MissionFolder, Order, Role, Task, TaskKind};

/// Draws the iHTN of the mission and of every alternative.
pub fn ihtn(folder: &MissionFolder) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "digraph {} {{", quote(&folder.mission.name));
    out.push_str("  compound=true;\n  rankdir=TB;\n");
    out.push_str("  node [fontname=\"Helvetica\", fontsize=11];\n");
    out.push_str("  edge [fontname=\"Helvetica\", fontsize=9];\n");
    let _ = writeln!(
        out,
        "  label={}; labelloc=t;",
        quote(&format!("mission {}", folder.mission.name))
    );
    let roles = &folder.mission.roles;
    tree(
        &mut out,
        "main",
        &folder.mission.root,
        &|r| role_managed(roles, None, r),
        "  ",
    );
    for alt in &folder.alternatives {
        alternative(&mut out, folder, alt);
    }
    out.push_str("}\n");
    out
}

fn alternative(out: &mut String, folder: &MissionFolder, alt: &Alternative) {
    let prefix = format!("alt.{}", alt.name);
    let cluster = format!("cluster_alt_{}", alt.name);
    let _ = writeln!(out, "  subgraph {} {{", quote(&cluster));
    let mut label = format!("alternative {} (priority {}", alt.name, alt.priority);
    if alt.default {
        label.push_str(", default");
    }
    label.push(')');
    let _ = writeln!(out, "    label={}; style=dashed;", quote(&label));
    let roles = &folder.mission.roles;
    tree(
        out,
        &prefix,
        &alt.root,
        &|r| role_managed(roles, Some(&alt.roles), r),
        "    ",
    );
    out.push_str("  }\n");
    let adaptable = task_id("main", &alt.refines);
    let _ = writeln!(
        out,
        "  {} -> {} [style=dashed, lhead={}, label={}];",
        quote(&adaptable),
        quote(&task_id(&prefix, &alt.root.name)),
        quote(&cluster),
        quote(&format!("trigger {}", alt.trigger.plugin))
    );
}

/// Whether `role` is managed, looking in the alternative's roles first.
fn role_managed(
    mission: &std::collections::BTreeMap<String, Role>,
    alternative: Option<&std::collections::BTreeMap<String, Role>>,
    role: &str,
) -> bool {
    alternative
        .and_then(|roles| roles.get(role))
        .or_else(|| mission.get(role))
        .is_none_or(|r| r.managed)
}

/// Writes the nodes and edges of a task tree whose ids start with `prefix`.
fn tree(out: &mut String, prefix: &str, task: &Task, managed: &dyn Fn(&str) -> bool, indent: &str) {
    let id = task_id(prefix, &task.name);
    match &task.kind {
        TaskKind::Abstract {
            method,
            order,
            subtasks,
        } => {
            let _ = writeln!(
                out,
                "{indent}{} [shape=ellipse, label={}];",
                quote(&id),
                quote(&task.name)
            );
            let method_id = format!("{id}#method");
            let shape = match order {
                Order::Sequential => "diamond",
                Order::Unordered => "parallelogram",
            };
            let _ = writeln!(
                out,
                "{indent}{} [shape={shape}, label={}];",
                quote(&method_id),
                quote(method)
            );
            let _ = writeln!(out, "{indent}{} -> {};", quote(&id), quote(&method_id));
            for (index, sub) in subtasks.iter().enumerate() {
                tree(out, prefix, sub, managed, indent);
                let sub_id = task_id(prefix, &sub.name);
                match order {
                    Order::Sequential => {
                        let _ = writeln!(
                            out,
                            "{indent}{} -> {} [label=\"{}\"];",
                            quote(&method_id),
                            quote(&sub_id),
                            index + 1
                        );
                    }
                    Order::Unordered => {
                        let _ =
                            writeln!(out, "{indent}{} -> {};", quote(&method_id), quote(&sub_id));
                    }
                }
            }
        }
        TaskKind::Concrete {
            role,
            skill,
            done_when,
            ..
        } => {
            let label = match (skill, done_when) {
                (Some(skill), _) => format!("{}\n{role} · {skill}", task.name),
                (None, Some(event)) => {
                    format!("{}\n{role} (not managed)\ndone when {event}", task.name)
                }
                (None, None) => format!("{}\n{role} (not managed)", task.name),
            };
            let style = if managed(role) {
                String::new()
            } else {
                ", style=filled, fillcolor=lightgrey".to_owned()
            };
            let _ = writeln!(
                out,
                "{indent}{} [shape=ellipse{style}, label={}];",
                quote(&id),
                quote(&label)
            );
        }
        TaskKind::Adaptable { role } => {
            let label = format!("{}\n{role} (adaptable)", task.name);
            let _ = writeln!(
                out,
                "{indent}{} [shape=ellipse, style=dashed, penwidth=2, label={}];",
                quote(&id),
                quote(&label)
            );
        }
    }
}

/// The node id of task `name` in the tree `prefix` (task names are unique per tree).
fn task_id(prefix: &str, name: &str) -> String {
    format!("{prefix}/{name}")
}

/// A DOT double-quoted string: `"` and `\` escaped, newlines as `\n`.
pub fn quote(text: &str) -> String {
    let mut out = String::with_capacity(text.len() + 2);
    out.push('"');
    for c in text.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            '\r' => {}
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
    fn quote_escapes_quotes_backslashes_and_newlines() {
        assert_eq!(quote("a \"b\"\\\nc"), "\"a \\\"b\\\"\\\\\\nc\"");
    }
}
