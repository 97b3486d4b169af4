//! Robot models: the TurtleBot3 limits and what each can carry.

/// Limits and equipment of a robot model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RobotModel {
    /// `burger` or `waffle`.
    pub name: &'static str,
    /// Top linear speed, m/s.
    pub max_speed: f64,
    /// Top turn rate, rad/s.
    pub max_turn: f64,
    /// Footprint radius, metres.
    pub radius: f64,
    /// Has a tray the kitchen assistant can load (the carrier).
    pub has_tray: bool,
    /// Has a gripper for pick / place / unfold (the assistant robot).
    pub has_arm: bool,
}

/// TurtleBot3 burger: 0.22 m/s, 2.84 rad/s, 0.105 m; carries a tray.
pub const BURGER: RobotModel = RobotModel {
    name: "burger",
    max_speed: 0.22,
    max_turn: 2.84,
    radius: 0.105,
    has_tray: true,
    has_arm: false,
};

/// TurtleBot3 waffle: 0.26 m/s, 1.82 rad/s, 0.22 m; has a gripper.
pub const WAFFLE: RobotModel = RobotModel {
    name: "waffle",
    max_speed: 0.26,
    max_turn: 1.82,
    radius: 0.22,
    has_tray: false,
    has_arm: true,
};

impl RobotModel {
    /// The model called `name`.
    pub fn named(name: &str) -> Option<Self> {
        match name {
            "burger" => Some(BURGER),
            "waffle" => Some(WAFFLE),
            _ => None,
        }
    }
}
