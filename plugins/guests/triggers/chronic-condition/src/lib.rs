//! `trigger-chronic-condition`: see `adaptask_plugin_logic::rules::plugins::chronic_condition`.

adaptask_guest_support::trigger_plugin!(adaptask_plugin_logic::rules::plugins::chronic_condition);
