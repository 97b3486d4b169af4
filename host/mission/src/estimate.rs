//! Cost estimation of a robot playing a role (MissionControl's bids): task by
//! task, navigation = shortest route length from where the robot is / its max
//! speed, other skills their constant duration; energy = time × the skill's
//! `energy_per_s`.
//!
//! A role's work is summarised once as [`Segment`]s (its main-plan tasks, and
//! its tasks in each alternative); only the first move of a segment that
//! starts at the robot depends on the robot, so a bid costs O(segments).

use std::collections::{BTreeMap, BTreeSet, HashMap};

use serde::Serialize;

use crate::map::Map;
use crate::model::{Cost, MissionFolder, Pose, Robot, RobotState, Task, TaskKind};
use crate::routes::RouteLengths;
use crate::validate::start_place;

/// A robot's estimated share of the mission in a role.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, serde::Deserialize)]
pub struct Estimate {
    /// Estimated time in seconds (main tasks + the longest alternative of each adaptable task + trigger evaluations).
    pub time_s: f64,
    /// Estimated battery use in percent.
    pub energy_pct: f64,
    /// Battery left at the end, in percent.
    pub end_battery_pct: f64,
}

/// Why a robot cannot play a role.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "snake_case", tag = "reason")]
pub enum Unfit {
    /// The robot is not `ready`.
    NotReady {
        /// Its state.
        state: RobotState,
    },
    /// The robot lacks skills the role needs.
    MissingSkills {
        /// The skills it lacks.
        skills: Vec<String>,
    },
    /// A place of the role cannot be reached from the robot's position.
    Unreachable {
        /// The place.
        place: String,
        /// Where the robot is.
        from: String,
    },
    /// The estimate exceeds the mission's time bound.
    TooSlow {
        /// Estimated seconds.
        time_s: f64,
        /// The bound.
        bound_s: f64,
    },
    /// The robot would end below the minimum battery.
    LowBattery {
        /// Estimated battery at the end, percent.
        end_pct: f64,
        /// The mission's minimum, percent.
        min_pct: f64,
    },
    /// The robot fits but won another role (a robot plays at most one role).
    TakenBy {
        /// The role it plays.
        role: String,
    },
}

impl std::fmt::Display for Unfit {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Unfit::NotReady { state } => write!(f, "not ready ({state})"),
            Unfit::MissingSkills { skills } => write!(f, "lacks skill(s) {}", skills.join(", ")),
            Unfit::Unreachable { place, from } => {
                write!(f, "cannot reach `{place}` from `{from}` (no route)")
            }
            Unfit::TooSlow { time_s, bound_s } => write!(
                f,
                "would need {time_s:.1} s, over the {bound_s:.1} s time bound by {:.1} s",
                time_s - bound_s
            ),
            Unfit::LowBattery { end_pct, min_pct } => write!(
                f,
                "would end at {end_pct:.1} % battery, {:.1} % short of the {min_pct:.1} % minimum",
                min_pct - end_pct
            ),
            Unfit::TakenBy { role } => write!(
                f,
                "fits, but plays role `{role}` (a robot plays at most one role)"
            ),
        }
    }
}

/// A role's consecutive tasks in one plan (main, or one alternative).
#[derive(Debug, Clone, Default)]
pub(crate) struct Segment {
    /// The first navigation target when the segment starts wherever the robot is, with its energy rate.
    from_robot: Option<(usize, f64)>,
    /// Robot-independent navigation length, metres.
    nav_len: f64,
    /// Σ length × energy rate over those navigations.
    nav_energy_len: f64,
    /// Σ constant durations, seconds.
    const_time: f64,
    /// Σ constant duration × energy rate.
    const_energy: f64,
    /// A leg with no route: (from, to).
    unreachable: Option<(String, String)>,
    /// The last navigation target: where the segment leaves the robot.
    end: Option<usize>,
}

/// Everything a role needs from its robot, kept per alternative so a running
/// mission can add or drop one alternative's share without recomputing the rest.
#[derive(Debug, Clone, Default)]
pub(crate) struct Demand {
    /// Skills of the role's main-plan tasks.
    main_skills: BTreeSet<String>,
    /// The role's main-plan tasks.
    main: Segment,
    /// Per alternative the role takes part in (or evaluates the trigger of).
    alternatives: BTreeMap<String, AltDemand>,
    /// All required skills (main, alternatives, triggers).
    pub skills: BTreeSet<String>,
}

