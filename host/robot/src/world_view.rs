//! The robot's view of the simulated world, as the plugins' services.
//!
//! Perception reads the latest [`WorldState`] received from the simulation
//! link (copied once per received sample, read in place by every query).
//! Motion commands go to an outbox that the host flushes to the link after
//! each tick; their results come back as simulator events matched by the
//! command's sequence number, so a navigation or action is `Moving` /
//! `InProgress` until the simulator has answered that very command — never
//! a stale answer to an earlier one.
//!
//! A navigation or action not answered within [`RESEND_S`] of simulated
//! time is sent again, with its sequence number, and again every
//! [`RESEND_S`]: across hosts a command or its answer can be lost (a Zenoh
//! router that restarts drops what it held). The simulator applies a
//! command once and answers a repeat with the answer it gave.

use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Mutex, PoisonError, RwLock};

use adaptask_mission::map::Map;
use adaptask_plugin_host::services::{
    ActionStatus, Clock, CommandOutcome, Fleet, Human, Motion as MotionService, NavigationStatus,
    ObjectInfo, Perception, Pose, Position,
};
use adaptask_protocol::Motion;
use adaptask_sim::perception;
use adaptask_sim_ipc::{CommandKind, EventKind, NavStatus, RobotCommand, SimEvent, WorldState};

/// A command whose answer is awaited, or the last answer.
#[derive(Debug, Clone, PartialEq)]
enum Track<S> {
    /// Nothing asked.
    Idle,
    /// Command `seq` sent, no answer yet.
    Pending(u64),
    /// The answer.
    Answered(S),
}

/// Simulated seconds after which an unanswered navigation or action is sent again.
pub(crate) const RESEND_S: f64 = 2.0;

/// A navigation or action sent, kept to send again while it is unanswered.
#[derive(Debug, Clone, Copy)]
struct Unanswered {
    command: RobotCommand,
    /// The world step when it was last sent.
    sent_step: u64,
}

/// The world as one robot sees it, and its commands.
#[derive(Debug)]
pub(crate) struct WorldView {
    id: String,
    map: RwLock<Map>,
    state: RwLock<Box<WorldState>>,
    outbox: Mutex<Vec<RobotCommand>>,
    seq: AtomicU64,
    navigation: Mutex<Track<NavigationStatus>>,
    action: Mutex<Track<ActionStatus>>,
    /// The navigation and the action awaiting their answers, to send again.
    unanswered: Mutex<[Option<Unanswered>; 2]>,
    /// Where the last navigation command goes, what the last action does.
    goal: Mutex<(Motion, Motion)>,
    calls: Mutex<Vec<(String, String)>>,
    sensing: crate::sensing::SensingNoise,
}

fn lock<T>(m: &Mutex<T>) -> std::sync::MutexGuard<'_, T> {
    m.lock().unwrap_or_else(PoisonError::into_inner)
}

impl WorldView {
    /// The view of robot `id`, before any world state arrived.
    pub(crate) fn new(id: &str, sensing: crate::sensing::SensingNoise) -> Self {
        Self {
            id: id.to_string(),
            map: RwLock::new(Map::default()),
            state: RwLock::new(Box::default()),
            outbox: Mutex::new(Vec::new()),
            // Sequence numbers 1.. are the link's hello; commands start above.
            seq: AtomicU64::new(1_000),
            navigation: Mutex::new(Track::Idle),
            action: Mutex::new(Track::Idle),
            unanswered: Mutex::new([None, None]),
            goal: Mutex::new((Motion::None, Motion::None)),
            calls: Mutex::new(Vec::new()),
            sensing,
        }
    }

    /// Sets the map (from the assignment).
    pub(crate) fn set_map(&self, map: Map) {
        *self.map.write().unwrap_or_else(PoisonError::into_inner) = map;
    }

    /// Takes a received world state as the latest.
    pub(crate) fn receive(&self, world: &WorldState) {
        self.state
            .write()
            .unwrap_or_else(PoisonError::into_inner)
            .copy_from(world);
        self.send_unanswered_again(world.step, world.dt);
    }

