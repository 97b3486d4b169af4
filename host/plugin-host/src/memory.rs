//! An in-memory implementation of the host services: a key-value knowledge
//! base and a settable world snapshot whose commands update it. Used by the
//! tests, the benchmark and `adaptask plugin check` (over a
//! sample world or a mission's); the robot runtime uses
//! the simulation instead.

use std::collections::BTreeMap;
use std::sync::{Arc, PoisonError, RwLock};

use crate::services::{
    ActionStatus, Clock, CommandOutcome, Fleet, Human, HumanKind, Knowledge, Motion,
    NavigationStatus, ObjectInfo, Perception, Pose, Position, Services,
};

/// A key-value knowledge base.
#[derive(Debug, Default)]
pub struct MemoryKnowledge {
    facts: RwLock<BTreeMap<String, String>>,
}

impl MemoryKnowledge {
    /// A knowledge base holding `facts`.
    pub fn with_facts<K: Into<String>, V: Into<String>>(
        facts: impl IntoIterator<Item = (K, V)>,
    ) -> Self {
        Self {
            facts: RwLock::new(
                facts
                    .into_iter()
                    .map(|(k, v)| (k.into(), v.into()))
                    .collect(),
            ),
        }
    }

    /// Every fact, sorted by key.
    pub fn facts(&self) -> BTreeMap<String, String> {
        self.facts
            .read()
            .unwrap_or_else(PoisonError::into_inner)
            .clone()
    }
}

impl Knowledge for MemoryKnowledge {
    fn get(&self, key: &str) -> Option<String> {
        self.facts
            .read()
            .unwrap_or_else(PoisonError::into_inner)
            .get(key)
            .cloned()
    }
    fn set(&self, key: &str, value: &str) {
        self.facts
            .write()
            .unwrap_or_else(PoisonError::into_inner)
            .insert(key.to_string(), value.to_string());
    }
}

/// An axis-aligned room of the map.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RoomBounds {
    /// Lower-left corner.
    pub min: Position,
    /// Upper-right corner.
    pub max: Position,
}

impl RoomBounds {
    fn contains(&self, p: Position) -> bool {
        p.x >= self.min.x && p.x <= self.max.x && p.y >= self.min.y && p.y <= self.max.y
    }
}

/// An object action that was accepted and is under way.
#[derive(Debug, Clone, PartialEq)]
pub enum PendingAction {
    /// Picking the object onto the robot.
    Pick(String),
    /// Placing the object on a place.
    Place(String, String),
    /// Unfolding the object at a place.
    Unfold(String, String),
    /// Taking the data action `.0` on the object `.1`.
    Act(String, String),
}

/// A data action `act` may take in the in-memory world (the robot side of a
/// map.yaml `actions:` entry): on `object`, from one of the states `from`
/// (empty: any), leaving it in state `to`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct DataAction {
    /// The verb, e.g. `open`.
    pub name: String,
    /// The object it acts on, e.g. `locked_drawer`.
    pub object: String,
    /// The states the object must be in (empty: any).
    pub from: Vec<String>,
    /// The state afterwards.
    pub to: String,
}

/// The state of the world as one robot sees it.
#[derive(Debug, Clone, PartialEq)]
pub struct Snapshot {
    /// This robot's id.
    pub robot_id: String,
    /// This robot's pose.
    pub pose: Pose,
    /// Named places.
    pub places: BTreeMap<String, Position>,
    /// Rooms.
    pub rooms: BTreeMap<String, RoomBounds>,
    /// Humans.
    pub humans: Vec<Human>,
    /// The simulation's kind name of a human by id (`technician`,
    /// `resident`, ...), for `count_kind_*`; a human not listed has the name
    /// of their [`HumanKind`] (see [`Snapshot::kind_name`]).
    pub kinds: BTreeMap<String, String>,
    /// Objects by name.
    pub objects: BTreeMap<String, ObjectInfo>,
    /// The navigation goal, if any.
    pub goal: Option<Position>,
    /// Progress of navigation.
    pub navigation: NavigationStatus,
    /// The object action under way, if any.
    pub pending: Option<PendingAction>,
    /// The data actions `act` may take.
    pub actions: Vec<DataAction>,
    /// Progress of the object action.
    pub action: ActionStatus,
    /// The last velocity command `(linear, angular)`.
    pub velocity: (f64, f64),
    /// Roles called through `fleet`, in order, with the reason.
    pub calls: Vec<(String, String)>,
    /// Roles that `fleet.call-robot` accepts.
    pub callable_roles: Vec<String>,
    /// Simulation seconds.
    pub time: f64,
    /// Simulation steps.
    pub step: u64,
}

