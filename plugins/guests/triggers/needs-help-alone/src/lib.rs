//! `trigger-needs-help-alone`: see `adaptask_plugin_logic::triggers::needs_help_alone`.

adaptask_guest_support::trigger_plugin!(adaptask_plugin_logic::triggers::needs_help_alone);
