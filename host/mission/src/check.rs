//! Plan checks, for the main plans and for every alternative's plans:
//!
//! - every `wait` has exactly one matching `send` (same task name, sent by the
//!   awaited robot to the waiting robot), and every `send` is awaited; a wait
//!   with `from: "environment"` matches a task of a not-managed role (a human)
//!   of the same tree, by name, and awaits that task's `done_when` event;
//! - the cross-robot synchronisation graph is acyclic: steps of one plan in
//!   order, `send` → its `wait`, and (main plans) `adaptable` → every
//!   `adaptation-wait` of that task. A cycle would deadlock the robots.

use std::collections::{BTreeMap, BTreeSet, HashMap};
use std::fmt;

use crate::model::{MissionFolder, Task, TaskKind};
use crate::plan::{ENVIRONMENT, Plans, Step, StepKind};

/// A step of a plan, for reports.
#[derive(Debug, Clone, PartialEq)]
pub struct StepRef {
    /// The robot.
    pub robot: String,
    /// 0-based position in the plan.
    pub index: usize,
    /// The step, as text.
    pub step: String,
}

impl fmt::Display for StepRef {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} #{}: {}", self.robot, self.index + 1, self.step)
    }
}

/// A violated plan property.
#[derive(Debug, Clone, PartialEq)]
pub struct Violation {
    /// `main` or the alternative's name.
    pub scope: String,
    /// What is wrong.
    pub message: String,
    /// The steps involved.
    pub steps: Vec<StepRef>,
}

impl fmt::Display for Violation {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "[{}] {}", self.scope, self.message)?;
        for step in &self.steps {
            write!(f, "\n    {step}")?;
        }
        Ok(())
    }
}

/// The plans violate at least one property.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{} plan check violation(s):\n{}", .violations.len(), .violations.iter().map(ToString::to_string).collect::<Vec<_>>().join("\n"))]
pub struct PlanCheckError {
    /// Every violation found.
    pub violations: Vec<Violation>,
}

/// Checks the main plans and every alternative's plans.
pub fn check_plans(folder: &MissionFolder, plans: &Plans) -> Result<(), PlanCheckError> {
    let _span = tracing::info_span!("check_plans", mission = %folder.mission.name).entered();
    let mut violations = Vec::new();
    let main: Vec<(&str, &[Step])> = plans
        .robots
        .iter()
        .map(|r| (r.robot.as_str(), r.main.as_slice()))
        .collect();
    let humans = human_tasks(folder, &folder.mission.root, &BTreeSet::new());
    check_scope("main", &main, &humans, true, &mut violations);
    for alt in &folder.alternatives {
        let scope: Vec<(&str, &[Step])> = plans
            .robots
            .iter()
            .filter_map(|r| {
                r.alternatives
                    .get(&alt.name)
                    .map(|s| (r.robot.as_str(), s.as_slice()))
            })
            .collect();
        let not_managed: BTreeSet<&str> = alt
            .roles
            .iter()
            .filter(|(_, r)| !r.managed)
            .map(|(n, _)| n.as_str())
            .collect();
        let humans = human_tasks(folder, &alt.root, &not_managed);
        check_scope(&alt.name, &scope, &humans, false, &mut violations);
    }
    tracing::debug!(violations = violations.len(), "plans checked");
    if violations.is_empty() {
        Ok(())
    } else {
        Err(PlanCheckError { violations })
    }
}

/// The tasks of not-managed roles in a tree, by name, with their `done_when`.
fn human_tasks<'a>(
    folder: &MissionFolder,
    root: &'a Task,
    extra: &BTreeSet<&str>,
) -> BTreeMap<&'a str, Option<&'a str>> {
    let mut out = BTreeMap::new();
    root.walk(&mut |t| {
        if let Some(role) = t.role() {
            let human =
                extra.contains(role) || folder.mission.roles.get(role).is_some_and(|r| !r.managed);
            if human {
                let done_when = match &t.kind {
                    TaskKind::Concrete { done_when, .. } => done_when.as_deref(),
                    _ => None,
                };
                out.insert(t.name.as_str(), done_when);
            }
        }
    });
    out
}

fn step_ref(robot: &str, index: usize, step: &Step) -> StepRef {
    StepRef {
        robot: robot.to_string(),
        index,
        step: step.to_string(),
    }
}

