//! `skill-authenticate-person`: see `adaptask_plugin_logic::skills::meet::AuthenticatePerson`.

adaptask_guest_support::skill_plugin!(adaptask_plugin_logic::skills::meet::AuthenticatePerson);
