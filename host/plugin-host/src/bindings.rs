//! wasmtime bindings of the two hospital worlds, generated from `wit/`
//! (`adaptask:mission@0.2.1`). The core `trigger` and `skill` worlds import
//! a subset of them, so the same linkers serve both; plugins built for 0.2.0
//! link against them by wasmtime's semver matching (0.2.0 names resolve to
//! the 0.2.1 definitions, which only add functions and `actions`). The skill
//! world reuses the trigger world's interface modules so one set of host
//! impls (in [`crate::state`]) serves both.

pub(crate) mod trigger {
    wasmtime::component::bindgen!({
        world: "hospital-trigger",
        path: "../../wit",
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