/// A role's share of one alternative.
#[derive(Debug, Clone, Default)]
pub(crate) struct AltDemand {
    /// The adaptable task the alternative refines: the worst alternative of
    /// each adaptable task is charged, summed over the tasks.
    refines: String,
    /// Skills of its tasks and, for the adaptable task's role, of the trigger.
    pub skills: BTreeSet<String>,
    /// Its tasks, plus the change to the role's next main-plan leg when the
    /// alternative leaves the robot elsewhere than the main tree does.
    segment: Segment,
    /// One evaluation of the trigger (adaptable task's role only).
    trigger: Segment,
}

impl Demand {
    /// A demand from the main-plan tasks only.
    pub(crate) fn new(main_skills: BTreeSet<String>, main: Segment) -> Self {
        Demand {
            skills: main_skills.clone(),
            main_skills,
            main,
            alternatives: BTreeMap::new(),
        }
    }

    /// Adds (or replaces) an alternative's share.
    pub(crate) fn set_alternative(&mut self, name: &str, share: AltDemand) {
        self.alternatives.insert(name.to_string(), share);
        self.refresh_skills();
    }

    /// Drops an alternative's share.
    pub(crate) fn remove_alternative(&mut self, name: &str) {
        if self.alternatives.remove(name).is_some() {
            self.refresh_skills();
        }
    }

    fn refresh_skills(&mut self) {
        let mut skills = self.main_skills.clone();
        for share in self.alternatives.values() {
            skills.extend(share.skills.iter().cloned());
        }
        self.skills = skills;
    }
}

/// Builds demands and estimates bids for one folder.
pub(crate) struct Estimator<'a> {
    folder: &'a MissionFolder,
    routes: RouteLengths,
    skill_index: HashMap<&'a str, usize>,
    words: usize,
    /// Per robot: skill bitset, start place index, straight-line offset to it.
    robots: Vec<Option<RobotFacts>>,
}

#[derive(Clone)]
struct RobotFacts {
    skills: Vec<u64>,
    start: Option<(usize, String, f64)>,
}

impl<'a> Estimator<'a> {
    pub(crate) fn new(folder: &'a MissionFolder) -> Self {
        let routes = RouteLengths::new(&folder.map);
        let skill_index: HashMap<&str, usize> = folder
            .skills
            .keys()
            .enumerate()
            .map(|(i, s)| (s.as_str(), i))
            .collect();
        let words = skill_index.len().div_ceil(64).max(1);
        // Robot facts are computed on first use: a running mission re-estimates few robots.
        let robots = vec![None; folder.robots.len()];
        Estimator {
            folder,
            routes,
            skill_index,
            words,
            robots,
        }
    }

    /// A robot's skill bitset and start, computed once.
    fn facts(&mut self, robot: usize) -> &RobotFacts {
        let (folder, routes, index, words) =
            (self.folder, &self.routes, &self.skill_index, self.words);
        self.robots[robot].get_or_insert_with(|| {
            let r = &folder.robots[robot];
            RobotFacts {
                skills: bitset(index, words, r.skills.iter().map(String::as_str)),
                start: robot_start(&folder.map, routes, r),
            }
        })
    }

    /// A segment from a role's tasks in order, starting at `start` (a place) or at the robot.
    pub(crate) fn segment(&mut self, tasks: &[&Task], start: Option<&str>) -> Segment {
        let mut segment = Segment::default();
        let mut at = start.and_then(|s| self.routes.place(s));
        for task in tasks {
            let TaskKind::Concrete {
                skill: Some(skill), ..
            } = &task.kind
            else {
                continue;
            };
            let Some(descriptor) = self.folder.skills.get(skill) else {
                continue;
            };
            let rate = descriptor.energy_per_s;
            match descriptor.cost {
                Cost::ConstantS(s) => {
                    segment.const_time += s;
                    segment.const_energy += s * rate;
                }
                Cost::Navigation => {
                    let Some(target) = self
                        .folder
                        .navigation_target(task)
                        .and_then(|p| self.routes.place(p))
                    else {
                        continue;
                    };
                    match at {
                        None => segment.from_robot = Some((target, rate)),
                        Some(from) => match self.routes.length(from, target) {
                            Some(len) => {
                                segment.nav_len += len;
                                segment.nav_energy_len += len * rate;
                            }
                            None => {
                                if segment.unreachable.is_none() {
                                    segment.unreachable =
                                        Some((self.place_name(from), self.place_name(target)));
                                }
                            }
                        },
                    }
                    at = Some(target);
                    segment.end = Some(target);
                }
            }
        }
        segment
    }

