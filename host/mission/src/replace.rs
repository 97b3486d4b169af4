//! Replacing a lost robot in a running mission: the role is staffed again
//! from the robots outside the coalition, with the cost model of coalition
//! formation ([`crate::coalition`]: the role's demand, the cheapest viable
//! bid, ties by robot id), and every plan that named the lost robot names
//! the replacement instead.
//!
//! The demand is the role's whole share (as at formation), so a replacement
//! is never recruited that could not have played the role from the start.

use crate::coalition::{RoleFailure, recruit_for};
use crate::estimate::Estimator;
use crate::incremental::RunningMission;
use crate::model::{Robot, RobotState};
use crate::plan::{RobotPlans, Step};

/// Why a role could not be staffed again.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ReplaceError {
    /// `robot` plays no role of the coalition.
    #[error("robot `{0}` plays no role of the coalition")]
    NotInCoalition(String),
    /// No robot outside the coalition qualifies, with the per-robot reasons.
    #[error("no robot can take role `{role}` of `{lost}`: {failure}", role = .failure.role)]
    NoRobot {
        /// The robot lost.
        lost: String,
        /// Why no robot qualifies.
        failure: RoleFailure,
    },
}

impl RunningMission {
    /// Gives the role of robot `lost` to the best robot outside the
    /// coalition. `robots` is the inventory as it stands now (poses,
    /// batteries, states: a robot that is not there must be `Offline`);
    /// robots named in `unavailable` (the lost one, failed ones) never
    /// qualify. Returns the replacement's plans (the lost robot's, with
    /// every robot name updated); every other plan naming `lost` now names
    /// the replacement. A refusal changes nothing.
    pub fn replace_robot(
        &mut self,
        lost: &str,
        robots: &[Robot],
        unavailable: &[String],
    ) -> Result<RobotPlans, ReplaceError> {
        let Some(role) = self.coalition.role_of(lost).map(str::to_string) else {
            return Err(ReplaceError::NotInCoalition(lost.to_string()));
        };
        let mut folder = self.folder.clone();
        folder.robots = robots.to_vec();
        for robot in &mut folder.robots {
            if unavailable.contains(&robot.id) || robot.id == lost {
                robot.state = RobotState::Offline;
            }
        }
        let demand = self
            .demands
            .get(&role)
            .cloned()
            .ok_or_else(|| ReplaceError::NotInCoalition(lost.to_string()))?;
        let mut estimator = Estimator::new(&folder);
        let chosen = recruit_for(&folder, &mut estimator, &self.coalition, &role, &demand)
            .map_err(|failure| ReplaceError::NoRobot {
                lost: lost.to_string(),
                failure,
            })?;
        let replacement = chosen.robot.clone();
        tracing::info!(role, lost, replacement, "role staffed again");
        self.coalition.assignments.insert(role.clone(), chosen);
        self.plans.coalition.insert(role, replacement.clone());
        for plans in &mut self.plans.robots {
            if plans.robot == lost {
                plans.robot.clone_from(&replacement);
            }
            rename_steps(&mut plans.main, lost, &replacement);
            for steps in plans.alternatives.values_mut() {
                rename_steps(steps, lost, &replacement);
            }
        }
        self.plans.robots.sort_by(|a, b| a.robot.cmp(&b.robot));
        let plans = self
            .plans
            .robot(&replacement)
            .cloned()
            .ok_or(ReplaceError::NotInCoalition(replacement))?;
        Ok(plans)
    }
}

/// Every `to` and `from` naming `lost` names `replacement` instead.
pub fn rename_steps(steps: &mut [Step], lost: &str, replacement: &str) {
    for step in steps {
        for peer in [&mut step.to, &mut step.from].into_iter().flatten() {
            if peer == lost {
                *peer = replacement.to_string();
            }
        }
    }
}