impl Snapshot {
    /// An empty world with one robot at the origin.
    pub fn new(robot_id: &str) -> Self {
        Self {
            robot_id: robot_id.to_string(),
            pose: Pose::default(),
            places: BTreeMap::new(),
            rooms: BTreeMap::new(),
            humans: Vec::new(),
            kinds: BTreeMap::new(),
            objects: BTreeMap::new(),
            goal: None,
            navigation: NavigationStatus::Idle,
            pending: None,
            actions: Vec::new(),
            action: ActionStatus::Idle,
            velocity: (0.0, 0.0),
            calls: Vec::new(),
            callable_roles: Vec::new(),
            time: 0.0,
            step: 0,
        }
    }

    /// The simulation's kind name of `human`: its entry in [`Snapshot::kinds`],
    /// else `inpatient` for a patient, `nurse`, `visitor`, `staff` or `other`.
    pub fn kind_name<'a>(&'a self, human: &'a Human) -> &'a str {
        if let Some(kind) = self.kinds.get(&human.id) {
            return kind;
        }
        match human.kind {
            HumanKind::Patient => "inpatient",
            HumanKind::Nurse => "nurse",
            HumanKind::Visitor => "visitor",
            HumanKind::Staff => "staff",
            HumanKind::Other => "other",
        }
    }

    /// Applies the data action `action` on `object`: its new state, or why not.
    fn apply_act(&mut self, action: &str, object: &str) -> ActionStatus {
        let Some(rule) = self
            .actions
            .iter()
            .find(|a| a.name == action && a.object == object)
        else {
            return ActionStatus::Failed(format!("no action `{action}` on `{object}`"));
        };
        let Some(obj) = self.objects.get_mut(object) else {
            return ActionStatus::Failed(format!("object `{object}` vanished"));
        };
        if !rule.from.is_empty() && !rule.from.contains(&obj.state) {
            return ActionStatus::Failed(format!(
                "{object} is {}, not {}",
                obj.state,
                rule.from.join(" or ")
            ));
        }
        obj.state = rule.to.clone();
        ActionStatus::Done
    }
}

/// A settable world snapshot implementing perception, motion, fleet and clock.
/// Commands update the snapshot; [`MemoryWorld::settle`] completes them.
#[derive(Debug)]
pub struct MemoryWorld {
    state: RwLock<Snapshot>,
}

impl MemoryWorld {
    /// A world in the given state.
    pub fn new(snapshot: Snapshot) -> Self {
        Self {
            state: RwLock::new(snapshot),
        }
    }

    /// A copy of the current state.
    pub fn snapshot(&self) -> Snapshot {
        self.state
            .read()
            .unwrap_or_else(PoisonError::into_inner)
            .clone()
    }

    /// Changes the state.
    pub fn update<R>(&self, change: impl FnOnce(&mut Snapshot) -> R) -> R {
        change(&mut self.state.write().unwrap_or_else(PoisonError::into_inner))
    }

    /// Advances the clock by one step of `dt` seconds and completes the
    /// navigation goal and the object action under way.
    pub fn settle(&self, dt: f64) {
        self.update(|s| {
            s.step += 1;
            s.time += dt;
            if let Some(goal) = s.goal.take() {
                s.pose.x = goal.x;
                s.pose.y = goal.y;
                s.navigation = NavigationStatus::Arrived;
            }
            let Some(pending) = s.pending.take() else {
                return;
            };
            if let PendingAction::Act(action, object) = &pending {
                s.action = s.apply_act(action, object);
                return;
            }
            let robot = s.robot_id.clone();
            let pose = s.pose;
            let (name, state, holder, at) = match &pending {
                PendingAction::Pick(o) => (
                    o,
                    "held",
                    Some(robot),
                    Position {
                        x: pose.x,
                        y: pose.y,
                    },
                ),
                PendingAction::Place(o, p) | PendingAction::Unfold(o, p) => {
                    let at = s.places.get(p).copied().unwrap_or(Position {
                        x: pose.x,
                        y: pose.y,
                    });
                    let state = if matches!(pending, PendingAction::Place(..)) {
                        "on-table"
                    } else {
                        "unfolded"
                    };
                    (o, state, Some(p.clone()), at)
                }
                PendingAction::Act(..) => return,
            };
            if let Some(obj) = s.objects.get_mut(name) {
                obj.state = state.to_string();
                obj.holder = holder;
                obj.position = at;
                s.action = ActionStatus::Done;
            } else {
                s.action = ActionStatus::Failed(format!("object `{name}` vanished"));
            }
        });
    }

