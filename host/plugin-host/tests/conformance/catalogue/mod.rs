//! The catalogue's plugins (the five missions beside food delivery): every
//! trigger component decides like its native logic and as the catalogue
//! says over a few worlds ([`triggers`]); every skill component runs against
//! the in-memory world: data actions, people by kind, the knowledge base
//! ([`skills`]). This file: the worlds they run in.

mod skills;
mod triggers;

pub use skills::*;
pub use triggers::*;

use std::sync::Arc;

use adaptask_plugin_host::memory::{
    DataAction, MemoryKnowledge, MemoryWorld, RoomBounds, Snapshot,
};
use adaptask_plugin_host::services::{Human, HumanKind, ObjectInfo, Position, Posture};

/// A world for the catalogue: robot `carrier-1` at the origin, rooms
/// `patient_room` (around (10, 0)), `laboratory` (around (30, 0)) and
/// `entrance` (around the origin).
pub struct World {
    snapshot: Snapshot,
    facts: Vec<(String, String)>,
}

pub fn at(x: f64, y: f64) -> Position {
    Position { x, y }
}

impl World {
    pub fn new() -> Self {
        let mut s = Snapshot::new("carrier-1");
        for (name, cx) in [
            ("entrance", 0.0),
            ("patient_room", 10.0),
            ("laboratory", 30.0),
        ] {
            s.rooms.insert(
                name.into(),
                RoomBounds {
                    min: at(cx - 4.0, -4.0),
                    max: at(cx + 4.0, 4.0),
                },
            );
        }
        Self {
            snapshot: s,
            facts: Vec::new(),
        }
    }

    pub fn fact(mut self, key: &str, value: &str) -> Self {
        self.facts.push((key.into(), value.into()));
        self
    }

    /// A person of `kind` at (x, y).
    pub fn person(mut self, id: &str, kind: &str, x: f64, y: f64) -> Self {
        self.snapshot.humans.push(Human {
            id: id.into(),
            kind: HumanKind::Other,
            posture: Posture::Standing,
            position: at(x, y),
        });
        self.snapshot.kinds.insert(id.into(), kind.into());
        self
    }

    /// A person of `kind` inside `room` (its centre).
    pub fn in_room(self, id: &str, kind: &str, room: &str) -> Self {
        let x = match room {
            "patient_room" => 10.0,
            "laboratory" => 30.0,
            _ => 0.0,
        };
        self.person(id, kind, x, 1.0)
    }

    pub fn object(mut self, name: &str, state: &str, holder: Option<&str>) -> Self {
        self.snapshot.objects.insert(
            name.into(),
            ObjectInfo {
                name: name.into(),
                state: state.into(),
                holder: holder.map(str::to_string),
                position: at(0.0, 0.0),
            },
        );
        self
    }

    /// A data action `verb` on `object` from `from` (empty: any) to `to`.
    pub fn action(mut self, verb: &str, object: &str, from: &[&str], to: &str) -> Self {
        self.snapshot.actions.push(DataAction {
            name: verb.into(),
            object: object.into(),
            from: from.iter().map(|s| s.to_string()).collect(),
            to: to.into(),
        });
        self
    }

    pub fn build(self) -> (Arc<MemoryWorld>, Arc<MemoryKnowledge>) {
        (
            Arc::new(MemoryWorld::new(self.snapshot)),
            Arc::new(MemoryKnowledge::with_facts(self.facts)),
        )
    }
}
