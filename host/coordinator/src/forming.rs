//! Forming the coalition once every expected robot said hello: the folder's
//! robots take what the robots reported, the coalition is formed, the plans
//! synthesized, and every coalition robot gets its `Assign`; the others a
//! `Release` (they stay in the inventory: a deploy may recruit them).

use adaptask_mission::{RunningMission, form};

use crate::coordinator::{Coordinator, Stage};
use crate::distribution::assignment;
use crate::inventory::RobotPhase;

impl Coordinator {
    /// Forms the coalition if the mission is forming and every expected robot said hello.
    pub(crate) fn try_form(&mut self) {
        let Stage::Forming(folder) = &self.stage else {
            return;
        };
        if self.outcome.is_some() || !self.expected.iter().all(|r| self.inventory.contains(r)) {
            return;
        }
        let mut folder = (**folder).clone();
        self.inventory.apply_to(&mut folder);
        let coalition = match form(&folder) {
            Ok(coalition) => coalition,
            Err(error) => {
                self.fail(error.to_string(), None);
                return;
            }
        };
        let mut running = RunningMission::new(folder, coalition);
        // Every assignment is built before anything is sent: a missing
        // plugin fails the mission with nobody half-assigned.
        let mut outgoing = Vec::with_capacity(running.plans().robots.len());
        for plans in &running.plans().robots {
            match assignment(&running, plans, &self.catalog, &self.knowledge) {
                Ok(out) => outgoing.push(out),
                Err(missing) => {
                    self.fail(
                        format!(
                            "plugin `{}` needed by robot `{}` is not in the coordinator's catalog; add its component",
                            missing.plugin, missing.robot
                        ),
                        None,
                    );
                    return;
                }
            }
        }
        let roles: Vec<String> = running
            .plans()
            .coalition
            .iter()
            .map(|(role, robot)| format!("{role} → {robot}"))
            .collect();
        let refused: Vec<String> = self
            .decided_early
            .iter()
            .filter_map(|task| running.mark_decided(task).err())
            .map(|error| format!("decided early: {error}"))
            .collect();
        for warning in refused {
            self.warn(None, warning);
        }
        self.stage = Stage::Running(Box::new(running));
        self.info(None, format!("coalition formed: {}", roles.join(", ")));
        self.journal_coalition();
        for out in outgoing {
            let summary = out.summary().join(", ");
            let robot = out.robot.clone();
            let plugins = out.plugins.len();
            let revision = self.dispatch(out);
            self.info(
                Some(&robot),
                format!("assigned: {summary}, {plugins} plugins, plan revision {revision}"),
            );
        }
        for robot in self.inventory.in_phase(RobotPhase::Waiting) {
            self.release(&robot);
        }
    }
}
