//! Property tests on random well-formed missions: four managed roles and one
//! human role, random sequential / unordered trees, an adaptable task with
//! one alternative.
//!
//! - the projection keeps each role's task order (depth-first order);
//! - every cross-role dependency of the tree is covered: in the
//!   synchronisation graph (plan order, send → wait, environment event → wait,
//!   adaptable → adaptation-wait) the earlier task reaches the later one;
//! - a wait on the environment awaits the human task's `done_when` event;
//! - the plan checks pass on the synthesized plans.

use std::collections::{BTreeMap, HashMap, VecDeque};

use adaptask_mission::map::{Map, Place};
use adaptask_mission::model::{
    Alternative, Cost, FieldLocs, Limits, Loc, Mission, MissionFolder, Order, Pose, Robot,
    RobotState, Role, Skill, Task, TaskKind, Trigger,
};
use adaptask_mission::plan::ENVIRONMENT;
use adaptask_mission::{Plans, StepKind, check_plans, form, synthesize};
use proptest::prelude::*;

const ROLES: [&str; 5] = ["r0", "r1", "r2", "r3", "human"];

#[derive(Debug, Clone)]
enum Shape {
    Leaf(usize),
    Node(bool, Vec<Shape>),
}

fn shape() -> impl Strategy<Value = Shape> {
    let leaf = (0..ROLES.len()).prop_map(Shape::Leaf);
    leaf.prop_recursive(4, 40, 4, |inner| {
        (any::<bool>(), prop::collection::vec(inner, 1..4))
            .prop_map(|(seq, kids)| Shape::Node(seq, kids))
    })
}

fn task(name: String, kind: TaskKind) -> Task {
    Task {
        name,
        kind,
        loc: Loc::default(),
        field_locs: FieldLocs::default(),
    }
}

fn leaf(prefix: &str, counter: &mut usize, role: usize) -> Task {
    *counter += 1;
    let human = ROLES[role] == "human";
    task(
        format!("{prefix}{counter}"),
        TaskKind::Concrete {
            role: ROLES[role].to_string(),
            skill: (!human).then(|| "work".to_string()),
            params: BTreeMap::new(),
            done_when: human.then(|| format!("{prefix}{counter}-done")),
            timeout_s: None,
        },
    )
}

fn build(shape: &Shape, prefix: &str, counter: &mut usize) -> Task {
    match shape {
        Shape::Leaf(role) => leaf(prefix, counter, *role),
        Shape::Node(seq, kids) => {
            *counter += 1;
            let name = format!("{prefix}a{counter}");
            let subtasks = kids.iter().map(|k| build(k, prefix, counter)).collect();
            task(
                name.clone(),
                TaskKind::Abstract {
                    method: format!("m_{name}"),
                    order: if *seq {
                        Order::Sequential
                    } else {
                        Order::Unordered
                    },
                    subtasks,
                },
            )
        }
    }
}

fn abstract_root(name: &str, order: Order, subtasks: Vec<Task>) -> Task {
    task(
        name.to_string(),
        TaskKind::Abstract {
            method: format!("m_{name}"),
            order,
            subtasks,
        },
    )
}

