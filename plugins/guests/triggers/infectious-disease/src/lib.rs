//! `trigger-infectious-disease`: see `adaptask_plugin_logic::rules::plugins::infectious_disease`.

adaptask_guest_support::trigger_plugin!(adaptask_plugin_logic::rules::plugins::infectious_disease);
