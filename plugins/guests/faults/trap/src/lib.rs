//! `fault-trap`: `evaluate` panics, which traps the instance.

wit_bindgen::generate!({ world: "trigger", path: "../../../../wit" });

struct Plugin;

impl Guest for Plugin {
    fn evaluate(ctx: Context) -> Result<Verdict, String> {
        panic!("fault-trap panics on purpose ({} params)", ctx.params.len())
    }
}

export!(Plugin);
