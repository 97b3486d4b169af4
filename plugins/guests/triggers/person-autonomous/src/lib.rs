//! `trigger-person-autonomous`: see `adaptask_plugin_logic::rules::plugins::person_autonomous`.

adaptask_guest_support::trigger_plugin!(adaptask_plugin_logic::rules::plugins::person_autonomous);
