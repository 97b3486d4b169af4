//! `trigger-self-care-or-company`: see `adaptask_plugin_logic::triggers::self_care_or_company`.

adaptask_guest_support::trigger_plugin!(adaptask_plugin_logic::triggers::self_care_or_company);
