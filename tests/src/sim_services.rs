//! The plugin host's services for one robot, answered by the simulation.

use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex, MutexGuard, PoisonError};

use adaptask_mission::map::Map;
use adaptask_plugin_host::services::{
    ActionStatus, Clock, CommandOutcome, Fleet, Human, HumanKind as PluginHumanKind, Knowledge,
    Motion, NavigationStatus, ObjectInfo, Perception, Pose, Position, Posture, Services,
};
use adaptask_sim::{BED_PLACE, TABLE_PLACE, World, perception};
use adaptask_sim_ipc::{
    CommandKind, EventKind, HumanKind, HumanPosture, NavStatus, RobotCommand, SimEvent, WorldState,
};

/// A simulated world shared by the robots acting in it.
pub type SharedWorld = Arc<Mutex<World>>;

/// Locks the shared world, going on after a panic elsewhere (the world stays consistent
/// between steps).
pub fn lock(world: &SharedWorld) -> MutexGuard<'_, World> {
    world.lock().unwrap_or_else(PoisonError::into_inner)
}

/// Simulator events that nobody has consumed yet: the spontaneous ones
/// (people acting) drained from the world while answering a robot's command.
#[derive(Debug, Clone, Default)]
pub struct EventLog(Arc<Mutex<Vec<SimEvent>>>);

impl EventLog {
    fn keep(&self, events: impl IntoIterator<Item = SimEvent>) {
        self.0
            .lock()
            .unwrap_or_else(PoisonError::into_inner)
            .extend(events);
    }

    /// Takes the events logged so far followed by those the world holds now.
    pub fn take_with(&self, world: &SharedWorld) -> Vec<SimEvent> {
        let fresh = lock(world).drain_events();
        let mut kept = std::mem::take(&mut *self.0.lock().unwrap_or_else(PoisonError::into_inner));
        kept.extend(fresh);
        kept
    }
}

/// One robot's perception, motion, fleet requests and clock over a shared world.
pub struct SimRobot {
    id: String,
    world: SharedWorld,
    map: Map,
    events: EventLog,
    seq: AtomicU64,
    action: Mutex<ActionStatus>,
    calls: Mutex<Vec<(String, String)>>,
}

impl std::fmt::Debug for SimRobot {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SimRobot")
            .field("id", &self.id)
            .finish_non_exhaustive()
    }
}

impl SimRobot {
    /// The robot `id` of `world`; events it drains that answer no command of
    /// its own go to `events`, shared with whoever watches the world.
    pub fn new(id: &str, world: SharedWorld, events: EventLog) -> Arc<Self> {
        let map = lock(&world).map().clone();
        Arc::new(Self {
            id: id.to_string(),
            world,
            map,
            events,
            seq: AtomicU64::new(1),
            action: Mutex::new(ActionStatus::Idle),
            calls: Mutex::new(Vec::new()),
        })
    }

    /// The services a plugin of this robot gets, with `knowledge` as its knowledge base.
    pub fn services(self: &Arc<Self>, knowledge: Arc<dyn Knowledge>) -> Services {
        Services {
            knowledge,
            perception: self.clone(),
            motion: self.clone(),
            fleet: self.clone(),
            clock: self.clone(),
        }
    }

    /// The robots called so far through the fleet interface, as `(role, reason)`.
    pub fn calls(&self) -> Vec<(String, String)> {
        self.calls
            .lock()
            .unwrap_or_else(PoisonError::into_inner)
            .clone()
    }

    fn state(&self) -> Box<WorldState> {
        lock(&self.world).state()
    }

    /// Sends a command now and returns the event the world answered it with at once, if any.
    fn command(&self, kind: CommandKind, target: &str, x: f64, y: f64) -> Option<SimEvent> {
        let seq = self.seq.fetch_add(1, Ordering::Relaxed);
        let mut world = lock(&self.world);
        world.apply(&RobotCommand::new(seq, &self.id, kind, target, x, y));
        let (answers, others): (Vec<SimEvent>, Vec<SimEvent>) = world
            .drain_events()
            .into_iter()
            .partition(|e| e.seq == seq && e.robot.as_str() == self.id);
        self.events.keep(others);
        answers.into_iter().next()
    }

    fn action_command(&self, kind: CommandKind, target: &str) -> CommandOutcome {
        let answer = self.command(kind, target, 0.0, 0.0);
        let status = match answer.as_ref().and_then(SimEvent::event_kind) {
            Some(EventKind::ActionDone) => ActionStatus::Done,
            Some(EventKind::ActionFailed | EventKind::Rejected) => ActionStatus::Failed(format!(
                "{} `{target}`: {}",
                kind.as_str(),
                answer
                    .map(|e| e.detail.as_str().to_string())
                    .unwrap_or_default()
            )),
            _ => ActionStatus::InProgress,
        };
        *self.action.lock().unwrap_or_else(PoisonError::into_inner) = status;
        CommandOutcome::Accepted
    }
}

