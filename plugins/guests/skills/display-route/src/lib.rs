//! `skill-display-route`: see `adaptask_plugin_logic::skills::actions::DisplayRoute`.

adaptask_guest_support::skill_plugin!(adaptask_plugin_logic::skills::actions::DisplayRoute);
