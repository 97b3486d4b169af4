//! Data actions (map.yaml `actions:`, see `docs/mission-format.md`).
//!
//! - A robot's action starts on the command `act(action, object)`
//!   ([`adaptask_sim_ipc::CommandKind::Act`]): its conditions (`by: robot`,
//!   `robot`, `from`, `requires`, `near`) are checked at once — a failure is
//!   answered with `action-failed` and a reason — and again when its
//!   duration (in steps of the clock) has run out; then `to` and `holder`
//!   apply, its `event` is reported ([`EventKind::Happened`]) and the command
//!   is answered with `action-done`, its sequence number echoed.
//! - A person's action happens by itself ([`crate::people_actions`]).
//!
//! "The robot at hand": with `near: robot`, the robot standing still within
//! reach of the actor (another robot, for a robot's action) for which the
//! action is enabled, lowest index first; otherwise, for a robot's action,
//! the object's holder if that is a robot, else the acting robot; for a
//! person's, the robot of a per-robot instance, the robot holding the
//! object, or — for an action with `robot:` conditions — any robot meeting
//! them. Actions and people are visited in order, so runs are deterministic.

use adaptask_mission::map::{MapAction, Near, NewHolder};
use adaptask_sim_ipc::DETAIL_CAPACITY;
use adaptask_sim_ipc::{EventKind, NavStatus};
use rand::Rng;
use rand_chacha::ChaCha8Rng;

use crate::nav::dist;
use crate::objects::Holder;
use crate::world::World;

/// How close an actor must be to what `near` names when the action gives
/// no `reach_m`, metres.
pub const ACT_RANGE: f64 = 1.5;

/// A robot's action in progress.
#[derive(Debug, Clone)]
struct Running {
    robot: usize,
    seq: u64,
    action: usize,
    hand: Hand,
    done_at: u64,
}

/// A person's action being enabled with a robot at hand (or none).
#[derive(Debug, Clone)]
pub(crate) struct Waiting {
    pub(crate) action: usize,
    pub(crate) at_hand: Option<usize>,
    pub(crate) since: u64,
}

/// The actions in progress, and each action's duration in steps.
#[derive(Debug, Clone, Default)]
pub(crate) struct Actions {
    running: Vec<Running>,
    pub(crate) waiting: Vec<Waiting>,
    /// Steps from the step an action is started (or enabled, for a
    /// person's) to the step it is done, by action index.
    pub(crate) durations: Vec<u64>,
}

impl Actions {
    /// The actions of `actions` with their durations in steps of `dt`: a
    /// fixed `duration_s` rounded to steps; a drawn one `[min, max]` a
    /// number of steps n drawn once from `rng` (uniformly, both ends
    /// included; in map order), the action done on the n-th step, the step
    /// it starts counting as the first.
    pub(crate) fn new(actions: &[MapAction], dt: f64, rng: &mut ChaCha8Rng) -> Self {
        let steps = |seconds: f64| (seconds / dt).round().max(0.0);
        let durations = actions
            .iter()
            .map(|a| match a.duration_max_s {
                None => steps(a.duration_s) as u64,
                Some(max) => {
                    let (lo, hi) = (steps(a.duration_s) as u32, steps(max) as u32);
                    let n: u32 = rng.random_range(lo.min(hi)..=hi.max(lo));
                    u64::from(n.saturating_sub(1))
                }
            })
            .collect();
        Self {
            durations,
            ..Self::default()
        }
    }

    /// Drops robot `robot`'s action in progress without an answer (the
    /// robot was disabled); returns its command's sequence number, if any.
    pub(crate) fn drop_running(&mut self, robot: usize) -> Option<u64> {
        let i = self.running.iter().position(|r| r.robot == robot)?;
        Some(self.running.remove(i).seq)
    }
}

/// Who acts.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Actor {
    Robot(usize),
    Person(usize),
}

/// The instance acted on and the robot at hand.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Hand {
    pub(crate) instance: usize,
    pub(crate) robot: Option<usize>,
}