    /// Every service of one robot over this world and `knowledge`.
    pub fn services(self: &Arc<Self>, knowledge: Arc<MemoryKnowledge>) -> Services {
        Services {
            knowledge,
            perception: self.clone(),
            motion: self.clone(),
            fleet: self.clone(),
            clock: self.clone(),
        }
    }

    fn start_action(&self, object: &str, action: PendingAction) -> CommandOutcome {
        self.update(|s| {
            if !s.objects.contains_key(object) {
                return CommandOutcome::Refused(format!("no object `{object}` in the world"));
            }
            if let PendingAction::Place(_, p) | PendingAction::Unfold(_, p) = &action
                && !s.places.contains_key(p)
            {
                return CommandOutcome::Refused(format!("no place `{p}` on the map"));
            }
            s.pending = Some(action);
            s.action = ActionStatus::InProgress;
            CommandOutcome::Accepted
        })
    }
}

fn in_radius(h: &Human, c: Position, r: f64) -> bool {
    let (dx, dy) = (h.position.x - c.x, h.position.y - c.y);
    dx * dx + dy * dy <= r * r
}

impl Perception for MemoryWorld {
    fn robot_id(&self) -> String {
        self.state
            .read()
            .unwrap_or_else(PoisonError::into_inner)
            .robot_id
            .clone()
    }
    fn own_pose(&self) -> Pose {
        self.state
            .read()
            .unwrap_or_else(PoisonError::into_inner)
            .pose
    }
    fn humans_in_room(&self, room: &str) -> Result<Vec<Human>, String> {
        let s = self.state.read().unwrap_or_else(PoisonError::into_inner);
        let bounds = s
            .rooms
            .get(room)
            .ok_or_else(|| format!("the map has no room `{room}`"))?;
        Ok(s.humans
            .iter()
            .filter(|h| bounds.contains(h.position))
            .cloned()
            .collect())
    }
    fn count_in_room(&self, room: &str, except: Option<&str>) -> Result<u32, String> {
        let s = self.state.read().unwrap_or_else(PoisonError::into_inner);
        let bounds = s
            .rooms
            .get(room)
            .ok_or_else(|| format!("the map has no room `{room}`"))?;
        let n = s
            .humans
            .iter()
            .filter(|h| bounds.contains(h.position) && Some(h.id.as_str()) != except)
            .count();
        Ok(u32::try_from(n).unwrap_or(u32::MAX))
    }
    fn humans_within(&self, center: Position, radius: f64) -> Vec<Human> {
        let s = self.state.read().unwrap_or_else(PoisonError::into_inner);
        s.humans
            .iter()
            .filter(|h| in_radius(h, center, radius))
            .cloned()
            .collect()
    }
    fn count_kind_in_room(&self, room: &str, kind: &str) -> Result<u32, String> {
        let s = self.state.read().unwrap_or_else(PoisonError::into_inner);
        let bounds = s
            .rooms
            .get(room)
            .ok_or_else(|| format!("the map has no room `{room}`"))?;
        let n = s
            .humans
            .iter()
            .filter(|h| bounds.contains(h.position) && s.kind_name(h) == kind)
            .count();
        Ok(u32::try_from(n).unwrap_or(u32::MAX))
    }
    fn count_kind_within(&self, center: Position, radius: f64, kind: &str) -> u32 {
        let s = self.state.read().unwrap_or_else(PoisonError::into_inner);
        let n = s
            .humans
            .iter()
            .filter(|h| in_radius(h, center, radius) && s.kind_name(h) == kind)
            .count();
        u32::try_from(n).unwrap_or(u32::MAX)
    }
    fn object_state(&self, name: &str) -> Option<ObjectInfo> {
        self.state
            .read()
            .unwrap_or_else(PoisonError::into_inner)
            .objects
            .get(name)
            .cloned()
    }
    fn navigation(&self) -> NavigationStatus {
        self.state
            .read()
            .unwrap_or_else(PoisonError::into_inner)
            .navigation
            .clone()
    }
    fn action(&self) -> ActionStatus {
        self.state
            .read()
            .unwrap_or_else(PoisonError::into_inner)
            .action
            .clone()
    }
}

