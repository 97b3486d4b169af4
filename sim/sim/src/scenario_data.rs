//! The scenario's part of the data-driven world, checked against the mission
//! folder with located errors: its overrides of map.yaml's data objects (a
//! state, a holder) and the adaptable tasks of what the run must choose
//! (`expect:`).

use std::collections::BTreeMap;
use std::path::Path;

use adaptask_mission::MissionFolder;
use adaptask_mission::map::Map;
use adaptask_mission::model::TaskKind;
use adaptask_mission::world_data::NAME_LIMIT;
use marked_yaml::Spanned;

use crate::error::SimError;
use crate::files::located;
use crate::objects::resolve_holder;
use crate::scenario::{Expected, ObjectOverride};
use crate::world::{HumanSpec, RobotSpec};

/// `in-drawer`, `arm_free`: lowercase letters and digits in words joined by
/// single `-` or `_`, starting with a letter, at most 31 bytes.
fn is_state(text: &str) -> bool {
    text.len() <= NAME_LIMIT
        && text.starts_with(|c: char| c.is_ascii_lowercase())
        && text.split(['-', '_']).all(|word| {
            !word.is_empty()
                && word
                    .chars()
                    .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit())
        })
}

/// Applies the scenario's `objects:` overrides of data objects to `map`
/// (the world's start): each must name an object of map.yaml, a state name,
/// and a holder that is a robot or person of the scenario or a place (never
/// for a per-robot object).
pub(crate) fn apply_overrides(
    path: &Path,
    overrides: &BTreeMap<String, Spanned<ObjectOverride>>,
    map: &mut Map,
    robots: &[RobotSpec],
    humans: &[HumanSpec],
) -> Result<(), SimError> {
    for (name, entry) in overrides {
        let error = |message: String| located(path, entry.span(), message);
        let known = map.objects.keys().cloned().collect::<Vec<_>>().join(", ");
        let Some(per_robot) = map.objects.get(name).map(|o| o.per_robot) else {
            return Err(error(format!(
                "unknown object `{name}`; a scenario sets the objects of map.yaml ({})",
                if known.is_empty() { "none" } else { &known }
            )));
        };
        if let Some(state) = &entry.state
            && !is_state(state)
        {
            return Err(error(format!(
                "object `{name}`: `{state}` is not a state name; use lowercase letters and digits in words joined by single `-` or `_`, starting with a letter, at most {NAME_LIMIT} bytes"
            )));
        }
        let holder = match &entry.holder {
            None => None,
            Some(_) if per_robot => {
                return Err(error(format!(
                    "object `{name}` is per_robot: each robot holds its own instance, so it takes no `holder`"
                )));
            }
            Some(holder) => {
                if resolve_holder(holder, robots, humans, map).is_none() {
                    return Err(error(format!(
                        "object `{name}`: holder `{holder}` is no robot or person of this scenario and no place of map.yaml"
                    )));
                }
                Some(holder.clone())
            }
        };
        if let Some(object) = map.objects.get_mut(name) {
            if let Some(state) = &entry.state {
                object.state.clone_from(state);
            }
            if holder.is_some() {
                object.holder = holder;
            }
        }
    }
    Ok(())
}

/// Checks that every holder map.yaml gives a shared object is a robot or
/// person of the scenario at `scenario`, or a place.
pub(crate) fn check_map_holders(
    map_file: &Path,
    scenario: &Path,
    map: &Map,
    robots: &[RobotSpec],
    humans: &[HumanSpec],
) -> Result<(), SimError> {
    for (name, object) in &map.objects {
        if let Some(holder) = &object.holder
            && resolve_holder(holder, robots, humans, map).is_none()
        {
            return Err(SimError::invalid(
                map_file,
                format!(
                    "object `{name}`: holder `{holder}` is no robot or person of scenario {} and no place of the map; add the person to the scenario, or set the object's holder there",
                    scenario.display()
                ),
            ));
        }
    }
    Ok(())
}

/// Checks `expect:`: each key an adaptable task of the mission. The
/// alternative is not looked up: a run may deploy it later (`run --watch`,
/// a hot deploy), or load only some of the folder's (the experiment), and
/// those that read the expectation judge it against what was loaded.
pub(crate) fn check_expect(
    path: &Path,
    expect: &BTreeMap<String, Spanned<Expected>>,
    folder: &MissionFolder,
) -> Result<(), SimError> {
    let mut adaptable = Vec::new();
    folder.mission.root.walk(&mut |t| {
        if matches!(t.kind, TaskKind::Adaptable { .. }) {
            adaptable.push(t.name.as_str());
        }
    });
    for (task, expected) in expect {
        if !adaptable.contains(&task.as_str()) {
            return Err(located(
                path,
                expected.span(),
                format!(
                    "`expect` names `{task}`, which is not an adaptable task of mission `{}` (adaptable tasks: {})",
                    folder.mission.name,
                    adaptable.join(", ")
                ),
            ));
        }
    }
    Ok(())
}
