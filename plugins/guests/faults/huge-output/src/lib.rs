//! `fault-huge-output`: `evaluate` returns a 4 MiB error string.

wit_bindgen::generate!({ world: "trigger", path: "../../../../wit" });

struct Plugin;

impl Guest for Plugin {
    fn evaluate(_ctx: Context) -> Result<Verdict, String> {
        Err("x".repeat(4 << 20))
    }
}

export!(Plugin);
