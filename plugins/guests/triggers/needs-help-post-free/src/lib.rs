//! `trigger-needs-help-post-free`: see `adaptask_plugin_logic::rules::plugins::needs_help_post_free`.

adaptask_guest_support::trigger_plugin!(
    adaptask_plugin_logic::rules::plugins::needs_help_post_free
);