fn folder(before: &Shape, after: &Shape, alternative: &Shape) -> MissionFolder {
    let mut counter = 0;
    let adaptable = task("adapt".into(), TaskKind::Adaptable { role: "r0".into() });
    let root = abstract_root(
        "root",
        Order::Sequential,
        vec![
            build(before, "t", &mut counter),
            adaptable,
            build(after, "t", &mut counter),
        ],
    );
    let mut alt_counter = 0;
    let alt_root = abstract_root(
        "alt_root",
        Order::Sequential,
        vec![build(alternative, "x", &mut alt_counter)],
    );
    let roles: BTreeMap<String, Role> = ROLES
        .iter()
        .map(|r| {
            (
                r.to_string(),
                Role {
                    managed: *r != "human",
                    description: None,
                    loc: Loc::default(),
                },
            )
        })
        .collect();
    let mut skills = BTreeMap::new();
    skills.insert(
        "work".to_string(),
        Skill {
            plugin: "p".into(),
            cost: Cost::ConstantS(1.0),
            energy_per_s: 0.01,
            plugin_loc: Default::default(),
        },
    );
    let mut map = Map::default();
    map.places.insert("dock".into(), Place { x: 0.0, y: 0.0 });
    let robots = (0..4)
        .map(|i| Robot {
            id: format!("robot{i}"),
            model: "m".into(),
            max_speed: 1.0,
            skills: vec!["work".into()],
            battery: 100.0,
            pose: Pose::Place {
                place: "dock".into(),
            },
            state: RobotState::Ready,
            loc: Loc::default(),
            field_locs: FieldLocs::default(),
        })
        .collect();
    MissionFolder {
        dir: ".".into(),
        mission: Mission {
            name: "random".into(),
            description: None,
            limits: Limits::default(),
            on_robot_loss: None,
            roles: roles.clone(),
            root,
        },
        alternatives: vec![Alternative {
            name: "alt".into(),
            refines: "adapt".into(),
            priority: 1,
            default: true,
            trigger: Trigger {
                plugin: "t".into(),
                params: BTreeMap::new(),
                skills: Vec::new(),
            },
            leaves_early: Vec::new(),
            roles,
            root: alt_root,
            loc: Loc::default(),
            field_locs: FieldLocs::default(),
        }],
        robots,
        skills,
        map,
    }
}

/// Leaf names in depth-first order, with their roles.
fn leaves(root: &Task) -> Vec<(String, String)> {
    let mut out = Vec::new();
    root.walk(&mut |t| {
        if let Some(role) = t.role() {
            out.push((t.name.clone(), role.to_string()));
        }
    });
    out
}

/// Every ordered pair (earlier, later) of leaves the tree orders.
fn precedence(task: &Task, out: &mut Vec<(String, String)>) -> Vec<String> {
    match &task.kind {
        TaskKind::Abstract {
            order, subtasks, ..
        } => {
            let groups: Vec<Vec<String>> = subtasks.iter().map(|t| precedence(t, out)).collect();
            if *order == Order::Sequential {
                for i in 0..groups.len() {
                    for j in i + 1..groups.len() {
                        for a in &groups[i] {
                            for b in &groups[j] {
                                out.push((a.clone(), b.clone()));
                            }
                        }
                    }
                }
            }
            groups.concat()
        }
        _ => vec![task.name.clone()],
    }
}

/// The synchronisation graph of one scope: node per step, plus one node per
/// human task (its completion event). Returns (edges, task name → node).
fn sync_graph(
    scope: &[(&str, &[adaptask_mission::Step])],
    humans: &[String],
) -> (Vec<Vec<usize>>, HashMap<String, usize>) {
    let mut offsets = Vec::new();
    let mut total = 0;
    for (_, steps) in scope {
        offsets.push(total);
        total += steps.len();
    }
    let mut node_of = HashMap::new();
    for (i, h) in humans.iter().enumerate() {
        node_of.insert(h.clone(), total + i);
    }
    let mut edges = vec![Vec::new(); total + humans.len()];
    let mut sends: HashMap<(&str, &str, &str), usize> = HashMap::new();
    let mut adaptables: HashMap<&str, usize> = HashMap::new();
    for (p, (robot, steps)) in scope.iter().enumerate() {
        for (i, step) in steps.iter().enumerate() {
            let node = offsets[p] + i;
            if i + 1 < steps.len() {
                edges[node].push(node + 1);
            }
            match step.kind {
                StepKind::Task | StepKind::Adaptable => {
                    node_of.insert(step.name.clone(), node);
                    if step.kind == StepKind::Adaptable {
                        adaptables.insert(&step.name, node);
                    }
                }
                StepKind::Send => {
                    sends.insert((robot, &step.name, step.to.as_deref().unwrap_or("")), node);
                }
                _ => {}
            }
        }
    }
    for (p, (robot, steps)) in scope.iter().enumerate() {
        for (i, step) in steps.iter().enumerate() {
            let node = offsets[p] + i;
            match step.kind {
                StepKind::Wait if step.from.as_deref() == Some(ENVIRONMENT) => {
                    // It awaits the human task's own `done_when` event.
                    assert_eq!(
                        step.done_when.as_deref(),
                        Some(format!("{}-done", step.name).as_str()),
                        "{step:?}"
                    );
                    let event = node_of[&step.name];
                    edges[event].push(node);
                }
                StepKind::Wait => {
                    let from = step.from.as_deref().unwrap_or("");
                    if let Some(&s) = sends.get(&(from, step.name.as_str(), *robot)) {
                        edges[s].push(node);
                    }
                }
                StepKind::AdaptationWait => {
                    if let Some(&a) = adaptables.get(step.name.as_str()) {
                        edges[a].push(node);
                    }
                }
                _ => {}
            }
        }
    }
    (edges, node_of)
}