    /// Sends the navigation and the action again that have waited
    /// [`RESEND_S`] for their answers since they were last sent.
    fn send_unanswered_again(&self, step: u64, dt: f64) {
        if dt <= 0.0 {
            return;
        }
        let every = (RESEND_S / dt).ceil().max(1.0) as u64;
        let pending = [
            match *lock(&self.navigation) {
                Track::Pending(seq) => Some(seq),
                _ => None,
            },
            match *lock(&self.action) {
                Track::Pending(seq) => Some(seq),
                _ => None,
            },
        ];
        let mut unanswered = lock(&self.unanswered);
        for (slot, pending) in unanswered.iter_mut().zip(pending) {
            match slot {
                Some(sent) if Some(sent.command.seq) == pending => {
                    if step >= sent.sent_step + every {
                        tracing::debug!(
                            seq = sent.command.seq,
                            "no answer from the simulator: the command is sent again"
                        );
                        sent.sent_step = step;
                        lock(&self.outbox).push(sent.command);
                    }
                }
                _ => *slot = None,
            }
        }
    }

    /// Keeps `command` (just sent) to send again while unanswered; slot 0 is
    /// the navigation, 1 the action.
    fn await_answer(&self, slot: usize, command: RobotCommand) {
        lock(&self.unanswered)[slot] = Some(Unanswered {
            command,
            sent_step: self.step(),
        });
    }

    /// The step of the latest world state.
    pub(crate) fn step(&self) -> u64 {
        self.state
            .read()
            .unwrap_or_else(PoisonError::into_inner)
            .step
    }

    /// The step length of the latest world state.
    pub(crate) fn dt(&self) -> f64 {
        self.state.read().unwrap_or_else(PoisonError::into_inner).dt
    }

    /// This robot's pose in the latest world state, if it is in it.
    pub(crate) fn pose(&self) -> Option<(f64, f64, f64)> {
        let state = self.state.read().unwrap_or_else(PoisonError::into_inner);
        perception::own_pose(&state, &self.id)
            .ok()
            .map(|p| (p.x, p.y, p.theta))
    }

    /// The objects this robot holds in the latest world state, by name.
    pub(crate) fn holds(&self) -> Vec<String> {
        let state = self.state.read().unwrap_or_else(PoisonError::into_inner);
        state
            .objects()
            .iter()
            .filter(|o| o.holder.as_str() == self.id)
            .map(|o| o.name.as_str().to_string())
            .collect()
    }

    /// Matches the simulator's answers to this robot's commands; returns the
    /// names of the other events (people acting: `meal-loaded`, ...; a data
    /// action's world event by its own name, e.g. `sample-deposited`, whichever
    /// robot was at hand).
    pub(crate) fn absorb(&self, events: &[SimEvent]) -> Vec<String> {
        let mut environment = Vec::new();
        for event in events {
            let Some(kind) = event.event_kind() else {
                continue;
            };
            let mine = event.robot.as_str() == self.id;
            match kind {
                EventKind::Arrived | EventKind::NavFailed if mine => {
                    let mut nav = lock(&self.navigation);
                    if *nav == Track::Pending(event.seq) {
                        *nav = Track::Answered(if kind == EventKind::Arrived {
                            NavigationStatus::Arrived
                        } else {
                            let status =
                                NavStatus::from_code(event.status).unwrap_or(NavStatus::NoPath);
                            NavigationStatus::Failed(status.as_str().to_string())
                        });
                    }
                }
                EventKind::ActionDone | EventKind::ActionFailed | EventKind::Rejected if mine => {
                    let answer = if kind == EventKind::ActionDone {
                        ActionStatus::Done
                    } else {
                        ActionStatus::Failed(event.detail.as_str().to_string())
                    };
                    let mut action = lock(&self.action);
                    if *action == Track::Pending(event.seq) {
                        *action = Track::Answered(answer);
                    } else if kind == EventKind::Rejected {
                        let mut nav = lock(&self.navigation);
                        if *nav == Track::Pending(event.seq) {
                            *nav = Track::Answered(NavigationStatus::Failed(
                                event.detail.as_str().to_string(),
                            ));
                        }
                    }
                }
                EventKind::Arrived
                | EventKind::NavFailed
                | EventKind::ActionDone
                | EventKind::ActionFailed
                | EventKind::Rejected
                | EventKind::Hello => {}
                EventKind::Happened => environment.push(event.detail.as_str().to_string()),
            }
        }
        environment
    }