/// The first of `reasons` that fits an event's detail, else the last one cut to fit.
pub(crate) fn fit(reasons: &[String]) -> String {
    if let Some(r) = reasons.iter().find(|r| r.len() <= DETAIL_CAPACITY) {
        return r.clone();
    }
    let last = reasons.last().map_or("", String::as_str);
    let mut end = DETAIL_CAPACITY.min(last.len());
    while !last.is_char_boundary(end) {
        end -= 1;
    }
    last[..end].to_string()
}

/// `closed`, `closed or ajar`.
fn any_of(states: &[String]) -> String {
    states.join(" or ")
}

impl World {
    fn actor_position(&self, actor: Actor) -> [f64; 2] {
        match actor {
            Actor::Robot(r) => [self.robots[r].x, self.robots[r].y],
            Actor::Person(p) => [self.humans[p].x, self.humans[p].y],
        }
    }

    /// Whether robot `index` stands still.
    fn still(&self, index: usize) -> bool {
        let r = &self.robots[index];
        r.status != NavStatus::Moving && r.v.abs() < 1e-3 && r.w.abs() < 1e-3
    }

    /// Why `action` cannot be taken by `actor` with `hand` now, if it cannot.
    pub(crate) fn refusal(&self, action: &MapAction, actor: Actor, hand: Hand) -> Option<String> {
        let robot = match actor {
            Actor::Robot(r) => Some(r),
            Actor::Person(_) => hand.robot,
        };
        self.robot_refusal(action, robot, hand)
            .or_else(|| self.state_refusal(action, hand))
            .or_else(|| self.reach_refusal(action, actor, hand))
            .or_else(|| {
                (action.holder == Some(NewHolder::Robot) && hand.robot.is_none())
                    .then(|| "no robot at hand".to_string())
            })
    }

    /// Why `robot` (the acting robot, or the robot at hand of a person's
    /// action) does not meet the action's `robot:` conditions, if it does not.
    pub(crate) fn robot_refusal(
        &self,
        action: &MapAction,
        robot: Option<usize>,
        hand: Hand,
    ) -> Option<String> {
        let condition = action.robot.as_ref()?;
        let Some(index) = robot else {
            return Some("no robot at hand".into());
        };
        let r = &self.robots[index];
        if let Some(missing) = condition.has.iter().find(|e| !r.model.has(e)) {
            return Some(fit(&[
                format!("{} has no {missing}", r.id),
                format!("robot has no {missing}"),
            ]));
        }
        if condition.holds && self.objects.instances[hand.instance].holder != Holder::Robot(index) {
            return Some(fit(&[
                format!("not holding {}", action.object),
                "not holding it".into(),
            ]));
        }
        if let Some(place) = &condition.at {
            let Some(p) = self.map.places.get(place) else {
                return Some(fit(&[format!("no place {place}"), "no such place".into()]));
            };
            let standing = r.status != NavStatus::Moving
                && r.v.abs() < 1e-3
                && dist([r.x, r.y], [p.x, p.y]) <= condition.within_m;
            if !standing {
                return Some(fit(&[format!("not at {place}"), "not there".into()]));
            }
            let came =
                r.status == NavStatus::Arrived && dist(r.goal, [p.x, p.y]) <= condition.within_m;
            if condition.arrived && !came {
                return Some(fit(&[
                    format!("did not come to {place}"),
                    "did not come".into(),
                ]));
            }
        }
        None
    }

    /// Why the object's state or the states `requires` names stand in the way.
    pub(crate) fn state_refusal(&self, action: &MapAction, hand: Hand) -> Option<String> {
        let o = &self.objects.instances[hand.instance];
        if !action.from.is_empty() && !action.from.contains(&o.state) {
            let (state, from) = (&o.state, any_of(&action.from));
            return Some(fit(&[
                format!("{} is {state}, not {from}", o.name),
                format!("is {state}, not {from}"),
                format!("is {state}"),
            ]));
        }
        for (other, wanted) in &action.requires {
            let robot = hand.robot.filter(|_| self.objects.per_robot(other));
            let Some(i) = self.objects.find(other, robot) else {
                return Some(fit(&[
                    format!("no {other} at hand"),
                    "no robot at hand".into(),
                ]));
            };
            let state = &self.objects.instances[i].state;
            if state != wanted {
                return Some(fit(&[
                    format!("{other} is {state}, not {wanted}"),
                    format!("{other} not {wanted}"),
                    format!("needs {other} {wanted}"),
                ]));
            }
        }
        None
    }

