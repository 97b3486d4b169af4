//! Local-plan synthesis: project a task tree onto each role and insert the
//! synchronisation that keeps the tree's order across robots.
//!
//! The order of a tree: in a sequential method every task of child *i* comes
//! before every task of child *i + 1*; an unordered method orders nothing
//! among its children. A role's local plan lists its leaves in depth-first
//! order (a linear extension of that order, so the plans cannot deadlock).
//! At each sequential boundary, the *last* leaves of child *i* precede the
//! *first* leaves of child *i + 1*; for every pair of different roles one
//! `send` (after the latest such leaf of the sender, in its plan order) and one
//! `wait` (before the earliest such leaf of the receiver) are inserted — the
//! other pairs follow from each robot's own order. This is also the join after
//! an unordered block: its last leaves are the last leaves of every branch.
//!
//! Tasks of not-managed roles (humans) appear in no plan. A robot whose task
//! follows one gets a `wait` with `from: "environment"`, `role: <human
//! role>` and `done_when: <event>` (the task's `done_when`, with its
//! `timeout_s` when it has one), satisfied when the robot observes that event
//! in the world. Nothing is sent to humans; a human task relays order: a robot
//! task after it also waits for the robot tasks (of other roles) and human
//! tasks before it.
//!
//! Adaptable tasks stay in their role's plan as an `adaptable` step carrying
//! the alternatives in selection order (priority high to low, ties by
//! name, ascending) and the default; every other coalition robot gets an
//! `adaptation-wait` at the same depth-first position. An alternative's local
//! plans are synthesized the same way from its tree, and end with a join: the
//! adaptable task's robot waits for the last leaves of the other roles, so the
//! adaptable task completes only when the whole alternative has.

use std::collections::{BTreeMap, HashMap};

use crate::coalition::Coalition;
use crate::model::{Alternative, MissionFolder, Order, Task, TaskKind};
use crate::plan::{ENVIRONMENT, Plans, RobotPlans, Step, StepKind};

/// Synthesizes every coalition robot's main plan and adaptation plans.
pub fn synthesize(folder: &MissionFolder, coalition: &Coalition) -> Plans {
    let _span = tracing::info_span!(
        "synthesize",
        mission = %folder.mission.name,
        robots = coalition.assignments.len(),
        alternatives = folder.alternatives.len()
    )
    .entered();
    let robot_of: HashMap<&str, &str> = coalition
        .assignments
        .iter()
        .map(|(role, a)| (role.as_str(), a.robot.as_str()))
        .collect();
    let mut main = project(&folder.mission.root, &robot_of, None, false);
    let adaptables = adaptable_roles(&folder.mission.root);
    for step in main.values_mut().flatten() {
        if step.kind == StepKind::Adaptable {
            let (order, default) = selection(folder, &step.name);
            step.alternatives = order;
            step.default = default;
        }
    }
    let mut alternatives: BTreeMap<&str, BTreeMap<String, Vec<Step>>> = BTreeMap::new();
    for alt in &folder.alternatives {
        let plans = alternative_plans(
            alt,
            adaptables.get(alt.refines.as_str()).copied(),
            &robot_of,
        );
        for (robot, steps) in plans {
            alternatives
                .entry(robot)
                .or_default()
                .insert(alt.name.clone(), steps);
        }
    }
    let mut robots: Vec<RobotPlans> = coalition
        .assignments
        .iter()
        .map(|(role, a)| RobotPlans {
            robot: a.robot.clone(),
            role: role.clone(),
            main: main.remove(a.robot.as_str()).unwrap_or_default(),
            alternatives: alternatives.remove(a.robot.as_str()).unwrap_or_default(),
        })
        .collect();
    robots.sort_by(|a, b| a.robot.cmp(&b.robot));
    let plans = Plans {
        coalition: coalition.roles(),
        robots,
    };
    tracing::debug!(steps = plans.steps(), "local plans synthesized");
    plans
}

