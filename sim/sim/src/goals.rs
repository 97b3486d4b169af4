//! A goal script: per robot, places to drive to in order, with a dwell time
//! at each (so that people's actions can happen), issued as commands.

use std::collections::{BTreeMap, VecDeque};

use adaptask_sim_ipc::{CommandKind, NavStatus, RobotCommand};

use crate::world::World;

/// What happened to a robot's goals.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum GoalOutcome {
    /// Goals still pending.
    Running,
    /// Every goal reached.
    Done,
    /// A goal failed; the rest were dropped.
    Failed {
        /// The goal.
        place: String,
        /// Why.
        status: NavStatus,
    },
}

#[derive(Debug)]
struct Queue {
    pending: VecDeque<String>,
    current: Option<String>,
    dwell_left: u64,
    outcome: GoalOutcome,
}

/// Goals per robot.
#[derive(Debug, Default)]
pub struct GoalScript {
    queues: BTreeMap<String, Queue>,
    dwell_steps: u64,
    seq: u64,
}

impl GoalScript {
    /// An empty script waiting `dwell_steps` after each arrival.
    pub fn new(dwell_steps: u64) -> Self {
        Self {
            queues: BTreeMap::new(),
            dwell_steps,
            seq: 1_000_000,
        }
    }

    /// Appends a goal for `robot`.
    pub fn push(&mut self, robot: &str, place: &str) {
        self.queues
            .entry(robot.to_string())
            .or_insert_with(|| Queue {
                pending: VecDeque::new(),
                current: None,
                dwell_left: 0,
                outcome: GoalOutcome::Running,
            })
            .pending
            .push_back(place.to_string());
    }

    /// Whether every robot is done or failed.
    pub fn finished(&self) -> bool {
        self.queues
            .values()
            .all(|q| q.outcome != GoalOutcome::Running)
    }

    /// Outcome per robot.
    pub fn outcomes(&self) -> impl Iterator<Item = (&str, &GoalOutcome)> {
        self.queues.iter().map(|(r, q)| (r.as_str(), &q.outcome))
    }

    /// Issues the next command where a robot has finished its current goal; call before each step.
    pub fn tick(&mut self, world: &mut World) {
        for (robot, queue) in &mut self.queues {
            if queue.outcome != GoalOutcome::Running {
                continue;
            }
            let Some(index) = world.robot_index(robot) else {
                queue.outcome = GoalOutcome::Failed {
                    place: queue.pending.front().cloned().unwrap_or_default(),
                    status: NavStatus::Idle,
                };
                continue;
            };
            let status = world.nav_status(index).unwrap_or(NavStatus::Idle);
            if let Some(place) = &queue.current {
                if status.is_failure() {
                    queue.outcome = GoalOutcome::Failed {
                        place: place.clone(),
                        status,
                    };
                    continue;
                }
                if status != NavStatus::Arrived {
                    continue;
                }
                if queue.dwell_left > 0 {
                    queue.dwell_left -= 1;
                    continue;
                }
                queue.current = None;
            }
            match queue.pending.pop_front() {
                Some(place) => {
                    self.seq += 1;
                    let command = RobotCommand::new(
                        self.seq,
                        robot,
                        CommandKind::GoToPlace,
                        &place,
                        0.0,
                        0.0,
                    );
                    world.apply(&command);
                    queue.current = Some(place);
                    queue.dwell_left = self.dwell_steps;
                }
                None => queue.outcome = GoalOutcome::Done,
            }
        }
    }
}
