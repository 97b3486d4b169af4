//! The local-plan drawing: one cluster per robot with the chain of its main
//! plan; one sub-cluster per local adaptation plan, hung off the robot's
//! `adaptable` / `adaptation-wait` step for the task it refines; dotted
//! send → wait edges between robots (within the main plans, and within each
//! alternative); waits on human tasks come from one `environment` node, each
//! edge labelled with the event awaited (`done_when`).

use std::collections::BTreeMap;
use std::fmt::Write as _;

use super::quote;
use crate::model::MissionFolder;
use crate::plan::{ENVIRONMENT, Plans, Step, StepKind};

/// Which plan a step belongs to: the main plans, or one alternative's.
type Scope<'a> = Option<&'a str>;

/// Draws every robot's local plans.
pub fn plans(folder: &MissionFolder, plans: &Plans) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "digraph {} {{",
        quote(&format!("{} plans", folder.mission.name))
    );
    out.push_str("  compound=true;\n  rankdir=TB;\n  newrank=true;\n");
    out.push_str("  node [fontname=\"Helvetica\", fontsize=10, shape=box, style=rounded];\n");
    out.push_str("  edge [fontname=\"Helvetica\", fontsize=9];\n");
    let _ = writeln!(
        out,
        "  label={}; labelloc=t;",
        quote(&format!("local plans of mission {}", folder.mission.name))
    );
    let refines: BTreeMap<&str, &str> = folder
        .alternatives
        .iter()
        .map(|a| (a.name.as_str(), a.refines.as_str()))
        .collect();
    let mut sends: Vec<(Scope<'_>, &str, &Step, String)> = Vec::new();
    let mut waits: Vec<(Scope<'_>, &str, &Step, String)> = Vec::new();
    let mut links = String::new();
    for robot in &plans.robots {
        let cluster = format!("cluster_robot_{}", robot.robot);
        let _ = writeln!(out, "  subgraph {} {{", quote(&cluster));
        let _ = writeln!(
            out,
            "    label={};",
            quote(&format!("{} ({})", robot.robot, robot.role))
        );
        let main_ids = chain(
            &mut out,
            &format!("{}/main", robot.robot),
            &robot.main,
            "    ",
        );
        for (step, id) in robot.main.iter().zip(&main_ids) {
            collect(step, id, None, &robot.robot, &mut sends, &mut waits);
        }
        for (alt, steps) in &robot.alternatives {
            if steps.is_empty() {
                continue;
            }
            let sub = format!("cluster_robot_{}_alt_{alt}", robot.robot);
            let _ = writeln!(out, "    subgraph {} {{", quote(&sub));
            let _ = writeln!(
                out,
                "      label={}; style=dashed;",
                quote(&format!("alternative {alt}"))
            );
            let ids = chain(
                &mut out,
                &format!("{}/alt/{alt}", robot.robot),
                steps,
                "      ",
            );
            out.push_str("    }\n");
            for (step, id) in steps.iter().zip(&ids) {
                collect(step, id, Some(alt), &robot.robot, &mut sends, &mut waits);
            }
            // Hang the adaptation plan off the step where the choice is made or awaited.
            let anchor = refines.get(alt.as_str()).and_then(|task| {
                robot.main.iter().zip(&main_ids).find(|(s, _)| {
                    s.name == *task
                        && matches!(s.kind, StepKind::Adaptable | StepKind::AdaptationWait)
                })
            });
            if let (Some((_, anchor)), Some(first)) = (anchor, ids.first()) {
                let _ = writeln!(
                    links,
                    "  {} -> {} [style=dashed, lhead={}, label={}];",
                    quote(anchor),
                    quote(first),
                    quote(&sub),
                    quote(alt)
                );
            }
        }
        out.push_str("  }\n");
    }
    if waits
        .iter()
        .any(|(_, _, step, _)| step.from.as_deref() == Some(ENVIRONMENT))
    {
        let _ = writeln!(
            out,
            "  {} [shape=house, style=filled, fillcolor=lightgrey, label={}];",
            quote(ENVIRONMENT),
            quote("environment\n(not-managed roles)")
        );
    }
    out.push_str(&links);
    for (scope, robot, wait, wait_id) in &waits {
        let from = wait.from.as_deref().unwrap_or_default();
        if from == ENVIRONMENT {
            let label = wait
                .done_when
                .as_deref()
                .map(|event| format!(", label={}", quote(event)))
                .unwrap_or_default();
            let _ = writeln!(
                out,
                "  {} -> {} [style=dotted, constraint=false{label}];",
                quote(ENVIRONMENT),
                quote(wait_id)
            );
            continue;
        }
        let matching = sends.iter().find(|(s_scope, s_robot, send, _)| {
            s_scope == scope
                && *s_robot == from
                && send.name == wait.name
                && send.to.as_deref() == Some(robot)
        });
        if let Some((_, _, _, send_id)) = matching {
            let _ = writeln!(
                out,
                "  {} -> {} [style=dotted, color=blue, constraint=false];",
                quote(send_id),
                quote(wait_id)
            );
        }
    }
    out.push_str("}\n");
    out
}

/// Writes the steps as a chain of nodes; returns their ids.
fn chain(out: &mut String, prefix: &str, steps: &[Step], indent: &str) -> Vec<String> {
    if steps.is_empty() {
        let id = format!("{prefix}/idle");
        let _ = writeln!(
            out,
            "{indent}{} [shape=plaintext, label=\"(no steps)\"];",
            quote(&id)
        );
        return Vec::new();
    }
    let ids: Vec<String> = (0..steps.len()).map(|i| format!("{prefix}/{i}")).collect();
    for (step, id) in steps.iter().zip(&ids) {
        let style = match step.kind {
            StepKind::Task => "",
            StepKind::Send | StepKind::Wait => ", style=\"rounded,filled\", fillcolor=\"#e8eefc\"",
            StepKind::Adaptable => ", style=\"rounded,dashed,bold\"",
            StepKind::AdaptationWait => ", style=\"rounded,dashed\"",
        };
        let _ = writeln!(
            out,
            "{indent}{} [label={}{style}];",
            quote(id),
            quote(&step.to_string())
        );
    }
    for pair in ids.windows(2) {
        let _ = writeln!(out, "{indent}{} -> {};", quote(&pair[0]), quote(&pair[1]));
    }
    ids
}

fn collect<'a>(
    step: &'a Step,
    id: &str,
    scope: Scope<'a>,
    robot: &'a str,
    sends: &mut Vec<(Scope<'a>, &'a str, &'a Step, String)>,
    waits: &mut Vec<(Scope<'a>, &'a str, &'a Step, String)>,
) {
    match step.kind {
        StepKind::Send => sends.push((scope, robot, step, id.to_owned())),
        StepKind::Wait => waits.push((scope, robot, step, id.to_owned())),
        _ => {}
    }
}