/// Adaptable task name → its role, for a mission tree.
pub(crate) fn adaptable_roles(root: &Task) -> HashMap<&str, &str> {
    crate::coalition::adaptables(root)
}

/// The selection order of an adaptable task's alternatives (priority high to
/// low, ties by name ascending) and its default alternative.
pub fn selection(folder: &MissionFolder, adaptable: &str) -> (Vec<String>, Option<String>) {
    let mut alts: Vec<&Alternative> = folder
        .alternatives
        .iter()
        .filter(|a| a.refines == adaptable)
        .collect();
    alts.sort_by(|a, b| {
        b.priority
            .cmp(&a.priority)
            .then_with(|| a.name.cmp(&b.name))
    });
    let default = alts.iter().find(|a| a.default).map(|a| a.name.clone());
    (alts.into_iter().map(|a| a.name.clone()).collect(), default)
}

/// The local adaptation plans of one alternative, by robot. The robot of
/// `adaptable_role` always gets a plan; it ends with the join (waits for
/// every other robot's last task), unless the alternative says that role
/// `leaves_early`.
pub fn alternative_plans<'a>(
    alt: &Alternative,
    adaptable_role: Option<&str>,
    robot_of: &HashMap<&str, &'a str>,
) -> BTreeMap<&'a str, Vec<Step>> {
    let joins = adaptable_role.is_some_and(|r| !alt.leaves_early.iter().any(|l| l == r));
    project(&alt.root, robot_of, adaptable_role, joins)
}

#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
enum Key {
    /// A robot's role (by index).
    Robot(usize),
    /// A human task (by leaf index): humans follow no plan, so no reduction.
    Human(usize),
}

struct Leaf<'t> {
    task: &'t Task,
    key: Key,
}

/// First / last leaves of a subtree, one per key (earliest / latest in plan order).
struct Summary {
    first: Vec<(Key, usize)>,
    last: Vec<(Key, usize)>,
}

struct Projector<'t, 'r> {
    leaves: Vec<Leaf<'t>>,
    roles: Vec<&'t str>,
    role_index: HashMap<&'t str, usize>,
    robot_of: &'r HashMap<&'r str, &'r str>,
    /// Dependency edges between leaves (`usize::MAX` = the alternative's end).
    edges: Vec<(usize, usize)>,
}

const END: usize = usize::MAX;

impl<'t, 'r> Projector<'t, 'r> {
    fn key(&mut self, role: &'t str, leaf: usize) -> Key {
        if self.robot_of.contains_key(role) {
            let next = self.roles.len();
            let i = *self.role_index.entry(role).or_insert(next);
            if i == next {
                self.roles.push(role);
            }
            Key::Robot(i)
        } else {
            Key::Human(leaf)
        }
    }

    fn summarize(&mut self, task: &'t Task) -> Summary {
        match &task.kind {
            TaskKind::Concrete { role, .. } | TaskKind::Adaptable { role } => {
                let index = self.leaves.len();
                let key = self.key(role, index);
                self.leaves.push(Leaf { task, key });
                Summary {
                    first: vec![(key, index)],
                    last: vec![(key, index)],
                }
            }
            TaskKind::Abstract {
                order, subtasks, ..
            } => {
                let children: Vec<Summary> = subtasks.iter().map(|t| self.summarize(t)).collect();
                match order {
                    Order::Sequential => {
                        for pair in children.windows(2) {
                            self.boundary(&pair[0].last, &pair[1].first);
                        }
                        let mut children = children.into_iter();
                        let first_child = children.next();
                        let last_child = children.next_back();
                        match (first_child, last_child) {
                            (Some(f), Some(l)) => Summary {
                                first: f.first,
                                last: l.last,
                            },
                            (Some(only), None) => only,
                            _ => Summary {
                                first: Vec::new(),
                                last: Vec::new(),
                            },
                        }
                    }
                    Order::Unordered => {
                        let mut first = Vec::new();
                        let mut last = Vec::new();
                        for child in children {
                            first.extend(child.first);
                            last.extend(child.last);
                        }
                        Summary {
                            first: reduce(first, false),
                            last: reduce(last, true),
                        }
                    }
                }
            }
        }
    }

