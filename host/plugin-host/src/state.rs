//! The data of one plugin store: an empty WASI context, the memory cap, the
//! services; and the host side of every WIT interface, forwarding to [`Services`].

use std::sync::Arc;

use std::time::Duration;
use wasmtime::ResourceLimiter;
use wasmtime::component::ResourceTable;

use wasmtime_wasi::{
    Deterministic, HostMonotonicClock, HostWallClock, WasiCtx, WasiCtxBuilder, WasiCtxView,
    WasiView,
};

use adaptask_plugin_logic::clinical::{self, Mobility};

use crate::bindings::skill::adaptask::mission::{
    actions, fleet, hospital_actions, knowledge_write, motion,
};
use crate::bindings::trigger::adaptask::mission::{
    hospital, knowledge, logging, perception, types,
};
use crate::bindings::{wit, wit_hospital};
use crate::services::{self, Services};
use crate::stdio::{Stream, TracingPipe};

/// Longest log message or knowledge value a plugin may pass; longer ones are cut.
const MAX_TEXT: usize = 4096;

/// Caps linear memory growth and records the first refused growth.
#[derive(Debug)]
pub(crate) struct MemoryCap {
    pub(crate) limit_bytes: usize,
    pub(crate) refused: Option<usize>,
}

impl ResourceLimiter for MemoryCap {
    fn memory_growing(
        &mut self,
        _current: usize,
        desired: usize,
        _max: Option<usize>,
    ) -> wasmtime::Result<bool> {
        if desired > self.limit_bytes {
            self.refused.get_or_insert(desired);
            wasmtime::bail!(
                "memory limit of {} bytes reached (asked for {desired})",
                self.limit_bytes
            );
        }
        Ok(true)
    }
    fn table_growing(
        &mut self,
        _current: usize,
        desired: usize,
        _max: Option<usize>,
    ) -> wasmtime::Result<bool> {
        Ok(desired <= 100_000)
    }
}

/// WASI's wall and monotonic clocks, reading the simulation clock: plugins
/// see no time but simulation time.
struct SimulationClock(Arc<dyn services::Clock>);

impl SimulationClock {
    fn elapsed(&self) -> Duration {
        Duration::try_from_secs_f64(self.0.now()).unwrap_or_default()
    }
}

impl HostWallClock for SimulationClock {
    fn resolution(&self) -> Duration {
        Duration::from_nanos(1)
    }
    fn now(&self) -> Duration {
        self.elapsed()
    }
}

impl HostMonotonicClock for SimulationClock {
    fn resolution(&self) -> u64 {
        1
    }
    fn now(&self) -> u64 {
        u64::try_from(self.elapsed().as_nanos()).unwrap_or(u64::MAX)
    }
}

/// Everything a plugin store holds.
pub(crate) struct StoreState {
    wasi: WasiCtx,
    table: ResourceTable,
    pub(crate) cap: MemoryCap,
    pub(crate) services: Services,
    plugin: Arc<str>,
    pub(crate) stderr: TracingPipe,
}

impl StoreState {
    /// A store for `plugin` with no ambient authority: no preopened
    /// directories, no environment, no arguments, no network; stdio goes to
    /// tracing; WASI clocks read simulation time and WASI randomness is a
    /// fixed sequence derived from `seed`, so runs stay deterministic.
    pub(crate) fn new(
        plugin: Arc<str>,
        services: Services,
        memory_bytes: usize,
        seed: [u8; 32],
    ) -> Self {
        let stderr = TracingPipe::new(plugin.clone(), Stream::Stderr);
        let wasi = WasiCtxBuilder::new()
            .stdout(TracingPipe::new(plugin.clone(), Stream::Stdout))
            .stderr(stderr.clone())
            .allow_tcp(false)
            .allow_udp(false)
            .allow_ip_name_lookup(false)
            .wall_clock(SimulationClock(services.clock.clone()))
            .monotonic_clock(SimulationClock(services.clock.clone()))
            .secure_random(Deterministic::new(seed.to_vec()))
            .insecure_random(Deterministic::new(seed.iter().rev().copied().collect()))
            .insecure_random_seed(u128::from_le_bytes(
                seed[..16].try_into().unwrap_or_default(),
            ))
            .build();
        Self {
            wasi,
            table: ResourceTable::new(),
            cap: MemoryCap {
                limit_bytes: memory_bytes,
                refused: None,
            },
            services,
            plugin,
            stderr,
        }
    }
}

