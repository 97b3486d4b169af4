//! A scripted robot for the skill unit tests.

use std::collections::BTreeMap;

use crate::env::{Action, Navigation, ObjectInfo, Outcome, SkillEnv};

/// A robot whose perceptions the test sets and whose commands it records.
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
