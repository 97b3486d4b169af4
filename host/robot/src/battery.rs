//! [`Battery`]: the robot's charge as its skills draw it, by the model the
//! coalition's estimates use (`skills.yaml` `energy_per_s`, percent per
//! second while the skill runs; nothing while idle or waiting), and the
//! moment it falls below the mission's minimum.

use std::collections::BTreeMap;

/// A robot's battery.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Battery {
    /// Percent.
    level: f64,
    /// Skill → percent per second while it runs.
    rates: BTreeMap<String, f64>,
    /// The mission's minimum, percent.
    min_pct: Option<f64>,
    /// The world step of the last draw.
    last_step: Option<u64>,
    /// Whether the fall below the minimum was reported.
    reported: bool,
}

impl Battery {
    /// A battery at `level` percent, drawing nothing yet.
    pub(crate) fn new(level: f64) -> Self {
        Self {
            level,
            rates: BTreeMap::new(),
            min_pct: None,
            last_step: None,
            reported: false,
        }
    }

    /// Percent now.
    pub(crate) fn level(&self) -> f64 {
        self.level
    }

    /// The rates and the minimum of a mission (from its assignment).
    pub(crate) fn set_mission(&mut self, rates: BTreeMap<String, f64>, min_pct: Option<f64>) {
        self.rates = rates;
        self.min_pct = min_pct;
        self.reported = false;
    }

    /// Draws what `skill` (running since the last draw, if any) used up to
    /// world step `step` of `dt` seconds; the reason to stop, once, when the
    /// level falls below the minimum.
    pub(crate) fn draw(&mut self, step: u64, dt: f64, skill: Option<&str>) -> Option<String> {
        let since = self.last_step.replace(step).unwrap_or(step);
        let seconds = step.saturating_sub(since) as f64 * dt;
        if let Some(rate) = skill.and_then(|s| self.rates.get(s)) {
            self.level = (self.level - rate * seconds).max(0.0);
        }
        let min = self.min_pct?;
        if self.reported || self.level >= min {
            return None;
        }
        self.reported = true;
        Some(format!(
            "battery {:.1} % is below the mission's {min} % minimum",
            self.level
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_running_skill_draws_its_rate_and_the_fall_below_the_minimum_is_said_once() {
        let mut battery = Battery::new(20.5);
        battery.set_mission([("navigate".to_string(), 0.02)].into(), Some(20.0));
        assert_eq!(
            battery.draw(100, 0.05, Some("navigate")),
            None,
            "the first draw starts the clock"
        );
        // 400 steps of 0.05 s = 20 s idle: nothing drawn.
        assert_eq!(battery.draw(500, 0.05, None), None);
        assert_eq!(battery.level(), 20.5);
        // 20 s of navigation: 0.4 %.
        assert_eq!(battery.draw(900, 0.05, Some("navigate")), None);
        assert!((battery.level() - 20.1).abs() < 1e-9);
        // 10 s more: 19.9 %, below the minimum.
        let reason = battery.draw(1100, 0.05, Some("navigate")).expect("below");
        assert_eq!(reason, "battery 19.9 % is below the mission's 20 % minimum");
        assert_eq!(
            battery.draw(1200, 0.05, Some("navigate")),
            None,
            "said once"
        );
        // A skill without a rate draws nothing.
        let before = battery.level();
        battery.draw(2000, 0.05, Some("unknown"));
        assert_eq!(battery.level(), before);
    }

    #[test]
    fn without_a_minimum_nothing_is_said() {
        let mut battery = Battery::new(1.0);
        battery.set_mission([("navigate".to_string(), 1.0)].into(), None);
        battery.draw(0, 0.05, None);
        assert_eq!(battery.draw(1000, 0.05, Some("navigate")), None);
        assert_eq!(battery.level(), 0.0);
    }
}
