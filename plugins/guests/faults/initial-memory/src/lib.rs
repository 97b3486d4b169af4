//! `fault-initial-memory`: a trivial trigger whose module declares 1 GiB of
//! initial linear memory (`build.rs` passes `--initial-memory` to the
//! linker); the host must refuse it naming the limit it exceeds.

wit_bindgen::generate!({ world: "trigger", path: "../../../../wit" });

struct Plugin;

impl Guest for Plugin {
    fn evaluate(ctx: Context) -> Result<Verdict, String> {
        Ok(Verdict {
            holds: ctx.params.is_empty(),
            reason: "no parameters".into(),
        })
    }
}

export!(Plugin);
