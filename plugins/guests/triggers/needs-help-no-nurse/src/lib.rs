//! `trigger-needs-help-no-nurse`: see `adaptask_plugin_logic::rules::plugins::needs_help_no_nurse`.

adaptask_guest_support::trigger_plugin!(adaptask_plugin_logic::rules::plugins::needs_help_no_nurse);