    fn boundary(&mut self, last: &[(Key, usize)], first: &[(Key, usize)]) {
        for &(ka, a) in last {
            for &(kb, b) in first {
                if ka != kb {
                    self.edges.push((a, b));
                }
            }
        }
    }

    fn key_of(&self, leaf: usize, join: Option<Key>) -> Option<Key> {
        if leaf == END {
            join
        } else {
            Some(self.leaves[leaf].key)
        }
    }

    /// Turns the raw leaf-order edges into synchronisation edges: nothing is
    /// sent to a human task, and a human task relays what precedes it to the
    /// robot tasks after it. Predecessors have smaller depth-first indices,
    /// so one pass in target order resolves chains of human tasks.
    fn resolve(&mut self, join: Option<Key>) -> Vec<(usize, usize)> {
        let mut raw = std::mem::take(&mut self.edges);
        raw.sort_unstable_by_key(|&(a, b)| (b, a));
        let mut relay: HashMap<usize, Vec<(Key, usize)>> = HashMap::new();
        let mut out = Vec::with_capacity(raw.len());
        for (a, b) in raw {
            let Some(kb) = self.key_of(b, join) else {
                continue;
            };
            let ka = self.leaves[a].key;
            match kb {
                Key::Robot(_) => {
                    out.push((a, b));
                    if let Key::Human(_) = ka
                        && let Some(before) = relay.get(&a)
                    {
                        out.extend(
                            before
                                .iter()
                                .filter(|(k, _)| *k != kb)
                                .map(|&(_, p)| (p, b)),
                        );
                    }
                }
                Key::Human(_) => {
                    let mut before = match ka {
                        Key::Robot(_) => vec![(ka, a)],
                        Key::Human(_) => {
                            let mut chain = relay.get(&a).cloned().unwrap_or_default();
                            chain.push((ka, a));
                            chain
                        }
                    };
                    let entry = relay.entry(b).or_default();
                    entry.append(&mut before);
                    let merged = reduce(std::mem::take(entry), true);
                    *entry = merged;
                }
            }
        }
        // One message per (sender task, receiving robot): the receiver waits
        // before its earliest dependent task, which orders the later ones.
        out.sort_unstable();
        out.dedup();
        let mut seen: std::collections::HashSet<(usize, Option<Key>)> =
            std::collections::HashSet::new();
        out.retain(|&(a, b)| seen.insert((a, self.key_of(b, join))));
        out
    }
}

/// One entry per key: the earliest (`latest = false`) or latest leaf.
fn reduce(mut entries: Vec<(Key, usize)>, latest: bool) -> Vec<(Key, usize)> {
    entries.sort_unstable();
    let mut out: Vec<(Key, usize)> = Vec::with_capacity(entries.len());
    for (key, leaf) in entries {
        match out.last_mut() {
            Some(prev) if prev.0 == key => {
                if latest {
                    prev.1 = leaf; // sorted ascending: the last one is the latest
                }
            }
            _ => out.push((key, leaf)),
        }
    }
    out
}

