//! Coalition formation: one robot per managed role, a robot plays at most
//! one role per mission, all or nothing.
//!
//! Candidates for a role are the robots whose skills cover every task of the
//! role in the mission and in every alternative (plus, for the role of an
//! adaptable task, the skills of every trigger refining it). Each candidate is
//! estimated ([`crate::estimate`]); a bid is viable if the robot is ready,
//! fits the time bound and ends at or above the minimum battery.
//!
//! Assignment: **optimal** (the Hungarian algorithm, `pathfinding`'s
//! `kuhn_munkres`, over roles × candidate robots): among the assignments that
//! fill the most roles (a maximum matching, so a coalition is found whenever
//! one exists, and one robot never wins two roles), the one of least total
//! estimated time. Ties are deterministic: roles in name order, and equal
//! totals prefer smaller robot ids. A role left without a viable robot is
//! explained (missing skills, battery, not ready, taken by another role).

use std::collections::{BTreeMap, BTreeSet, HashMap};
use std::fmt;

use serde::Serialize;

use crate::estimate::{Demand, Estimate, Estimator, Unfit};
use crate::model::{MissionFolder, Task, TaskKind};
use crate::validate::{role_next_moves_after_adaptables, role_places_at_adaptables};

/// The robot chosen for a role, and the bid that won.
#[derive(Debug, Clone, PartialEq, Serialize, serde::Deserialize)]
pub struct Assignment {
    /// The robot id.
    pub robot: String,
    /// Its estimate for the role.
    pub estimate: Estimate,
    /// How many robots were viable for the role.
    pub viable: usize,
}

/// A formed coalition: managed role → robot (not-managed roles get none).
#[derive(Debug, Clone, Default, PartialEq, Serialize, serde::Deserialize)]
pub struct Coalition {
    /// By role name.
    pub assignments: BTreeMap<String, Assignment>,
}

impl Coalition {
    /// The robot playing `role`.
    pub fn robot_of(&self, role: &str) -> Option<&str> {
        self.assignments.get(role).map(|a| a.robot.as_str())
    }

    /// The role played by `robot`.
    pub fn role_of(&self, robot: &str) -> Option<&str> {
        self.assignments
            .iter()
            .find(|(_, a)| a.robot == robot)
            .map(|(r, _)| r.as_str())
    }

    /// role → robot id.
    pub fn roles(&self) -> BTreeMap<String, String> {
        self.assignments
            .iter()
            .map(|(role, a)| (role.clone(), a.robot.clone()))
            .collect()
    }
}

/// Why one role could not be filled.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RoleFailure {
    /// The role.
    pub role: String,
    /// Skills the role needs that no robot of the inventory has.
    pub skills_nobody_has: Vec<String>,
    /// Per robot of the inventory, why it does not play the role.
    pub robots: Vec<(String, Unfit)>,
}

impl fmt::Display for RoleFailure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "role `{}` has no robot", self.role)?;
        if !self.skills_nobody_has.is_empty() {
            write!(
                f,
                "; no robot has skill(s) {}",
                self.skills_nobody_has.join(", ")
            )?;
        }
        if self.robots.is_empty() {
            write!(f, "; robots.yaml lists no robot")?;
        }
        for (robot, why) in &self.robots {
            write!(f, "\n  - {robot}: {why}")?;
        }
        Ok(())
    }
}

/// No coalition exists: one explanation per role that could not be filled.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("no coalition: {}", .failures.iter().map(ToString::to_string).collect::<Vec<_>>().join("\n"))]
pub struct CoalitionError {
    /// One entry per failing role, by role name.
    pub failures: Vec<RoleFailure>,
}

