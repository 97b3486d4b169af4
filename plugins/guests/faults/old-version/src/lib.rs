//! `fault-old-version`: a trigger built for `adaptask:mission@0.1.0` (the
//! 0.1 trigger world's shape, generated here for the test), which a 0.2 host
//! must refuse naming both versions.

wit_bindgen::generate!({
    inline: r#"
        package adaptask:mission@0.1.0;
        interface types {
            record param { name: string, value: string }
        }
        interface knowledge {
            get: func(key: string) -> option<string>;
        }
        world trigger {
            import knowledge;
            use types.{param};
            export evaluate: func(params: list<param>) -> result<bool, string>;
        }
    "#,
});

struct Plugin;

impl Guest for Plugin {
    fn evaluate(params: Vec<adaptask::mission::types::Param>) -> Result<bool, String> {
        let key = params.first().map_or("none", |p| p.value.as_str());
        Ok(adaptask::mission::knowledge::get(key).is_some())
    }
}

export!(Plugin);
