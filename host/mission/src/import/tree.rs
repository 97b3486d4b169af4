//! Checking the flat node graph and building the imported task tree.

use std::collections::{BTreeMap, BTreeSet, HashMap, HashSet};

use super::ImportOptions;
use super::raw::{NodeType, RawNode};
use crate::load::MAX_TASK_DEPTH;

/// The id of the root node.
const ROOT_ID: &str = "0";

/// A task of the imported tree (names already sanitized and unique).
#[derive(Debug, Clone, PartialEq)]
pub(super) enum Task {
    /// A task refined by one method.
    Abstract {
        name: String,
        method: String,
        /// `true` for the unordered method of a joint action.
        unordered: bool,
        subtasks: Vec<Task>,
    },
    /// A concrete task of one role.
    Leaf {
        name: String,
        role: String,
        /// `None` for a not-managed role.
        skill: Option<String>,
        /// `place`, then `location_2`, ... in the action's order.
        params: Vec<(String, String)>,
        /// For a not-managed role: the derived event `<task>-done`
        /// (the JSON names no events).
        done_when: Option<String>,
    },
}

/// A role of the imported mission.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Role {
    /// The agent's name in the JSON.
    pub agent: String,
    /// Played by a robot.
    pub managed: bool,
    /// Skills of the role's tasks (empty for not-managed roles).
    pub skills: BTreeSet<String>,
}

/// A skill used by the imported mission.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Skill {
    /// The action name it was made from.
    pub action: String,
    /// Every use names a place and the name looks like motion: navigation cost.
    pub navigation: bool,
}

/// Everything the emitter needs.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Mission {
    pub name: String,
    pub root: Task,
    pub roles: BTreeMap<String, Role>,
    pub skills: BTreeMap<String, Skill>,
    /// Sanitized place name → the location name in the JSON.
    pub places: BTreeMap<String, String>,
    /// Agents named only on tasks or methods, never on an action.
    pub agents_without_actions: BTreeSet<String>,
    /// The derived events of the not-managed roles' tasks, in tree order.
    pub events: Vec<String>,
}

/// A structural problem, located by node id and JSON path.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Problem {
    pub node_id: String,
    pub path: String,
    pub message: String,
}

fn problem(node_id: &str, path: String, message: String) -> Problem {
    Problem {
        node_id: node_id.to_owned(),
        path,
        message,
    }
}

/// Builds the task tree from the root `"0"`, checking that the nodes form one tree.
pub(super) fn build(
    nodes: &BTreeMap<String, RawNode>,
    options: &ImportOptions,
) -> Result<Mission, Problem> {
    let root = nodes.get(ROOT_ID).ok_or_else(|| {
        problem(
            ROOT_ID,
            "$".into(),
            format!(
                "no root node: the flat iHTN form has its root task under the key \"{ROOT_ID}\""
            ),
        )
    })?;
    if root.node_type != NodeType::Task {
        return Err(problem(
            ROOT_ID,
            format!("$[\"{ROOT_ID}\"].type"),
            format!("the root must be a task, found {:?}", root.node_type),
        ));
    }
    let mut builder = Builder {
        nodes,
        options,
        visited: BTreeSet::new(),
        names: HashSet::new(),
        roles: BTreeMap::new(),
        role_agents: HashMap::new(),
        skills: BTreeMap::new(),
        places: BTreeMap::new(),
        events: Vec::new(),
    };
    builder.visited.insert(ROOT_ID.to_owned());
    let root_task = builder.task(ROOT_ID, 1)?;
    if let Some(id) = nodes.keys().find(|id| !builder.visited.contains(*id)) {
        return Err(problem(
            id,
            format!("$[\"{id}\"]"),
            format!(
                "node \"{id}\" is not reachable from the root \"{ROOT_ID}\": list it in its parent's children or remove it"
            ),
        ));
    }
    let named: BTreeSet<String> = nodes
        .values()
        .flat_map(|node| node.agents.iter().cloned())
        .collect();
    let acting: BTreeSet<String> = builder.roles.values().map(|r| r.agent.clone()).collect();
    Ok(Mission {
        name: options.name.clone(),
        root: root_task,
        roles: builder.roles,
        skills: builder.skills,
        places: builder.places,
        agents_without_actions: named.difference(&acting).cloned().collect(),
        events: builder.events,
    })
}

struct Builder<'a> {
    nodes: &'a BTreeMap<String, RawNode>,
    options: &'a ImportOptions,
    visited: BTreeSet<String>,
    /// Task names handed out so far.
    names: HashSet<String>,
    roles: BTreeMap<String, Role>,
    /// Sanitized role name → agent, to catch two agents with one role name.
    role_agents: HashMap<String, String>,
    skills: BTreeMap<String, Skill>,
    places: BTreeMap<String, String>,
    /// Derived events (`<task>-done`) handed out so far, in tree order.
    events: Vec<String>,
}

