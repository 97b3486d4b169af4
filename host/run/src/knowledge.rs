//! The facts every robot's knowledge base starts with, taken from the
//! hospital's records of the scenario (the clinical record of each inpatient).

use std::collections::BTreeMap;

use adaptask_sim::World;
use adaptask_sim_ipc::{HumanKind, HumanStatus};

/// For every inpatient of the world: `<id>.mobility` = `self-sufficient` |
/// `needs-help` | `bedridden` (the key convention of the WIT `knowledge` interface).
pub fn clinical_records(world: &World) -> BTreeMap<String, String> {
    let state = world.state();
    state
        .humans()
        .iter()
        .filter(|h| HumanKind::from_code(h.kind) == Some(HumanKind::Inpatient))
        .filter_map(|h| {
            let status = HumanStatus::from_code(h.status)?;
            (status != HumanStatus::NotApplicable).then(|| {
                (
                    format!("{}.mobility", h.id.as_str()),
                    status.as_str().to_string(),
                )
            })
        })
        .collect()
}
