//! `fault-infinite-loop`: `evaluate` never returns.

wit_bindgen::generate!({ world: "trigger", path: "../../../../host/plugin-host/wit-0.1" });

struct Plugin;

impl Guest for Plugin {
    fn evaluate(_params: Vec<adaptask::mission::types::Param>) -> Result<bool, String> {
        let mut n: u64 = 0;
        loop {
            n = std::hint::black_box(n.wrapping_add(1));
        }
    }
}

export!(Plugin);
