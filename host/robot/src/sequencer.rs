//! The robot's local plans and where it is in them: a stack of frames, the
//! main plan at the bottom and the local adaptation plan of a chosen
//! alternative above it while it runs.
//!
//! Plan updates (a deploy) replace local adaptation plans and selection
//! orders in place; a frame that is already running keeps the steps it
//! started with (an alternative cannot change once decided).

use std::collections::BTreeMap;

use adaptask_mission::replace::rename_steps;
use adaptask_mission::{Step, StepKind};
use adaptask_protocol::{AlternativePosition, PlanPosition, Tree};

/// One plan being run.
#[derive(Debug, Clone)]
pub(crate) struct Frame {
    /// Which tree its steps belong to.
    pub(crate) tree: Tree,
    /// The steps.
    pub(crate) steps: Vec<Step>,
    /// The next step to take.
    pub(crate) next: usize,
    /// The adaptable task whose alternative this plan runs (`None`: the main plan).
    pub(crate) within: Option<String>,
}

/// The alternative a frame runs (`""` for the main plan).
fn alternative_of(frame: &Frame) -> &str {
    match &frame.tree {
        Tree::Alternative(name) => name,
        Tree::Main => "",
    }
}

/// The robot's plans and its position in them.
#[derive(Debug, Default)]
pub(crate) struct Sequencer {
    alternatives: BTreeMap<String, Vec<Step>>,
    frames: Vec<Frame>,
}

impl Sequencer {
    /// Starts a main plan with these local adaptation plans.
    pub(crate) fn assign(&mut self, main: Vec<Step>, alternatives: BTreeMap<String, Vec<Step>>) {
        self.alternatives = alternatives;
        self.frames = vec![Frame {
            tree: Tree::Main,
            steps: main,
            next: 0,
            within: None,
        }];
    }

    /// Replaces the main plan's steps that are not reached yet: the steps
    /// already taken must be a prefix of the new plan (a recruited robot's
    /// plan of adaptation waits only grows or shrinks ahead of it).
    pub(crate) fn replace_main(&mut self, main: Vec<Step>) {
        match self.frames.first_mut() {
            Some(frame) if frame.tree == Tree::Main => {
                let taken = frame.next.min(frame.steps.len());
                if main.len() >= taken && main[..taken] == frame.steps[..taken] {
                    frame.steps = main;
                } else {
                    // Keep what was taken, continue with the new steps not taken yet.
                    let rest: Vec<Step> = main
                        .into_iter()
                        .filter(|s| !frame.steps[..taken].contains(s))
                        .collect();
                    frame.steps.truncate(taken);
                    frame.steps.extend(rest);
                }
            }
            _ => {
                let alternatives = std::mem::take(&mut self.alternatives);
                self.assign(main, alternatives);
            }
        }
    }

    /// Sets (or with `None` removes) the local adaptation plan of an alternative.
    pub(crate) fn set_alternative(&mut self, name: &str, steps: Option<Vec<Step>>) {
        match steps {
            Some(steps) => {
                self.alternatives.insert(name.to_string(), steps);
            }
            None => {
                self.alternatives.remove(name);
            }
        }
    }

    /// Sets the selection order of the `adaptable` step of `task` in the main plan.
    pub(crate) fn set_selection(
        &mut self,
        task: &str,
        order: Vec<String>,
        default: Option<String>,
    ) {
        for frame in &mut self.frames {
            for step in &mut frame.steps[frame.next..] {
                if step.kind == StepKind::Adaptable && step.name == task {
                    step.alternatives = order.clone();
                    step.default = default.clone();
                }
            }
        }
    }

    /// The step to take now, with the tree it belongs to; `None` when every plan is done.
    pub(crate) fn current(&mut self) -> Option<(&Tree, &Step)> {
        while let Some(frame) = self.frames.last() {
            if frame.next < frame.steps.len() {
                break;
            }
            self.frames.pop();
        }
        let frame = self.frames.last()?;
        Some((&frame.tree, &frame.steps[frame.next]))
    }

    /// Moves past the current step.
    pub(crate) fn advance(&mut self) {
        if let Some(frame) = self.frames.last_mut() {
            frame.next += 1;
        }
    }

    /// Starts the local adaptation plan of `alternative`, chosen at
    /// adaptable task `task`, if this robot takes part in it.
    pub(crate) fn enter(&mut self, alternative: &str, task: &str) -> bool {
        match self.alternatives.get(alternative) {
            Some(steps) => {
                self.frames.push(Frame {
                    tree: Tree::Alternative(alternative.to_string()),
                    steps: steps.clone(),
                    next: 0,
                    within: Some(task.to_string()),
                });
                true
            }
            None => false,
        }
    }

