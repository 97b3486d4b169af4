//! The iceoryx2 backend: publish/subscribe for data, event services for wake-ups.

use std::time::Duration;

use iceoryx2::port::listener::Listener;
use iceoryx2::port::notifier::Notifier;
use iceoryx2::port::publisher::Publisher;
use iceoryx2::port::subscriber::Subscriber;
use iceoryx2::prelude::*;
use iceoryx2::sample::Sample;

use crate::error::LinkError;
use crate::payload::{RobotCommand, SimEvent, WorldState};
use crate::services::ServiceNames;

/// Most robot hosts (subscribers / command publishers) per simulation.
const MAX_PEERS: usize = 16;
/// Buffered commands / events per subscriber before the oldest is overwritten.
const QUEUE: usize = crate::in_process::QUEUE;
/// World-state samples a subscriber may hold at once: the newest one it keeps
/// for in-place reads, plus the one being received.
const WORLD_BORROWS: usize = 2;

type Svc = ipc::Service;

fn service_name(name: &str) -> Result<ServiceName, LinkError> {
    ServiceName::new(name).map_err(|err| LinkError::ServiceName {
        name: name.to_string(),
        reason: format!("{err:?}"),
    })
}

fn node() -> Result<Node<Svc>, LinkError> {
    // iceoryx2 warns on every start that it runs without a config file; keep
    // its log to errors unless IOX2_LOG_LEVEL says otherwise.
    set_log_level_from_env_or(LogLevel::Error);
    NodeBuilder::new()
        .signal_handling_mode(SignalHandlingMode::Disabled)
        .create::<Svc>()
        .map_err(|e| LinkError::iceoryx("create node", e))
}

fn world_service(
    node: &Node<Svc>,
    name: &str,
) -> Result<
    iceoryx2::service::port_factory::publish_subscribe::PortFactory<Svc, WorldState, ()>,
    LinkError,
> {
    node.service_builder(&service_name(name)?)
        .publish_subscribe::<WorldState>()
        .history_size(1)
        .subscriber_max_buffer_size(2)
        .subscriber_max_borrowed_samples(WORLD_BORROWS)
        .enable_safe_overflow(true)
        .max_subscribers(MAX_PEERS)
        .max_publishers(2)
        .open_or_create()
        .map_err(|e| LinkError::iceoryx("open world service", e))
}

fn queue_service<T: std::fmt::Debug + ZeroCopySend + 'static>(
    node: &Node<Svc>,
    name: &str,
) -> Result<iceoryx2::service::port_factory::publish_subscribe::PortFactory<Svc, T, ()>, LinkError>
{
    node.service_builder(&service_name(name)?)
        .publish_subscribe::<T>()
        .history_size(0)
        .subscriber_max_buffer_size(QUEUE)
        .enable_safe_overflow(true)
        .max_subscribers(MAX_PEERS)
        .max_publishers(MAX_PEERS)
        .open_or_create()
        .map_err(|e| LinkError::iceoryx("open queue service", e))
}

fn event_service(
    node: &Node<Svc>,
    name: &str,
) -> Result<iceoryx2::service::port_factory::event::PortFactory<Svc>, LinkError> {
    node.service_builder(&service_name(name)?)
        .event()
        .max_notifiers(MAX_PEERS)
        .max_listeners(MAX_PEERS)
        .open_or_create()
        .map_err(|e| LinkError::iceoryx("open event service", e))
}

/// The simulator's iceoryx2 ports.
pub(crate) struct IpcSim {
    world: Publisher<Svc, WorldState, ()>,
    world_ready: Notifier<Svc>,
    commands: Subscriber<Svc, RobotCommand, ()>,
    commands_ready: Listener<Svc>,
    events: Publisher<Svc, SimEvent, ()>,
    // Dropped last: the ports above belong to it.
    _node: Node<Svc>,
}

impl IpcSim {
    pub(crate) fn open(names: &ServiceNames) -> Result<Self, LinkError> {
        let node = node()?;
        let world = world_service(&node, &names.world)?
            .publisher_builder()
            .create()
            .map_err(|e| LinkError::iceoryx("create world publisher", e))?;
        let world_ready = event_service(&node, &names.world_ready)?
            .notifier_builder()
            .create()
            .map_err(|e| LinkError::iceoryx("create world notifier", e))?;
        let commands = queue_service::<RobotCommand>(&node, &names.commands)?
            .subscriber_builder()
            .create()
            .map_err(|e| LinkError::iceoryx("create command subscriber", e))?;
        let commands_ready = event_service(&node, &names.commands_ready)?
            .listener_builder()
            .create()
            .map_err(|e| LinkError::iceoryx("create command listener", e))?;
        let events = queue_service::<SimEvent>(&node, &names.events)?
            .publisher_builder()
            .create()
            .map_err(|e| LinkError::iceoryx("create event publisher", e))?;
        Ok(Self {
            world,
            world_ready,
            commands,
            commands_ready,
            events,
            _node: node,
        })
    }

