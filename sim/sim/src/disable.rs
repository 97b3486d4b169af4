//! Robots whose host is lost. A disabled robot halts at once (no
//! navigation goal, no velocity, no move aside, its data action in progress
//! dropped, status `idle`) and from then on stands where it stopped as an
//! inert obstacle: its rapier body is fixed (nothing pushes it), commands
//! to it are dropped ([`World::apply`]), it never makes way
//! ([`crate::make_way`]), and the occupancy grid every robot and person
//! plans on holds its footprint like a wall's, so others plan around it
//! instead of waiting for it to make way. A goal under its footprint ends
//! at the nearest free spot. Robots and people already under way whose
//! remaining path passes its footprint replan at once. Objects it holds
//! stay held. Enabling it makes it an ordinary robot again. Both are
//! recorded in the trace (`disable` / `enable` lines) and replayed.

use rapier2d::prelude::RigidBodyType;

use crate::grid::{CLEARANCE, Disc, segment_distance};
use crate::nav::{self, Plan};
use crate::world::World;

/// Distance from `p` to the polyline from `at` along a plan's remaining waypoints.
pub(crate) fn path_distance(p: [f64; 2], at: [f64; 2], plan: &Plan) -> f64 {
    let rest = &plan.path[plan.index.min(plan.path.len())..];
    let mut best = nav::dist(p, at);
    let mut from = at;
    for &point in rest {
        best = best.min(segment_distance(p, from, point));
        from = point;
    }
    best
}

impl World {
    /// Disables robot `id` (its host is lost): it halts at once and stays
    /// where it stopped as a static obstacle that ignores commands and never
    /// makes way (see the module `disable`). True when the robot exists and
    /// was not disabled already.
    pub fn disable_robot(&mut self, id: &str) -> bool {
        let Some(index) = self.robot_index(id) else {
            return false;
        };
        if self.robots[index].disabled {
            return false;
        }
        self.stop(index);
        let dropped = self.actions.drop_running(index);
        let robot = &mut self.robots[index];
        robot.disabled = true;
        if let Some(body) = self.physics.bodies.get_mut(robot.body) {
            body.set_body_type(RigidBodyType::Fixed, true);
        }
        tracing::info!(
            step = self.step,
            robot = id,
            at = ?[robot.x, robot.y],
            dropped_action_seq = ?dropped,
            "robot disabled: an obstacle until enabled"
        );
        if let Some(trace) = self.trace.as_mut() {
            trace.availability(self.step, id, false);
        }
        self.reroute_around(index);
        true
    }

    /// Enables robot `id` again: an ordinary robot that takes commands and
    /// makes way. True when the robot exists and was disabled.
    pub fn enable_robot(&mut self, id: &str) -> bool {
        let Some(index) = self.robot_index(id) else {
            return false;
        };
        if !self.robots[index].disabled {
            return false;
        }
        let robot = &mut self.robots[index];
        robot.disabled = false;
        if let Some(body) = self.physics.bodies.get_mut(robot.body) {
            body.set_body_type(RigidBodyType::Dynamic, true);
        }
        tracing::info!(step = self.step, robot = id, "robot enabled");
        if let Some(trace) = self.trace.as_mut() {
            trace.availability(self.step, id, true);
        }
        true
    }

    /// Whether robot `id` is disabled (false for an unknown robot).
    pub fn is_disabled(&self, id: &str) -> bool {
        self.robots.iter().any(|r| r.id == id && r.disabled)
    }

    /// The footprints of the disabled robots.
    pub(crate) fn disabled_discs(&self) -> impl Iterator<Item = Disc> + '_ {
        self.robots.iter().filter(|r| r.disabled).map(|r| Disc {
            x: r.x,
            y: r.y,
            r: r.model.radius,
        })
    }

    /// The goal tolerance for footprint `radius` planning to `goal`: `base`,
    /// plus how deep the goal lies inside a disabled robot's inflated
    /// footprint (so that the nearest free spot beside it counts).
    pub(crate) fn tolerance_around_disabled(&self, radius: f64, goal: [f64; 2], base: f64) -> f64 {
        self.disabled_discs()
            .map(|d| d.r + radius + CLEARANCE - nav::dist(goal, [d.x, d.y]))
            .fold(0.0, f64::max)
            + base
    }

    /// Robots (navigating or moving aside) and walking people whose
    /// remaining path passes the footprint of disabled robot `index` replan
    /// around it; one that finds no way keeps its path (a robot then fails
    /// as blocked unless the robot is enabled again first).
    fn reroute_around(&mut self, index: usize) {
        let disabled = &self.robots[index];
        let (centre, footprint) = ([disabled.x, disabled.y], disabled.model.radius);
        for i in 0..self.robots.len() {
            let r = &self.robots[i];
            if r.disabled {
                continue;
            }
            let aside = r.plan.is_none();
            let plan = match (&r.plan, &r.aside) {
                (Some(plan), _) => plan,
                (None, Some(a)) => match &a.plan {
                    Some(plan) => plan,
                    None => continue,
                },
                (None, None) => continue,
            };
            let (at, radius) = ([r.x, r.y], r.model.radius);
            if path_distance(centre, at, plan) >= footprint + radius + CLEARANCE {
                continue;
            }
            let goal = [plan.goal.x, plan.goal.y];
            let path = self.path_around(radius, at, goal, &[]);
            let step = self.step;
            let robot = &mut self.robots[i];
            let plan = if aside {
                robot.aside.as_mut().and_then(|a| a.plan.as_mut())
            } else {
                robot.plan.as_mut()
            };
            match (path, plan) {
                (Some(path), Some(plan)) => {
                    tracing::debug!(step, robot = %robot.id, aside, "replanning around a disabled robot");
                    plan.path = path;
                    plan.index = 0;
                    plan.best_remaining = f64::INFINITY;
                    plan.stalled = 0;
                }
                _ => {
                    tracing::debug!(step, robot = %robot.id, "no way around a disabled robot: keeping the path");
                }
            }
        }
        crate::people::reroute_around(
            self,
            Disc {
                x: centre[0],
                y: centre[1],
                r: footprint,
            },
        );
    }
}
