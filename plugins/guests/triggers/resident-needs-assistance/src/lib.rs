//! `trigger-resident-needs-assistance`: see `adaptask_plugin_logic::rules::plugins::resident_needs_assistance`.

adaptask_guest_support::trigger_plugin!(
    adaptask_plugin_logic::rules::plugins::resident_needs_assistance
);