impl WasiView for StoreState {
    fn ctx(&mut self) -> WasiCtxView<'_> {
        WasiCtxView {
            ctx: &mut self.wasi,
            table: &mut self.table,
        }
    }
}

fn cut(mut s: String) -> String {
    if s.len() > MAX_TEXT {
        let mut end = MAX_TEXT;
        while !s.is_char_boundary(end) {
            end -= 1;
        }
        s.truncate(end);
    }
    s
}

fn position(p: services::Position) -> wit::Position {
    wit::Position { x: p.x, y: p.y }
}

fn entity(h: services::Human) -> wit::Entity {
    wit::Entity {
        id: h.id,
        position: position(h.position),
    }
}

fn person(h: services::Human) -> wit_hospital::Person {
    wit_hospital::Person {
        id: h.id,
        kind: match h.kind {
            services::HumanKind::Patient => wit_hospital::PersonKind::Patient,
            services::HumanKind::Nurse => wit_hospital::PersonKind::Nurse,
            services::HumanKind::Visitor => wit_hospital::PersonKind::Visitor,
            services::HumanKind::Staff => wit_hospital::PersonKind::Staff,
            services::HumanKind::Other => wit_hospital::PersonKind::Other,
        },
        posture: match h.posture {
            services::Posture::Standing => wit_hospital::Posture::Standing,
            services::Posture::Sitting => wit_hospital::Posture::Sitting,
            services::Posture::Lying => wit_hospital::Posture::Lying,
            services::Posture::Walking => wit_hospital::Posture::Walking,
            services::Posture::Unknown => wit_hospital::Posture::Unknown,
        },
        position: position(h.position),
    }
}

fn outcome(o: services::CommandOutcome) -> wit::CommandOutcome {
    match o {
        services::CommandOutcome::Accepted => wit::CommandOutcome::Accepted,
        services::CommandOutcome::Refused(r) => wit::CommandOutcome::Refused(r),
    }
}

impl types::Host for StoreState {}

impl knowledge::Host for StoreState {
    fn get(&mut self, key: String) -> Option<String> {
        self.services.knowledge.get(&key)
    }
}

impl knowledge_write::Host for StoreState {
    fn set(&mut self, key: String, value: String) {
        if value.len() > MAX_TEXT || key.len() > MAX_TEXT {
            tracing::warn!(plugin = %self.plugin, "knowledge value for `{}` cut to {MAX_TEXT} bytes", cut(key.clone()));
        }
        self.services.knowledge.set(&cut(key), &cut(value));
    }
}

impl perception::Host for StoreState {
    fn robot_id(&mut self) -> String {
        self.services.perception.robot_id()
    }
    fn own_pose(&mut self) -> wit::Pose {
        let p = self.services.perception.own_pose();
        wit::Pose {
            x: p.x,
            y: p.y,
            theta: p.theta,
        }
    }
    fn count_in_room(&mut self, room: String, except: Option<String>) -> Result<u32, String> {
        self.services
            .perception
            .count_in_room(&room, except.as_deref())
    }
    fn entities_in_room(&mut self, room: String) -> Result<Vec<wit::Entity>, String> {
        Ok(self
            .services
            .perception
            .humans_in_room(&room)?
            .into_iter()
            .map(entity)
            .collect())
    }
    fn entities_within(&mut self, center: wit::Position, radius: f64) -> Vec<wit::Entity> {
        let c = services::Position {
            x: center.x,
            y: center.y,
        };
        self.services
            .perception
            .humans_within(c, radius)
            .into_iter()
            .map(entity)
            .collect()
    }
    fn count_kind_in_room(&mut self, room: String, kind: String) -> Result<u32, String> {
        self.services.perception.count_kind_in_room(&room, &kind)
    }
    fn count_kind_within(&mut self, center: wit::Position, radius: f64, kind: String) -> u32 {
        let c = services::Position {
            x: center.x,
            y: center.y,
        };
        self.services.perception.count_kind_within(c, radius, &kind)
    }
    fn object_state(&mut self, name: String) -> Option<wit::ObjectInfo> {
        self.services
            .perception
            .object_state(&name)
            .map(|o| wit::ObjectInfo {
                name: o.name,
                state: o.state,
                holder: o.holder,
                position: position(o.position),
            })
    }
    fn navigation(&mut self) -> wit::NavigationStatus {
        match self.services.perception.navigation() {
            services::NavigationStatus::Idle => wit::NavigationStatus::Idle,
            services::NavigationStatus::Moving => wit::NavigationStatus::Moving,
            services::NavigationStatus::Arrived => wit::NavigationStatus::Arrived,
            services::NavigationStatus::Failed(r) => wit::NavigationStatus::Failed(r),
        }
    }
    fn action(&mut self) -> wit::ActionStatus {
        match self.services.perception.action() {
            services::ActionStatus::Idle => wit::ActionStatus::Idle,
            services::ActionStatus::InProgress => wit::ActionStatus::InProgress,
            services::ActionStatus::Done => wit::ActionStatus::Done,
            services::ActionStatus::Failed(r) => wit::ActionStatus::Failed(r),
        }
    }
}