/// Checks one scope: the plans (robot, steps) that run together;
/// `human_tasks` are the tasks of not-managed roles of its tree, by name,
/// with the event that says each is done.
pub fn check_scope(
    scope: &str,
    plans: &[(&str, &[Step])],
    human_tasks: &BTreeMap<&str, Option<&str>>,
    adaptation: bool,
    violations: &mut Vec<Violation>,
) {
    let mut offsets = Vec::with_capacity(plans.len());
    let mut total = 0usize;
    for (_, steps) in plans {
        offsets.push(total);
        total += steps.len();
    }
    // (sender, name, receiver) → node ids
    let mut sends: HashMap<(&str, &str, &str), Vec<usize>> = HashMap::new();
    let mut adaptables: HashMap<&str, usize> = HashMap::new();
    for (p, (robot, steps)) in plans.iter().enumerate() {
        for (i, step) in steps.iter().enumerate() {
            match step.kind {
                StepKind::Send => {
                    let to = step.to.as_deref().unwrap_or("");
                    sends
                        .entry((robot, step.name.as_str(), to))
                        .or_default()
                        .push(offsets[p] + i);
                }
                StepKind::Adaptable => {
                    adaptables.insert(step.name.as_str(), offsets[p] + i);
                }
                _ => {}
            }
        }
    }
    let locate = |node: usize| -> StepRef {
        let p = offsets.partition_point(|&o| o <= node) - 1;
        let (robot, steps) = plans[p];
        step_ref(robot, node - offsets[p], &steps[node - offsets[p]])
    };
    let mut edges: Vec<Vec<usize>> = vec![Vec::new(); total];
    let mut matched_sends: HashMap<(&str, &str, &str), usize> = HashMap::new();
    for (p, (robot, steps)) in plans.iter().enumerate() {
        for (i, step) in steps.iter().enumerate() {
            let node = offsets[p] + i;
            if i + 1 < steps.len() {
                edges[node].push(node + 1);
            }
            match step.kind {
                StepKind::Wait => {
                    let from = step.from.as_deref().unwrap_or("");
                    if from == ENVIRONMENT {
                        let message = match human_tasks.get(step.name.as_str()) {
                            None => Some(format!(
                                "wait on the environment for `{}`, which is no task of a not-managed role",
                                step.name
                            )),
                            Some(event) if *event != step.done_when.as_deref() => Some(format!(
                                "wait on the environment for `{}` awaits event {}, but the task is done when {}",
                                step.name,
                                event_name(step.done_when.as_deref()),
                                event_name(*event)
                            )),
                            Some(_) => None,
                        };
                        if let Some(message) = message {
                            violations.push(Violation {
                                scope: scope.to_string(),
                                message,
                                steps: vec![step_ref(robot, i, step)],
                            });
                        }
                        continue;
                    }
                    let key = (from, step.name.as_str(), *robot);
                    let found = sends.get(&key).map_or(&[][..], Vec::as_slice);
                    *matched_sends.entry(key).or_default() += 1;
                    if found.len() != 1 {
                        let mut involved = vec![step_ref(robot, i, step)];
                        involved.extend(found.iter().map(|&n| locate(n)));
                        violations.push(Violation {
                            scope: scope.to_string(),
                            message: format!(
                                "wait has {} matching sends (needs exactly one)",
                                found.len()
                            ),
                            steps: involved,
                        });
                    }
                    for &s in found {
                        edges[s].push(node);
                    }
                }
                StepKind::AdaptationWait if adaptation => {
                    match adaptables.get(step.name.as_str()) {
                        Some(&a) => edges[a].push(node),
                        None => violations.push(Violation {
                            scope: scope.to_string(),
                            message: format!(
                                "adaptation-wait for `{}`, which no robot adapts",
                                step.name
                            ),
                            steps: vec![step_ref(robot, i, step)],
                        }),
                    }
                }
                _ => {}
            }
        }
    }
    let mut orphan: Vec<_> = sends
        .iter()
        .filter(|(key, _)| !matched_sends.contains_key(*key))
        .flat_map(|(_, nodes)| nodes.iter().copied())
        .collect();
    orphan.sort_unstable();
    for node in orphan {
        violations.push(Violation {
            scope: scope.to_string(),
            message: "send that no robot waits for".into(),
            steps: vec![locate(node)],
        });
    }
    if let Some(cycle) = find_cycle(&edges) {
        violations.push(Violation {
            scope: scope.to_string(),
            message: "synchronisation cycle (the robots would deadlock)".into(),
            steps: cycle.into_iter().map(locate).collect(),
        });
    }
}

/// `` `event` ``, or "(none)".
fn event_name(event: Option<&str>) -> String {
    event.map_or_else(|| "(none)".to_string(), |e| format!("`{e}`"))
}

