//! `skill-uv-disinfect`: see `adaptask_plugin_logic::skills::actions::UvDisinfect`.

adaptask_guest_support::skill_plugin!(adaptask_plugin_logic::skills::actions::UvDisinfect);
