//! `fault-huge-output`: `evaluate` returns a 4 MiB error string.

wit_bindgen::generate!({ world: "trigger", path: "../../../../host/plugin-host/wit-0.1" });

struct Plugin;

impl Guest for Plugin {
    fn evaluate(_params: Vec<adaptask::mission::types::Param>) -> Result<bool, String> {
        Err("x".repeat(4 << 20))
    }
}

export!(Plugin);
