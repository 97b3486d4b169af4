//! How the mission's types travel: every field, always, in declaration order.
//!
//! [`Step`]'s and [`Map`]'s own serde derives skip empty fields
//! (`skip_serializing_if`) to keep their JSON and YAML short. postcard is
//! not self-describing, so a skipped field would shift every field after it
//! and the message would not decode. The fields of messages that carry
//! steps or a map therefore name one of the modules below in
//! `#[serde(with = …)]`; the mirror structs here serialize every field. A
//! field added to [`Step`] or [`Map`] fails to compile here (the struct
//! literals are exhaustive) instead of being dropped silently; the nested
//! types ([`StepKind`], places, routes, walls, rooms, objects, actions) use their own derives,
//! which skip nothing (the codec's round-trip tests check it).

use std::collections::BTreeMap;

use adaptask_mission::map::{Map, MapAction, MapObject, Place, Room, Route, Wall};
use adaptask_mission::{Step, StepKind};
use serde::{Deserialize, Deserializer, Serialize, Serializer};

/// A map as sent: borrows every field of a [`Map`].
#[derive(Serialize)]
struct MapRef<'a> {
    places: &'a BTreeMap<String, Place>,
    routes: &'a [Route],
    events: &'a [String],
    walls: &'a [Wall],
    rooms: &'a BTreeMap<String, Room>,
    objects: &'a BTreeMap<String, MapObject>,
    actions: &'a [MapAction],
}

/// A map as received: the fields of [`MapRef`], owned, in the same order.
#[derive(Deserialize)]
struct WireMap {
    places: BTreeMap<String, Place>,
    routes: Vec<Route>,
    events: Vec<String>,
    walls: Vec<Wall>,
    rooms: BTreeMap<String, Room>,
    objects: BTreeMap<String, MapObject>,
    actions: Vec<MapAction>,
}

/// `Map`.
pub(crate) mod map {
    use super::*;

    /// Serializes a map in its wire form.
    pub(crate) fn serialize<S: Serializer>(map: &Map, serializer: S) -> Result<S::Ok, S::Error> {
        // Destructured so that a new field of `Map` is a compile error here.
        let Map {
            places,
            routes,
            events,
            walls,
            rooms,
            objects,
            actions,
        } = map;
        MapRef {
            places,
            routes,
            events,
            walls,
            rooms,
            objects,
            actions,
        }
        .serialize(serializer)
    }

    /// Deserializes a map from its wire form.
    pub(crate) fn deserialize<'de, D: Deserializer<'de>>(deserializer: D) -> Result<Map, D::Error> {
        let WireMap {
            places,
            routes,
            events,
            walls,
            rooms,
            objects,
            actions,
        } = WireMap::deserialize(deserializer)?;
        Ok(Map {
            places,
            routes,
            events,
            walls,
            rooms,
            objects,
            actions,
        })
    }
}

/// A step as sent: borrows every field of a [`Step`].
#[derive(Serialize)]
struct StepRef<'a> {
    kind: StepKind,
    name: &'a str,
    to: &'a Option<String>,
    from: &'a Option<String>,
    role: &'a Option<String>,
    skill: &'a Option<String>,
    params: &'a BTreeMap<String, String>,
    alternatives: &'a [String],
    default: &'a Option<String>,
    done_when: &'a Option<String>,
    timeout_s: &'a Option<f64>,
}

impl<'a> From<&'a Step> for StepRef<'a> {
    fn from(step: &'a Step) -> Self {
        // Destructured so that a new field of `Step` is a compile error here.
        let Step {
            kind,
            name,
            to,
            from,
            role,
            skill,
            params,
            alternatives,
            default,
            done_when,
            timeout_s,
        } = step;
        StepRef {
            kind: *kind,
            name,
            to,
            from,
            role,
            skill,
            params,
            alternatives,
            default,
            done_when,
            timeout_s,
        }
    }
}

/// A step as received: the fields of [`StepRef`], owned, in the same order.
#[derive(Deserialize)]
struct WireStep {
    kind: StepKind,
    name: String,
    to: Option<String>,
    from: Option<String>,
    role: Option<String>,
    skill: Option<String>,
    params: BTreeMap<String, String>,
    alternatives: Vec<String>,
    default: Option<String>,
    done_when: Option<String>,
    timeout_s: Option<f64>,
}

