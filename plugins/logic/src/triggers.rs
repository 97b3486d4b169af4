//! The food-delivery trigger functions (paper, Section 3). Each takes the
//! parameters `patient` (a person's id) and `room` (a room of the map) and
//! answers with a verdict whose reason names the patient's mobility and who
//! else is in the room.
//!
//! "Alone" means that perception sees no person other than the patient in the room.

use crate::clinical::Mobility;
use crate::env::{Param, TriggerEnv, Verdict};
use crate::params;

/// What every trigger reads: the patient's mobility and how many others are in the room.
struct Situation<'a> {
    patient: &'a str,
    room: &'a str,
    mobility: Mobility,
    others: u32,
}

impl Situation<'_> {
    fn alone(&self) -> bool {
        self.others == 0
    }

    /// The verdict with its reason, e.g. `inpatient bedridden, alone in
    /// patient_room` (built by pushes: this runs on every evaluation).
    fn verdict(&self, holds: bool) -> Verdict {
        let mobility = self.mobility.as_str();
        let mut reason =
            String::with_capacity(self.patient.len() + mobility.len() + self.room.len() + 32);
        reason.push_str(self.patient);
        reason.push(' ');
        reason.push_str(mobility);
        match self.others {
            0 => reason.push_str(", alone in "),
            1 => reason.push_str(", 1 other person in "),
            n => {
                reason.push_str(", ");
                push_number(&mut reason, n);
                reason.push_str(" other people in ");
            }
        }
        reason.push_str(self.room);
        Verdict { holds, reason }
    }
}

/// Appends the decimal digits of `n`.
fn push_number(out: &mut String, n: u32) {
    let mut digits = [0u8; 10];
    let mut i = digits.len();
    let mut n = n;
    loop {
        i -= 1;
        digits[i] = b'0' + (n % 10) as u8;
        n /= 10;
        if n == 0 {
            break;
        }
    }
    for d in &digits[i..] {
        out.push(char::from(*d));
    }
}

fn situation<'a>(env: &dyn TriggerEnv, params: &'a [Param]) -> Result<Situation<'a>, String> {
    let patient = params::required(params, "patient")?;
    let room = params::required(params, "room")?;
    let mobility = env.mobility(patient)?;
    let others = env.count_in_room(room, Some(patient))?;
    Ok(Situation {
        patient,
        room,
        mobility,
        others,
    })
}

/// Alternative 1 (`trigger-self-care-or-company`): the patient can take the
/// meal, or another person in the room can hand it over.
pub fn self_care_or_company(env: &dyn TriggerEnv, params: &[Param]) -> Result<Verdict, String> {
    let s = situation(env, params)?;
    Ok(s.verdict(s.mobility.can_self_care() || !s.alone()))
}

/// Alternative 2 (`trigger-needs-help-alone`): the patient cannot take the
/// meal and nobody else is in the room.
pub fn needs_help_alone(env: &dyn TriggerEnv, params: &[Param]) -> Result<Verdict, String> {
    let s = situation(env, params)?;
    Ok(s.verdict(!s.mobility.can_self_care() && s.alone()))
}

/// Alternative 3 (`trigger-bedridden-alone`): the patient is bedridden and alone.
pub fn bedridden_alone(env: &dyn TriggerEnv, params: &[Param]) -> Result<Verdict, String> {
    let s = situation(env, params)?;
    Ok(s.verdict(s.mobility == Mobility::Bedridden && s.alone()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::clinical;
    use std::collections::BTreeMap;

    /// The facts, the people in `patient_room` by id (a person's kind is
    /// the id up to its first `-`: `nurse-1` is a nurse) and the objects.
    struct World {
        facts: BTreeMap<String, String>,
        room: Vec<&'static str>,
        objects: BTreeMap<String, crate::env::ObjectInfo>,
    }

    impl TriggerEnv for World {
        fn mobility(&self, patient: &str) -> Result<Mobility, String> {
            clinical::mobility(|k| self.facts.get(k).cloned(), patient)
        }
        fn count_in_room(&self, room: &str, except: Option<&str>) -> Result<u32, String> {
            if room == "patient_room" {
                Ok(self.room.iter().filter(|id| Some(**id) != except).count() as u32)
            } else {
                Err(format!("no room `{room}`"))
            }
        }
        fn knowledge(&self, key: &str) -> Option<String> {
            self.facts.get(key).cloned()
        }
        fn count_kind_in_room(&self, room: &str, kind: &str) -> Result<u32, String> {
            if room == "patient_room" {
                let of_kind = |id: &&&str| id.split('-').next() == Some(kind);
                Ok(self.room.iter().filter(of_kind).count() as u32)
            } else {
                Err(format!("no room `{room}`"))
            }
        }
        fn object_state(&self, name: &str) -> Option<crate::env::ObjectInfo> {
            self.objects.get(name).cloned()
        }
    }

    fn world(mobility: &str, others: &[&'static str]) -> World {
        let mut room = vec!["inpatient"];
        room.extend(others);
        World {
            facts: BTreeMap::from([("inpatient.mobility".to_string(), mobility.to_string())]),
            room,
            objects: BTreeMap::new(),
        }
    }

    fn params() -> Vec<Param> {
        vec![
            ("patient".into(), "inpatient".into()),
            ("room".into(), "patient_room".into()),
        ]
    }

    type Trigger = fn(&dyn TriggerEnv, &[Param]) -> Result<Verdict, String>;

    /// (mobility, others in room) → (alt 1, alt 2, alt 3)
    #[test]
    fn truth_table_of_the_three_triggers() {
        let cases: [(&str, &[&'static str], [bool; 3]); 6] = [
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
                let verdict = trigger(&w, &params()).expect("decides");
                assert_eq!(
                    verdict.holds,
                    expected[i],
                    "alt {} with {mobility}, others {others:?}",
                    i + 1
                );
            }
        }
    }

    #[test]
    fn the_reason_names_mobility_and_company() {
        let alone = bedridden_alone(&world("bedridden", &[]), &params()).expect("decides");
        assert_eq!(alone.reason, "inpatient bedridden, alone in patient_room");
        let two = self_care_or_company(&world("needs-help", &["nurse-1", "visitor-1"]), &params())
            .expect("decides");
        assert_eq!(
            two.reason,
            "inpatient needs-help, 2 other people in patient_room"
        );
        let mut n = String::new();
        push_number(&mut n, 4_294_967_295);
        push_number(&mut n, 0);
        assert_eq!(n, "42949672950");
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
