//! wasmtime bindings of the three hospital worlds, generated from `wit/`
//! (`adaptask:mission@0.2.2`). The core `trigger`, `bound-trigger` and
//! `skill` worlds import a subset of them, so the same linkers serve them;
//! plugins built for 0.2.0 or 0.2.1 link against them by wasmtime's semver
//! matching (their names resolve to the 0.2.2 definitions, which only add
//! functions, `actions` and the `bound-trigger` world). The bound trigger and
//! the skill world reuse the trigger world's interface modules so one set of
//! host impls (in [`crate::state`]) serves all three, and one trigger linker
//! both trigger worlds (they import the same).

pub(crate) mod trigger {
    wasmtime::component::bindgen!({
        world: "hospital-trigger",
        path: "../../wit",
    });
}

pub(crate) mod bound_trigger {
    wasmtime::component::bindgen!({
        world: "hospital-bound-trigger",
        path: "../../wit",
        with: {
            "adaptask:mission/types": super::trigger::adaptask::mission::types,
            "adaptask:mission/knowledge": super::trigger::adaptask::mission::knowledge,
            "adaptask:mission/perception": super::trigger::adaptask::mission::perception,
            "adaptask:mission/logging": super::trigger::adaptask::mission::logging,
            "adaptask:mission/hospital": super::trigger::adaptask::mission::hospital,
        },
    });
}

pub(crate) mod skill {
    wasmtime::component::bindgen!({
        world: "hospital-skill",
        path: "../../wit",
        with: {
            "adaptask:mission/types": super::trigger::adaptask::mission::types,
            "adaptask:mission/knowledge": super::trigger::adaptask::mission::knowledge,
            "adaptask:mission/perception": super::trigger::adaptask::mission::perception,
            "adaptask:mission/logging": super::trigger::adaptask::mission::logging,
            "adaptask:mission/hospital": super::trigger::adaptask::mission::hospital,
        },
    });
}

pub(crate) use trigger::adaptask::mission::hospital as wit_hospital;
pub(crate) use trigger::adaptask::mission::types as wit;
