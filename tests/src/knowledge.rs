//! A robot's knowledge base, filled from the clinical records of a scenario.

use adaptask_plugin_host::memory::MemoryKnowledge;
use adaptask_sim::World;
use adaptask_sim_ipc::{HumanKind, HumanStatus};

/// The knowledge base a robot starts with: for every inpatient of the world,
/// `<id>.mobility` = `self-sufficient` | `needs-help` | `bedridden` (the key
/// convention of the WIT `knowledge` interface).
pub fn clinical_records(world: &World) -> MemoryKnowledge {
    let state = world.state();
    let facts: Vec<(String, String)> = state
        .humans()
        .iter()
        .filter(|h| HumanKind::from_code(h.kind) == Some(HumanKind::Inpatient))
        .filter_map(|h| {
            let status = HumanStatus::from_code(h.status)?;
            (status != HumanStatus::NotApplicable).then(|| {
                (
                    format!("{}.mobility", h.id.as_str()),
                    status.as_str().into(),
                )
            })
        })
        .collect();
    MemoryKnowledge::with_facts(facts)
}
