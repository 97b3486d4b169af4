//! The YAML input layer: serde structs mirroring the files one to one, with
//! `Spanned` values so every later error can name `file:line:col`.
//! Unknown fields are errors everywhere (`deny_unknown_fields`); every
//! number is finite and every coordinate within the map's extent
//! ([`crate::yaml`]).

use std::collections::BTreeMap;

use marked_yaml::Spanned;
use serde::{Deserialize, Deserializer};

use crate::yaml;

/// A located string.
pub(crate) type S = Spanned<String>;

/// A mapping key that keeps its location (marked-yaml's `Spanned` has no `Ord`).
#[derive(Debug, Clone)]
pub(crate) struct Key(pub S);

impl PartialEq for Key {
    fn eq(&self, other: &Self) -> bool {
        self.0.as_str() == other.0.as_str()
    }
}
impl Eq for Key {}
impl PartialOrd for Key {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Key {
    fn cmp(&self, other: &Self) -> std::cmp::Ordering {
        self.0.as_str().cmp(other.0.as_str())
    }
}
impl<'de> Deserialize<'de> for Key {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        S::deserialize(deserializer).map(Key)
    }
}

/// A mapping of scalar parameters.
pub(crate) type Params = BTreeMap<Key, S>;

/// `mission.yaml`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawMission {
    pub name: S,
    pub description: Option<S>,
    pub limits: Option<RawLimits>,
    pub on_robot_loss: Option<RawRobotLoss>,
    pub roles: BTreeMap<Key, RawRole>,
    pub root: RawTask,
}

/// `limits:`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawLimits {
    #[serde(default, deserialize_with = "yaml::finite_spanned_opt")]
    pub time_bound_s: Option<Spanned<f64>>,
    #[serde(default, deserialize_with = "yaml::finite_spanned_opt")]
    pub min_battery_pct: Option<Spanned<f64>>,
}

/// `on_robot_loss:`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawRobotLoss {
    #[serde(deserialize_with = "yaml::finite_spanned")]
    pub lost_after_s: Spanned<f64>,
    pub replace: Option<Spanned<bool>>,
    pub reconcile: Option<S>,
}

/// An entry of `roles:`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawRole {
    pub managed: Spanned<bool>,
    pub description: Option<S>,
}

/// A task of any kind; which kind is decided from the fields present.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawTask {
    pub task: S,
    pub method: Option<S>,
    pub order: Option<S>,
    pub subtasks: Option<Vec<RawTask>>,
    pub role: Option<S>,
    pub skill: Option<S>,
    pub params: Option<Params>,
    pub done_when: Option<S>,
    pub timeout_s: Option<Spanned<f64>>,
    pub adaptable: Option<Spanned<bool>>,
}

/// `alternatives/<file>.yaml`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawAlternative {
    pub name: S,
    pub refines: S,
    pub priority: Spanned<i64>,
    pub default: Option<Spanned<bool>>,
    pub trigger: RawTrigger,
    pub leaves_early: Option<Vec<S>>,
    pub roles: BTreeMap<Key, RawRole>,
    pub root: RawTask,
}

/// `trigger:`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawTrigger {
    pub plugin: S,
    pub params: Option<Params>,
    pub skills: Option<Vec<S>>,
}

/// `robots.yaml`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawRobots {
    pub robots: Vec<RawRobot>,
}

/// An entry of `robots:`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawRobot {
    pub id: S,
    pub model: S,
    #[serde(deserialize_with = "yaml::finite_spanned")]
    pub max_speed: Spanned<f64>,
    pub skills: Vec<S>,
    #[serde(deserialize_with = "yaml::finite_spanned")]
    pub battery: Spanned<f64>,
    pub pose: RawPose,
    pub state: S,
}

/// `pose:` — either `{place}` or `{x, y, theta}`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawPose {
    pub place: Option<S>,
    #[serde(default, deserialize_with = "yaml::coordinate_spanned_opt")]
    pub x: Option<Spanned<f64>>,
    #[serde(default, deserialize_with = "yaml::coordinate_spanned_opt")]
    pub y: Option<Spanned<f64>>,
    #[serde(default, deserialize_with = "yaml::finite_spanned_opt")]
    pub theta: Option<Spanned<f64>>,
}

/// `skills.yaml`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawSkills {
    pub skills: BTreeMap<Key, RawSkill>,
}

/// An entry of `skills:`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawSkill {
    pub plugin: S,
    pub cost: RawCost,
    #[serde(deserialize_with = "yaml::finite_spanned")]
    pub energy_per_s: Spanned<f64>,
}

/// `cost:` — `navigation` or `{constant_s: <seconds>}`.
#[derive(Debug, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub(crate) enum RawCost {
    Navigation,
    ConstantS(#[serde(deserialize_with = "yaml::finite_spanned")] Spanned<f64>),
}

/// `map.yaml`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawMap {
    pub places: BTreeMap<Key, RawPlace>,
    pub routes: Option<Vec<Vec<S>>>,
    pub events: Option<Vec<S>>,
    pub walls: Option<Vec<RawWall>>,
    pub rooms: Option<BTreeMap<Key, RawRoom>>,
    pub objects: Option<BTreeMap<Key, crate::world_data::RawObject>>,
    pub actions: Option<Vec<crate::world_data::RawAction>>,
}

/// An entry of `places:`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawPlace {
    #[serde(deserialize_with = "yaml::coordinate")]
    pub x: f64,
    #[serde(deserialize_with = "yaml::coordinate")]
    pub y: f64,
}

/// An entry of `walls:`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawWall {
    #[serde(deserialize_with = "yaml::point")]
    pub from: [f64; 2],
    #[serde(deserialize_with = "yaml::point")]
    pub to: [f64; 2],
}

/// An entry of `rooms:`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawRoom {
    #[serde(deserialize_with = "yaml::point")]
    pub min: [f64; 2],
    #[serde(deserialize_with = "yaml::point")]
    pub max: [f64; 2],
}