/// Kahn's algorithm; on a cycle, one cycle's nodes in order.
fn find_cycle(edges: &[Vec<usize>]) -> Option<Vec<usize>> {
    let n = edges.len();
    let mut indegree = vec![0usize; n];
    for targets in edges {
        for &t in targets {
            indegree[t] += 1;
        }
    }
    let mut ready: Vec<usize> = (0..n).filter(|&v| indegree[v] == 0).collect();
    let mut done = vec![false; n];
    while let Some(v) = ready.pop() {
        done[v] = true;
        for &t in &edges[v] {
            indegree[t] -= 1;
            if indegree[t] == 0 {
                ready.push(t);
            }
        }
    }
    let start = (0..n).find(|&v| !done[v])?;
    // Every remaining node has a remaining predecessor: walk predecessors
    // until a node repeats, then reverse into successor order.
    let mut predecessor = vec![usize::MAX; n];
    for (v, targets) in edges.iter().enumerate() {
        if done[v] {
            continue;
        }
        for &t in targets {
            if !done[t] && predecessor[t] == usize::MAX {
                predecessor[t] = v;
            }
        }
    }
    let mut position = HashMap::new();
    let mut path = Vec::new();
    let mut at = start;
    loop {
        if let Some(&p) = position.get(&at) {
            let mut cycle: Vec<usize> = path[p..].to_vec();
            cycle.reverse();
            return Some(cycle);
        }
        position.insert(at, path.len());
        path.push(at);
        at = predecessor[at];
        if at == usize::MAX {
            return None;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn step(kind: StepKind, name: &str, peer: Option<&str>) -> Step {
        let mut s = Step::new(kind, name);
        match kind {
            StepKind::Send => s.to = peer.map(str::to_string),
            StepKind::Wait => s.from = peer.map(str::to_string),
            _ => {}
        }
        s
    }

    fn human_wait(name: &str, event: Option<&str>) -> Step {
        let mut s = step(StepKind::Wait, name, Some(ENVIRONMENT));
        s.done_when = event.map(str::to_string);
        s
    }

    fn run(plans: &[(&str, Vec<Step>)]) -> Vec<Violation> {
        let scope: Vec<(&str, &[Step])> = plans.iter().map(|(r, s)| (*r, s.as_slice())).collect();
        let humans = BTreeMap::from([("human_task", Some("task-done"))]);
        let mut violations = Vec::new();
        check_scope("main", &scope, &humans, true, &mut violations);
        violations
    }

    #[test]
    fn matched_acyclic_plans_pass() {
        use StepKind::*;
        let plans = [
            ("a", vec![step(Task, "x", None), step(Send, "x", Some("b"))]),
            (
                "b",
                vec![
                    step(Wait, "x", Some("a")),
                    step(Task, "y", None),
                    human_wait("human_task", Some("task-done")),
                ],
            ),
        ];
        assert_eq!(run(&plans), []);
    }

    #[test]
    fn a_wait_without_send_and_a_send_without_wait_are_reported() {
        use StepKind::*;
        let plans = [
            ("a", vec![step(Task, "x", None), step(Send, "x", Some("c"))]),
            ("b", vec![step(Wait, "x", Some("a")), step(Task, "y", None)]),
        ];
        let v = run(&plans);
        assert_eq!(v.len(), 2, "{v:?}");
        assert!(v[0].message.contains("0 matching sends"));
        assert_eq!(v[0].steps[0].to_string(), "b #1: wait x <- a");
        assert!(v[1].message.contains("no robot waits"));
        assert_eq!(v[1].steps[0].to_string(), "a #2: send x -> c");
    }

    #[test]
    fn a_cycle_is_reported_with_its_steps() {
        use StepKind::*;
        let plans = [
            (
                "a",
                vec![
                    step(Wait, "y", Some("b")),
                    step(Task, "x", None),
                    step(Send, "x", Some("b")),
                ],
            ),
            (
                "b",
                vec![
                    step(Wait, "x", Some("a")),
                    step(Task, "y", None),
                    step(Send, "y", Some("a")),
                ],
            ),
        ];
        let v = run(&plans);
        assert_eq!(v.len(), 1, "{v:?}");
        assert!(v[0].message.contains("cycle"));
        let steps: Vec<String> = v[0].steps.iter().map(ToString::to_string).collect();
        assert_eq!(steps.len(), 6, "{steps:?}");
        assert!(steps.contains(&"a #1: wait y <- b".to_string()));
        assert!(steps.contains(&"b #3: send y -> a".to_string()));
    }

    #[test]
    fn unknown_environment_events_and_orphan_adaptation_waits_are_reported() {
        use StepKind::*;
        let plans = [(
            "a",
            vec![
                step(Wait, "nobody", Some(ENVIRONMENT)),
                step(AdaptationWait, "adapt", None),
            ],
        )];
        let v = run(&plans);
        assert_eq!(v.len(), 2, "{v:?}");
        assert!(v[0].message.contains("no task of a not-managed role"));
        assert!(v[1].message.contains("which no robot adapts"));
    }

    #[test]
    fn a_wait_on_the_environment_must_await_the_tasks_event() {
        let plans = [(
            "a",
            vec![
                human_wait("human_task", None),
                human_wait("human_task", Some("other-event")),
            ],
        )];
        let v = run(&plans);
        let messages: Vec<&str> = v.iter().map(|v| v.message.as_str()).collect();
        assert_eq!(
            messages,
            [
                "wait on the environment for `human_task` awaits event (none), but the task is done when `task-done`",
                "wait on the environment for `human_task` awaits event `other-event`, but the task is done when `task-done`",
            ]
        );
    }
}
