//! `trigger-nurse-present`: see `adaptask_plugin_logic::rules::plugins::nurse_present`.

adaptask_guest_support::trigger_plugin!(adaptask_plugin_logic::rules::plugins::nurse_present);
