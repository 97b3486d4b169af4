//! `compat-trigger-0-2-0`: a trigger built for `adaptask:mission@0.2.0` (the
//! 0.2.0 shapes it uses, pinned inline here, so it stays a 0.2.0 component
//! whatever `wit/` becomes), which a 0.2.2 host must still load and run. Its
//! rule is food delivery's `bedridden-alone`: the patient's clinical record
//! says `bedridden` and nobody else is in the room.

wit_bindgen::generate!({
    inline: r#"
        package adaptask:mission@0.2.0;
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
        interface perception {
            count-in-room: func(room: string, except: option<string>) -> result<u32, string>;
        }
        world trigger {
            import knowledge;
            import perception;
            use types.{context, verdict};
            export evaluate: func(ctx: context) -> result<verdict, string>;
        }
    "#,
});

use adaptask::mission::{knowledge, perception};

fn param<'a>(ctx: &'a Context, name: &str) -> Result<&'a str, String> {
    ctx.params
        .iter()
        .find(|p| p.name == name)
        .map(|p| p.value.as_str())
        .ok_or_else(|| format!("missing parameter `{name}`"))
}

struct Plugin;

impl Guest for Plugin {
    fn evaluate(ctx: Context) -> Result<Verdict, String> {
        let patient = param(&ctx, "patient")?;
        let room = param(&ctx, "room")?;
        let key = format!("{patient}.mobility");
        let mobility = knowledge::get(&key).ok_or_else(|| format!("no clinical record `{key}`"))?;
        let others = perception::count_in_room(room, Some(patient))?;
        Ok(Verdict {
            holds: mobility == "bedridden" && others == 0,
            reason: format!("{patient} {mobility}, {others} other people in {room}"),
        })
    }
}

export!(Plugin);
