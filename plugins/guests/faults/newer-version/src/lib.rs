//! `fault-newer-version`: a trigger built for `adaptask:mission@0.2.3` (the
//! 0.2 shapes it uses, with a later patch version, generated here for the
//! test), which a 0.2.2 host must refuse: it loads 0.2.y only for y ≤ 2.

wit_bindgen::generate!({
    inline: r#"
        package adaptask:mission@0.2.3;
        interface types {
            record param { name: string, value: string }
            record context {
                mission: string,
                adaptable-task: string,
                alternative: string,
                robot: string,
                params: list<param>,
            }
            record verdict { holds: bool, reason: string }
        }
        interface knowledge {
            get: func(key: string) -> option<string>;
        }
        world trigger {
            import knowledge;
            use types.{context, verdict};
            export evaluate: func(ctx: context) -> result<verdict, string>;
        }
    "#,
});

struct Plugin;

impl Guest for Plugin {
    fn evaluate(ctx: Context) -> Result<Verdict, String> {
        let holds = adaptask::mission::knowledge::get(&ctx.alternative).is_some();
        Ok(Verdict {
            holds,
            reason: "read one fact".into(),
        })
    }
}

export!(Plugin);