    /// The task of the robot's own plan the current step belongs to: the
    /// first task, adaptable task or adaptation wait from the current step
    /// on in the plan being run, else the adaptable task whose alternative
    /// that plan is; with the alternative, if the plan is one.
    pub(crate) fn holding(&self) -> (Option<String>, Option<String>) {
        let Some(frame) = self.frames.last() else {
            return (None, None);
        };
        let task = frame
            .steps
            .get(frame.next..)
            .unwrap_or_default()
            .iter()
            .find(|s| {
                matches!(
                    s.kind,
                    StepKind::Task | StepKind::Adaptable | StepKind::AdaptationWait
                )
            })
            .map(|s| s.name.clone())
            .or_else(|| frame.within.clone());
        let alternative = match &frame.tree {
            Tree::Main => None,
            Tree::Alternative(name) => Some(name.clone()),
        };
        (task, alternative)
    }

    /// Whether a main plan was assigned and every plan has been run to its end.
    #[cfg(test)]
    pub(crate) fn finished(&mut self) -> bool {
        self.current().is_none()
    }

    /// How far the robot is: the steps taken in the main plan and in the
    /// alternative being run. With `running` (the current task's skill has
    /// not finished), that task is not counted as taken.
    pub(crate) fn position(&self, running: bool) -> PlanPosition {
        let Some(main) = self.frames.first() else {
            return PlanPosition::default();
        };
        PlanPosition {
            main: self.taken(0, main, running),
            within: self.frames.get(1).map(|frame| AlternativePosition {
                task: frame.within.clone().unwrap_or_default(),
                alternative: alternative_of(frame).to_string(),
                next: self.taken(1, frame, running),
            }),
        }
    }

    /// Whether [`Sequencer::position`] is `position`, without building it
    /// (the robot asks on every tick).
    pub(crate) fn is_at(&self, position: &PlanPosition, running: bool) -> bool {
        let Some(main) = self.frames.first() else {
            return *position == PlanPosition::default();
        };
        self.taken(0, main, running) == position.main
            && match (self.frames.get(1), &position.within) {
                (None, None) => true,
                (Some(frame), Some(w)) => {
                    self.taken(1, frame, running) == w.next
                        && alternative_of(frame) == w.alternative
                        && frame.within.as_deref().unwrap_or_default() == w.task
                }
                _ => false,
            }
    }

    /// The steps taken in frame number `depth`: its next step, less the
    /// running task's if it is the top frame.
    fn taken(&self, depth: usize, frame: &Frame, running: bool) -> u32 {
        let next = if running && depth + 1 == self.frames.len() {
            frame.next.saturating_sub(1)
        } else {
            frame.next
        };
        u32::try_from(next).unwrap_or(u32::MAX)
    }

    /// Starts the plans at `position` (a replacement taking over a lost
    /// robot's role): the main plan's steps before it are taken, and the
    /// alternative it names runs from its own position. `false` when the
    /// position does not fit the plans (then the plans start from the top).
    pub(crate) fn resume(&mut self, position: &PlanPosition) -> bool {
        let Some(main) = self.frames.first_mut() else {
            return false;
        };
        let at = position.main as usize;
        if at > main.steps.len() {
            return false;
        }
        main.next = at;
        let Some(within) = &position.within else {
            return true;
        };
        let Some(steps) = self.alternatives.get(&within.alternative) else {
            main.next = 0;
            return false;
        };
        let next = (within.next as usize).min(steps.len());
        self.frames.push(Frame {
            tree: Tree::Alternative(within.alternative.clone()),
            steps: steps.clone(),
            next,
            within: Some(within.task.clone()),
        });
        true
    }

    /// Every step that names robot `lost` (a send's `to`, a wait's `from`)
    /// names `replacement` instead, in every plan and frame.
    pub(crate) fn rename(&mut self, lost: &str, replacement: &str) {
        for frame in &mut self.frames {
            rename_steps(&mut frame.steps, lost, replacement);
        }
        for steps in self.alternatives.values_mut() {
            rename_steps(steps, lost, replacement);
        }
    }

    /// Drops every plan.
    pub(crate) fn clear(&mut self) {
        self.frames.clear();
    }

