//! `fault-infinite-loop`: `evaluate` never returns.

wit_bindgen::generate!({ world: "trigger", path: "../../../../wit" });

struct Plugin;

impl Guest for Plugin {
    fn evaluate(_ctx: Context) -> Result<Verdict, String> {
        let mut n: u64 = 0;
        loop {
            n = std::hint::black_box(n.wrapping_add(1));
        }
    }
}

export!(Plugin);