/// The managed roles of a folder (mission and alternatives) with what each needs.
pub(crate) fn demands(
    folder: &MissionFolder,
    estimator: &mut Estimator<'_>,
) -> BTreeMap<String, Demand> {
    let mut managed: BTreeSet<&str> = folder
        .mission
        .roles
        .iter()
        .filter(|(_, r)| r.managed)
        .map(|(n, _)| n.as_str())
        .collect();
    for alt in &folder.alternatives {
        managed.extend(
            alt.roles
                .iter()
                .filter(|(_, r)| r.managed)
                .map(|(n, _)| n.as_str()),
        );
    }
    let main_leaves = leaves_by_role(&folder.mission.root);
    let alt_leaves: Vec<HashMap<&str, Vec<&Task>>> = folder
        .alternatives
        .iter()
        .map(|a| leaves_by_role(&a.root))
        .collect();
    let snapshots = role_places_at_adaptables(folder);
    let next_moves = role_next_moves_after_adaptables(folder);
    let adaptable_role: HashMap<&str, &str> = adaptables(&folder.mission.root);
    let mut out = BTreeMap::new();
    for role in managed {
        let mut skills = BTreeSet::new();
        let empty = Vec::new();
        let main_tasks = main_leaves.get(role).unwrap_or(&empty);
        add_skills(&mut skills, main_tasks);
        let main = estimator.segment(main_tasks, None);
        let mut demand = Demand::new(skills, main);
        for (alt, leaves) in folder.alternatives.iter().zip(&alt_leaves) {
            let evaluates = adaptable_role.get(alt.refines.as_str()) == Some(&role);
            let tasks = leaves.get(role);
            if tasks.is_none() && !evaluates {
                continue;
            }
            let start = snapshots
                .get(&alt.refines)
                .and_then(|s| s.get(role))
                .map(String::as_str);
            let trigger: &[String] = if evaluates { &alt.trigger.skills } else { &[] };
            let next = next_moves
                .get(&alt.refines)
                .and_then(|n| n.get(role))
                .copied();
            let share =
                estimator.alt_demand(&alt.refines, tasks.unwrap_or(&empty), start, next, trigger);
            demand.set_alternative(&alt.name, share);
        }
        out.insert(role.to_string(), demand);
    }
    out
}

fn add_skills(skills: &mut BTreeSet<String>, tasks: &[&Task]) {
    for task in tasks {
        if let TaskKind::Concrete {
            skill: Some(skill), ..
        } = &task.kind
        {
            skills.insert(skill.clone());
        }
    }
}

/// Leaf tasks grouped by role, depth-first order.
pub(crate) fn leaves_by_role(root: &Task) -> HashMap<&str, Vec<&Task>> {
    let mut out: HashMap<&str, Vec<&Task>> = HashMap::new();
    root.walk(&mut |t| {
        if let Some(role) = t.role() {
            out.entry(role).or_default().push(t);
        }
    });
    out
}

/// Adaptable task name → its role.
pub(crate) fn adaptables(root: &Task) -> HashMap<&str, &str> {
    let mut out = HashMap::new();
    root.walk(&mut |t| {
        if let TaskKind::Adaptable { role } = &t.kind {
            out.insert(t.name.as_str(), role.as_str());
        }
    });
    out
}

/// Forms the coalition for a folder (see the module docs for the rules).
pub fn form(folder: &MissionFolder) -> Result<Coalition, CoalitionError> {
    form_with(folder, optimal_assignment)
}

/// The old assignment (cheapest-first greedy, then augmenting paths), kept
/// only as the baseline `adaptask bench synthesis` compares the optimal one
/// with (`coalition_cost_vs_greedy`) and for a test. Not for use.
#[doc(hidden)]
pub fn form_greedy_baseline_for_bench(folder: &MissionFolder) -> Result<Coalition, CoalitionError> {
    form_with(folder, greedy_assignment_baseline)
}

/// Viable bids per role (by role name), cheapest first, ties by robot id:
/// (estimated time, robot index, estimate).
type Bids = [Vec<(f64, usize, Estimate)>];

/// An assignment strategy: fills `owner` (robot → role) and `granted`
/// (role → index into its bids).
type Strategy = fn(&MissionFolder, &[&String], &Bids, &mut [Option<usize>], &mut [Option<usize>]);