impl From<WireStep> for Step {
    fn from(w: WireStep) -> Self {
        Step {
            kind: w.kind,
            name: w.name,
            to: w.to,
            from: w.from,
            role: w.role,
            skill: w.skill,
            params: w.params,
            alternatives: w.alternatives,
            default: w.default,
            done_when: w.done_when,
            timeout_s: w.timeout_s,
        }
    }
}

/// A plan (a slice of steps) in its wire form.
struct PlanRef<'a>(&'a [Step]);

impl Serialize for PlanRef<'_> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.collect_seq(self.0.iter().map(StepRef::from))
    }
}

fn into_plan(steps: Vec<WireStep>) -> Vec<Step> {
    steps.into_iter().map(Step::from).collect()
}

/// `Vec<Step>`.
pub(crate) mod plan {
    use super::*;

    /// Serializes a plan in its wire form.
    pub(crate) fn serialize<S: Serializer>(
        steps: &[Step],
        serializer: S,
    ) -> Result<S::Ok, S::Error> {
        PlanRef(steps).serialize(serializer)
    }

    /// Deserializes a plan from its wire form.
    pub(crate) fn deserialize<'de, D: Deserializer<'de>>(
        deserializer: D,
    ) -> Result<Vec<Step>, D::Error> {
        Vec::<WireStep>::deserialize(deserializer).map(into_plan)
    }
}

/// `Option<Vec<Step>>`.
pub(crate) mod optional_plan {
    use super::*;

    /// Serializes an optional plan in its wire form.
    pub(crate) fn serialize<S: Serializer>(
        steps: &Option<Vec<Step>>,
        serializer: S,
    ) -> Result<S::Ok, S::Error> {
        steps.as_deref().map(PlanRef).serialize(serializer)
    }

    /// Deserializes an optional plan from its wire form.
    pub(crate) fn deserialize<'de, D: Deserializer<'de>>(
        deserializer: D,
    ) -> Result<Option<Vec<Step>>, D::Error> {
        Option::<Vec<WireStep>>::deserialize(deserializer).map(|steps| steps.map(into_plan))
    }
}

/// `BTreeMap<String, Vec<Step>>`.
pub(crate) mod plans {
    use super::*;

    /// Serializes plans by name in their wire form.
    pub(crate) fn serialize<S: Serializer>(
        plans: &BTreeMap<String, Vec<Step>>,
        serializer: S,
    ) -> Result<S::Ok, S::Error> {
        serializer.collect_map(plans.iter().map(|(name, steps)| (name, PlanRef(steps))))
    }

    /// Deserializes plans by name from their wire form.
    pub(crate) fn deserialize<'de, D: Deserializer<'de>>(
        deserializer: D,
    ) -> Result<BTreeMap<String, Vec<Step>>, D::Error> {
        BTreeMap::<String, Vec<WireStep>>::deserialize(deserializer).map(|plans| {
            plans
                .into_iter()
                .map(|(name, steps)| (name, into_plan(steps)))
                .collect()
        })
    }
}

/// `BTreeMap<String, Option<Vec<Step>>>`.
pub(crate) mod optional_plans {
    use super::*;

    /// Serializes optional plans by name in their wire form.
    pub(crate) fn serialize<S: Serializer>(
        plans: &BTreeMap<String, Option<Vec<Step>>>,
        serializer: S,
    ) -> Result<S::Ok, S::Error> {
        serializer.collect_map(
            plans
                .iter()
                .map(|(name, steps)| (name, steps.as_deref().map(PlanRef))),
        )
    }

    /// Deserializes optional plans by name from their wire form.
    pub(crate) fn deserialize<'de, D: Deserializer<'de>>(
        deserializer: D,
    ) -> Result<BTreeMap<String, Option<Vec<Step>>>, D::Error> {
        BTreeMap::<String, Option<Vec<WireStep>>>::deserialize(deserializer).map(|plans| {
            plans
                .into_iter()
                .map(|(name, steps)| (name, steps.map(into_plan)))
                .collect()
        })
    }
}
