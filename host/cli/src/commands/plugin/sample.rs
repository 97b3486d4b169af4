//! The sample food-delivery world `adaptask plugin check` and `adaptask
//! bench plugins` run plugins in: the paper's situation, in memory.

use std::collections::BTreeMap;
use std::sync::Arc;

use adaptask_plugin_host::memory::{
    DataAction, MemoryKnowledge, MemoryWorld, RoomBounds, Snapshot,
};
use adaptask_plugin_host::services::{Human, HumanKind, ObjectInfo, Position, Posture};

/// The food-delivery situation of the paper: `inpatient` alone in
/// `patient_room` with the given mobility (`self-sufficient`, `needs-help`,
/// `bedridden`), a `meal` on the tray of robot `carrier-1`, a folded
/// `bed_table`, and the data action `pick` on the meal (from the tray into
/// the robot's hand) as food delivery's map.yaml declares it, so that a
/// data-action skill's sample call, `act(pick, meal)` (the sample
/// parameters' `action`), is answered as in that mission's world.
pub fn food_delivery(mobility: &str) -> (Arc<MemoryWorld>, Arc<MemoryKnowledge>) {
    let mut s = Snapshot::new("carrier-1");
    let at = |x, y| Position { x, y };
    s.places = BTreeMap::from([
        ("kitchen".to_string(), at(1.0, 1.0)),
        ("patient_room_door".to_string(), at(10.0, 4.0)),
        ("patient_table".to_string(), at(12.0, 6.0)),
        ("bed_side".to_string(), at(13.0, 7.0)),
    ]);
    s.rooms.insert(
        "patient_room".to_string(),
        RoomBounds {
            min: at(9.0, 4.0),
            max: at(15.0, 9.0),
        },
    );
    s.humans.push(Human {
        id: "inpatient".into(),
        kind: HumanKind::Patient,
        posture: if mobility == "bedridden" {
            Posture::Lying
        } else {
            Posture::Sitting
        },
        position: at(13.0, 7.5),
    });
    s.objects.insert(
        "meal".into(),
        ObjectInfo {
            name: "meal".into(),
            state: "on-tray".into(),
            holder: Some("carrier-1".into()),
            position: at(0.0, 0.0),
        },
    );
    s.objects.insert(
        "bed_table".into(),
        ObjectInfo {
            name: "bed_table".into(),
            state: "folded".into(),
            holder: Some("bed_side".into()),
            position: at(13.0, 7.0),
        },
    );
    s.actions.push(DataAction {
        name: "pick".into(),
        object: "meal".into(),
        from: vec!["on-tray".into()],
        to: "held".into(),
    });
    s.callable_roles.push("assistant_robot".into());
    let knowledge = MemoryKnowledge::with_facts([
        ("inpatient.mobility", mobility),
        ("mission.patient", "inpatient"),
    ]);
    (Arc::new(MemoryWorld::new(s)), Arc::new(knowledge))
}