fn form_with(folder: &MissionFolder, strategy: Strategy) -> Result<Coalition, CoalitionError> {
    let _span = tracing::info_span!(
        "form_coalition",
        mission = %folder.mission.name,
        robots = folder.robots.len()
    )
    .entered();
    let mut estimator = Estimator::new(folder);
    let demands = demands(folder, &mut estimator);
    let roles: Vec<&String> = demands.keys().collect();
    // Viable bids per role, cheapest first (ties by robot id).
    let mut bids: Vec<Vec<(f64, usize, Estimate)>> = Vec::with_capacity(roles.len());
    for role in &roles {
        let demand = &demands[*role];
        let bits = estimator.demand_bits(demand);
        let mut viable: Vec<(f64, usize, Estimate)> = (0..folder.robots.len())
            .filter_map(|r| {
                estimator
                    .bid(r, demand, &bits)
                    .ok()
                    .map(|e| (e.time_s, r, e))
            })
            .collect();
        viable.sort_by(|a, b| {
            a.0.total_cmp(&b.0)
                .then_with(|| folder.robots[a.1].id.cmp(&folder.robots[b.1].id))
        });
        bids.push(viable);
    }
    let mut owner: Vec<Option<usize>> = vec![None; folder.robots.len()]; // robot → role
    let mut granted: Vec<Option<usize>> = vec![None; roles.len()]; // role → index into its bids
    strategy(folder, &roles, &bids, &mut owner, &mut granted);
    let mut coalition = Coalition::default();
    let mut failures = Vec::new();
    for (role, name) in roles.iter().enumerate() {
        match granted[role] {
            Some(i) => {
                let (_, robot, estimate) = bids[role][i];
                coalition.assignments.insert(
                    (*name).clone(),
                    Assignment {
                        robot: folder.robots[robot].id.clone(),
                        estimate,
                        viable: bids[role].len(),
                    },
                );
            }
            None => failures.push(explain(
                folder,
                &mut estimator,
                name,
                &demands[*name],
                &owner,
                &roles,
            )),
        }
    }
    if failures.is_empty() {
        tracing::debug!(coalition = ?coalition.roles(), "coalition formed");
        Ok(coalition)
    } else {
        let failing: Vec<&str> = failures.iter().map(|f| f.role.as_str()).collect();
        tracing::debug!(roles = ?failing, "no coalition");
        Err(CoalitionError { failures })
    }
}

/// The optimal assignment: the Hungarian algorithm (`pathfinding`'s
/// `kuhn_munkres`) over roles × candidate robots (robots with at least one
/// viable bid, by robot id), minimising the total estimated time.
///
/// Weights are negated costs in milliseconds, scaled past any sum of robot
/// ranks, plus the robot's rank by id, so equal totals prefer the smallest
/// sum of robot ranks (roles are rows in name order; the algorithm is
/// deterministic). A pair without a viable bid, and the
/// padding columns when robots are fewer than roles, weigh `-PENALTY`, larger
/// than any sum of real costs: the optimum first maximises the number of
/// viable pairs (a maximum matching, so a coalition is found whenever one
/// exists), then minimises their cost. Pairs assigned at the penalty are
/// dropped afterwards; their roles get the per-role failure explanation.
fn optimal_assignment(
    folder: &MissionFolder,
    roles: &[&String],
    bids: &Bids,
    owner: &mut [Option<usize>],
    granted: &mut [Option<usize>],
) {
    if roles.is_empty() {
        return;
    }
    // Candidate robots (columns), by id.
    let mut candidates: Vec<usize> = bids.iter().flatten().map(|b| b.1).collect();
    candidates.sort_by(|a, b| folder.robots[*a].id.cmp(&folder.robots[*b].id));
    candidates.dedup();
    let mut column_of = vec![usize::MAX; folder.robots.len()];
    for (c, &r) in candidates.iter().enumerate() {
        column_of[r] = c;
    }
    let columns = candidates.len().max(roles.len());
    // i128: costs × scale × penalty never overflow.
    let scale = (roles.len() * columns) as i128 + 1;
    let weight = |time_s: f64, column: usize| -> i128 {
        let ms = (time_s * 1000.0).round().max(0.0) as i128;
        ms * scale + column as i128
    };
    let max_cost = bids
        .iter()
        .flatten()
        .map(|b| weight(b.0, column_of[b.1]))
        .max()
        .unwrap_or(0);
    let penalty = (max_cost + 1) * (roles.len() as i128 + 1);
    let mut matrix = pathfinding::matrix::Matrix::new(roles.len(), columns, -penalty);
    for (role, list) in bids.iter().enumerate() {
        for &(time_s, robot, _) in list {
            let c = column_of[robot];
            matrix[(role, c)] = -weight(time_s, c);
        }
    }
    let (_, columns_of_roles) = pathfinding::kuhn_munkres::kuhn_munkres(&matrix);
    for (role, &c) in columns_of_roles.iter().enumerate() {
        let Some(&robot) = candidates.get(c) else {
            continue; // padding
        };
        if let Some(i) = bids[role].iter().position(|b| b.1 == robot) {
            granted[role] = Some(i);
            owner[robot] = Some(role);
        }
    }
}

