//! [`Happening`]: what a robot did, in order (for the live log and tests).

use adaptask_protocol::TriggerAnswer;
use serde::Serialize;

/// One thing a robot did.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub enum Happening {
    /// It started the skill of a task.
    Started {
        /// Simulation step.
        step: u64,
        /// Task name.
        task: String,
        /// Skill name.
        skill: String,
    },
    /// A skill finished.
    Finished {
        /// Simulation step.
        step: u64,
        /// Task name.
        task: String,
        /// Whether it succeeded.
        success: bool,
    },
    /// It decided an adaptable task.
    Chose {
        /// Simulation step.
        step: u64,
        /// The adaptable task.
        task: String,
        /// Every trigger's answer, in selection order.
        answers: Vec<TriggerAnswer>,
        /// The alternative chosen (`None`: no applicable alternative).
        alternative: Option<String>,
    },
    /// It learnt another robot's choice.
    Learnt {
        /// Simulation step.
        step: u64,
        /// The adaptable task.
        task: String,
        /// The alternative chosen.
        alternative: String,
    },
}
