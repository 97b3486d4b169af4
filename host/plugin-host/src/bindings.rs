//! wasmtime bindings of the two worlds, generated from `wit/`. The skill
//! world reuses the trigger world's interface modules so one set of host
//! impls (in [`crate::state`]) serves both.

pub(crate) mod trigger {
    wasmtime::component::bindgen!({
        world: "trigger",
        path: "wit-0.1",
    });
}

pub(crate) mod skill {
    wasmtime::component::bindgen!({
        world: "skill",
        path: "wit-0.1",
        with: {
            "adaptask:mission/types": super::trigger::adaptask::mission::types,
            "adaptask:mission/knowledge": super::trigger::adaptask::mission::knowledge,
            "adaptask:mission/perception": super::trigger::adaptask::mission::perception,
            "adaptask:mission/clock": super::trigger::adaptask::mission::clock,
            "adaptask:mission/logging": super::trigger::adaptask::mission::logging,
        },
    });
}

pub(crate) use trigger::adaptask::mission::types as wit;
