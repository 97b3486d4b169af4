//! [`Message`]: the one type that travels on the bus, and [`Address`].

use std::fmt;

use serde::{Deserialize, Serialize};

use crate::coordinator_to_robot::CoordinatorToRobot;
use crate::robot_to_coordinator::RobotToCoordinator;
use crate::robot_to_robot::RobotToRobot;

/// A participant of a run: the coordinator or one robot.
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
pub enum Address {
    /// The coordinator.
    Coordinator,
    /// The robot with this id.
    Robot(String),
}

impl Address {
    /// The address of robot `id`.
    pub fn robot(id: impl Into<String>) -> Self {
        Address::Robot(id.into())
    }

    /// A name usable in a service or key name: `coordinator` or `robot.<id>`.
    pub fn key(&self) -> String {
        match self {
            Address::Coordinator => "coordinator".to_string(),
            Address::Robot(id) => format!("robot.{id}"),
        }
    }
}

impl fmt::Display for Address {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Address::Coordinator => f.write_str("coordinator"),
            Address::Robot(id) => f.write_str(id),
        }
    }
}

/// Everything that travels on the bus, by direction.
// An assignment (plans and map) makes the coordinator's variant the largest;
// a message is built once and moved a few times, so it stays unboxed and the
// variants keep their plain shape for pattern matching.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Message {
    /// From the coordinator to one robot.
    CoordinatorToRobot(CoordinatorToRobot),
    /// From a robot to the coordinator.
    RobotToCoordinator(RobotToCoordinator),
    /// From one robot to another.
    RobotToRobot(RobotToRobot),
}
