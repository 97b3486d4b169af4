//! `fault-wrong-world`: a trigger built against `adaptask:mission@0.2.0`
//! (a copy of the package with another version in `wit/`), which the host,
//! serving `@0.1.0`, must reject at deploy time naming the mismatching import.

wit_bindgen::generate!({ world: "trigger", path: "wit" });

struct Plugin;

impl Guest for Plugin {
    fn evaluate(_params: Vec<adaptask::mission::types::Param>) -> Result<bool, String> {
        Ok(adaptask::mission::knowledge::get("anything").is_some())
    }
}

export!(Plugin);