    /// Why `actor` is not where `near` wants it, if it is not.
    fn reach_refusal(&self, action: &MapAction, actor: Actor, hand: Hand) -> Option<String> {
        let reach = action.reach_m.unwrap_or(ACT_RANGE);
        let here = self.actor_position(actor);
        let (target, what) = match &action.near {
            Some(Near::Holder) => (
                Some(self.object_position(hand.instance)),
                self.holder_name(hand.instance).to_string(),
            ),
            Some(Near::Place(place)) => (
                self.map.places.get(place).map(|p| [p.x, p.y]),
                place.clone(),
            ),
            Some(Near::Robot) | None => (None, String::new()),
        };
        if let Some(target) = target
            && dist(here, target) > reach
        {
            return Some(fit(&[format!("too far from {what}"), "too far".into()]));
        }
        if action.near == Some(Near::Robot) && !self.standing_by(actor, hand.robot, reach) {
            return Some("no robot standing by".into());
        }
        None
    }

    /// Whether `robot` is another robot than `actor`, standing still within
    /// `reach` of it.
    fn standing_by(&self, actor: Actor, robot: Option<usize>, reach: f64) -> bool {
        let Some(r) = robot else {
            return false;
        };
        let other = !matches!(actor, Actor::Robot(a) if a == r);
        let here = self.actor_position(actor);
        other && self.still(r) && dist(here, [self.robots[r].x, self.robots[r].y]) <= reach
    }

    /// The robots standing by `actor` (see [`World::standing_by`]), lowest index first.
    pub(crate) fn robots_by(&self, actor: Actor, action: &MapAction) -> Vec<Option<usize>> {
        let reach = action.reach_m.unwrap_or(ACT_RANGE);
        (0..self.robots.len())
            .map(Some)
            .filter(|&r| self.standing_by(actor, r, reach))
            .collect()
    }

    /// Robot `robot`'s hand for `action`, or why it cannot take it now. With
    /// `near: robot`, the robot at hand is the first robot standing by for
    /// which the action is enabled; otherwise the object's holder if that is
    /// a robot, else the acting robot (its own instance of a per-robot object).
    fn robot_hand(&self, action: &MapAction, robot: usize) -> Result<Hand, String> {
        let actor = Actor::Robot(robot);
        if action.near == Some(Near::Robot) {
            let mut first = None;
            for candidate in self.robots_by(actor, action) {
                let Some(instance) = self.objects.find(&action.object, candidate) else {
                    continue;
                };
                let hand = Hand {
                    instance,
                    robot: candidate,
                };
                match self.refusal(action, actor, hand) {
                    None => return Ok(hand),
                    Some(reason) => {
                        first.get_or_insert(reason);
                    }
                }
            }
            return Err(first.unwrap_or_else(|| "no robot standing by".into()));
        }
        let Some(instance) = self.objects.find(&action.object, Some(robot)) else {
            return Err(fit(&[
                format!("no {} here", action.object),
                "no such object".into(),
            ]));
        };
        let at_hand = match self.objects.instances[instance].holder {
            Holder::Robot(r) => r,
            _ => robot,
        };
        let hand = Hand {
            instance,
            robot: Some(at_hand),
        };
        match self.refusal(action, actor, hand) {
            None => Ok(hand),
            Some(reason) => Err(reason),
        }
    }

