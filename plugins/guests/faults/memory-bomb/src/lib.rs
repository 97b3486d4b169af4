//! `fault-memory-bomb`: `evaluate` allocates 1 MiB blocks until memory runs out.

wit_bindgen::generate!({ world: "trigger", path: "../../../../wit" });

struct Plugin;

impl Guest for Plugin {
    fn evaluate(_params: Vec<adaptask::mission::types::Param>) -> Result<bool, String> {
        let mut blocks: Vec<Vec<u8>> = Vec::new();
        loop {
            blocks.push(std::hint::black_box(vec![1u8; 1 << 20]));
        }
    }
}

export!(Plugin);
