//! `trigger-independent-patient`: see `adaptask_plugin_logic::rules::plugins::independent_patient`.

adaptask_guest_support::trigger_plugin!(adaptask_plugin_logic::rules::plugins::independent_patient);
