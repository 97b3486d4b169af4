//! `skill-unfold-bed-table`: see `adaptask_plugin_logic::skills::unfold`.

adaptask_guest_support::skill_plugin!(adaptask_plugin_logic::skills::unfold::Unfold);
