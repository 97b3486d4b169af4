//! Data objects (map.yaml `objects:`, see `docs/mission-format.md`): one
//! instance per shared object, one per robot for a `per_robot` object, each
//! with a state, a holder (a robot, a person, a place or nothing) and a
//! position (its holder's, or where it was left).
//!
//! In the world state they go in the map's order of objects (by name), a
//! per-robot object once per robot in robot order, each with its state as
//! text.

use adaptask_mission::map::Map;
use adaptask_sim_ipc::{MAX_OBJECTS, Name, ObjectState};

use crate::error::SimError;
use crate::world::{HumanSpec, RobotSpec, World};

/// Who or what holds an instance.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Holder {
    /// Nothing: it lies where it was left.
    Nobody,
    /// Robot `n` (index).
    Robot(usize),
    /// Person `n` (index).
    Person(usize),
    /// A place of the map.
    Place(String),
}

/// One instance of a data object.
#[derive(Debug, Clone)]
pub(crate) struct Instance {
    /// The object's name (`locked_drawer`).
    pub(crate) name: String,
    /// Its state (`closed`).
    pub(crate) state: String,
    /// Who or what holds it.
    pub(crate) holder: Holder,
    /// The robot whose own instance this is (a `per_robot` object).
    pub(crate) owner: Option<usize>,
    /// Where it lies while nothing holds it.
    pub(crate) rest: [f64; 2],
}

/// The data objects of a world.
#[derive(Debug, Clone, Default)]
pub(crate) struct Objects {
    pub(crate) instances: Vec<Instance>,
}

/// What the holder named `text` is: a robot id, else a person id, else a
/// place of the map (robots first, as in a scenario's names).
pub(crate) fn resolve_holder(
    text: &str,
    robots: &[RobotSpec],
    humans: &[HumanSpec],
    map: &Map,
) -> Option<Holder> {
    if let Some(i) = robots.iter().position(|r| r.id == text) {
        Some(Holder::Robot(i))
    } else if let Some(i) = humans.iter().position(|h| h.id == text) {
        Some(Holder::Person(i))
    } else {
        map.places
            .contains_key(text)
            .then(|| Holder::Place(text.to_string()))
    }
}

impl Objects {
    /// The instances of the map's objects, in their start states. Fails when a
    /// holder is no robot, person or place of the world, when a name or state
    /// does not fit a world-state name, or when the world state has no room
    /// for every instance.
    pub(crate) fn new(
        map: &Map,
        robots: &[RobotSpec],
        humans: &[HumanSpec],
    ) -> Result<Self, SimError> {
        let mut instances = Vec::new();
        for (name, object) in &map.objects {
            for text in [name, &object.state] {
                if Name::new(text).is_none() {
                    return Err(SimError::NameTooLong(text.clone()));
                }
            }
            if object.per_robot {
                for (i, r) in robots.iter().enumerate() {
                    instances.push(Instance {
                        name: name.clone(),
                        state: object.state.clone(),
                        holder: Holder::Robot(i),
                        owner: Some(i),
                        rest: [r.x, r.y],
                    });
                }
                continue;
            }
            let holder = match &object.holder {
                None => Holder::Nobody,
                Some(text) => resolve_holder(text, robots, humans, map).ok_or_else(|| {
                    SimError::UnknownHolder {
                        object: name.clone(),
                        holder: text.clone(),
                    }
                })?,
            };
            instances.push(Instance {
                name: name.clone(),
                state: object.state.clone(),
                holder,
                owner: None,
                rest: [0.0, 0.0],
            });
        }
        if instances.len() > MAX_OBJECTS {
            return Err(SimError::Capacity {
                what: "objects (every instance of the map's objects)",
                count: instances.len(),
                max: MAX_OBJECTS,
            });
        }
        Ok(Self { instances })
    }

    /// The instance of object `name` for `robot`: its own one for a
    /// per-robot object (none without a robot), else the shared one.
    pub(crate) fn find(&self, name: &str, robot: Option<usize>) -> Option<usize> {
        self.instances
            .iter()
            .position(|o| o.name == name && (o.owner.is_none() || o.owner == robot))
    }

    /// Whether `name` is a per-robot object.
    pub(crate) fn per_robot(&self, name: &str) -> bool {
        self.instances
            .iter()
            .any(|o| o.name == name && o.owner.is_some())
    }
}

impl World {
    /// Where instance `index` is: its holder's position, a place's, or where
    /// it was left.
    pub(crate) fn object_position(&self, index: usize) -> [f64; 2] {
        let o = &self.objects.instances[index];
        match &o.holder {
            Holder::Robot(r) => self.robots.get(*r).map_or(o.rest, |r| [r.x, r.y]),
            Holder::Person(p) => self.humans.get(*p).map_or(o.rest, |h| [h.x, h.y]),
            Holder::Place(place) => self.map.places.get(place).map_or(o.rest, |p| [p.x, p.y]),
            Holder::Nobody => o.rest,
        }
    }

    /// The id of who or what holds instance `index` (empty for nothing).
    pub(crate) fn holder_name(&self, index: usize) -> &str {
        match &self.objects.instances[index].holder {
            Holder::Robot(r) => self.robots.get(*r).map_or("", |r| r.id.as_str()),
            Holder::Person(p) => self.humans.get(*p).map_or("", |h| h.id.as_str()),
            Holder::Place(place) => place,
            Holder::Nobody => "",
        }
    }

    /// Writes the data objects, and returns the object count.
    pub(crate) fn write_data_objects(&self, out: &mut [ObjectState]) -> u32 {
        for (index, (slot, o)) in out.iter_mut().zip(&self.objects.instances).enumerate() {
            let [x, y] = self.object_position(index);
            *slot = ObjectState {
                name: Name::new(&o.name).unwrap_or_default(),
                holder: Name::new(self.holder_name(index)).unwrap_or_default(),
                reserved: [0; 8],
                state: Name::new(&o.state).unwrap_or_default(),
                x,
                y,
            };
        }
        self.objects.instances.len().min(out.len()) as u32
    }

    /// Object `name` now: (state, holder id or empty) of its first instance
    /// (a per-robot object: the first robot's).
    pub fn object(&self, name: &str) -> Option<(&str, &str)> {
        let i = self.objects.instances.iter().position(|o| o.name == name)?;
        Some((
            self.objects.instances[i].state.as_str(),
            self.holder_name(i),
        ))
    }

    /// The data objects now: (name, state, holder id) of every instance, in
    /// world-state order.
    pub fn data_objects(&self) -> Vec<(&str, &str, &str)> {
        (0..self.objects.instances.len())
            .map(|i| {
                let o = &self.objects.instances[i];
                (o.name.as_str(), o.state.as_str(), self.holder_name(i))
            })
            .collect()
    }
}
