//! `skill-speak`: see `adaptask_plugin_logic::skills::talk::Speak`.

adaptask_guest_support::skill_plugin!(adaptask_plugin_logic::skills::talk::Speak);
