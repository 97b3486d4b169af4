//! docs/mission-format.md shows the complete food-delivery example: its files
//! must appear there verbatim, so the document stays true.

use std::path::PathBuf;

#[test]
fn the_format_document_embeds_the_food_delivery_files() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..");
    let doc = std::fs::read_to_string(root.join("docs/mission-format.md"))
        .expect("docs/mission-format.md exists");
    let mission = root.join("missions/food-delivery");
    let mut stale = Vec::new();
    for file in [
        "mission.yaml",
        "alternatives/tray_handover.yaml",
        "alternatives/assistant_places_meal.yaml",
        "alternatives/bed_table_service.yaml",
        "robots.yaml",
        "skills.yaml",
        "map.yaml",
    ] {
        let text = std::fs::read_to_string(mission.join(file)).expect("example file exists");
        if !doc.contains(text.trim_end()) {
            stale.push(file);
        }
    }
    assert!(
        stale.is_empty(),
        "docs/mission-format.md shows outdated copies of: {stale:?}"
    );
}