impl Motion for MemoryWorld {
    fn go_to_place(&self, place: &str) -> CommandOutcome {
        self.update(|s| match s.places.get(place) {
            Some(p) => {
                s.goal = Some(*p);
                s.navigation = NavigationStatus::Moving;
                CommandOutcome::Accepted
            }
            None => CommandOutcome::Refused(format!("no place `{place}` on the map")),
        })
    }
    fn go_to_point(&self, target: Position) -> CommandOutcome {
        self.update(|s| {
            s.goal = Some(target);
            s.navigation = NavigationStatus::Moving;
            CommandOutcome::Accepted
        })
    }
    fn set_velocity(&self, linear: f64, angular: f64) -> CommandOutcome {
        self.update(|s| {
            s.velocity = (linear, angular);
            CommandOutcome::Accepted
        })
    }
    fn stop(&self) {
        self.update(|s| {
            s.goal = None;
            s.velocity = (0.0, 0.0);
            s.navigation = NavigationStatus::Idle;
        })
    }
    fn pick(&self, object: &str) -> CommandOutcome {
        self.start_action(object, PendingAction::Pick(object.to_string()))
    }
    fn place(&self, object: &str, place: &str) -> CommandOutcome {
        self.start_action(
            object,
            PendingAction::Place(object.to_string(), place.to_string()),
        )
    }
    fn unfold(&self, object: &str, place: &str) -> CommandOutcome {
        self.start_action(
            object,
            PendingAction::Unfold(object.to_string(), place.to_string()),
        )
    }
    fn act(&self, action: &str, object: &str) -> CommandOutcome {
        self.start_action(
            object,
            PendingAction::Act(action.to_string(), object.to_string()),
        )
    }
}

impl Fleet for MemoryWorld {
    fn call_robot(&self, role: &str, reason: &str) -> CommandOutcome {
        self.update(|s| {
            if s.callable_roles.iter().any(|r| r == role) {
                s.calls.push((role.to_string(), reason.to_string()));
                CommandOutcome::Accepted
            } else {
                CommandOutcome::Refused(format!("no robot plays the role `{role}`"))
            }
        })
    }
}

impl Clock for MemoryWorld {
    fn now(&self) -> f64 {
        self.state
            .read()
            .unwrap_or_else(PoisonError::into_inner)
            .time
    }
    fn step(&self) -> u64 {
        self.state
            .read()
            .unwrap_or_else(PoisonError::into_inner)
            .step
    }
}

/// The tests' sample world, shared with the integration tests.
#[cfg(test)]
#[path = "../tests/common/food_delivery.rs"]
mod food_delivery_sample;

#[cfg(test)]
mod tests {
    use super::food_delivery_sample::food_delivery;
    use super::*;
    use crate::services::Posture;

    /// A human standing at a point.
    fn human(id: &str, kind: HumanKind, x: f64, y: f64) -> Human {
        Human {
            id: id.into(),
            kind,
            posture: Posture::Standing,
            position: Position { x, y },
        }
    }

    #[test]
    fn room_membership_and_unknown_room() {
        let (world, _) = food_delivery("bedridden");
        world.update(|s| s.humans.push(human("nurse-1", HumanKind::Nurse, 2.0, 2.0)));
        let in_room = world.humans_in_room("patient_room").expect("room exists");
        assert_eq!(
            in_room.iter().map(|h| h.id.as_str()).collect::<Vec<_>>(),
            ["inpatient"]
        );
        assert!(
            world
                .humans_in_room("kitchen")
                .expect_err("no such room")
                .contains("kitchen")
        );
        assert_eq!(
            world.humans_within(Position { x: 2.0, y: 2.5 }, 1.0).len(),
            1
        );
    }

    #[test]
    fn commands_update_the_world_and_settle_completes_them() {
        let (world, knowledge) = food_delivery("needs-help");
        assert_eq!(
            world.go_to_place("nowhere"),
            CommandOutcome::Refused("no place `nowhere` on the map".into())
        );
        assert_eq!(world.go_to_place("patient_table"), CommandOutcome::Accepted);
        assert_eq!(world.pick("meal"), CommandOutcome::Accepted);
        assert_eq!(world.action(), ActionStatus::InProgress);
        world.settle(0.1);
        assert_eq!(world.navigation(), NavigationStatus::Arrived);
        assert_eq!(world.action(), ActionStatus::Done);
        assert_eq!(world.object_state("meal").expect("meal").state, "held");
        assert_eq!(world.step(), 1);
        knowledge.set("call.x", "y");
        assert_eq!(knowledge.get("call.x").as_deref(), Some("y"));
        assert!(matches!(
            world.call_robot("pilot", "r"),
            CommandOutcome::Refused(_)
        ));
    }
}