    pub(crate) fn publish_world(
        &self,
        fill: impl FnOnce(&mut WorldState),
    ) -> Result<usize, LinkError> {
        let mut sample = self
            .world
            .loan()
            .map_err(|e| LinkError::iceoryx("loan world sample", e))?;
        fill(sample.payload_mut());
        sample
            .send()
            .map_err(|e| LinkError::iceoryx("send world sample", e))
    }

    pub(crate) fn publish_event(&self, event: SimEvent) -> Result<usize, LinkError> {
        self.events
            .send_copy(event)
            .map_err(|e| LinkError::iceoryx("send event", e))
    }

    pub(crate) fn wake(&self) -> Result<usize, LinkError> {
        self.world_ready
            .notify()
            .map_err(|e| LinkError::iceoryx("notify world ready", e))
    }

    pub(crate) fn receive_commands(&self, out: &mut Vec<RobotCommand>) -> Result<(), LinkError> {
        while let Some(sample) = self
            .commands
            .receive()
            .map_err(|e| LinkError::iceoryx("receive command", e))?
        {
            out.push(*sample.payload());
        }
        Ok(())
    }

    pub(crate) fn wait_commands(&self, timeout: Duration) -> Result<bool, LinkError> {
        let woken = self
            .commands_ready
            .timed_wait(|_| {}, timeout)
            .map_err(|e| LinkError::iceoryx("wait for commands", e))?;
        Ok(woken > 0)
    }
}

/// A robot host's iceoryx2 ports.
pub(crate) struct IpcRobot {
    /// The newest world-state sample, kept borrowed (in shared memory) until a
    /// newer one arrives. Declared first so it is dropped before its subscriber.
    latest: Option<Sample<Svc, WorldState, ()>>,
    world: Subscriber<Svc, WorldState, ()>,
    world_ready: Listener<Svc>,
    commands: Publisher<Svc, RobotCommand, ()>,
    commands_ready: Notifier<Svc>,
    events: Subscriber<Svc, SimEvent, ()>,
    _node: Node<Svc>,
}

impl IpcRobot {
    pub(crate) fn open(names: &ServiceNames) -> Result<Self, LinkError> {
        let node = node()?;
        let world = world_service(&node, &names.world)?
            .subscriber_builder()
            .create()
            .map_err(|e| LinkError::iceoryx("create world subscriber", e))?;
        let world_ready = event_service(&node, &names.world_ready)?
            .listener_builder()
            .create()
            .map_err(|e| LinkError::iceoryx("create world listener", e))?;
        let commands = queue_service::<RobotCommand>(&node, &names.commands)?
            .publisher_builder()
            .create()
            .map_err(|e| LinkError::iceoryx("create command publisher", e))?;
        let commands_ready = event_service(&node, &names.commands_ready)?
            .notifier_builder()
            .create()
            .map_err(|e| LinkError::iceoryx("create command notifier", e))?;
        let events = queue_service::<SimEvent>(&node, &names.events)?
            .subscriber_builder()
            .create()
            .map_err(|e| LinkError::iceoryx("create event subscriber", e))?;
        Ok(Self {
            latest: None,
            world,
            world_ready,
            commands,
            commands_ready,
            events,
            _node: node,
        })
    }

    pub(crate) fn receive_world(
        &mut self,
        mut visit: impl FnMut(&WorldState),
    ) -> Result<usize, LinkError> {
        let mut count = 0;
        while let Some(sample) = self
            .world
            .receive()
            .map_err(|e| LinkError::iceoryx("receive world sample", e))?
        {
            visit(sample.payload());
            // Returns the previous sample to the publisher: at most
            // WORLD_BORROWS are ever held.
            self.latest = Some(sample);
            count += 1;
        }
        Ok(count)
    }

    pub(crate) fn newest(&self) -> Option<&WorldState> {
        self.latest.as_ref().map(|sample| sample.payload())
    }

    pub(crate) fn receive_events(&self, out: &mut Vec<SimEvent>) -> Result<(), LinkError> {
        while let Some(sample) = self
            .events
            .receive()
            .map_err(|e| LinkError::iceoryx("receive event", e))?
        {
            out.push(*sample.payload());
        }
        Ok(())
    }

    pub(crate) fn send_command(&self, command: RobotCommand) -> Result<usize, LinkError> {
        let delivered = self
            .commands
            .send_copy(command)
            .map_err(|e| LinkError::iceoryx("send command", e))?;
        self.commands_ready
            .notify()
            .map_err(|e| LinkError::iceoryx("notify commands ready", e))?;
        Ok(delivered)
    }

    pub(crate) fn wait_world(&self, timeout: Duration) -> Result<bool, LinkError> {
        let woken = self
            .world_ready
            .timed_wait(|_| {}, timeout)
            .map_err(|e| LinkError::iceoryx("wait for world", e))?;
        Ok(woken > 0)
    }
}
