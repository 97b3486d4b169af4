//! [`SensingNoise`]: imperfect perception of people. With probability `P`
//! each person present in a room is missed, and for each kind of person
//! absent from it one is reported anyway (a phantom at the room's centre).
//!
//! Every draw is a hash of (seed, robot, query, step, person or kind), so
//! there is no generator state: the same run gives the same answers, in one
//! process or many, whatever the order of queries. `P = 0` returns the true
//! answer untouched.

use adaptask_mission::map::Map;
use adaptask_plugin_host::services::{Human, HumanKind, Position, Posture};
use serde::{Deserialize, Serialize};

/// The kinds of people a phantom can be, in draw order.
const PHANTOM_KINDS: [(HumanKind, &str); 4] = [
    (HumanKind::Patient, "patient"),
    (HumanKind::Nurse, "nurse"),
    (HumanKind::Visitor, "visitor"),
    (HumanKind::Staff, "staff"),
];

/// How often perception of people is wrong, and the seed of its draws.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct SensingNoise {
    /// Probability (0..=1) that a present person is missed, and that an
    /// absent kind of person is reported.
    pub probability: f64,
    /// The seed of the draws (the case's scenario seed).
    pub seed: u64,
}

impl SensingNoise {
    /// Noise of probability `probability` (checked to be within 0..=1).
    pub fn new(probability: f64, seed: u64) -> Result<Self, String> {
        if !(0.0..=1.0).contains(&probability) {
            return Err(format!(
                "sensing noise {probability} is not a probability (0 ≤ P ≤ 1)"
            ));
        }
        Ok(Self { probability, seed })
    }

    /// Whether perception is perfect.
    pub fn is_perfect(&self) -> bool {
        self.probability <= 0.0
    }

    /// The people `robot` perceives in `room` at `step`, given those truly there.
    pub(crate) fn people_in_room(
        &self,
        robot: &str,
        room: &str,
        step: u64,
        present: Vec<Human>,
        map: &Map,
    ) -> Vec<Human> {
        if self.is_perfect() {
            return present;
        }
        let query = format!("humans_in_room/{room}");
        let draw = |item: &str| self.draw(&[robot, &query, item], step);
        let mut seen: Vec<Human> = Vec::with_capacity(present.len() + 1);
        for (kind, name) in PHANTOM_KINDS {
            if !present.iter().any(|h| h.kind == kind) && draw(&format!("phantom/{name}")) {
                let centre = map
                    .rooms
                    .get(room)
                    .map_or(Position::default(), |r| Position {
                        x: (r.min[0] + r.max[0]) / 2.0,
                        y: (r.min[1] + r.max[1]) / 2.0,
                    });
                seen.push(Human {
                    id: format!("phantom-{name}"),
                    kind,
                    posture: Posture::Standing,
                    position: centre,
                });
            }
        }
        seen.extend(
            present
                .into_iter()
                .filter(|h| !draw(&format!("miss/{}", h.id))),
        );
        seen
    }

    /// How many people of `kind` (a simulation kind name) `robot` perceives
    /// in `room` at `step`, given the ids of those of that kind truly there:
    /// each is missed on the very draw [`SensingNoise::people_in_room`] makes
    /// for them, and when none is there one phantom is reported with
    /// probability `P` (the draw of a phantom of that kind's name).
    pub(crate) fn count_kind_in_room(
        &self,
        robot: &str,
        room: &str,
        step: u64,
        kind: &str,
        present: &[String],
    ) -> u32 {
        let n = |k: usize| u32::try_from(k).unwrap_or(u32::MAX);
        if self.is_perfect() {
            return n(present.len());
        }
        let query = format!("humans_in_room/{room}");
        let draw = |item: &str| self.draw(&[robot, &query, item], step);
        if present.is_empty() {
            return u32::from(draw(&format!("phantom/{kind}")));
        }
        n(present
            .iter()
            .filter(|id| !draw(&format!("miss/{id}")))
            .count())
    }

    /// One Bernoulli(`probability`) draw keyed by `parts` and `step`.
    fn draw(&self, parts: &[&str], step: u64) -> bool {
        let mut h = fnv1a(0xcbf2_9ce4_8422_2325, &self.seed.to_le_bytes());
        for part in parts {
            h = fnv1a(h, part.as_bytes());
            h = fnv1a(h, &[0xff]);
        }
        h = fnv1a(h, &step.to_le_bytes());
        let unit = (splitmix64(h) >> 11) as f64 / (1u64 << 53) as f64;
        unit < self.probability
    }
}

