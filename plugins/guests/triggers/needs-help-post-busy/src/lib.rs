//! `trigger-needs-help-post-busy`: see `adaptask_plugin_logic::rules::plugins::needs_help_post_busy`.

adaptask_guest_support::trigger_plugin!(
    adaptask_plugin_logic::rules::plugins::needs_help_post_busy
);
