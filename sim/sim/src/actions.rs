//! Data actions (map.yaml `actions:`, see `docs/mission-format.md`).
//!
//! - A robot's action starts on the command `act(action, object)`
//!   ([`adaptask_sim_ipc::CommandKind::Act`]): its conditions (`by: robot`,
//!   `from`, `requires`, `near`) are checked at once — a failure is answered
//!   with `action-failed` and a reason — and again when its `duration_s` (in
//!   steps of the clock) has run out; then `to` and `holder` apply, its
//!   `event` is reported ([`EventKind::Happened`]) and the command is answered
//!   with `action-done`, its sequence number echoed.
//! - A person's action happens by itself: a present person of the kind `by`
//!   who stands still and for whom the action is enabled keeps a timer; after
//!   `duration_s` of being enabled (the same robot at hand all along) it
//!   applies and its event is reported. The timer restarts when the action
//!   stops being enabled.
//!
//! "The robot at hand": with `near: robot`, the robot standing still within
//! [`ACT_RANGE`] of the actor (another robot, for a robot's action) for which
//! the action is enabled, lowest index first; otherwise, for a robot's
//! action, the object's holder if that is a robot, else the acting robot; for
//! a person's, the robot of a per-robot instance, or the robot holding the
//! object. Actions and people are visited
//! in order, so runs are deterministic.

use adaptask_mission::map::{MapAction, Near, NewHolder};
use adaptask_mission::world_data::NAME_LIMIT as NAME_CAPACITY;
use adaptask_sim_ipc::{EventKind, HumanKind, NavStatus};

use crate::nav::dist;
use crate::objects::Holder;
use crate::world::World;

/// How close an actor must be to what `near` names, metres.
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

/// A person's action being enabled.
#[derive(Debug, Clone)]
struct Waiting {
    action: usize,
    person: usize,
    at_hand: Option<usize>,
    since: u64,
}

/// The actions in progress.
#[derive(Debug, Clone, Default)]
pub(crate) struct Actions {
    running: Vec<Running>,
    waiting: Vec<Waiting>,
}

/// Who acts.
#[derive(Debug, Clone, Copy)]
enum Actor {
    Robot(usize),
    Person(usize),
}

/// The instance acted on and the robot at hand.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Hand {
    instance: usize,
    robot: Option<usize>,
}

/// The first of `reasons` that fits an event's detail, else the last one cut to fit.
fn fit(reasons: &[String]) -> String {
    if let Some(r) = reasons.iter().find(|r| r.len() <= NAME_CAPACITY) {
        return r.clone();
    }
    let last = reasons.last().map_or("", String::as_str);
    let mut end = NAME_CAPACITY.min(last.len());
    while !last.is_char_boundary(end) {
        end -= 1;
    }
    last[..end].to_string()
}

/// `closed`, `closed or ajar`.
fn any_of(states: &[String]) -> String {
    states.join(" or ")
}

/// The number of steps `seconds` take.
fn steps(world: &World, seconds: f64) -> u64 {
    (seconds / world.dt()).round().max(0.0) as u64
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
    fn refusal(&self, action: &MapAction, actor: Actor, hand: Hand) -> Option<String> {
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
            && dist(here, target) > ACT_RANGE
        {
            return Some(fit(&[format!("too far from {what}"), "too far".into()]));
        }
        if action.near == Some(Near::Robot) && !self.standing_by(actor, hand.robot) {
            return Some("no robot standing by".into());
        }
        if action.holder == Some(NewHolder::Robot) && hand.robot.is_none() {
            return Some("no robot at hand".into());
        }
        None
    }

    /// Whether `robot` is another robot than `actor`, standing still within
    /// [`ACT_RANGE`] of it.
    fn standing_by(&self, actor: Actor, robot: Option<usize>) -> bool {
        let Some(r) = robot else {
            return false;
        };
        let other = !matches!(actor, Actor::Robot(a) if a == r);
        let here = self.actor_position(actor);
        other && self.still(r) && dist(here, [self.robots[r].x, self.robots[r].y]) <= ACT_RANGE
    }

    /// The robots standing by `actor` (see [`World::standing_by`]), lowest index first.
    fn robots_by(&self, actor: Actor) -> Vec<Option<usize>> {
        (0..self.robots.len())
            .map(Some)
            .filter(|&r| self.standing_by(actor, r))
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
            for candidate in self.robots_by(actor) {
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

    /// The first hand for which person `person` may take `action` now.
    fn person_hand(&self, action: &MapAction, person: usize) -> Option<Hand> {
        let candidates: Vec<Option<usize>> = if action.near == Some(Near::Robot) {
            self.robots_by(Actor::Person(person))
        } else if self.objects.per_robot(&action.object) {
            (0..self.robots.len()).map(Some).collect()
        } else {
            let shared = self.objects.find(&action.object, None);
            vec![shared.and_then(|i| match self.objects.instances[i].holder {
                Holder::Robot(r) => Some(r),
                _ => None,
            })]
        };
        candidates.into_iter().find_map(|robot| {
            let instance = self.objects.find(&action.object, robot)?;
            let hand = Hand { instance, robot };
            self.refusal(action, Actor::Person(person), hand)
                .is_none()
                .then_some(hand)
        })
    }

    /// Applies `action` (index into the map's actions) by `actor` on `hand`.
    fn take_action(&mut self, action: usize, actor: Actor, hand: Hand) {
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
        let duration = steps(self, action.duration_s);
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

    fn people_act(&mut self) {
        for action in 0..self.map.actions.len() {
            let a = &self.map.actions[action];
            if a.by_robot() {
                continue;
            }
            let Some(kind) = HumanKind::parse(&a.by) else {
                continue;
            };
            let duration = steps(self, a.duration_s);
            for person in 0..self.humans.len() {
                let a = &self.map.actions[action];
                let hand = (self.humans[person].kind == kind && self.people[person].resting())
                    .then(|| self.person_hand(a, person))
                    .flatten();
                let slot = self
                    .actions
                    .waiting
                    .iter()
                    .position(|w| w.action == action && w.person == person);
                let Some(hand) = hand else {
                    if let Some(i) = slot {
                        self.actions.waiting.remove(i);
                    }
                    continue;
                };
                let since = match slot {
                    Some(i) if self.actions.waiting[i].at_hand == hand.robot => {
                        self.actions.waiting[i].since
                    }
                    Some(i) => {
                        self.actions.waiting[i].at_hand = hand.robot;
                        self.actions.waiting[i].since = self.step;
                        self.step
                    }
                    None => {
                        self.actions.waiting.push(Waiting {
                            action,
                            person,
                            at_hand: hand.robot,
                            since: self.step,
                        });
                        self.step
                    }
                };
                if self.step >= since + duration {
                    self.actions
                        .waiting
                        .retain(|w| !(w.action == action && w.person == person));
                    tracing::info!(
                        step = self.step,
                        person = %self.humans[person].id,
                        action = %self.map.actions[action].name,
                        object = %self.map.actions[action].object,
                        "a person's data action"
                    );
                    self.take_action(action, Actor::Person(person), hand);
                }
            }
        }
    }
}