    /// The current step as text, for reports.
    pub(crate) fn describe(&mut self) -> String {
        match self.current() {
            Some((Tree::Main, step)) => step.to_string(),
            Some((Tree::Alternative(alt), step)) => format!("{step} (in {alt})"),
            None => "done".to_string(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn task(name: &str) -> Step {
        Step::new(StepKind::Task, name)
    }

    #[test]
    fn frames_run_the_alternative_then_resume_the_main_plan() {
        let mut s = Sequencer::default();
        s.assign(
            vec![Step::new(StepKind::Adaptable, "adapt"), task("after")],
            BTreeMap::from([("alt".to_string(), vec![task("inside")])]),
        );
        assert_eq!(
            s.current().map(|(_, st)| st.name.clone()),
            Some("adapt".into())
        );
        s.advance();
        assert!(s.enter("alt", "adapt"));
        assert_eq!(
            s.current().map(|(t, st)| (t.clone(), st.name.clone())),
            Some((Tree::Alternative("alt".into()), "inside".into()))
        );
        assert_eq!(s.holding(), (Some("inside".into()), Some("alt".into())));
        s.advance();
        assert_eq!(
            s.current().map(|(t, st)| (t.clone(), st.name.clone())),
            Some((Tree::Main, "after".into()))
        );
        s.advance();
        assert!(s.finished());
        assert!(!s.enter("unknown", "adapt"));
    }

    #[test]
    fn a_wait_holds_the_next_task_back() {
        let mut s = Sequencer::default();
        let mut wait = Step::new(StepKind::Wait, "theirs");
        wait.from = Some("r2".into());
        s.assign(
            vec![task("mine"), wait.clone(), task("after"), wait.clone()],
            BTreeMap::from([("alt".to_string(), vec![wait])]),
        );
        assert_eq!(s.holding(), (Some("mine".into()), None));
        s.advance();
        assert_eq!(s.holding(), (Some("after".into()), None));
        s.advance();
        s.advance();
        assert_eq!(s.holding(), (None, None), "the end of the main plan");
        assert!(s.enter("alt", "adapt"));
        assert_eq!(
            s.holding(),
            (Some("adapt".into()), Some("alt".into())),
            "the join at an alternative's end holds its adaptable task"
        );
    }

    #[test]
    fn a_selection_change_reaches_the_adaptable_step_ahead() {
        let mut s = Sequencer::default();
        s.assign(
            vec![Step::new(StepKind::Adaptable, "adapt")],
            BTreeMap::new(),
        );
        s.set_selection("adapt", vec!["b".into(), "a".into()], Some("a".into()));
        let (_, step) = s.current().expect("a step");
        assert_eq!(step.alternatives, ["b", "a"]);
        assert_eq!(step.default.as_deref(), Some("a"));
    }

    #[test]
    fn a_position_taken_is_resumed_in_the_alternative() {
        let mut s = Sequencer::default();
        let alternatives =
            BTreeMap::from([("alt".to_string(), vec![task("first"), task("second")])]);
        let main = vec![
            task("before"),
            Step::new(StepKind::AdaptationWait, "adapt"),
            task("after"),
        ];
        s.assign(main.clone(), alternatives.clone());
        s.advance();
        s.advance();
        assert!(s.enter("alt", "adapt"));
        s.advance(); // `first` started: running, not taken
        let running = s.position(true);
        assert!(s.is_at(&running, true) && !s.is_at(&running, false));
        assert_eq!(running.main, 2);
        let within = running.within.clone().expect("in the alternative");
        assert_eq!((within.alternative.as_str(), within.next), ("alt", 0));
        assert_eq!(s.position(false).within.map(|w| w.next), Some(1));

        let mut replacement = Sequencer::default();
        replacement.assign(main, alternatives);
        assert!(replacement.resume(&running));
        assert_eq!(
            replacement
                .current()
                .map(|(t, st)| (t.clone(), st.name.clone())),
            Some((Tree::Alternative("alt".into()), "first".into()))
        );
        replacement.advance();
        replacement.advance();
        assert_eq!(
            replacement.current().map(|(_, st)| st.name.clone()),
            Some("after".into())
        );
        let beyond = PlanPosition {
            main: 9,
            within: None,
        };
        assert!(!replacement.resume(&beyond), "a position past the plan");
    }

    #[test]
    fn renaming_reaches_every_frame_and_alternative() {
        let mut s = Sequencer::default();
        let mut send = Step::new(StepKind::Send, "mine");
        send.to = Some("r2".into());
        let mut wait = Step::new(StepKind::Wait, "theirs");
        wait.from = Some("r2".into());
        s.assign(
            vec![send.clone()],
            BTreeMap::from([("alt".to_string(), vec![wait])]),
        );
        s.rename("r2", "r5");
        let (_, step) = s.current().expect("a step");
        assert_eq!(step.to.as_deref(), Some("r5"));
        assert!(s.enter("alt", "adapt"));
        let (_, step) = s.current().expect("a step");
        assert_eq!(step.from.as_deref(), Some("r5"));
    }

    #[test]
    fn a_new_main_plan_keeps_the_steps_taken() {
        let mut s = Sequencer::default();
        let wait = |t: &str| Step::new(StepKind::AdaptationWait, t);
        s.assign(vec![wait("a")], BTreeMap::new());
        s.advance();
        s.replace_main(vec![wait("a"), wait("b")]);
        assert_eq!(s.current().map(|(_, st)| st.name.clone()), Some("b".into()));
    }
}