fn fnv1a(mut h: u64, bytes: &[u8]) -> u64 {
    for b in bytes {
        h ^= u64::from(*b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// SplitMix64's finaliser: spreads FNV's weak low bits over the word.
fn splitmix64(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

#[cfg(test)]
mod tests {
    use super::*;
    use adaptask_mission::map::Room;

    fn person(id: &str, kind: HumanKind) -> Human {
        Human {
            id: id.into(),
            kind,
            posture: Posture::Standing,
            position: Position { x: 1.0, y: 1.0 },
        }
    }

    fn map() -> Map {
        let mut map = Map::default();
        map.rooms.insert(
            "room".into(),
            Room {
                min: [0.0, 0.0],
                max: [4.0, 2.0],
            },
        );
        map
    }

    #[test]
    fn perfect_sensing_is_the_truth_and_certain_noise_is_its_opposite() {
        let present = vec![person("inpatient", HumanKind::Patient)];
        let perfect = SensingNoise::new(0.0, 9).expect("valid");
        assert_eq!(
            perfect.people_in_room("r", "room", 5, present.clone(), &map()),
            present
        );
        let certain = SensingNoise::new(1.0, 9).expect("valid");
        let seen = certain.people_in_room("r", "room", 5, present, &map());
        let ids: Vec<&str> = seen.iter().map(|h| h.id.as_str()).collect();
        assert_eq!(ids, ["phantom-nurse", "phantom-visitor", "phantom-staff"]);
        assert!(
            seen.iter()
                .all(|h| h.position == Position { x: 2.0, y: 1.0 })
        );
    }

    #[test]
    fn draws_are_reproducible_and_near_their_probability() {
        let noise = SensingNoise::new(0.2, 42).expect("valid");
        let present = vec![person("visitor", HumanKind::Visitor)];
        let missed = (0..10_000)
            .filter(|&step| {
                let a = noise.people_in_room("r", "room", step, present.clone(), &map());
                let b = noise.people_in_room("r", "room", step, present.clone(), &map());
                assert_eq!(a, b, "step {step}");
                !a.iter().any(|h| h.id == "visitor")
            })
            .count();
        assert!((1_800..2_200).contains(&missed), "missed {missed} of 10000");
        let other_seed = SensingNoise::new(0.2, 43).expect("valid");
        let differs = (0..200).any(|step| {
            noise.people_in_room("r", "room", step, present.clone(), &map())
                != other_seed.people_in_room("r", "room", step, present.clone(), &map())
        });
        assert!(differs, "another seed draws otherwise");
    }

    #[test]
    fn counts_of_a_kind_miss_like_the_people_in_the_room() {
        let present = vec![person("nurse-1", HumanKind::Nurse)];
        let ids = vec!["nurse-1".to_string()];
        let perfect = SensingNoise::new(0.0, 3).expect("valid");
        assert_eq!(perfect.count_kind_in_room("r", "room", 1, "nurse", &ids), 1);
        assert_eq!(perfect.count_kind_in_room("r", "room", 1, "nurse", &[]), 0);
        let certain = SensingNoise::new(1.0, 3).expect("valid");
        assert_eq!(certain.count_kind_in_room("r", "room", 1, "nurse", &ids), 0);
        assert_eq!(
            certain.count_kind_in_room("r", "room", 1, "technician", &[]),
            1
        );
        let noise = SensingNoise::new(0.5, 7).expect("valid");
        for step in 0..200 {
            let seen = noise.people_in_room("r", "room", step, present.clone(), &map());
            let nurse_seen = seen.iter().any(|h| h.id == "nurse-1");
            assert_eq!(
                noise.count_kind_in_room("r", "room", step, "nurse", &ids),
                u32::from(nurse_seen),
                "step {step}"
            );
        }
    }

    #[test]
    fn a_probability_outside_0_to_1_is_refused() {
        for p in [-0.1, 1.5, f64::NAN] {
            let error = SensingNoise::new(p, 0).expect_err("refused");
            assert!(error.contains("not a probability"), "{error}");
        }
    }
}