/// Projects a tree onto the robots of `robot_of`. With `join_role`, the tree
/// is an alternative whose plan on that role's robot always exists; with
/// `joins`, its end is joined there.
fn project<'a>(
    root: &Task,
    robot_of: &HashMap<&str, &'a str>,
    join_role: Option<&str>,
    joins: bool,
) -> BTreeMap<&'a str, Vec<Step>> {
    let mut p = Projector {
        leaves: Vec::new(),
        roles: Vec::new(),
        role_index: HashMap::new(),
        robot_of,
        edges: Vec::new(),
    };
    let summary = p.summarize(root);
    let join_key = join_role.and_then(|r| {
        p.role_index
            .get(r)
            .copied()
            .map(Key::Robot)
            .or_else(|| {
                robot_of.contains_key(r).then(|| {
                    let i = p.roles.len();
                    p.roles.push(r);
                    p.role_index.insert(r, i);
                    Key::Robot(i)
                })
            })
            .map(|k| (k, r))
    });
    if let Some((join, _)) = join_key.filter(|_| joins) {
        for &(k, a) in &summary.last {
            if k != join {
                p.edges.push((a, END));
            }
        }
    }
    let edges = p.resolve(join_key.map(|(k, _)| k));
    let robot = |key: Key, p: &Projector<'_, '_>| match key {
        Key::Robot(i) => robot_of.get(p.roles[i]).copied(),
        Key::Human(_) => None,
    };
    let n = p.leaves.len();
    let mut before: Vec<Vec<Step>> = vec![Vec::new(); n + 1];
    let mut after: Vec<Vec<Step>> = vec![Vec::new(); n];
    for &(a, b) in &edges {
        let leaf_a = &p.leaves[a];
        let target = if b == END { n } else { b };
        let receiver = if b == END {
            join_key.and_then(|(k, _)| robot(k, &p))
        } else {
            robot(p.leaves[b].key, &p)
        };
        let Some(receiver) = receiver else { continue };
        match robot(leaf_a.key, &p) {
            Some(sender) => {
                let mut send = Step::new(StepKind::Send, &leaf_a.task.name);
                send.to = Some(receiver.to_string());
                after[a].push(send);
                let mut wait = Step::new(StepKind::Wait, &leaf_a.task.name);
                wait.from = Some(sender.to_string());
                before[target].push(wait);
            }
            None => {
                let mut wait = Step::new(StepKind::Wait, &leaf_a.task.name);
                wait.from = Some(ENVIRONMENT.to_string());
                wait.role = leaf_a.task.role().map(str::to_string);
                if let TaskKind::Concrete {
                    done_when,
                    timeout_s,
                    ..
                } = &leaf_a.task.kind
                {
                    wait.done_when.clone_from(done_when);
                    wait.timeout_s = *timeout_s;
                }
                before[target].push(wait);
            }
        }
    }
    let mut plans: BTreeMap<&'a str, Vec<Step>> = BTreeMap::new();
    let coalition_robots: Vec<&'a str> = {
        let mut all: Vec<&'a str> = robot_of.values().copied().collect();
        all.sort_unstable();
        all.dedup();
        all
    };
    let mut waits = before.into_iter();
    let mut sends = after.into_iter();
    for leaf in &p.leaves {
        let before = waits.next().unwrap_or_default();
        let after = sends.next().unwrap_or_default();
        let Some(robot) = robot(leaf.key, &p) else {
            continue;
        };
        let plan = plans.entry(robot).or_default();
        plan.extend(before);
        match &leaf.task.kind {
            TaskKind::Concrete { skill, params, .. } => {
                let mut step = Step::new(StepKind::Task, &leaf.task.name);
                step.skill = skill.clone();
                step.params = params.clone();
                plan.push(step);
            }
            TaskKind::Adaptable { .. } => {
                plan.push(Step::new(StepKind::Adaptable, &leaf.task.name));
                for other in &coalition_robots {
                    if *other != robot {
                        plans
                            .entry(other)
                            .or_default()
                            .push(Step::new(StepKind::AdaptationWait, &leaf.task.name));
                    }
                }
            }
            TaskKind::Abstract { .. } => {}
        }
        plans.entry(robot).or_default().extend(after);
    }
    if let Some((key, _)) = join_key
        && let Some(robot) = robot(key, &p)
    {
        let end_waits = waits.next().unwrap_or_default();
        plans.entry(robot).or_default().extend(end_waits);
    }
    plans
}
