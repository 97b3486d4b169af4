//! `fault-wrong-world`: a trigger that also imports `motion`, which only the
//! skill world offers. Its world is generated from `wit/` (the trigger world
//! plus one import); the host must reject it at deploy time naming the import.

wit_bindgen::generate!({
    inline: r#"
        package fault:wrong-world;
        world trigger-that-moves {
            include adaptask:mission/trigger@0.2.2;
            import adaptask:mission/motion@0.2.2;
        }
    "#,
    path: "../../../../wit",
    world: "fault:wrong-world/trigger-that-moves",
    generate_all,
});

struct Plugin;

impl Guest for Plugin {
    fn evaluate(_ctx: Context) -> Result<Verdict, String> {
        adaptask::mission::motion::stop();
        Ok(Verdict {
            holds: true,
            reason: "moved the robot".into(),
        })
    }
}

export!(Plugin);
