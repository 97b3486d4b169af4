//! A scripted robot for the skill unit tests.

use std::collections::BTreeMap;

use crate::env::{Action, Navigation, ObjectInfo, Outcome, SkillEnv};

/// A person the scripted robot perceives.
#[derive(Debug, Clone, Default)]
pub struct Person {
    /// The simulation's kind name, e.g. `nurse`.
    pub kind: String,
    /// Metres from the robot.
    pub distance: f64,
    /// The room the person is in, if any.
    pub room: Option<String>,
}

/// A robot whose perceptions the test sets and whose commands it records.
/// `facts` is its knowledge base (read and written).
#[derive(Debug, Default)]
pub struct Robot {
    pub objects: BTreeMap<String, ObjectInfo>,
    pub navigation: Option<Navigation>,
    pub action: Option<Action>,
    pub time: f64,
    pub refuse: Option<String>,
    pub commands: Vec<String>,
    pub facts: BTreeMap<String, String>,
    pub logs: Vec<String>,
    pub people: Vec<Person>,
    pub rooms: Vec<String>,
}

impl Robot {
    fn outcome(&self) -> Outcome {
        match &self.refuse {
            Some(r) => Outcome::Refused(r.clone()),
            None => Outcome::Accepted,
        }
    }

    pub fn put(&mut self, name: &str, state: &str, holder: Option<&str>) {
        self.objects.insert(
            name.into(),
            ObjectInfo {
                name: name.into(),
                state: state.into(),
                holder: holder.map(str::to_string),
                x: 0.0,
                y: 0.0,
            },
        );
    }
}

impl SkillEnv for Robot {
    fn robot_id(&self) -> String {
        "carrier-1".into()
    }
    fn object_state(&self, name: &str) -> Option<ObjectInfo> {
        self.objects.get(name).cloned()
    }
    fn navigation(&self) -> Navigation {
        self.navigation.clone().unwrap_or(Navigation::Idle)
    }
    fn action(&self) -> Action {
        self.action.clone().unwrap_or(Action::Idle)
    }
    fn now(&self) -> f64 {
        self.time
    }
    fn go_to_place(&mut self, place: &str) -> Outcome {
        self.commands.push(format!("go {place}"));
        self.outcome()
    }
    fn stop(&mut self) {
        self.commands.push("stop".into());
    }
    fn pick(&mut self, object: &str) -> Outcome {
        self.commands.push(format!("pick {object}"));
        self.outcome()
    }
    fn place(&mut self, object: &str, place: &str) -> Outcome {
        self.commands.push(format!("place {object} {place}"));
        self.outcome()
    }
    fn unfold(&mut self, object: &str, place: &str) -> Outcome {
        self.commands.push(format!("unfold {object} {place}"));
        self.outcome()
    }
    fn act(&mut self, action: &str, object: &str) -> Outcome {
        self.commands.push(format!("act {action} {object}"));
        self.outcome()
    }
    fn knowledge(&self, key: &str) -> Option<String> {
        self.facts.get(key).cloned()
    }
    fn count_kind_within(&self, radius: f64, kind: &str) -> u32 {
        self.people
            .iter()
            .filter(|p| p.kind == kind && p.distance <= radius)
            .count() as u32
    }
    fn count_kind_in_room(&self, room: &str, kind: &str) -> Result<u32, String> {
        if !self.rooms.iter().any(|r| r == room) {
            return Err(format!("no room `{room}`"));
        }
        Ok(self
            .people
            .iter()
            .filter(|p| p.kind == kind && p.room.as_deref() == Some(room))
            .count() as u32)
    }
    fn call_robot(&mut self, role: &str, reason: &str) -> Outcome {
        self.commands.push(format!("call {role}: {reason}"));
        self.outcome()
    }
    fn set_knowledge(&mut self, key: &str, value: &str) {
        self.facts.insert(key.into(), value.into());
    }
    fn log(&mut self, message: &str) {
        self.logs.push(message.into());
    }
}

/// Parameters from pairs.
pub fn params(pairs: &[(&str, &str)]) -> Vec<crate::env::Param> {
    pairs
        .iter()
        .map(|(n, v)| (n.to_string(), v.to_string()))
        .collect()
}
