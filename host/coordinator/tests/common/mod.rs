//! A real coordinator on a real in-process bus, with test robots that speak
//! the protocol (hello, heartbeat, fetch, ready, deciding, decided, done,
//! failed) and keep what the coordinator sends them.

#![allow(dead_code)]

use std::collections::BTreeMap;
use std::path::PathBuf;
use std::sync::Arc;

use adaptask_coordinator::{Coordinator, CoordinatorConfig, DeployRequest, PluginCatalog};
use adaptask_mission::model::Pose;
use adaptask_mission::{MissionFolder, load};
use adaptask_plugin_artifacts::{Kind, PLUGINS};
use adaptask_plugin_host::{HostConfig, PluginHost};
use adaptask_protocol::{
    Activity, Address, Assignment, Bus, CoordinatorToRobot, Endpoint, Hello, InProcessBus, Message,
    PROTOCOL_VERSION, RobotReport, RobotToCoordinator, TriggerAnswer,
};

/// Every robot of the food-delivery mission.
pub const ROBOTS: [&str; 4] = ["turtlebot1", "turtlebot2", "turtlebot3", "turtlebot4"];

pub const HEARTBEAT_TIMEOUT_S: f64 = 2.0;
pub const DT_S: f64 = 0.05;

/// A path in the repository.
pub fn repo(relative: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .join(relative)
}

/// The food-delivery mission without the alternatives named.
pub fn food_delivery(without: &[&str]) -> MissionFolder {
    let mut folder = load(repo("missions/food-delivery")).expect("food-delivery loads");
    // These tests are about the heartbeat timeout and a lost robot failing
    // the mission; replacing it (`on_robot_loss`) is tested in host/run.
    folder.mission.on_robot_loss = None;
    folder
        .alternatives
        .retain(|a| !without.contains(&a.name.as_str()));
    folder
}

/// Every trigger and skill component, but those named.
pub fn catalog_without(without: &[&str]) -> PluginCatalog {
    let mut catalog = PluginCatalog::new();
    for plugin in PLUGINS
        .iter()
        .filter(|p| p.kind != Kind::Fault && !without.contains(&p.name))
    {
        catalog.add(plugin.name, plugin.bytes().expect("component file"));
    }
    catalog
}

/// The bytes of a built component.
/// A deploy of the alternative file at `path` (in the repository) with
/// the built components of `plugins`.
pub fn deploy_request(path: &str, plugins: &[&str]) -> DeployRequest {
    let path = repo(path);
    DeployRequest {
        yaml: std::fs::read_to_string(&path).expect("alternative file"),
        path,
        plugins: plugins
            .iter()
            .map(|name| (name.to_string(), component(name)))
            .collect(),
    }
}

pub fn component(name: &str) -> Vec<u8> {
    adaptask_plugin_artifacts::by_name(name)
        .unwrap_or_else(|| panic!("no component {name}"))
        .bytes()
        .expect("component file")
}

/// A plugin host caching compiled components under the test target dir.
pub fn host() -> Arc<PluginHost> {
    Arc::new(
        PluginHost::new(HostConfig {
            cache_dir: Some(PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("coordinator-aot")),
            pooling: false,
            ..HostConfig::default()
        })
        .expect("plugin host"),
    )
}

/// A robot of the test, speaking the protocol by hand.
pub struct Peer {
    pub id: String,
    endpoint: Box<dyn Endpoint>,
    /// Everything received, in order.
    pub received: Vec<CoordinatorToRobot>,
}

impl Peer {
    pub fn send(&mut self, message: RobotToCoordinator) {
        self.endpoint
            .send(&Address::Coordinator, &Message::RobotToCoordinator(message))
            .expect("the coordinator listens");
    }

    /// A hello as `robots.yaml` describes the robot, in protocol `version`.
    pub fn hello_version(&mut self, folder: &MissionFolder, version: u32) {
        let robot = folder.robot(&self.id);
        let pose = match robot.map(|r| &r.pose) {
            Some(Pose::Coordinates { x, y, theta }) => (*x, *y, *theta),
            Some(Pose::Place { place }) => {
                let p = &folder.map.places[place];
                (p.x, p.y, 0.0)
            }
            None => (0.0, 0.0, 0.0),
        };
        self.send(RobotToCoordinator::Hello(Hello {
            protocol_version: version,
            robot: self.id.clone(),
            skills: robot.map(|r| r.skills.clone()).unwrap_or_default(),
            pose,
            battery: robot.map_or(100.0, |r| r.battery),
            state: robot.map_or("ready".to_string(), |r| r.state.to_string()),
        }));
    }

    pub fn hello(&mut self, folder: &MissionFolder) {
        self.hello_version(folder, PROTOCOL_VERSION);
    }

    pub fn heartbeat(&mut self, step: u64, current: &str) {
        self.heartbeat_doing(step, current, Activity::default());
    }

    /// A heartbeat that reports what the robot does, since when.
    pub fn heartbeat_doing(&mut self, step: u64, current: &str, activity: Activity) {
        self.send(RobotToCoordinator::Heartbeat {
            robot: self.id.clone(),
            report: RobotReport {
                step,
                pose: (0.0, 0.0, 0.0),
                current: current.to_string(),
                activity,
                ..RobotReport::default()
            },
        });
    }

