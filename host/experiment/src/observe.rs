//! Reading a case's observations ([`crate::spec::Observation`]) from a
//! [`View`] of its world: the world state at the moment of a decision, or
//! the scenario's world once every scheduled move is made (before a run).

use std::collections::BTreeMap;

use adaptask_mission::map::Map;
use adaptask_sim::HumanSpec;
use adaptask_sim_ipc::{HumanKind, HumanPosture, HumanStatus, WorldState};

use crate::spec::{ABSENT, NONE, Observation, Reading};

/// A person as an observation sees them.
#[derive(Debug, Clone, PartialEq)]
pub struct Seen {
    /// Id.
    pub id: String,
    /// Kind.
    pub kind: HumanKind,
    /// Posture.
    pub posture: HumanPosture,
    /// x, metres.
    pub x: f64,
    /// y, metres.
    pub y: f64,
}

/// What observations read: the people present, the objects' states and
/// the records (the people's mobility and the scenario's facts).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct View {
    /// The people present.
    pub people: Vec<Seen>,
    /// Object name → state (the first instance of a name).
    pub objects: Vec<(String, String)>,
    /// The records every robot is sent.
    pub records: BTreeMap<String, String>,
}

impl View {
    /// The world at the moment of a decision: its state and records.
    pub fn of_state(state: &WorldState, records: BTreeMap<String, String>) -> Self {
        let people = state
            .humans()
            .iter()
            .map(|h| Seen {
                id: h.id.as_str().to_string(),
                kind: HumanKind::from_code(h.kind).unwrap_or(HumanKind::Visitor),
                posture: HumanPosture::from_code(h.posture).unwrap_or(HumanPosture::Standing),
                x: h.x,
                y: h.y,
            })
            .collect();
        let mut objects: Vec<(String, String)> = Vec::new();
        for o in state.objects() {
            if !objects.iter().any(|(n, _)| n == o.name.as_str()) {
                objects.push((o.name.as_str().to_string(), o.state.as_str().to_string()));
            }
        }
        Self {
            people,
            objects,
            records,
        }
    }

    /// A scenario's world once every scheduled move is made
    /// (`adaptask_sim::settled_humans`), its objects as they start (name,
    /// state) and its records (everyone's mobility, then the facts).
    pub fn settled(
        humans: &[HumanSpec],
        objects: Vec<(String, String)>,
        facts: &BTreeMap<String, String>,
    ) -> Self {
        let mut records: BTreeMap<String, String> = humans
            .iter()
            .filter(|h| h.status != HumanStatus::NotApplicable)
            .map(|h| (format!("{}.mobility", h.id), h.status.as_str().to_string()))
            .collect();
        records.extend(facts.iter().map(|(k, v)| (k.clone(), v.clone())));
        let people = adaptask_sim::settled_humans(humans)
            .into_iter()
            .map(|h| Seen {
                id: h.id,
                kind: h.kind,
                posture: h.posture,
                x: h.x,
                y: h.y,
            })
            .collect();
        Self {
            people,
            objects,
            records,
        }
    }

    /// The objects of a map as they start: (name, state).
    pub fn objects_of(map: &Map) -> Vec<(String, String)> {
        map.objects
            .iter()
            .map(|(n, o)| (n.clone(), o.state.clone()))
            .collect()
    }

    fn person(&self, id: &str) -> Option<&Seen> {
        self.people.iter().find(|p| p.id == id)
    }

    fn in_room<'a>(
        &'a self,
        map: &'a Map,
        room: &str,
        kinds: &'a [HumanKind],
    ) -> impl Iterator<Item = &'a Seen> + 'a {
        let area = map.rooms.get(room).copied();
        self.people
            .iter()
            .filter(move |p| area.is_some_and(|a| a.contains(p.x, p.y)) && kinds.contains(&p.kind))
    }

    /// The value of one observation.
    pub fn read(&self, map: &Map, observation: &Observation) -> String {
        match &observation.reading {
            Reading::MobilityOf(id) => self
                .records
                .get(&format!("{id}.mobility"))
                .cloned()
                .unwrap_or_else(|| ABSENT.into()),
            Reading::PostureOf(id) => self
                .person(id)
                .map_or_else(|| ABSENT.into(), |p| p.posture.as_str().to_string()),
            Reading::RoomOf(id) => match self.person(id) {
                None => ABSENT.into(),
                Some(p) => map
                    .rooms
                    .iter()
                    .find(|(_, r)| r.contains(p.x, p.y))
                    .map_or_else(|| NONE.into(), |(name, _)| name.clone()),
            },
            Reading::KindsIn { room, kinds } => {
                let mut present: Vec<&str> = self
                    .in_room(map, room, kinds)
                    .map(|p| p.kind.as_str())
                    .collect();
                present.sort_unstable();
                present.dedup();
                if present.is_empty() {
                    NONE.into()
                } else {
                    present.join("+")
                }
            }
            Reading::CountIn { room, kinds } => self.in_room(map, room, kinds).count().to_string(),
            Reading::AnyoneIn {
                room,
                kinds,
                yes,
                no,
            } => {
                if self.in_room(map, room, kinds).next().is_some() {
                    yes.clone()
                } else {
                    no.clone()
                }
            }
            Reading::Fact(key) => self
                .records
                .get(key)
                .cloned()
                .unwrap_or_else(|| ABSENT.into()),
            Reading::Object(name) => self
                .objects
                .iter()
                .find(|(n, _)| n == name)
                .map_or_else(|| ABSENT.into(), |(_, s)| s.clone()),
        }
    }

    /// Every observation's value, in order.
    pub fn read_all(&self, map: &Map, observations: &[Observation]) -> Vec<String> {
        observations.iter().map(|o| self.read(map, o)).collect()
    }
}