impl Builder<'_> {
    /// A unique task name from `base`: `base`, then `base_2`, `base_3`, ...
    fn unique(&mut self, base: String) -> String {
        if self.names.insert(base.clone()) {
            return base;
        }
        let mut n = 2;
        loop {
            let candidate = format!("{base}_{n}");
            if self.names.insert(candidate.clone()) {
                return candidate;
            }
            n += 1;
        }
    }

    /// The children of `id`, each checked to exist, to name `id` as its
    /// parent, and to be seen for the first time.
    fn children(&mut self, id: &str) -> Result<Vec<String>, Problem> {
        let nodes = self.nodes;
        let node = &nodes[id];
        let mut ids = Vec::with_capacity(node.children.len());
        for (index, child) in node.children.iter().enumerate() {
            let path = format!("$[\"{id}\"].children[{index}]");
            let Some(child_node) = nodes.get(child) else {
                return Err(problem(
                    id,
                    path,
                    format!("child \"{child}\" is not a node of the file"),
                ));
            };
            if child_node.parent != id {
                return Err(problem(
                    child,
                    format!("$[\"{child}\"].parent"),
                    format!(
                        "node \"{child}\" is a child of \"{id}\" but names \"{}\" as its parent",
                        child_node.parent
                    ),
                ));
            }
            if !self.visited.insert(child.clone()) {
                return Err(problem(
                    id,
                    path,
                    format!(
                        "node \"{child}\" is reached twice (a cycle or a shared child): an iHTN is a tree"
                    ),
                ));
            }
            ids.push(child.clone());
        }
        Ok(ids)
    }

    /// A task node at task level `level` (the root is 1): its one method,
    /// whose children become the subtasks. A mission folder allows at most
    /// [`MAX_TASK_DEPTH`] levels, so deeper trees are refused before the
    /// recursion can go on.
    fn task(&mut self, id: &str, level: usize) -> Result<Task, Problem> {
        let nodes = self.nodes;
        let node = &nodes[id];
        if level > MAX_TASK_DEPTH {
            return Err(too_deep(id, &node.name, level));
        }
        match node.node_type {
            NodeType::Action => return self.action(id, level),
            NodeType::Method => {
                return Err(problem(
                    id,
                    format!("$[\"{id}\"].type"),
                    format!(
                        "method \"{}\" stands where a task or action is expected: a method's parent must be a task",
                        node.name
                    ),
                ));
            }
            NodeType::Task => {}
        }
        let name = self.unique(sanitize(&node.name));
        let methods = self.children(id)?;
        let [method_id] = methods.as_slice() else {
            return Err(problem(
                id,
                format!("$[\"{id}\"].children"),
                format!(
                    "task \"{}\" has {} children: an iHTN task is refined by exactly one method",
                    node.name,
                    methods.len()
                ),
            ));
        };
        let method_id = method_id.clone();
        let method = &nodes[&method_id];
        if method.node_type != NodeType::Method {
            return Err(problem(
                &method_id,
                format!("$[\"{method_id}\"].type"),
                format!(
                    "the child of task \"{}\" must be a method, found {:?} \"{}\"",
                    node.name, method.node_type, method.name
                ),
            ));
        }
        let method_name = sanitize(&method.name);
        let sub_ids = self.children(&method_id)?;
        if sub_ids.is_empty() {
            return Err(problem(
                &method_id,
                format!("$[\"{method_id}\"].children"),
                format!(
                    "method \"{}\" has no children: give it at least one task or action",
                    method.name
                ),
            ));
        }
        let subtasks = sub_ids
            .iter()
            .map(|sub| self.task(sub, level + 1))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Task::Abstract {
            name,
            method: method_name,
            unordered: false,
            subtasks,
        })
    }

    /// An action at task level `level`: one concrete task, or a joint task
    /// with one part per agent (one level further down).
    fn action(&mut self, id: &str, level: usize) -> Result<Task, Problem> {
        let nodes = self.nodes;
        let node = &nodes[id];
        if !node.children.is_empty() {
            return Err(problem(
                id,
                format!("$[\"{id}\"].children"),
                format!("action \"{}\" has children: actions are leaves", node.name),
            ));
        }
        if node.agents.is_empty() {
            return Err(problem(
                id,
                format!("$[\"{id}\"].agents"),
                format!(
                    "action \"{}\" has no agents: name who performs it",
                    node.name
                ),
            ));
        }
        let skill = sanitize(&node.name);
        let mut base = skill.clone();
        if let Some(first) = node.locations.first() {
            base = format!("{base}_{}", sanitize(first));
        }
        let mut params = Vec::new();
        for (index, location) in node.locations.iter().enumerate() {
            let place = sanitize(location);
            self.places.insert(place.clone(), location.clone());
            let key = if index == 0 {
                "place".to_owned()
            } else {
                format!("location_{}", index + 1)
            };
            params.push((key, place));
        }
        let navigation = looks_like_motion(&skill) && !node.locations.is_empty();
        let mut roles = Vec::with_capacity(node.agents.len());
        for (index, agent) in node.agents.iter().enumerate() {
            roles.push(self.role(id, index, agent)?);
        }
        let leaf = |this: &mut Self, name: String, role: &String| {
            let managed = this.roles[role].managed;
            if managed {
                this.roles
                    .get_mut(role)
                    .map(|r| r.skills.insert(skill.clone()));
                let entry = this.skills.entry(skill.clone()).or_insert(Skill {
                    action: node.name.clone(),
                    navigation,
                });
                entry.navigation &= navigation;
            }
            let done_when = (!managed).then(|| derived_event(&name));
            this.events.extend(done_when.clone());
            Task::Leaf {
                name,
                role: role.clone(),
                skill: managed.then(|| skill.clone()),
                params: params.clone(),
                done_when,
            }
        };
        if let [role] = roles.as_slice() {
            let name = self.unique(base);
            return Ok(leaf(self, name, role));
        }
        if level == MAX_TASK_DEPTH {
            return Err(too_deep(id, &node.name, level + 1));
        }
        let name = self.unique(base.clone());
        let mut parts = Vec::with_capacity(roles.len());
        for role in &roles {
            let part = self.unique(format!("{base}_{role}"));
            parts.push(leaf(self, part, role));
        }
        Ok(Task::Abstract {
            name,
            method: format!("m_{base}"),
            unordered: true,
            subtasks: parts,
        })
    }

    /// The role of `agent`, created on first use.
    fn role(&mut self, id: &str, index: usize, agent: &str) -> Result<String, Problem> {
        let name = sanitize(agent);
        match self.role_agents.get(&name) {
            Some(known) if known != agent => {
                return Err(problem(
                    id,
                    format!("$[\"{id}\"].agents[{index}]"),
                    format!(
                        "agents \"{known}\" and \"{agent}\" both become role `{name}`: rename one of them"
                    ),
                ));
            }
            Some(_) => {}
            None => {
                self.role_agents.insert(name.clone(), agent.to_owned());
                self.roles.insert(
                    name.clone(),
                    Role {
                        agent: agent.to_owned(),
                        managed: self.options.is_managed(agent),
                        skills: BTreeSet::new(),
                    },
                );
            }
        }
        Ok(name)
    }
}