    pub fn ready(&mut self, revision: u64) {
        self.send(RobotToCoordinator::Ready {
            robot: self.id.clone(),
            revision,
        });
    }

    pub fn deciding(&mut self, task: &str) {
        self.send(RobotToCoordinator::Deciding {
            robot: self.id.clone(),
            task: task.to_string(),
        });
    }

    pub fn decided(&mut self, task: &str, alternative: Option<&str>, answers: Vec<TriggerAnswer>) {
        self.send(RobotToCoordinator::Decided {
            robot: self.id.clone(),
            task: task.to_string(),
            alternative: alternative.map(str::to_string),
            answers,
        });
    }

    pub fn done(&mut self) {
        self.send(RobotToCoordinator::Done {
            robot: self.id.clone(),
        });
    }

    pub fn failed(&mut self, reason: &str) {
        self.send(RobotToCoordinator::Failed {
            robot: self.id.clone(),
            reason: reason.to_string(),
        });
    }

    pub fn fetch(&mut self, sha256: &str) {
        self.send(RobotToCoordinator::FetchPlugin {
            robot: self.id.clone(),
            sha256: sha256.to_string(),
        });
    }

    /// What arrived since the last call (also kept in `received`).
    pub fn inbox(&mut self) -> Vec<CoordinatorToRobot> {
        let mut new = Vec::new();
        while let Some(message) = self.endpoint.try_receive().expect("receive") {
            match message {
                Message::CoordinatorToRobot(m) => new.push(m),
                other => panic!("{} got an unexpected message {other:?}", self.id),
            }
        }
        self.received.extend(new.iter().cloned());
        new
    }

    /// The one assignment that arrived since the last call.
    pub fn assignment(&mut self) -> Assignment {
        let inbox = self.inbox();
        match inbox.as_slice() {
            [CoordinatorToRobot::Assign(a)] => a.clone(),
            other => panic!("{}: expected one Assign, got {other:?}", self.id),
        }
    }
}

/// A coordinator and its robots on one in-process bus.
pub struct Run {
    pub coordinator: Coordinator,
    pub folder: MissionFolder,
    pub peers: BTreeMap<String, Peer>,
    pub now_s: f64,
    pub bus: InProcessBus,
}

impl Run {
    /// A coordinator for `folder` waiting for `expected`, with an open
    /// endpoint for every robot of the mission.
    pub fn new(folder: MissionFolder, catalog: PluginCatalog, expected: &[&str]) -> Run {
        let bus = InProcessBus::new();
        let endpoint = bus
            .open(&Address::Coordinator)
            .expect("coordinator endpoint");
        let knowledge =
            BTreeMap::from([("inpatient.mobility".to_string(), "bedridden".to_string())]);
        let coordinator = Coordinator::new(
            CoordinatorConfig {
                folder: folder.clone(),
                catalog,
                knowledge,
                expected_robots: expected.iter().map(|s| s.to_string()).collect(),
                heartbeat_timeout_s: HEARTBEAT_TIMEOUT_S,
                dt_s: DT_S,
                decided_early: Default::default(),
            },
            endpoint,
            host(),
        )
        .expect("coordinator");
        let mut peers = BTreeMap::new();
        for id in ROBOTS.iter().chain(["intruder"].iter()) {
            let endpoint = bus.open(&Address::robot(*id)).expect("robot endpoint");
            peers.insert(
                id.to_string(),
                Peer {
                    id: id.to_string(),
                    endpoint,
                    received: Vec::new(),
                },
            );
        }
        Run {
            coordinator,
            folder,
            peers,
            now_s: 0.0,
            bus,
        }
    }

    /// The food-delivery mission without `without`, every robot expected,
    /// every plugin in the catalog but `missing_plugins`; all robots said
    /// hello and the coalition is formed.
    pub fn formed(without: &[&str], missing_plugins: &[&str]) -> Run {
        let mut run = Run::new(
            food_delivery(without),
            catalog_without(missing_plugins),
            &ROBOTS,
        );
        for id in ROBOTS {
            run.hello(id);
        }
        run.tick();
        run
    }

    pub fn peer(&mut self, id: &str) -> &mut Peer {
        self.peers
            .get_mut(id)
            .unwrap_or_else(|| panic!("no peer {id}"))
    }

    pub fn hello(&mut self, id: &str) {
        let folder = self.folder.clone();
        self.peer(id).hello(&folder);
    }

    /// One tick, `DT_S` later.
    pub fn tick(&mut self) {
        self.now_s += DT_S;
        self.coordinator.tick(self.now_s).expect("tick");
    }

    /// Every peer's new messages.
    pub fn inboxes(&mut self) -> BTreeMap<String, Vec<CoordinatorToRobot>> {
        self.peers
            .iter_mut()
            .map(|(id, p)| (id.clone(), p.inbox()))
            .filter(|(_, m)| !m.is_empty())
            .collect()
    }

    /// Each coalition robot's assignment (the first thing it got).
    pub fn assignments(&mut self) -> BTreeMap<String, Assignment> {
        self.inboxes()
            .into_iter()
            .filter_map(|(id, messages)| match messages.first() {
                Some(CoordinatorToRobot::Assign(a)) => Some((id, a.clone())),
                _ => None,
            })
            .collect()
    }
}
