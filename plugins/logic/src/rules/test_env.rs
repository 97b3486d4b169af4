//! A scripted world for the trigger-rule unit tests: knowledge facts, people
//! (id, kind) in rooms, objects in states.

use std::collections::BTreeMap;

use crate::clinical::{self, Mobility};
use crate::env::{ObjectInfo, TriggerEnv};

/// Facts, people and objects a test sets up with the builder methods.
#[derive(Debug, Default, Clone)]
pub struct Facts {
    facts: BTreeMap<String, String>,
    /// (room, id, kind)
    people: Vec<(String, String, String)>,
    objects: BTreeMap<String, String>,
    rooms: Vec<String>,
}

impl Facts {
    /// A world with the rooms `patient_room`, `laboratory`, `entrance` and nothing in them.
    pub fn new() -> Self {
        Self {
            rooms: ["patient_room", "laboratory", "entrance"]
                .map(String::from)
                .to_vec(),
            ..Self::default()
        }
    }

    /// Adds the knowledge fact `key` = `value`.
    pub fn fact(mut self, key: &str, value: &str) -> Self {
        self.facts.insert(key.into(), value.into());
        self
    }

    /// Puts a person of `kind` with `id` in `room`.
    pub fn person(mut self, room: &str, id: &str, kind: &str) -> Self {
        self.people.push((room.into(), id.into(), kind.into()));
        self
    }

    /// Adds the object `name` in `state`.
    pub fn object(mut self, name: &str, state: &str) -> Self {
        self.objects.insert(name.into(), state.into());
        self
    }

    fn room(&self, room: &str) -> Result<(), String> {
        if self.rooms.iter().any(|r| r == room) {
            Ok(())
        } else {
            Err(format!("no room `{room}`"))
        }
    }
}

impl TriggerEnv for Facts {
    fn mobility(&self, patient: &str) -> Result<Mobility, String> {
        clinical::mobility(|k| self.facts.get(k).cloned(), patient)
    }
    fn count_in_room(&self, room: &str, except: Option<&str>) -> Result<u32, String> {
        self.room(room)?;
        Ok(self
            .people
            .iter()
            .filter(|(r, id, _)| r == room && Some(id.as_str()) != except)
            .count() as u32)
    }
    fn knowledge(&self, key: &str) -> Option<String> {
        self.facts.get(key).cloned()
    }
    fn count_kind_in_room(&self, room: &str, kind: &str) -> Result<u32, String> {
        self.room(room)?;
        Ok(self
            .people
            .iter()
            .filter(|(r, _, k)| r == room && k == kind)
            .count() as u32)
    }
    fn object_state(&self, name: &str) -> Option<ObjectInfo> {
        self.objects.get(name).map(|state| ObjectInfo {
            name: name.into(),
            state: state.clone(),
            holder: None,
            x: 0.0,
            y: 0.0,
        })
    }
}
