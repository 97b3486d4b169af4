//! `trigger-technician-present`: see `adaptask_plugin_logic::rules::plugins::technician_present`.

adaptask_guest_support::trigger_plugin!(adaptask_plugin_logic::rules::plugins::technician_present);
