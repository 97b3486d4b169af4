//! `trigger-diabetes-history`: see `adaptask_plugin_logic::rules::plugins::diabetes_history`.

adaptask_guest_support::trigger_plugin!(adaptask_plugin_logic::rules::plugins::diabetes_history);
