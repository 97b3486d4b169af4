//! `experiment --faults robot-loss=P`: Table 1 under faults. Each case,
//! with probability P (seeded by the experiment's seed and the case's
//! index), loses one coalition robot's host at a random moment: a uniform
//! fraction (5–95 %) of the coalition's estimated mission time, the robot
//! drawn among those still playing a role then. The coordinator sees its
//! heartbeats stop and applies the mission's `on_robot_loss` policy.
//!
//! `coordinator-restart` is named by the interface but refused until the
//! coordinator's journal exists (issue 17, item 2).

use std::fmt;

use adaptask_run::EmbeddedRun;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// How often each kind of fault is injected (probabilities per case).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Faults {
    /// Probability that a case loses one robot's host.
    pub robot_loss: f64,
}

impl Faults {
    /// Reads `robot-loss=0.3[,coordinator-restart=…]`.
    pub fn parse(text: &str) -> Result<Self, String> {
        let mut faults = Faults::default();
        for part in text.split(',').map(str::trim).filter(|p| !p.is_empty()) {
            let Some((kind, value)) = part.split_once('=') else {
                return Err(format!(
                    "`{part}`: write <fault>=<probability>, e.g. robot-loss=0.3"
                ));
            };
            let p: f64 = value
                .trim()
                .parse()
                .ok()
                .filter(|p: &f64| (0.0..=1.0).contains(p))
                .ok_or_else(|| format!("`{part}`: the probability must be a number from 0 to 1"))?;
            match kind.trim() {
                "robot-loss" => faults.robot_loss = p,
                "coordinator-restart" => {
                    return Err(format!(
                        "`{part}`: coordinator restarts are not injected yet (they need the coordinator's journal); use robot-loss"
                    ));
                }
                other => {
                    return Err(format!(
                        "`{other}` is not a fault; the faults are robot-loss (and, later, coordinator-restart)"
                    ));
                }
            }
        }
        Ok(faults)
    }

    /// Whether any fault is injected.
    pub fn any(&self) -> bool {
        self.robot_loss > 0.0
    }

    /// The fault planned for case number `index` of an experiment of `seed`.
    pub(crate) fn plan(&self, seed: u64, index: usize) -> Option<FaultPlan> {
        let mut rng = ChaCha8Rng::seed_from_u64(
            seed ^ (index as u64).wrapping_mul(0x9e37_79b9_7f4a_7c15) ^ 0xfa17,
        );
        let roll: f64 = rng.random();
        (roll < self.robot_loss).then(|| FaultPlan {
            fraction: rng.random_range(0.05..0.95),
            pick: rng.random(),
        })
    }
}

/// A robot loss planned for one case, before its coalition is known.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct FaultPlan {
    /// When: this fraction of the coalition's estimated mission time.
    fraction: f64,
    /// Which robot: this fraction into the robots playing a role then.
    pick: f64,
}

/// What happened to one case's fault.
#[derive(Debug, Clone, PartialEq)]
pub struct FaultRecord {
    /// Simulated seconds at which the robot's host was lost (or was due).
    pub at_s: f64,
    /// The robot lost; `None` when the case ended before the moment.
    pub robot: Option<String>,
    /// The robot that took its role, if one did.
    pub replaced_by: Option<String>,
}

impl FaultRecord {
    /// Whether the fault was injected (the case had not ended before it).
    pub fn injected(&self) -> bool {
        self.robot.is_some()
    }
}

impl fmt::Display for FaultRecord {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match (&self.robot, &self.replaced_by) {
            (None, _) => write!(f, "robot-loss due at {:.1} s, not reached", self.at_s),
            (Some(robot), None) => write!(f, "robot-loss {robot} at {:.1} s", self.at_s),
            (Some(robot), Some(by)) => {
                write!(
                    f,
                    "robot-loss {robot} at {:.1} s, replaced by {by}",
                    self.at_s
                )
            }
        }
    }
}

/// A planned fault while its case runs: [`Injector::step`] after every step.
#[derive(Debug)]
pub(crate) struct Injector {
    plan: FaultPlan,
    due_s: Option<f64>,
    /// The role of the robot lost.
    role: Option<String>,
    record: Option<FaultRecord>,
}

impl Injector {
    pub(crate) fn new(plan: FaultPlan) -> Self {
        Self {
            plan,
            due_s: None,
            role: None,
            record: None,
        }
    }

    /// Once the coalition is formed, fixes the moment; at the moment, drops
    /// the drawn robot's host; afterwards, notes who took its role.
    pub(crate) fn step(&mut self, run: &mut EmbeddedRun) {
        let now = run.world().time();
        if self.due_s.is_none() {
            let estimate = run.coordinator().coalition().map(|c| {
                c.assignments
                    .values()
                    .map(|a| a.estimate.time_s)
                    .fold(0.0, f64::max)
            });
            self.due_s = estimate.map(|t| now + self.plan.fraction * t);
        }
        match (&mut self.record, self.due_s) {
            (None, Some(due)) if now >= due => {
                let robots = run.coordinator().assigned_robots();
                let robot = (!robots.is_empty()).then(|| {
                    let at =
                        ((self.plan.pick * robots.len() as f64) as usize).min(robots.len() - 1);
                    robots[at].clone()
                });
                self.role = robot.as_ref().and_then(|robot| {
                    let plans = run.coordinator().plans()?;
                    plans
                        .robots
                        .iter()
                        .find(|r| r.robot == *robot)
                        .map(|r| r.role.clone())
                });
                if let Some(robot) = &robot {
                    run.drop_robot(robot);
                }
                self.record = Some(FaultRecord {
                    at_s: now,
                    robot,
                    replaced_by: None,
                });
            }
            (Some(record), _) if record.replaced_by.is_none() => {
                // Its role went to another robot once the coalition names one.
                let now_playing = self
                    .role
                    .as_ref()
                    .and_then(|role| run.coordinator().plans()?.coalition.get(role).cloned());
                if now_playing.is_some() && now_playing != record.robot {
                    record.replaced_by = now_playing;
                }
            }
            _ => {}
        }
    }

    /// The fault's record once the case ended (`None`: the coalition never formed).
    pub(crate) fn finish(self) -> Option<FaultRecord> {
        self.record.or(self.due_s.map(|at_s| FaultRecord {
            at_s,
            robot: None,
            replaced_by: None,
        }))
    }
}