fn reaches(edges: &[Vec<usize>], from: usize, to: usize) -> bool {
    let mut seen = vec![false; edges.len()];
    let mut queue = VecDeque::from([from]);
    while let Some(v) = queue.pop_front() {
        if v == to {
            return true;
        }
        for &t in &edges[v] {
            if !seen[t] {
                seen[t] = true;
                queue.push_back(t);
            }
        }
    }
    false
}

fn steps_of<'p>(
    robot: &'p adaptask_mission::RobotPlans,
    scope: Option<&str>,
) -> Option<&'p [adaptask_mission::Step]> {
    match scope {
        None => Some(robot.main.as_slice()),
        Some(alt) => robot.alternatives.get(alt).map(Vec::as_slice),
    }
}

fn assert_tree_properties(
    root: &Task,
    plans: &Plans,
    scope: Option<&str>,
) -> Result<(), TestCaseError> {
    let leaves = leaves(root);
    let role_of: HashMap<&str, &str> = leaves
        .iter()
        .map(|(n, r)| (n.as_str(), r.as_str()))
        .collect();
    // Projection keeps each role's depth-first order.
    for robot in &plans.robots {
        let expected: Vec<&str> = leaves
            .iter()
            .filter(|(_, r)| *r == robot.role)
            .map(|(n, _)| n.as_str())
            .collect();
        let got: Vec<&str> = steps_of(robot, scope)
            .unwrap_or(&[])
            .iter()
            .filter(|s| matches!(s.kind, StepKind::Task | StepKind::Adaptable))
            .map(|s| s.name.as_str())
            .collect();
        prop_assert_eq!(got, expected, "robot {} ({:?})", &robot.robot, scope);
    }
    // Cross-role dependencies are covered.
    let scope_plans: Vec<(&str, &[adaptask_mission::Step])> = plans
        .robots
        .iter()
        .filter_map(|r| steps_of(r, scope).map(|s| (r.robot.as_str(), s)))
        .collect();
    let humans: Vec<String> = leaves
        .iter()
        .filter(|(_, r)| r == "human")
        .map(|(n, _)| n.clone())
        .collect();
    let (edges, node_of) = sync_graph(&scope_plans, &humans);
    let mut pairs = Vec::new();
    precedence(root, &mut pairs);
    for (a, b) in pairs {
        if role_of[b.as_str()] == "human" || role_of[a.as_str()] == role_of[b.as_str()] {
            continue;
        }
        prop_assert!(
            reaches(&edges, node_of[&a], node_of[&b]),
            "{a} ({}) must precede {b} ({}) through the plans ({:?})",
            role_of[a.as_str()],
            role_of[b.as_str()],
            scope
        );
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 500, rng_seed: proptest::test_runner::RngSeed::Fixed(2024), ..ProptestConfig::default() })]

    #[test]
    fn synthesized_plans_keep_order_cover_dependencies_and_pass_checks(
        before in shape(),
        after in shape(),
        alternative in shape(),
    ) {
        let folder = folder(&before, &after, &alternative);
        let coalition = form(&folder).expect("four ready robots for four roles");
        prop_assert_eq!(coalition.assignments.len(), 4);
        let plans = synthesize(&folder, &coalition);
        assert_tree_properties(&folder.mission.root, &plans, None)?;
        assert_tree_properties(&folder.alternatives[0].root, &plans, Some("alt"))?;
        if let Err(err) = check_plans(&folder, &plans) {
            return Err(TestCaseError::fail(err.to_string()));
        }
    }
}
