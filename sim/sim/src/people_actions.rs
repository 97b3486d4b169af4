//! People's data actions (map.yaml `actions:` whose `by` names kinds of
//! person): they happen by themselves.
//!
//! At every step, for each person's action in map order, every robot at
//! hand for which someone may take it (see [`crate::actions`]) keeps a
//! timer: it starts on the first step someone may, runs while anyone may
//! (whoever it is), and restarts once nobody may. When it runs out the
//! action is taken by the first person of the first `who:` entry anyone
//! meets, in scenario order (without `who:`, any person of a `by` kind who
//! stands still). With `approach: true` on an entry, a person who meets
//! it but lies in bed gets up and walks to the robot at hand when the
//! action is enabled but for the person, and nobody of that entry walks
//! already.

use std::borrow::Cow;

use adaptask_mission::map::{MapAction, Near, PersonCondition};
use adaptask_sim_ipc::{HumanKind, HumanPosture};

use crate::actions::{Actor, Hand, Waiting};
use crate::objects::Holder;
use crate::world::World;

/// The `who:` entries of `action`, or the one its `by` implies.
fn entries(action: &MapAction) -> Cow<'_, [PersonCondition]> {
    if action.who.is_empty() {
        Cow::Owned(vec![PersonCondition {
            kinds: action.kinds().map(str::to_string).collect(),
            status: Vec::new(),
            posture: Vec::new(),
            in_room: None,
            still: true,
            approach: false,
        }])
    } else {
        Cow::Borrowed(&action.who)
    }
}

impl World {
    /// Whether person `person` meets `entry` (its posture aside when `any_posture`).
    fn meets(&self, entry: &PersonCondition, person: usize, any_posture: bool) -> bool {
        let (h, p) = (&self.humans[person], &self.people[person]);
        let named = |list: &[String], name: &str| list.is_empty() || list.iter().any(|n| n == name);
        p.present
            && (!entry.still || p.resting())
            && entry
                .kinds
                .iter()
                .any(|k| HumanKind::parse(k) == Some(h.kind))
            && named(&entry.status, h.status.as_str())
            && (any_posture || named(&entry.posture, h.posture.as_str()))
            && entry.in_room.as_ref().is_none_or(|room| {
                self.map
                    .rooms
                    .get(room)
                    .is_some_and(|r| r.contains(h.x, h.y))
            })
    }

    /// The hands a person's `action` may be taken with: robots standing by
    /// `person` (`near: robot`; none without a person), every robot (a
    /// per-robot object, or `robot:` conditions on a shared object no robot
    /// holds), the robot holding the shared object, or no robot.
    fn hands(&self, action: &MapAction, person: Option<usize>) -> Vec<Hand> {
        let robots: Vec<Option<usize>> = if action.near == Some(Near::Robot) {
            person.map_or_else(Vec::new, |p| self.robots_by(Actor::Person(p), action))
        } else if self.objects.per_robot(&action.object) {
            (0..self.robots.len()).map(Some).collect()
        } else {
            let shared = self.objects.find(&action.object, None);
            match shared.map(|i| &self.objects.instances[i].holder) {
                Some(Holder::Robot(r)) => vec![Some(*r)],
                _ if action.robot.is_some() => (0..self.robots.len()).map(Some).collect(),
                _ => vec![None],
            }
        };
        robots
            .into_iter()
            .filter_map(|robot| {
                let instance = self.objects.find(&action.object, robot)?;
                Some(Hand { instance, robot })
            })
            .collect()
    }

    /// Who may take `action` now, per robot at hand: (hand, person), by robot.
    fn takers(&self, action: &MapAction) -> Vec<(Hand, usize)> {
        let mut found: Vec<(Hand, usize)> = Vec::new();
        for entry in entries(action).iter() {
            for person in 0..self.humans.len() {
                if !self.meets(entry, person, false) {
                    continue;
                }
                for hand in self.hands(action, Some(person)) {
                    if !found.iter().any(|(h, _)| h.robot == hand.robot)
                        && self.refusal(action, Actor::Person(person), hand).is_none()
                    {
                        found.push((hand, person));
                    }
                }
            }
        }
        found.sort_by_key(|(hand, _)| hand.robot);
        found
    }

    /// The robots at hand for which `action` is enabled but for the person.
    fn waiting_for_someone(&self, action: &MapAction, taken: &[(Hand, usize)]) -> Vec<usize> {
        self.hands(action, None)
            .into_iter()
            .filter(|hand| !taken.iter().any(|(h, _)| h.robot == hand.robot))
            .filter(|&hand| {
                self.robot_refusal(action, hand.robot, hand).is_none()
                    && self.state_refusal(action, hand).is_none()
            })
            .filter_map(|hand| hand.robot)
            .collect()
    }

    /// A person of an `approach` entry lying in bed gets up and walks to robot `robot`.
    fn approach(&mut self, action: usize, robot: usize) {
        let entries = entries(&self.map.actions[action]).into_owned();
        for entry in entries.iter().filter(|e| e.approach) {
            let mut loose = entry.clone();
            loose.still = false;
            let walking = (0..self.humans.len())
                .any(|p| self.people[p].walk.is_some() && self.meets(&loose, p, true));
            if walking {
                return;
            }
            let in_bed = (0..self.humans.len()).find(|&p| {
                self.humans[p].posture == HumanPosture::InBed
                    && self.people[p].resting()
                    && self.meets(entry, p, true)
            });
            if let Some(person) = in_bed {
                if !crate::people::get_up_to(self, person, robot) {
                    tracing::info!(step = self.step, person = %self.humans[person].id, "finds no way to the robot");
                }
                return;
            }
        }
    }

    /// One step of the people's actions.
    pub(crate) fn people_act(&mut self) {
        for action in 0..self.map.actions.len() {
            if self.map.actions[action].by_robot() {
                continue;
            }
            let a = &self.map.actions[action];
            let ready = self.takers(a);
            if a.who.iter().any(|e| e.approach) {
                for robot in self.waiting_for_someone(a, &ready) {
                    self.approach(action, robot);
                }
            }
            self.actions
                .waiting
                .retain(|w| w.action != action || ready.iter().any(|(h, _)| h.robot == w.at_hand));
            let duration = self.actions.durations.get(action).copied().unwrap_or(0);
            for (hand, _) in ready {
                let since = match self
                    .actions
                    .waiting
                    .iter()
                    .find(|w| w.action == action && w.at_hand == hand.robot)
                {
                    Some(w) => w.since,
                    None => {
                        self.actions.waiting.push(Waiting {
                            action,
                            at_hand: hand.robot,
                            since: self.step,
                        });
                        self.step
                    }
                };
                if self.step < since + duration {
                    continue;
                }
                // Chosen now: an action taken just before may have changed who may.
                let now = self.takers(&self.map.actions[action]);
                let Some(&(hand, person)) = now.iter().find(|(h, _)| h.robot == hand.robot) else {
                    continue;
                };
                self.actions
                    .waiting
                    .retain(|w| !(w.action == action && w.at_hand == hand.robot));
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
