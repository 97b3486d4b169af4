//! The imports a trigger calls on every evaluation, defined over the guest's
//! memory: `perception.count-in-room` and `hospital.patient-mobility` read
//! their string arguments where the guest put them (no host `String` per
//! argument), and the clinical record's key is built on the stack. They
//! replace the generated definitions of the same names in both linkers
//! (whose `Host` methods in [`crate::state`] the generated traits still
//! require) and answer exactly as those do: the same [`crate::services`]
//! calls, the same errors.

use std::sync::LazyLock;

use wasmtime::StoreContextMut;
use wasmtime::component::{Linker, WasmStr};

use adaptask_plugin_logic::clinical::{self, Mobility};

use crate::bindings::wit_hospital;
use crate::services::Knowledge;
use crate::state::StoreState;
use crate::world::{PACKAGE, VERSION};

/// Longest record key built on the stack (longer ones take the allocating path).
const STACK_KEY_BYTES: usize = 128;

/// What `clinical::mobility_key` appends to a patient's id (`.mobility`),
/// taken from it so the convention stays in one place.
static MOBILITY_SUFFIX: LazyLock<String> = LazyLock::new(|| clinical::mobility_key(""));

/// Defines the fast imports in `linker`, over the generated ones. Fails when
/// a name is not one the generated bindings defined (the world and the
/// bindings are out of step), so a fast import can never sit unused beside
/// the one plugins link to.
pub(crate) fn add_to_linker(linker: &mut Linker<StoreState>) -> wasmtime::Result<()> {
    shadow(linker, "perception", "count-in-room", |linker, name| {
        linker.func_wrap(name, count_in_room)
    })?;
    shadow(linker, "hospital", "patient-mobility", |linker, name| {
        linker.func_wrap(name, patient_mobility)
    })
}

/// Replaces `interface.function`, which must be defined already.
fn shadow(
    linker: &mut Linker<StoreState>,
    interface: &str,
    function: &str,
    define: impl Fn(
        &mut wasmtime::component::LinkerInstance<'_, StoreState>,
        &str,
    ) -> wasmtime::Result<()>,
) -> wasmtime::Result<()> {
    let instance = format!("{PACKAGE}/{interface}@{VERSION}");
    linker.allow_shadowing(false);
    let mut probe = linker.instance(&instance)?;
    if define(&mut probe, function).is_ok() {
        wasmtime::bail!(
            "`{instance}#{function}` was not defined by the generated bindings \
             (the WIT package and the host's version are out of step)"
        );
    }
    linker.allow_shadowing(true);
    let result = define(&mut linker.instance(&instance)?, function);
    linker.allow_shadowing(false);
    result
}

/// `perception.count-in-room`, the strings read in place.
fn count_in_room(
    store: StoreContextMut<'_, StoreState>,
    (room, except): (WasmStr, Option<WasmStr>),
) -> wasmtime::Result<(Result<u32, String>,)> {
    let room = room.to_str(&store)?;
    let except = match &except {
        Some(except) => Some(except.to_str(&store)?),
        None => None,
    };
    let perception = &store.data().services.perception;
    Ok((perception.count_in_room(&room, except.as_deref()),))
}

/// `hospital.patient-mobility`, the patient's id read in place.
fn patient_mobility(
    store: StoreContextMut<'_, StoreState>,
    (patient,): (WasmStr,),
) -> wasmtime::Result<(Result<wit_hospital::Mobility, String>,)> {
    let patient = patient.to_str(&store)?;
    let knowledge = &*store.data().services.knowledge;
    Ok((mobility(knowledge, &patient).map(wit_mobility),))
}

/// The patient's mobility from the clinical record, as
/// [`clinical::mobility`] reads it: the key (`clinical::mobility_key`) is
/// built on the stack, and any failure is left to `clinical::mobility`, so
/// the errors are its own.
pub(crate) fn mobility(knowledge: &dyn Knowledge, patient: &str) -> Result<Mobility, String> {
    let suffix = MOBILITY_SUFFIX.as_str();
    let mut key = [0u8; STACK_KEY_BYTES];
    let len = patient.len() + suffix.len();
    if len <= key.len() {
        key[..patient.len()].copy_from_slice(patient.as_bytes());
        key[patient.len()..len].copy_from_slice(suffix.as_bytes());
        if let Ok(key) = std::str::from_utf8(&key[..len])
            && let Some(value) = knowledge.get(key)
            && let Ok(mobility) = Mobility::parse(&value)
        {
            return Ok(mobility);
        }
    }
    clinical::mobility(|key| knowledge.get(key), patient)
}

/// The WIT enum of a mobility.
pub(crate) fn wit_mobility(mobility: Mobility) -> wit_hospital::Mobility {
    match mobility {
        Mobility::SelfSufficient => wit_hospital::Mobility::SelfSufficient,
        Mobility::NeedsHelp => wit_hospital::Mobility::NeedsHelp,
        Mobility::Bedridden => wit_hospital::Mobility::Bedridden,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::memory::MemoryKnowledge;

    #[test]
    fn the_stack_key_is_the_clinical_key() {
        for patient in ["inpatient", "", "bed-3", "ü"] {
            assert_eq!(
                format!("{patient}{}", *MOBILITY_SUFFIX),
                clinical::mobility_key(patient)
            );
        }
    }

    #[test]
    fn mobility_answers_as_the_clinical_record() {
        let long = "p".repeat(STACK_KEY_BYTES);
        let knowledge = MemoryKnowledge::with_facts([
            ("inpatient.mobility".to_string(), "bedridden".to_string()),
            ("walker.mobility".to_string(), "flying".to_string()),
            (format!("{long}.mobility"), "needs-help".to_string()),
        ]);
        for patient in ["inpatient", "walker", "nobody", long.as_str()] {
            assert_eq!(
                mobility(&knowledge, patient),
                clinical::mobility(|key| knowledge.get(key), patient),
                "{patient}"
            );
        }
        assert_eq!(mobility(&knowledge, "inpatient"), Ok(Mobility::Bedridden));
        assert_eq!(mobility(&knowledge, &long), Ok(Mobility::NeedsHelp));
    }
}
