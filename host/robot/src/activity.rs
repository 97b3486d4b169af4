//! What the robot does now and since which simulation step: the
//! [`Activity`] its heartbeats carry, so that the coordinator can say why a
//! run is stuck (`robot waits in task for event e since 3.1 s`).
//!
//! The host notes an activity whenever a step holds it back (a wait, a
//! send nobody takes, a decision awaiting the coordinator) and when a skill
//! starts; noting the same activity again keeps its start, so a wait noted
//! tick after tick is dated from the tick it began.

use adaptask_mission::plan::ENVIRONMENT;
use adaptask_mission::{Step, StepKind};
use adaptask_protocol::{Activity, Doing, Motion};

/// The robot's current activity.
#[derive(Debug, Default)]
pub(crate) struct Tracker {
    current: Activity,
}

impl Tracker {
    /// Records that the robot does `doing` in `task` (of `alternative`'s
    /// local plan, if any) at simulation step `step`. The same activity as
    /// before keeps the step it began at.
    pub(crate) fn note(
        &mut self,
        doing: Doing,
        task: Option<String>,
        alternative: Option<String>,
        step: u64,
    ) {
        let same = self.current.doing == doing
            && self.current.task == task
            && self.current.alternative == alternative;
        if !same {
            self.current = Activity {
                doing,
                task,
                alternative,
                since_step: step,
            };
        }
    }

    /// The robot has nothing of a plan to do (from `step` on).
    pub(crate) fn clear(&mut self, step: u64) {
        self.note(Doing::Nothing, None, None, step);
    }

    /// The simulation step the current activity began at.
    pub(crate) fn since_step(&self) -> u64 {
        self.current.since_step
    }

    /// The activity as reported, with what a running skill has the robot do
    /// in the world now (`motion`).
    pub(crate) fn report(&self, motion: Motion) -> Activity {
        let mut activity = self.current.clone();
        if let Doing::Runs { motion: m, .. } = &mut activity.doing {
            *m = motion;
        }
        activity
    }
}

/// What a step the robot cannot take yet has it wait for.
pub(crate) fn waiting_at(step: &Step) -> Doing {
    match step.kind {
        StepKind::Wait if step.from.as_deref() == Some(ENVIRONMENT) => Doing::WaitsForEvent {
            task: step.name.clone(),
            role: step.role.clone(),
            event: step.done_when.clone().unwrap_or_default(),
            timeout_s: step.timeout_s,
        },
        StepKind::Wait => Doing::WaitsForRobot {
            robot: step.from.clone().unwrap_or_default(),
            task: step.name.clone(),
        },
        StepKind::Send => Doing::Sends {
            to: step.to.clone().unwrap_or_default(),
            task: step.name.clone(),
        },
        StepKind::Adaptable => Doing::WaitsForDecide {
            task: step.name.clone(),
        },
        StepKind::AdaptationWait => Doing::WaitsForChoice {
            task: step.name.clone(),
        },
        StepKind::Task => Doing::Runs {
            skill: step.skill.clone().unwrap_or_default(),
            motion: Motion::None,
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_same_activity_keeps_its_start() {
        let mut t = Tracker::default();
        let wait = Doing::WaitsForChoice {
            task: "deliver".into(),
        };
        t.note(wait.clone(), Some("deliver".into()), None, 10);
        t.note(wait.clone(), Some("deliver".into()), None, 30);
        assert_eq!(t.since_step(), 10);
        t.note(wait, Some("deliver".into()), Some("alt".into()), 40);
        assert_eq!(t.since_step(), 40, "another plan is another activity");
        t.clear(50);
        assert_eq!(
            t.report(Motion::None),
            Activity {
                since_step: 50,
                ..Activity::default()
            }
        );
    }

    #[test]
    fn a_running_skill_reports_its_motion() {
        let mut t = Tracker::default();
        t.note(
            waiting_at(&Step {
                skill: Some("navigate".into()),
                ..Step::new(StepKind::Task, "go")
            }),
            Some("go".into()),
            None,
            3,
        );
        let drives = Motion::DrivesTo {
            place: "kitchen".into(),
        };
        assert_eq!(
            t.report(drives.clone()).doing,
            Doing::Runs {
                skill: "navigate".into(),
                motion: drives,
            }
        );
    }

    #[test]
    fn waits_name_what_they_wait_for() {
        let mut human = Step::new(StepKind::Wait, "load");
        human.from = Some(ENVIRONMENT.into());
        human.role = Some("nurse".into());
        human.done_when = Some("loaded".into());
        human.timeout_s = Some(12.0);
        assert_eq!(
            waiting_at(&human),
            Doing::WaitsForEvent {
                task: "load".into(),
                role: Some("nurse".into()),
                event: "loaded".into(),
                timeout_s: Some(12.0),
            }
        );
        let mut sync = Step::new(StepKind::Wait, "fetch");
        sync.from = Some("r2".into());
        assert_eq!(
            waiting_at(&sync),
            Doing::WaitsForRobot {
                robot: "r2".into(),
                task: "fetch".into(),
            }
        );
    }
}
