//! `skill-wait-tray`: see `adaptask_plugin_logic::skills::wait_tray`.

adaptask_guest_support::skill_plugin!(adaptask_plugin_logic::skills::wait_tray::WaitTray);