/// Cheapest-first greedy, then an augmenting path for any role left empty:
/// a maximum matching, but not of least total cost. The bench's baseline only.
fn greedy_assignment_baseline(
    folder: &MissionFolder,
    roles: &[&String],
    bids: &Bids,
    owner: &mut [Option<usize>],
    granted: &mut [Option<usize>],
) {
    let mut all: Vec<(f64, usize, usize)> = Vec::new();
    for (role, list) in bids.iter().enumerate() {
        for (i, bid) in list.iter().enumerate() {
            all.push((bid.0, role, i));
        }
    }
    all.sort_by(|a, b| {
        a.0.total_cmp(&b.0)
            .then_with(|| roles[a.1].cmp(roles[b.1]))
            .then_with(|| {
                folder.robots[bids[a.1][a.2].1]
                    .id
                    .cmp(&folder.robots[bids[b.1][b.2].1].id)
            })
    });
    for (_, role, i) in all {
        let robot = bids[role][i].1;
        if granted[role].is_none() && owner[robot].is_none() {
            granted[role] = Some(i);
            owner[robot] = Some(role);
        }
    }
    for role in 0..roles.len() {
        if granted[role].is_none() {
            let mut visited = vec![false; folder.robots.len()];
            augment(role, bids, owner, granted, &mut visited);
        }
    }
}

/// Kuhn's augmenting path from `role`, trying its cheapest robots first.
fn augment(
    role: usize,
    bids: &Bids,
    owner: &mut [Option<usize>],
    granted: &mut [Option<usize>],
    visited: &mut [bool],
) -> bool {
    for (i, &(_, robot, _)) in bids[role].iter().enumerate() {
        if visited[robot] {
            continue;
        }
        visited[robot] = true;
        let free = match owner[robot] {
            None => true,
            Some(other) => augment(other, bids, owner, granted, visited),
        };
        if free {
            owner[robot] = Some(role);
            granted[role] = Some(i);
            return true;
        }
    }
    false
}

fn explain(
    folder: &MissionFolder,
    estimator: &mut Estimator<'_>,
    role: &str,
    demand: &Demand,
    owner: &[Option<usize>],
    roles: &[&String],
) -> RoleFailure {
    let bits = estimator.demand_bits(demand);
    let skills_nobody_has = demand
        .skills
        .iter()
        .filter(|s| !folder.robots.iter().any(|r| r.skills.contains(s)))
        .cloned()
        .collect();
    let robots = (0..folder.robots.len())
        .map(|r| {
            let why = match estimator.bid(r, demand, &bits) {
                Err(unfit) => unfit,
                Ok(_) => Unfit::TakenBy {
                    role: owner[r].map(|o| roles[o].clone()).unwrap_or_default(),
                },
            };
            (folder.robots[r].id.clone(), why)
        })
        .collect();
    RoleFailure {
        role: role.to_string(),
        skills_nobody_has,
        robots,
    }
}

/// Recruits a robot for a role a new alternative brings: the cheapest viable
/// bid for `demand` among robots outside the coalition (ties by robot id).
pub(crate) fn recruit_for(
    folder: &MissionFolder,
    estimator: &mut Estimator<'_>,
    coalition: &Coalition,
    role: &str,
    demand: &Demand,
) -> Result<Assignment, RoleFailure> {
    let bits = estimator.demand_bits(demand);
    let taken: HashMap<&str, &str> = coalition
        .assignments
        .iter()
        .map(|(r, a)| (a.robot.as_str(), r.as_str()))
        .collect();
    let mut best: Option<(usize, Estimate)> = None;
    let mut viable = 0;
    let mut reasons = Vec::new();
    for r in 0..folder.robots.len() {
        let id = folder.robots[r].id.as_str();
        match estimator.bid(r, demand, &bits) {
            Ok(estimate) => {
                if let Some(other) = taken.get(id) {
                    reasons.push((
                        id.to_string(),
                        Unfit::TakenBy {
                            role: (*other).to_string(),
                        },
                    ));
                    continue;
                }
                viable += 1;
                let better = best.as_ref().is_none_or(|(b, e)| {
                    estimate
                        .time_s
                        .total_cmp(&e.time_s)
                        .then_with(|| id.cmp(&folder.robots[*b].id))
                        .is_lt()
                });
                if better {
                    best = Some((r, estimate));
                }
            }
            Err(unfit) => reasons.push((id.to_string(), unfit)),
        }
    }
    match best {
        Some((r, estimate)) => Ok(Assignment {
            robot: folder.robots[r].id.clone(),
            estimate,
            viable,
        }),
        None => Err(RoleFailure {
            role: role.to_string(),
            skills_nobody_has: demand
                .skills
                .iter()
                .filter(|s| !folder.robots.iter().any(|r| r.skills.contains(s)))
                .cloned()
                .collect(),
            robots: reasons,
        }),
    }
}
