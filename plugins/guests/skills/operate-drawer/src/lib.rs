//! `skill-operate-drawer`: see `adaptask_plugin_logic::skills::operate_drawer::OperateDrawer`.

adaptask_guest_support::skill_plugin!(adaptask_plugin_logic::skills::operate_drawer::OperateDrawer);