fn human(h: perception::PerceivedHuman) -> Human {
    Human {
        id: h.id,
        kind: match h.kind {
            HumanKind::Inpatient => PluginHumanKind::Patient,
            HumanKind::Visitor => PluginHumanKind::Visitor,
            HumanKind::Nurse => PluginHumanKind::Nurse,
            HumanKind::KitchenAssistant => PluginHumanKind::Staff,
        },
        posture: match h.posture {
            HumanPosture::Standing => Posture::Standing,
            HumanPosture::InBed => Posture::Lying,
            HumanPosture::ByTable => Posture::Sitting,
        },
        position: Position { x: h.x, y: h.y },
    }
}

impl Perception for SimRobot {
    fn robot_id(&self) -> String {
        self.id.clone()
    }

    fn own_pose(&self) -> Pose {
        perception::own_pose(&self.state(), &self.id)
            .map(|p| Pose {
                x: p.x,
                y: p.y,
                theta: p.theta,
            })
            .unwrap_or_default()
    }

    fn humans_in_room(&self, room: &str) -> Result<Vec<Human>, String> {
        perception::humans_in_room(&self.state(), &self.map, room)
            .map(|hs| hs.into_iter().map(human).collect())
            .map_err(|e| e.to_string())
    }

    fn humans_within(&self, center: Position, radius: f64) -> Vec<Human> {
        perception::humans_within(&self.state(), center.x, center.y, radius)
            .into_iter()
            .map(human)
            .collect()
    }

    fn object_state(&self, name: &str) -> Option<ObjectInfo> {
        let state = self.state();
        let object = perception::object_state(&state, name).ok()?;
        let position = object
            .holder
            .as_deref()
            .and_then(|holder| perception::own_pose(&state, holder).ok())
            .map(|p| Position { x: p.x, y: p.y })
            .unwrap_or_default();
        Some(ObjectInfo {
            name: object.name,
            state: object.status.as_str().to_string(),
            holder: object.holder,
            position,
        })
    }

    fn navigation(&self) -> NavigationStatus {
        match perception::nav_status(&self.state(), &self.id) {
            Ok(NavStatus::Idle) => NavigationStatus::Idle,
            Ok(NavStatus::Moving | NavStatus::Teleoperated) => NavigationStatus::Moving,
            Ok(NavStatus::Arrived) => NavigationStatus::Arrived,
            Ok(failure) => NavigationStatus::Failed(failure.as_str().to_string()),
            Err(e) => NavigationStatus::Failed(e.to_string()),
        }
    }

    fn action(&self) -> ActionStatus {
        self.action
            .lock()
            .unwrap_or_else(PoisonError::into_inner)
            .clone()
    }
}

impl Motion for SimRobot {
    fn go_to_place(&self, place: &str) -> CommandOutcome {
        if !self.map.places.contains_key(place) {
            return CommandOutcome::Refused(format!("no place `{place}` on the map"));
        }
        self.command(CommandKind::GoToPlace, place, 0.0, 0.0);
        CommandOutcome::Accepted
    }

    fn go_to_point(&self, target: Position) -> CommandOutcome {
        self.command(CommandKind::GoToPoint, "", target.x, target.y);
        CommandOutcome::Accepted
    }

    fn set_velocity(&self, linear: f64, angular: f64) -> CommandOutcome {
        self.command(CommandKind::Velocity, "", linear, angular);
        CommandOutcome::Accepted
    }

    fn stop(&self) {
        self.command(CommandKind::Stop, "", 0.0, 0.0);
    }

    fn pick(&self, object: &str) -> CommandOutcome {
        // The simulator picks from the tray of the robot holding the object.
        match self.object_state(object).and_then(|o| o.holder) {
            Some(holder) => self.action_command(CommandKind::Pick, &holder),
            None => CommandOutcome::Refused(format!("`{object}` is on no robot's tray")),
        }
    }

    fn place(&self, _object: &str, place: &str) -> CommandOutcome {
        let surface = match place {
            TABLE_PLACE => "table",
            BED_PLACE => "bed_table",
            other => {
                return CommandOutcome::Refused(format!(
                    "nothing to place on at `{other}` (surfaces: {TABLE_PLACE}, {BED_PLACE})"
                ));
            }
        };
        self.action_command(CommandKind::Place, surface)
    }

    fn unfold(&self, _object: &str, place: &str) -> CommandOutcome {
        if place != BED_PLACE {
            return CommandOutcome::Refused(format!(
                "the bed table unfolds at `{BED_PLACE}`, not `{place}`"
            ));
        }
        self.action_command(CommandKind::Unfold, "bed_table")
    }
}

impl Fleet for SimRobot {
    fn call_robot(&self, role: &str, reason: &str) -> CommandOutcome {
        self.calls
            .lock()
            .unwrap_or_else(PoisonError::into_inner)
            .push((role.to_string(), reason.to_string()));
        CommandOutcome::Accepted
    }
}

impl Clock for SimRobot {
    fn now(&self) -> f64 {
        lock(&self.world).time()
    }

    fn step(&self) -> u64 {
        lock(&self.world).step_count()
    }
}
