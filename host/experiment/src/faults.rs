//! `experiment --faults robot-loss=P,coordinator-restart=Q`: Table 1 under
//! faults. Each kind is rolled for each case on its own (seeded by the
//! experiment's seed and the case's index), and strikes at a random moment:
//! a uniform fraction (5–95 %) of the coalition's estimated mission time.
//!
//! - `robot-loss` loses one coalition robot's host, drawn among those still
//!   playing a role then. The coordinator sees its heartbeats stop and
//!   applies the mission's `on_robot_loss` policy.
//! - `coordinator-restart` kills the coordinator in process and starts it
//!   again from the case's journal (a state directory of its own); the
//!   robots keep running and rejoin it.

use std::fmt;

use adaptask_run::EmbeddedRun;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// How often each kind of fault is injected (probabilities per case).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Faults {
    /// Probability that a case loses one robot's host.
    pub robot_loss: f64,
    /// Probability that a case's coordinator is restarted.
    pub coordinator_restart: f64,
}

/// A kind of fault.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum FaultKind {
    /// A coalition robot's host is lost.
    RobotLoss,
    /// The coordinator dies and starts again from its journal.
    CoordinatorRestart,
}

impl FaultKind {
    /// As `--faults` names it.
    pub fn as_str(self) -> &'static str {
        match self {
            FaultKind::RobotLoss => "robot-loss",
            FaultKind::CoordinatorRestart => "coordinator-restart",
        }
    }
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
                "coordinator-restart" => faults.coordinator_restart = p,
                other => {
                    return Err(format!(
                        "`{other}` is not a fault; the faults are robot-loss and coordinator-restart"
                    ));
                }
            }
        }
        Ok(faults)
    }

    /// Whether any fault is injected.
    pub fn any(&self) -> bool {
        self.robot_loss > 0.0 || self.coordinator_restart > 0.0
    }

    /// The faults planned for case number `index` of an experiment of
    /// `seed`, each kind rolled on its own.
    pub(crate) fn plan(&self, seed: u64, index: usize) -> Vec<FaultPlan> {
        let rng = |salt: u64| {
            ChaCha8Rng::seed_from_u64(
                seed ^ (index as u64).wrapping_mul(0x9e37_79b9_7f4a_7c15) ^ salt,
            )
        };
        let mut planned = Vec::new();
        for (kind, p, mut rng) in [
            (FaultKind::RobotLoss, self.robot_loss, rng(0xfa17)),
            (
                FaultKind::CoordinatorRestart,
                self.coordinator_restart,
                rng(0xc0de),
            ),
        ] {
            let roll: f64 = rng.random();
            if roll < p {
                planned.push(FaultPlan {
                    kind,
                    fraction: rng.random_range(0.05..0.95),
                    pick: rng.random(),
                });
            }
        }
        planned
    }
}

/// A fault planned for one case, before its coalition is known.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct FaultPlan {
    kind: FaultKind,
    /// When: this fraction of the coalition's estimated mission time.
    fraction: f64,
    /// Which robot (a robot loss): this fraction into the robots playing a role then.
    pick: f64,
}

impl FaultPlan {
    /// Whether the case needs a journal (a coordinator restart resumes from it).
    pub(crate) fn needs_journal(&self) -> bool {
        self.kind == FaultKind::CoordinatorRestart
    }
}

/// What happened to one planned fault of a case.
#[derive(Debug, Clone, PartialEq)]
pub struct FaultRecord {
    /// Its kind.
    pub kind: FaultKind,
    /// Simulated seconds at which it struck (or was due).
    pub at_s: f64,
    /// Whether it struck (the case had not ended before its moment).
    pub struck: bool,
    /// A robot loss: the robot lost.
    pub robot: Option<String>,
    /// A robot loss: the robot that took its role, if one did.
    pub replaced_by: Option<String>,
    /// A coordinator restart: every coalition robot rejoined the new one.
    pub rejoined: bool,
}

impl FaultRecord {
    /// Whether the fault was injected (the case had not ended before it).
    pub fn injected(&self) -> bool {
        self.struck
    }

    /// Whether the run recovered from it: the lost robot's role taken
    /// over, or every robot rejoined the restarted coordinator.
    pub fn recovered(&self) -> bool {
        match self.kind {
            FaultKind::RobotLoss => self.replaced_by.is_some(),
            FaultKind::CoordinatorRestart => self.rejoined,
        }
    }
}

impl fmt::Display for FaultRecord {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let kind = self.kind.as_str();
        if !self.struck {
            return write!(f, "{kind} due at {:.1} s, not reached", self.at_s);
        }
        match (self.kind, &self.robot, &self.replaced_by) {
            (FaultKind::CoordinatorRestart, _, _) => {
                write!(f, "{kind} at {:.1} s", self.at_s)?;
                if self.rejoined {
                    f.write_str(", every robot rejoined")?;
                }
                Ok(())
            }
            (FaultKind::RobotLoss, robot, None) => write!(
                f,
                "{kind} {} at {:.1} s",
                robot.as_deref().unwrap_or("(none)"),
                self.at_s
            ),
            (FaultKind::RobotLoss, robot, Some(by)) => write!(
                f,
                "{kind} {} at {:.1} s, replaced by {by}",
                robot.as_deref().unwrap_or("(none)"),
                self.at_s
            ),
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

    /// Once the coalition is formed, fixes the moment; at the moment,
    /// strikes; afterwards, notes how the run recovered.
    pub(crate) fn step(&mut self, run: &mut EmbeddedRun) -> Result<(), adaptask_run::RunError> {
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
                let mut record = FaultRecord {
                    kind: self.plan.kind,
                    at_s: now,
                    struck: true,
                    robot: None,
                    replaced_by: None,
                    rejoined: false,
                };
                match self.plan.kind {
                    FaultKind::RobotLoss => record.robot = self.lose_robot(run),
                    FaultKind::CoordinatorRestart => run.restart_coordinator()?,
                }
                self.record = Some(record);
            }
            (Some(record), _) => match record.kind {
                FaultKind::CoordinatorRestart => {
                    record.rejoined |= run.coordinator().reconciled() == Some(true);
                }
                // Its role went to another robot once the coalition names one.
                FaultKind::RobotLoss if record.replaced_by.is_none() => {
                    let now_playing = self
                        .role
                        .as_ref()
                        .and_then(|role| run.coordinator().plans()?.coalition.get(role).cloned());
                    if now_playing.is_some() && now_playing != record.robot {
                        record.replaced_by = now_playing;
                    }
                }
                FaultKind::RobotLoss => {}
            },
            _ => {}
        }
        Ok(())
    }

    /// Drops the drawn coalition robot's host; returns it (`None`: no robot
    /// plays a role any more).
    fn lose_robot(&mut self, run: &mut EmbeddedRun) -> Option<String> {
        let robots = run.coordinator().assigned_robots();
        let robot = (!robots.is_empty()).then(|| {
            let at = ((self.plan.pick * robots.len() as f64) as usize).min(robots.len() - 1);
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
        robot
    }

    /// The fault's record once the case ended (`None`: the coalition never formed).
    pub(crate) fn finish(self) -> Option<FaultRecord> {
        let kind = self.plan.kind;
        self.record.or(self.due_s.map(|at_s| FaultRecord {
            kind,
            at_s,
            struck: false,
            robot: None,
            replaced_by: None,
            rejoined: false,
        }))
    }
}
