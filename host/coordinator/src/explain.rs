//! Saying why a run is stuck: every coalition robot's activity, as its
//! heartbeats last reported it, in one clause each —
//! `transporter1 waits in close_drawer for event sample-deposited since 3.1 s`,
//! `turtlebot1 runs navigate_to_kitchen (navigate) since 12.0 s, driving to
//! kitchen`, `turtlebot2 waits in deliver_meal for turtlebot1's choice of an
//! alternative since 40.0 s`. "since" is the simulated time the activity
//! began at (its step); a lost robot is described by its last report, whose
//! time the clause also says.
//!
//! The failure on the time bound and on a lost robot carries these clauses;
//! with [`Coordinator::explain_every`] (`adaptask run --explain`) they are
//! live-log lines every so many simulated seconds.

use adaptask_protocol::{Activity, Doing, Motion};

use crate::coordinator::Coordinator;
use crate::distribution::adaptable_robot;
use crate::inventory::{RobotPhase, RobotRecord};

impl Coordinator {
    /// Every coalition robot's activity, one clause each, by robot id
    /// (empty before the coalition is formed).
    pub fn activities(&self) -> Vec<String> {
        self.activities_with_lost(None)
    }

    /// [`Coordinator::activities`], robot `lost` described by its last report.
    pub(crate) fn activities_with_lost(&self, lost: Option<&str>) -> Vec<String> {
        let Some(plans) = self.plans() else {
            return Vec::new();
        };
        plans
            .robots
            .iter()
            .map(|r| self.clause(&r.robot, lost == Some(r.robot.as_str())))
            .collect()
    }

    /// The clause of one robot: what it runs or waits for, since when.
    pub(crate) fn clause(&self, robot: &str, lost: bool) -> String {
        let Some(record) = self.inventory.get(robot) else {
            return format!("{robot} never said hello");
        };
        let dt = self.dt_s;
        let who = if lost {
            format!(
                "{robot} (lost, last report at {:.1} s)",
                record.report.step as f64 * dt
            )
        } else {
            robot.to_string()
        };
        let activity = &record.report.activity;
        let since = activity.since_step as f64 * dt;
        match record.phase {
            RobotPhase::Done => format!("{who} is done"),
            RobotPhase::Released => format!("{who} is released (not needed by the coalition)"),
            RobotPhase::Waiting => format!("{who} waits for the coalition to form"),
            RobotPhase::Lost => format!("{who} was lost; its role went to another robot"),
            RobotPhase::Failed if !lost => format!("{who} {}", record.report.current),
            RobotPhase::Failed | RobotPhase::Assigned => {
                format!("{who} {}", self.doing(record, activity, since))
            }
        }
    }

    /// What an assigned robot does, as the predicate of its clause.
    fn doing(&self, record: &RobotRecord, activity: &Activity, since: f64) -> String {
        let within = match &activity.task {
            Some(task) => format!("in {task}"),
            None => "at the end of its plan".to_string(),
        };
        let since = format!("since {since:.1} s");
        match &activity.doing {
            Doing::Nothing if record.ready != Some(record.revision) => format!(
                "has not confirmed its plans yet (revision {})",
                record.revision
            ),
            Doing::Nothing => "has not reported what it does yet".to_string(),
            Doing::FetchesPlugins { missing } => format!(
                "waits {within} for {missing} plugin{} from the coordinator {since}",
                if *missing == 1 { "" } else { "s" }
            ),
            Doing::Runs { skill, motion } => {
                let task = activity.task.as_deref().unwrap_or("a task");
                let motion = match motion {
                    Motion::None => String::new(),
                    Motion::DrivesTo { place } => format!(", driving to {place}"),
                    Motion::DrivesToPoint { x, y } => format!(", driving to ({x:.2}, {y:.2})"),
                    Motion::Acts { action, object } => {
                        format!(", doing `{action}` on {object}")
                    }
                };
                format!("runs {task} ({skill}) {since}{motion}")
            }
            Doing::WaitsForRobot { robot, task } => {
                format!("waits {within} for {robot}'s {task} {since}")
            }
            Doing::WaitsForEvent {
                task,
                role,
                event,
                timeout_s,
            } => {
                let by = match role {
                    Some(role) => format!("{role}'s {task}"),
                    None => task.clone(),
                };
                let timeout = match timeout_s {
                    Some(t) => format!(", timeout_s {t}"),
                    None => String::new(),
                };
                format!("waits {within} for event {event} {since} ({by}{timeout})")
            }
            Doing::WaitsForChoice { task } => {
                let decider = self
                    .running()
                    .and_then(|running| adaptable_robot(running, task))
                    .map_or("the".to_string(), |r| format!("{r}'s"));
                format!("waits in {task} for {decider} choice of an alternative {since}")
            }
            Doing::WaitsForDecide { task } => {
                format!("waits in {task} for the coordinator's go-ahead to decide {since}")
            }
            Doing::Sends { to, task } => format!(
                "waits {within} to tell {to} that {task} is done, and {to} does not listen, {since}"
            ),
        }
    }

    /// With `Some(seconds)`, the live log names every coalition robot's
    /// activity every `seconds` of simulated time (`adaptask run
    /// --explain`); `None` (the default) stops it. Refused unless positive.
    pub fn explain_every(&mut self, every_s: Option<f64>) -> Result<(), f64> {
        if let Some(s) = every_s
            && !(s > 0.0 && s.is_finite())
        {
            return Err(s);
        }
        self.explain_every_s = every_s;
        self.next_explain_s = every_s.unwrap_or(0.0);
        Ok(())
    }

    /// The explain lines, when simulated time has reached the next multiple
    /// of the period.
    pub(crate) fn explain_due(&mut self) {
        let Some(every) = self.explain_every_s else {
            return;
        };
        if self.outcome.is_some() || self.running().is_none() {
            return;
        }
        let now = self.sim_time_s();
        if now + 1e-9 < self.next_explain_s {
            return;
        }
        self.next_explain_s = ((now + 1e-9) / every).floor() * every + every;
        for clause in self.activities() {
            self.info(None, format!("explain: {clause}"));
        }
    }
}