    /// Applies `action` (index into the map's actions) by `actor` on `hand`.
    pub(crate) fn take_action(&mut self, action: usize, actor: Actor, hand: Hand) {
        let action = self.map.actions[action].clone();
        let position = self.object_position(hand.instance);
        let instance = &mut self.objects.instances[hand.instance];
        if let Some(to) = &action.to {
            instance.state.clone_from(to);
        }
        match &action.holder {
            None => {}
            Some(NewHolder::Robot) => {
                if let Some(r) = hand.robot {
                    instance.holder = Holder::Robot(r);
                }
            }
            Some(NewHolder::Actor) => {
                instance.holder = match actor {
                    Actor::Robot(r) => Holder::Robot(r),
                    Actor::Person(p) => Holder::Person(p),
                }
            }
            Some(NewHolder::Place(place)) => instance.holder = Holder::Place(place.clone()),
            Some(NewHolder::Nobody) => {
                instance.holder = Holder::Nobody;
                instance.rest = position;
            }
        }
        tracing::debug!(
            step = self.step,
            action = %action.name,
            object = %action.object,
            actor = ?actor,
            state = %instance.state,
            "data action done"
        );
        if let Some(event) = &action.event {
            let robot = hand.robot.unwrap_or(usize::MAX);
            let status = hand
                .robot
                .map_or(NavStatus::Idle, |r| self.robots[r].status);
            self.event(EventKind::Happened, robot, 0, status, event);
        }
    }

    fn act_failed(&mut self, robot: usize, seq: u64, reason: &str) {
        tracing::debug!(step = self.step, robot = %self.robots[robot].id, seq, reason, "act failed");
        let status = self.robots[robot].status;
        self.event(EventKind::ActionFailed, robot, seq, status, reason);
    }

    fn act_done(&mut self, robot: usize, seq: u64, action: usize, hand: Hand) {
        self.take_action(action, Actor::Robot(robot), hand);
        let name = self.map.actions[action].name.clone();
        let status = self.robots[robot].status;
        self.event(EventKind::ActionDone, robot, seq, status, &name);
    }

    /// Robot `robot` starts the data action `name` on `object` (the command
    /// `act`, sequence number `seq`): refused at once, done at once (no
    /// duration), or running until its duration has passed.
    pub(crate) fn start_act(&mut self, robot: usize, seq: u64, name: &str, object: &str) {
        if let Some(busy) = self.actions.running.iter().find(|r| r.robot == robot) {
            let a = &self.map.actions[busy.action];
            let reason = fit(&[format!("busy with {} {}", a.name, a.object), "busy".into()]);
            self.act_failed(robot, seq, &reason);
            return;
        }
        let Some(index) = self
            .map
            .actions
            .iter()
            .position(|a| a.name == name && a.object == object)
        else {
            let reason = if self.map.objects.contains_key(object) {
                fit(&[
                    format!("no action {name} on {object}"),
                    "unknown action".into(),
                ])
            } else {
                fit(&[format!("unknown object {object}"), "unknown object".into()])
            };
            self.act_failed(robot, seq, &reason);
            return;
        };
        let action = &self.map.actions[index];
        if !action.by_robot() {
            let reason = fit(&[
                format!("{name} is for a {}", action.by),
                "not a robot's action".into(),
            ]);
            self.act_failed(robot, seq, &reason);
            return;
        }
        let hand = match self.robot_hand(action, robot) {
            Ok(hand) => hand,
            Err(reason) => {
                self.act_failed(robot, seq, &reason);
                return;
            }
        };
        let duration = self.actions.durations.get(index).copied().unwrap_or(0);
        if duration == 0 {
            self.act_done(robot, seq, index, hand);
            return;
        }
        tracing::debug!(step = self.step, robot = %self.robots[robot].id, seq, name, object, "act started");
        self.actions.running.push(Running {
            robot,
            seq,
            action: index,
            hand,
            done_at: self.step + duration,
        });
    }

    /// One step of the data actions: robots' actions whose time is up end,
    /// people take the actions enabled for them long enough.
    pub(crate) fn run_actions(&mut self) {
        if self.map.actions.is_empty() {
            return;
        }
        let (due, running): (Vec<Running>, Vec<Running>) =
            std::mem::take(&mut self.actions.running)
                .into_iter()
                .partition(|r| r.done_at <= self.step);
        self.actions.running = running;
        for r in due {
            // The same instance and robot at hand as when it started.
            match self.refusal(&self.map.actions[r.action], Actor::Robot(r.robot), r.hand) {
                None => self.act_done(r.robot, r.seq, r.action, r.hand),
                Some(reason) => self.act_failed(r.robot, r.seq, &reason),
            }
        }
        self.people_act();
    }
}