    fn place_name(&self, index: usize) -> String {
        self.folder
            .map
            .places
            .keys()
            .nth(index)
            .cloned()
            .unwrap_or_default()
    }

    /// The constant cost of evaluating triggers needing `skills`, once each.
    pub(crate) fn trigger_segment(&self, skills: &[&String]) -> Segment {
        let mut segment = Segment::default();
        for skill in skills {
            if let Some(d) = self.folder.skills.get(skill.as_str())
                && let Cost::ConstantS(s) = d.cost
            {
                segment.const_time += s;
                segment.const_energy += s * d.energy_per_s;
            }
        }
        segment
    }

    /// A role's share of an alternative of adaptable task `refines`: its tasks
    /// there (starting at `start`, or at the robot) and, if it evaluates the
    /// trigger, the trigger's skills.
    ///
    /// `next` is the role's first navigation task after the adaptable task in
    /// the main tree. The main segment costs that leg from `start` (the role's
    /// last main-tree place); when the alternative leaves the robot elsewhere,
    /// the share carries the difference, so the alternative's cost includes
    /// the real leg from where it ends. (When the role has no main-tree place
    /// before the adaptable task, the leg stays costed from the robot's start.)
    pub(crate) fn alt_demand(
        &mut self,
        refines: &str,
        tasks: &[&Task],
        start: Option<&str>,
        next: Option<&Task>,
        trigger_skills: &[String],
    ) -> AltDemand {
        let mut skills: BTreeSet<String> = tasks
            .iter()
            .filter_map(|t| match &t.kind {
                TaskKind::Concrete {
                    skill: Some(skill), ..
                } => Some(skill.clone()),
                _ => None,
            })
            .collect();
        skills.extend(trigger_skills.iter().cloned());
        let refs: Vec<&String> = trigger_skills.iter().collect();
        let mut segment = self.segment(tasks, start);
        self.reroute_next_leg(&mut segment, start, next);
        AltDemand {
            refines: refines.to_string(),
            skills,
            segment,
            trigger: self.trigger_segment(&refs),
        }
    }

    /// Adds to `segment` (an alternative's tasks) the difference between the
    /// next main-plan leg from where the segment ends and the same leg from
    /// `start`, as the main segment costs it.
    fn reroute_next_leg(
        &mut self,
        segment: &mut Segment,
        start: Option<&str>,
        next: Option<&Task>,
    ) {
        let (Some(end), Some(start), Some(next)) =
            (segment.end, start.and_then(|s| self.routes.place(s)), next)
        else {
            return;
        };
        if end == start || segment.unreachable.is_some() {
            return;
        }
        let Some(target) = self
            .folder
            .navigation_target(next)
            .and_then(|p| self.routes.place(p))
        else {
            return;
        };
        let rate = match &next.kind {
            TaskKind::Concrete {
                skill: Some(skill), ..
            } => self
                .folder
                .skills
                .get(skill)
                .map_or(0.0, |d| d.energy_per_s),
            _ => 0.0,
        };
        let Some(from_end) = self.routes.length(end, target) else {
            segment.unreachable = Some((self.place_name(end), self.place_name(target)));
            return;
        };
        // The main segment's leg; when it has no route the main segment reports it.
        let from_start = self.routes.length(start, target).unwrap_or(0.0);
        let delta = from_end - from_start;
        segment.nav_len += delta;
        segment.nav_energy_len += delta * rate;
    }

    /// The skill bitset of a demand.
    pub(crate) fn demand_bits(&self, demand: &Demand) -> Vec<u64> {
        bitset(
            &self.skill_index,
            self.words,
            demand.skills.iter().map(String::as_str),
        )
    }

