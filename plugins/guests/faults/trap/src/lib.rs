//! `fault-trap`: `evaluate` panics, which traps the instance.

wit_bindgen::generate!({ world: "trigger", path: "../../../../host/plugin-host/wit-0.1" });

struct Plugin;

impl Guest for Plugin {
    fn evaluate(params: Vec<adaptask::mission::types::Param>) -> Result<bool, String> {
        panic!("fault-trap panics on purpose ({} params)", params.len())
    }
}

export!(Plugin);
