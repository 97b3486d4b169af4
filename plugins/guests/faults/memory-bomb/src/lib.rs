//! `fault-memory-bomb`: `evaluate` allocates 1 MiB blocks (touching one byte
//! of each, so the loop is cheap and memory, not fuel, runs out first) forever.

wit_bindgen::generate!({ world: "trigger", path: "../../../../wit" });

struct Plugin;

impl Guest for Plugin {
    fn evaluate(_ctx: Context) -> Result<Verdict, String> {
        let mut blocks: Vec<Vec<u8>> = Vec::new();
        loop {
            let mut block: Vec<u8> = Vec::with_capacity(1 << 20);
            block.push(1);
            blocks.push(std::hint::black_box(block));
        }
    }
}

export!(Plugin);
