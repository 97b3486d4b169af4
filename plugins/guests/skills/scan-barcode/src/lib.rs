//! `skill-scan-barcode`: see `adaptask_plugin_logic::skills::actions::ScanBarcode`.

adaptask_guest_support::skill_plugin!(adaptask_plugin_logic::skills::actions::ScanBarcode);