    /// The commands given since the last call, in order.
    pub(crate) fn take_commands(&self) -> Vec<RobotCommand> {
        std::mem::take(&mut *lock(&self.outbox))
    }

    /// The robots called through the fleet interface, as `(role, reason)`.
    pub(crate) fn calls(&self) -> Vec<(String, String)> {
        lock(&self.calls).clone()
    }

    fn command(&self, kind: CommandKind, target: &str, x: f64, y: f64) -> u64 {
        let seq = self.seq.fetch_add(1, Ordering::Relaxed);
        lock(&self.outbox).push(RobotCommand::new(seq, &self.id, kind, target, x, y));
        seq
    }

    fn navigate(&self, kind: CommandKind, target: &str, x: f64, y: f64) -> CommandOutcome {
        let seq = self.command(kind, target, x, y);
        *lock(&self.navigation) = Track::Pending(seq);
        self.await_answer(0, RobotCommand::new(seq, &self.id, kind, target, x, y));
        lock(&self.goal).0 = match kind {
            CommandKind::GoToPlace => Motion::DrivesTo {
                place: target.to_string(),
            },
            _ => Motion::DrivesToPoint { x, y },
        };
        CommandOutcome::Accepted
    }

    /// Awaits the simulator's answer to the object action `seq`.
    fn track_action(&self, seq: u64) -> CommandOutcome {
        *lock(&self.action) = Track::Pending(seq);
        CommandOutcome::Accepted
    }

    /// Stops the robot (the mission ended for it).
    pub(crate) fn halt(&self) {
        MotionService::stop(self);
    }

    /// What the robot's commands have it do now: the action awaiting its
    /// answer, else the navigation awaiting its arrival, else nothing.
    pub(crate) fn motion(&self) -> Motion {
        let (driving, acting) = lock(&self.goal).clone();
        if matches!(*lock(&self.action), Track::Pending(_)) {
            acting
        } else if matches!(*lock(&self.navigation), Track::Pending(_)) {
            driving
        } else {
            Motion::None
        }
    }
}

impl Perception for WorldView {
    fn robot_id(&self) -> String {
        self.id.clone()
    }

    fn own_pose(&self) -> Pose {
        self.pose()
            .map(|(x, y, theta)| Pose { x, y, theta })
            .unwrap_or_default()
    }

    fn humans_in_room(&self, room: &str) -> Result<Vec<Human>, String> {
        let state = self.state.read().unwrap_or_else(PoisonError::into_inner);
        let map = self.map.read().unwrap_or_else(PoisonError::into_inner);
        perception::humans_in_room(&state, &map, room)
            .map(|hs| hs.into_iter().map(crate::perceived::human).collect())
            .map(|hs| {
                self.sensing
                    .people_in_room(&self.id, room, state.step, hs, &map)
            })
            .map_err(|e| e.to_string())
    }

    fn humans_within(&self, center: Position, radius: f64) -> Vec<Human> {
        let state = self.state.read().unwrap_or_else(PoisonError::into_inner);
        perception::humans_within(&state, center.x, center.y, radius)
            .into_iter()
            .map(crate::perceived::human)
            .collect()
    }

    fn count_kind_in_room(&self, room: &str, kind: &str) -> Result<u32, String> {
        let state = self.state.read().unwrap_or_else(PoisonError::into_inner);
        let map = self.map.read().unwrap_or_else(PoisonError::into_inner);
        let present: Vec<String> = perception::humans_in_room(&state, &map, room)
            .map_err(|e| e.to_string())?
            .into_iter()
            .filter(|h| h.kind.as_str() == kind)
            .map(|h| h.id)
            .collect();
        Ok(self
            .sensing
            .count_kind_in_room(&self.id, room, state.step, kind, &present))
    }

