//! Local control of one differential-drive robot along a planned path, with
//! arrival tolerance, yielding to robots and people ahead, and stall detection.

/// Distance to the goal that counts as arrived, metres.
pub const ARRIVAL_TOLERANCE: f64 = 0.12;
/// How far a goal may lie inside an inflated obstacle and still be planned to, metres.
pub const GOAL_TOLERANCE: f64 = 0.3;
/// Steps without progress after which the robot replans around the robots near it.
pub const REPLAN_STEPS: u32 = 60;
/// Steps without progress after which navigation fails as blocked.
pub const BLOCKED_STEPS: u32 = 600;
/// Distance to an intermediate waypoint at which the next one is taken, metres.
const WAYPOINT_REACHED: f64 = 0.15;
/// Heading error above which the robot turns in place, radians.
const TURN_IN_PLACE: f64 = 0.5;

/// A navigation goal.
#[derive(Debug, Clone, PartialEq)]
pub struct Goal {
    /// Target x.
    pub x: f64,
    /// Target y.
    pub y: f64,
    /// Sequence number of the command that set it.
    pub seq: u64,
}

/// The active plan of one robot.
#[derive(Debug, Clone)]
pub struct Plan {
    /// The goal.
    pub goal: Goal,
    /// Waypoints, last = goal.
    pub path: Vec<[f64; 2]>,
    /// Index of the waypoint being driven to.
    pub index: usize,
    /// Best remaining distance seen so far.
    pub best_remaining: f64,
    /// Steps since the remaining distance last shrank.
    pub stalled: u32,
}

impl Plan {
    /// A plan along `path` to `goal`.
    pub fn new(goal: Goal, path: Vec<[f64; 2]>) -> Self {
        Self {
            goal,
            path,
            index: 0,
            best_remaining: f64::INFINITY,
            stalled: 0,
        }
    }

    /// Remaining path length from `(x, y)`.
    pub fn remaining(&self, x: f64, y: f64) -> f64 {
        let mut total = 0.0;
        let mut from = [x, y];
        for p in &self.path[self.index.min(self.path.len())..] {
            total += dist(from, *p);
            from = *p;
        }
        total
    }
}

/// Euclidean distance.
pub fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt()
}

/// Wraps an angle to (-π, π].
pub fn wrap(angle: f64) -> f64 {
    let mut a = angle % std::f64::consts::TAU;
    if a > std::f64::consts::PI {
        a -= std::f64::consts::TAU;
    } else if a <= -std::f64::consts::PI {
        a += std::f64::consts::TAU;
    }
    a
}

/// What the controller decided this step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Control {
    /// Drive with (v, w).
    Drive(f64, f64),
    /// The goal is reached.
    Arrived,
}

/// A robot or person near the controlled robot.
#[derive(Debug, Clone, Copy)]
pub struct Neighbour {
    /// Position.
    pub at: [f64; 2],
    /// Footprint radius.
    pub radius: f64,
}

/// One control step: follow the path, stop for anything close ahead.
pub fn control(
    plan: &mut Plan,
    pose: (f64, f64, f64),
    radius: f64,
    limits: (f64, f64),
    neighbours: &[Neighbour],
) -> Control {
    let (x, y, theta) = pose;
    let (max_speed, max_turn) = limits;
    let here = [x, y];
    let goal = [plan.goal.x, plan.goal.y];
    if dist(here, goal) <= ARRIVAL_TOLERANCE {
        return Control::Arrived;
    }
    let last = plan.path.len().saturating_sub(1);
    while plan.index < last && dist(here, plan.path[plan.index]) < WAYPOINT_REACHED {
        plan.index += 1;
    }
    let target = plan.path.get(plan.index).copied().unwrap_or(goal);
    if plan.index == last && dist(here, target) <= ARRIVAL_TOLERANCE {
        // The goal lies inside an inflated obstacle: the nearest free cell counts.
        return Control::Arrived;
    }
    let remaining = plan.remaining(x, y);
    if remaining < plan.best_remaining - 0.02 {
        plan.best_remaining = remaining;
        plan.stalled = 0;
    } else {
        plan.stalled += 1;
    }
    let error = wrap((target[1] - y).atan2(target[0] - x) - theta);
    let w = (3.0 * error).clamp(-max_turn, max_turn);
    let mut v = if error.abs() > TURN_IN_PLACE {
        0.0
    } else {
        max_speed * (1.0 - error.abs() / TURN_IN_PLACE * 0.5)
    };
    if plan.index == last {
        v = v.min(0.8 * dist(here, target) + 0.03);
    }
    let heading = [theta.cos(), theta.sin()];
    let to_target = dist(here, target);
    for n in neighbours {
        // Stop only for what lies on the robot's course: ahead, within a short
        // braking distance (no farther than the waypoint), and laterally
        // closer than the two footprints. Driving up to a goal beside a
        // neighbour that the footprint at the goal does not touch goes on.
        let rel = [n.at[0] - x, n.at[1] - y];
        let ahead = rel[0] * heading[0] + rel[1] * heading[1];
        let lateral = (rel[1] * heading[0] - rel[0] * heading[1]).abs();
        let reach = radius + n.radius;
        let braking = (reach + 0.3).min(to_target + reach);
        let beyond_goal = plan.index == last && ahead > to_target && dist(n.at, target) >= reach;
        if ahead > 0.0 && ahead < braking && lateral < reach && !beyond_goal {
            v = 0.0;
        }
    }
    Control::Drive(v.clamp(0.0, max_speed), w)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrap_stays_in_range() {
        assert!((wrap(3.0 * std::f64::consts::PI) - std::f64::consts::PI).abs() < 1e-9);
        assert!((wrap(-0.5) + 0.5).abs() < 1e-12);
    }

    #[test]
    fn stops_for_a_robot_ahead_and_turns_towards_the_goal() {
        let goal = Goal {
            x: 5.0,
            y: 0.0,
            seq: 1,
        };
        let mut plan = Plan::new(goal, vec![[5.0, 0.0]]);
        let free = control(&mut plan, (0.0, 0.0, 0.0), 0.1, (0.2, 2.0), &[]);
        assert!(matches!(free, Control::Drive(v, _) if v > 0.1));
        let blocker = Neighbour {
            at: [0.4, 0.0],
            radius: 0.1,
        };
        let held = control(&mut plan, (0.0, 0.0, 0.0), 0.1, (0.2, 2.0), &[blocker]);
        assert_eq!(held, Control::Drive(0.0, 0.0));
        let turning = control(
            &mut plan,
            (0.0, 0.0, std::f64::consts::PI),
            0.1,
            (0.2, 2.0),
            &[],
        );
        assert!(matches!(turning, Control::Drive(v, w) if v == 0.0 && w.abs() > 1.0));
    }
}
