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
    /// What it carries, by the names map.yaml's `robot: { has: [...] }`
    /// conditions use (see `adaptask_mission::world_data::EQUIPMENT`).
    pub equipment: &'static [&'static str],
}

/// TurtleBot3 burger: 0.22 m/s, 2.84 rad/s, 0.105 m; carries a tray.
pub const BURGER: RobotModel = RobotModel {
    name: "burger",
    max_speed: 0.22,
    max_turn: 2.84,
    radius: 0.105,
    equipment: &["tray"],
};

/// TurtleBot3 waffle: 0.26 m/s, 1.82 rad/s, 0.22 m; has a gripper.
pub const WAFFLE: RobotModel = RobotModel {
    name: "waffle",
    max_speed: 0.26,
    max_turn: 1.82,
    radius: 0.22,
    equipment: &["arm"],
};

impl RobotModel {
    /// Whether it carries `equipment` (`tray`, `arm`).
    pub fn has(&self, equipment: &str) -> bool {
        self.equipment.contains(&equipment)
    }

    /// The model called `name`.
    pub fn named(name: &str) -> Option<Self> {
        match name {
            "burger" => Some(BURGER),
            "waffle" => Some(WAFFLE),
            _ => None,
        }
    }
}
