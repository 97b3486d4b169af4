//! `skill-converse`: see `adaptask_plugin_logic::skills::talk::Converse`.

adaptask_guest_support::skill_plugin!(adaptask_plugin_logic::skills::talk::Converse);