/// The problem of a node whose task would be at `level`, beyond the limit.
fn too_deep(id: &str, name: &str, level: usize) -> Problem {
    problem(
        id,
        format!("$[\"{id}\"]"),
        format!(
            "\"{name}\" would be a task at level {level}, beyond the mission format's limit of {MAX_TASK_DEPTH} levels of tasks (a joint action adds one level): flatten the tree"
        ),
    )
}

/// The derived completion event of a human task: its (unique) name in
/// kebab-case plus `-done`, e.g. `deposit_room_2` → `deposit-room-2-done`.
fn derived_event(task: &str) -> String {
    let words: Vec<&str> = task.split('_').filter(|w| !w.is_empty()).collect();
    format!("{}-done", words.join("-"))
}

/// Whether a skill name looks like motion to a place (navigation cost).
fn looks_like_motion(skill: &str) -> bool {
    ["nav", "move", "goto", "go_to", "drive"]
        .iter()
        .any(|word| skill.starts_with(word))
}

/// A mission-folder identifier from a JSON name: `GetFood` → `get_food`,
/// `PC Room 2` → `pc_room_2`, `wait-for-food` → `wait_for_food`. Names that
/// would start with a digit get an `n_` prefix.
pub(super) fn sanitize(name: &str) -> String {
    let mut out = String::with_capacity(name.len() + 4);
    let mut previous: Option<char> = None;
    for c in name.chars() {
        if c.is_ascii_alphanumeric() {
            let boundary = c.is_ascii_uppercase()
                && previous.is_some_and(|p| p.is_ascii_lowercase() || p.is_ascii_digit());
            if boundary && !out.ends_with('_') {
                out.push('_');
            }
            out.push(c.to_ascii_lowercase());
        } else if !out.is_empty() && !out.ends_with('_') {
            out.push('_');
        }
        previous = Some(c);
    }
    while out.ends_with('_') {
        out.pop();
    }
    if out.is_empty() || out.starts_with(|c: char| c.is_ascii_digit()) {
        out.insert_str(0, "n_");
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sanitize_makes_snake_case_identifiers() {
        assert_eq!(sanitize("GetFood"), "get_food");
        assert_eq!(sanitize("PC Room 2"), "pc_room_2");
        assert_eq!(sanitize("wait-for-food"), "wait_for_food");
        assert_eq!(sanitize("ROOT_M"), "root_m");
        assert_eq!(
            sanitize("PickDishesTwoRobotsAtLocation"),
            "pick_dishes_two_robots_at_location"
        );
        assert_eq!(sanitize("2nd floor"), "n_2nd_floor");
        assert_eq!(sanitize("--"), "n_");
    }

    #[test]
    fn derived_events_are_kebab_case() {
        assert_eq!(derived_event("deposit_room_2"), "deposit-room-2-done");
        assert_eq!(derived_event("n_"), "n-done");
        assert!(crate::convert::is_kebab_case(&derived_event(&sanitize(
            "Wait For Human_2"
        ))));
    }
}
