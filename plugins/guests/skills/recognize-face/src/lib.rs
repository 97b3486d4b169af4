//! `skill-recognize-face`: see `adaptask_plugin_logic::skills::meet::RecognizeFace`.

adaptask_guest_support::skill_plugin!(adaptask_plugin_logic::skills::meet::RecognizeFace);
