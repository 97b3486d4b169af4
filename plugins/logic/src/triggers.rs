//! The food-delivery trigger functions (paper, Section 3). Each takes the
//! parameters `patient` (a human id) and `room` (a room of the map).
//!
//! "Alone" means that perception sees no human other than the patient in the room.

use crate::clinical::{self, Mobility};
use crate::env::{Param, TriggerEnv};
use crate::params;

/// What every trigger reads: the patient's mobility and whether anyone else is in the room.
struct Situation {
    mobility: Mobility,
    alone: bool,
}

fn situation(env: &dyn TriggerEnv, params: &[Param]) -> Result<Situation, String> {
    let patient = params::required(params, "patient")?;
    let room = params::required(params, "room")?;
    let mobility = clinical::mobility(env, patient)?;
    let humans = env.humans_in_room(room)?;
    let alone = humans.iter().all(|h| h.id == patient);
    Ok(Situation { mobility, alone })
}

/// Alternative 1 (`trigger-self-care-or-company`): the patient can take the
/// meal, or another human in the room can hand it over.
pub fn self_care_or_company(env: &dyn TriggerEnv, params: &[Param]) -> Result<bool, String> {
    let s = situation(env, params)?;
    Ok(s.mobility.can_self_care() || !s.alone)
}

/// Alternative 2 (`trigger-needs-help-alone`): the patient cannot take the
/// meal and nobody else is in the room.
pub fn needs_help_alone(env: &dyn TriggerEnv, params: &[Param]) -> Result<bool, String> {
    let s = situation(env, params)?;
    Ok(!s.mobility.can_self_care() && s.alone)
}

/// Alternative 3 (`trigger-bedridden-alone`): the patient is bedridden and alone.
pub fn bedridden_alone(env: &dyn TriggerEnv, params: &[Param]) -> Result<bool, String> {
    let s = situation(env, params)?;
    Ok(s.mobility == Mobility::Bedridden && s.alone)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::env::{Human, HumanKind, Posture};
    use std::collections::BTreeMap;

    struct World {
        facts: BTreeMap<String, String>,
        room: Vec<Human>,
    }

    impl TriggerEnv for World {
        fn knowledge(&self, key: &str) -> Option<String> {
            self.facts.get(key).cloned()
        }
        fn humans_in_room(&self, room: &str) -> Result<Vec<Human>, String> {
            if room == "patient_room" {
                Ok(self.room.clone())
            } else {
                Err(format!("no room `{room}`"))
            }
        }
    }

    fn human(id: &str) -> Human {
        Human {
            id: id.into(),
            kind: HumanKind::Patient,
            posture: Posture::Lying,
            x: 1.0,
            y: 1.0,
        }
    }

    fn world(mobility: &str, others: &[&str]) -> World {
        let mut room = vec![human("inpatient")];
        room.extend(others.iter().map(|id| human(id)));
        World {
            facts: BTreeMap::from([("inpatient.mobility".to_string(), mobility.to_string())]),
            room,
        }
    }

    fn params() -> Vec<Param> {
        vec![
            ("patient".into(), "inpatient".into()),
            ("room".into(), "patient_room".into()),
        ]
    }

    type Trigger = fn(&dyn TriggerEnv, &[Param]) -> Result<bool, String>;

    /// (mobility, others in room) → (alt 1, alt 2, alt 3)
    #[test]
    fn truth_table_of_the_three_triggers() {
        let cases: [(&str, &[&str], [bool; 3]); 6] = [
            ("self-sufficient", &[], [true, false, false]),
            ("self-sufficient", &["nurse-1"], [true, false, false]),
            ("needs-help", &[], [false, true, false]),
            ("needs-help", &["visitor-1"], [true, false, false]),
            ("bedridden", &[], [false, true, true]),
            ("bedridden", &["nurse-1"], [true, false, false]),
        ];
        let triggers: [Trigger; 3] = [self_care_or_company, needs_help_alone, bedridden_alone];
        for (mobility, others, expected) in cases {
            let w = world(mobility, others);
            for (i, trigger) in triggers.iter().enumerate() {
                assert_eq!(
                    trigger(&w, &params()),
                    Ok(expected[i]),
                    "alt {} with {mobility}, others {others:?}",
                    i + 1
                );
            }
        }
    }

    #[test]
    fn missing_record_unknown_room_and_missing_param_are_errors() {
        let mut w = world("bedridden", &[]);
        w.facts.clear();
        let err = bedridden_alone(&w, &params()).expect_err("no record");
        assert!(err.contains("inpatient.mobility"), "{err}");

        let w = world("bedridden", &[]);
        let bad_room = vec![
            ("patient".into(), "inpatient".into()),
            ("room".into(), "kitchen".into()),
        ];
        assert_eq!(
            bedridden_alone(&w, &bad_room),
            Err("no room `kitchen`".into())
        );
        let err = bedridden_alone(&w, &bad_room[..1]).expect_err("no room param");
        assert!(err.contains("`room`"), "{err}");
    }
}