    /// Estimates robot `robot` (index into the folder's robots) playing a role.
    pub(crate) fn bid(
        &mut self,
        robot: usize,
        demand: &Demand,
        demand_bits: &[u64],
    ) -> Result<Estimate, Unfit> {
        let spec = &self.folder.robots[robot];
        if spec.state != RobotState::Ready {
            return Err(Unfit::NotReady { state: spec.state });
        }
        let facts = self.facts(robot);
        if demand_bits
            .iter()
            .zip(&facts.skills)
            .any(|(need, has)| need & !has != 0)
        {
            let skills = demand
                .skills
                .iter()
                .filter(|s| !spec.skills.contains(s))
                .cloned()
                .collect();
            return Err(Unfit::MissingSkills { skills });
        }
        let mut time = 0.0;
        let mut energy = 0.0;
        let main = self.cost(robot, &demand.main)?;
        time += main.0;
        energy += main.1;
        // Per adaptable task, its worst alternative by time and, separately,
        // by energy (the robot runs one alternative of each task, unknown in
        // advance); summed over the adaptable tasks. An alternative without
        // the role costs it nothing, hence the 0 floor. Every trigger is
        // evaluated once.
        let mut worst: BTreeMap<&str, (f64, f64)> = BTreeMap::new();
        for share in demand.alternatives.values() {
            let cost = self.cost(robot, &share.segment)?;
            let w = worst.entry(share.refines.as_str()).or_insert((0.0, 0.0));
            w.0 = w.0.max(cost.0);
            w.1 = w.1.max(cost.1);
            time += share.trigger.const_time;
            energy += share.trigger.const_energy;
        }
        for (t, e) in worst.values() {
            time += t;
            energy += e;
        }
        let end = spec.battery - energy;
        let limits = self.folder.mission.limits;
        if let Some(bound) = limits.time_bound_s
            && time > bound
        {
            return Err(Unfit::TooSlow {
                time_s: time,
                bound_s: bound,
            });
        }
        if let Some(min) = limits.min_battery_pct
            && end < min
        {
            return Err(Unfit::LowBattery {
                end_pct: end,
                min_pct: min,
            });
        }
        Ok(Estimate {
            time_s: time,
            energy_pct: energy,
            end_battery_pct: end,
        })
    }

    fn cost(&mut self, robot: usize, segment: &Segment) -> Result<(f64, f64), Unfit> {
        if let Some((from, to)) = &segment.unreachable {
            return Err(Unfit::Unreachable {
                place: to.clone(),
                from: from.clone(),
            });
        }
        let speed = self.folder.robots[robot].max_speed;
        let mut len = segment.nav_len;
        let mut energy_len = segment.nav_energy_len;
        if let Some((target, rate)) = segment.from_robot {
            let Some((start, start_name, offset)) = &self.facts(robot).start else {
                return Err(Unfit::Unreachable {
                    place: self.place_name(target),
                    from: "an unknown position".into(),
                });
            };
            let (start, start_name, offset) = (*start, start_name.clone(), *offset);
            // Undirected graph: one Dijkstra from the target serves every robot.
            let Some(d) = self.routes.length(target, start) else {
                return Err(Unfit::Unreachable {
                    place: self.place_name(target),
                    from: start_name,
                });
            };
            len += d + offset;
            energy_len += (d + offset) * rate;
        }
        Ok((
            len / speed + segment.const_time,
            energy_len / speed + segment.const_energy,
        ))
    }
}

fn bitset<'s>(
    index: &HashMap<&str, usize>,
    words: usize,
    names: impl Iterator<Item = &'s str>,
) -> Vec<u64> {
    let mut bits = vec![0u64; words];
    for name in names {
        if let Some(&i) = index.get(name) {
            bits[i / 64] |= 1 << (i % 64);
        }
    }
    bits
}

/// Where a robot starts: the place it is at, or the nearest place plus the
/// straight-line distance to it.
fn robot_start(map: &Map, routes: &RouteLengths, robot: &Robot) -> Option<(usize, String, f64)> {
    let place = start_place(map, &robot.pose)?;
    let index = routes.place(place)?;
    let offset = match &robot.pose {
        Pose::Place { .. } => 0.0,
        Pose::Coordinates { x, y, .. } => {
            let p = map.places.get(place)?;
            ((p.x - x).powi(2) + (p.y - y).powi(2)).sqrt()
        }
    };
    Some((index, place.to_string(), offset))
}
