//! `skill-wait-drawer`: see `adaptask_plugin_logic::skills::waits::WaitDrawer`.

adaptask_guest_support::skill_plugin!(adaptask_plugin_logic::skills::waits::WaitDrawer);