impl motion::Host for StoreState {
    fn go_to_place(&mut self, place: String) -> wit::CommandOutcome {
        outcome(self.services.motion.go_to_place(&place))
    }
    fn go_to_point(&mut self, target: wit::Position) -> wit::CommandOutcome {
        outcome(self.services.motion.go_to_point(services::Position {
            x: target.x,
            y: target.y,
        }))
    }
    fn set_velocity(&mut self, linear: f64, angular: f64) -> wit::CommandOutcome {
        outcome(self.services.motion.set_velocity(linear, angular))
    }
    fn stop(&mut self) {
        self.services.motion.stop()
    }
    fn pick(&mut self, object: String) -> wit::CommandOutcome {
        outcome(self.services.motion.pick(&object))
    }
    fn place(&mut self, object: String, place: String) -> wit::CommandOutcome {
        outcome(self.services.motion.place(&object, &place))
    }
}

impl hospital_actions::Host for StoreState {
    fn unfold_bed_table(&mut self, table: String, place: String) -> wit::CommandOutcome {
        outcome(self.services.motion.unfold(&table, &place))
    }
}

impl actions::Host for StoreState {
    fn act(&mut self, action: String, object: String) -> wit::CommandOutcome {
        outcome(self.services.motion.act(&action, &object))
    }
}

impl hospital::Host for StoreState {
    fn people_in_room(&mut self, room: String) -> Result<Vec<wit_hospital::Person>, String> {
        Ok(self
            .services
            .perception
            .humans_in_room(&room)?
            .into_iter()
            .map(person)
            .collect())
    }
    fn patient_mobility(&mut self, patient: String) -> Result<wit_hospital::Mobility, String> {
        let knowledge = &self.services.knowledge;
        Ok(
            match clinical::mobility(|key| knowledge.get(key), &patient)? {
                Mobility::SelfSufficient => wit_hospital::Mobility::SelfSufficient,
                Mobility::NeedsHelp => wit_hospital::Mobility::NeedsHelp,
                Mobility::Bedridden => wit_hospital::Mobility::Bedridden,
            },
        )
    }
}

impl fleet::Host for StoreState {
    fn call_robot(&mut self, role: String, reason: String) -> wit::CommandOutcome {
        outcome(self.services.fleet.call_robot(&role, &cut(reason)))
    }
}

impl logging::Host for StoreState {
    fn log(&mut self, level: wit::Level, message: String) {
        let plugin = &*self.plugin;
        let message = cut(message);
        match level {
            wit::Level::Trace => tracing::trace!(plugin, "{message}"),
            wit::Level::Debug => tracing::debug!(plugin, "{message}"),
            wit::Level::Info => tracing::info!(plugin, "{message}"),
            wit::Level::Warn => tracing::warn!(plugin, "{message}"),
            wit::Level::Error => tracing::error!(plugin, "{message}"),
        }
    }
}