    fn count_kind_within(&self, center: Position, radius: f64, kind: &str) -> u32 {
        let state = self.state.read().unwrap_or_else(PoisonError::into_inner);
        perception::count_kind_within(&state, center.x, center.y, radius, kind)
    }

    fn object_state(&self, name: &str) -> Option<ObjectInfo> {
        let state = self.state.read().unwrap_or_else(PoisonError::into_inner);
        crate::perceived::object_info(&state, &self.id, name)
    }

    fn navigation(&self) -> NavigationStatus {
        match &*lock(&self.navigation) {
            Track::Idle => NavigationStatus::Idle,
            Track::Pending(_) => NavigationStatus::Moving,
            Track::Answered(status) => status.clone(),
        }
    }

    fn action(&self) -> ActionStatus {
        match &*lock(&self.action) {
            Track::Idle => ActionStatus::Idle,
            Track::Pending(_) => ActionStatus::InProgress,
            Track::Answered(status) => status.clone(),
        }
    }
}

impl MotionService for WorldView {
    fn go_to_place(&self, place: &str) -> CommandOutcome {
        let known = self
            .map
            .read()
            .unwrap_or_else(PoisonError::into_inner)
            .places
            .contains_key(place);
        if !known {
            return CommandOutcome::Refused(format!("no place `{place}` on the map"));
        }
        self.navigate(CommandKind::GoToPlace, place, 0.0, 0.0)
    }

    fn go_to_point(&self, target: Position) -> CommandOutcome {
        self.navigate(CommandKind::GoToPoint, "", target.x, target.y)
    }

    fn set_velocity(&self, linear: f64, angular: f64) -> CommandOutcome {
        self.command(CommandKind::Velocity, "", linear, angular);
        *lock(&self.navigation) = Track::Idle;
        CommandOutcome::Accepted
    }

    fn stop(&self) {
        self.command(CommandKind::Stop, "", 0.0, 0.0);
        *lock(&self.navigation) = Track::Idle;
    }

    // pick / place / unfold are data actions of the map found by name
    // (`crate::map_actions`), sent as `act`.
    fn pick(&self, object: &str) -> CommandOutcome {
        self.act("pick", object)
    }

    fn place(&self, object: &str, place: &str) -> CommandOutcome {
        let map = self.map.read().unwrap_or_else(PoisonError::into_inner);
        match crate::map_actions::place_action(&map, object, place) {
            Ok(action) => {
                drop(map);
                self.act(&action, object)
            }
            Err(reason) => CommandOutcome::Refused(reason),
        }
    }

    fn unfold(&self, object: &str, place: &str) -> CommandOutcome {
        let map = self.map.read().unwrap_or_else(PoisonError::into_inner);
        match crate::map_actions::unfold_refusal(&map, object, place) {
            Some(reason) => CommandOutcome::Refused(reason),
            None => {
                drop(map);
                self.act("unfold", object)
            }
        }
    }

    fn act(&self, action: &str, object: &str) -> CommandOutcome {
        // The simulator checks the action against the map's `actions:` and
        // answers ActionDone / ActionFailed (with its reason) to this seq.
        let seq = self.seq.fetch_add(1, Ordering::Relaxed);
        let command = RobotCommand::act(seq, &self.id, action, object);
        lock(&self.outbox).push(command);
        self.await_answer(1, command);
        lock(&self.goal).1 = Motion::Acts {
            action: action.to_string(),
            object: object.to_string(),
        };
        self.track_action(seq)
    }
}

impl Fleet for WorldView {
    fn call_robot(&self, role: &str, reason: &str) -> CommandOutcome {
        tracing::info!(reason, "calls the robot playing `{role}`");
        lock(&self.calls).push((role.to_string(), reason.to_string()));
        CommandOutcome::Accepted
    }
}

impl Clock for WorldView {
    fn now(&self) -> f64 {
        let state = self.state.read().unwrap_or_else(PoisonError::into_inner);
        state.step as f64 * state.dt
    }

    fn step(&self) -> u64 {
        WorldView::step(self)
    }
}

#[cfg(test)]
mod tests;
