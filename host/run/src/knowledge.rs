//! The facts every robot's knowledge base starts with, taken from the
//! hospital's records of the scenario: each person's clinical record of
//! mobility, and the scenario's `knowledge:` facts.

use std::collections::BTreeMap;

use adaptask_sim::World;
use adaptask_sim_ipc::HumanStatus;

/// For every person of the world with a mobility (an inpatient's `state`,
/// anybody's `mobility`): `<id>.mobility` = `self-sufficient` | `needs-help` |
/// `bedridden` (the key convention of the WIT `knowledge` interface); then
/// the scenario's facts ([`World::knowledge`], e.g. `resident.conditions`).
pub fn clinical_records(world: &World) -> BTreeMap<String, String> {
    let mut records: BTreeMap<String, String> = world
        .humans()
        .iter()
        .filter(|h| h.status != HumanStatus::NotApplicable)
        .map(|h| (format!("{}.mobility", h.id), h.status.as_str().to_string()))
        .collect();
    records.extend(
        world
            .knowledge()
            .iter()
            .map(|(k, v)| (k.clone(), v.clone())),
    );
    records
}

#[cfg(test)]
mod tests {
    use adaptask_mission::map::Map;
    use adaptask_sim::{DEFAULT_DT, HumanSpec, WorldSpec};
    use adaptask_sim_ipc::{HumanKind, HumanPosture};

    use super::*;

    fn person(id: &str, kind: HumanKind, status: HumanStatus) -> HumanSpec {
        HumanSpec {
            id: id.into(),
            kind,
            status,
            posture: HumanPosture::Standing,
            x: 1.0,
            y: 1.0 + f64::from(u8::try_from(id.len()).unwrap_or(0)),
            schedule: Vec::new(),
        }
    }

    #[test]
    fn every_persons_mobility_and_the_scenarios_facts_are_recorded() {
        let mut world = World::new(WorldSpec {
            map: Map::default(),
            robots: Vec::new(),
            humans: vec![
                person("inpatient", HumanKind::Inpatient, HumanStatus::Bedridden),
                person("resident", HumanKind::Resident, HumanStatus::NeedsHelp),
                person("nurse", HumanKind::Nurse, HumanStatus::NotApplicable),
            ],
            seed: 1,
            dt: DEFAULT_DT,
        })
        .expect("world");
        world.set_knowledge(
            [("resident.conditions".to_string(), "diabetes".to_string())]
                .into_iter()
                .collect(),
        );
        let records: Vec<(String, String)> = clinical_records(&world).into_iter().collect();
        let pair = |k: &str, v: &str| (k.to_string(), v.to_string());
        assert_eq!(
            records,
            [
                pair("inpatient.mobility", "bedridden"),
                pair("resident.conditions", "diabetes"),
                pair("resident.mobility", "needs-help"),
            ]
        );
    }
}
