//! `skill-navigate`: see `adaptask_plugin_logic::skills::navigate`.

adaptask_guest_support::skill_plugin!(adaptask_plugin_logic::skills::navigate::Navigate);
