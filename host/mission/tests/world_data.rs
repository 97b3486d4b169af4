//! map.yaml's `objects:` and `actions:`: parsed into the `Map`, every
//! mistake reported at its `file:line:col`.

use std::path::PathBuf;

use adaptask_mission::map::{MapAction, MapObject, Near, NewHolder};
use adaptask_mission::{MissionFolder, load};

/// A mission folder under the system temp dir, removed when dropped.
struct Folder(PathBuf);

impl Folder {
    fn new(tag: &str, map: &str) -> Self {
        let dir =
            std::env::temp_dir().join(format!("adaptask-world-data-{tag}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).expect("temp dir is writable");
        let files = [
            (
                "mission.yaml",
                "name: m\nroles:\n  r: { managed: true }\nroot:\n  task: t\n  role: r\n  skill: work\n",
            ),
            (
                "robots.yaml",
                "robots:\n  - { id: r1, model: m, max_speed: 1, skills: [work], battery: 100, pose: { place: home }, state: ready }\n",
            ),
            (
                "skills.yaml",
                "skills:\n  work: { plugin: skill-work, cost: { constant_s: 1 }, energy_per_s: 0.0 }\n",
            ),
            ("map.yaml", map),
        ];
        for (name, text) in files {
            std::fs::write(dir.join(name), text).expect("writes");
        }
        Folder(dir)
    }

    fn map_file(&self) -> String {
        self.0.join("map.yaml").display().to_string()
    }
}

impl Drop for Folder {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

const PLACES: &str = "places:\n  home: { x: 0, y: 0 }\n  lab: { x: 5, y: 0 }\n";

/// Loads a folder whose map is `PLACES` + `rest`.
fn loaded(tag: &str, rest: &str) -> Result<MissionFolder, (String, Vec<String>)> {
    let folder = Folder::new(tag, &format!("{PLACES}{rest}"));
    load(&folder.0).map_err(|errors| {
        (
            folder.map_file(),
            errors.0.iter().map(ToString::to_string).collect(),
        )
    })
}

/// The errors of a folder that must not load, with the map's path replaced by `map.yaml`.
fn errors(tag: &str, rest: &str) -> Vec<String> {
    let (file, list) = loaded(tag, rest).expect_err("the map is refused");
    list.iter().map(|e| e.replace(&file, "map.yaml")).collect()
}

const LAB: &str = "\
events: [sample-deposited, sample-taken]
objects:
  locked_drawer: { state: closed, per_robot: true }
  sample: { state: with-nurse, holder: nurse_1 }
  lab_status: { state: arm-free, holder: lab, states: [arm-busy] }
actions:
  - { name: open, object: locked_drawer, by: robot, from: [closed], to: open, duration_s: 2 }
  - name: deposit
    object: sample
    by: nurse
    from: [with-nurse]
    to: in-drawer
    near: robot
    requires: { locked_drawer: open }
    holder: robot
    duration_s: 8
    event: sample-deposited
  - { name: take, object: sample, by: technician, from: [in-drawer], to: in-lab, near: lab, holder: actor, event: sample-taken }
  - { name: report, object: lab_status, by: robot, from: [arm-busy], near: holder }
";

#[test]
fn objects_and_actions_reach_the_map() {
    let folder = loaded("lab", LAB).expect("the lab map loads");
    let map = &folder.map;
    assert_eq!(
        map.object("locked_drawer"),
        Some(&MapObject {
            state: "closed".into(),
            holder: None,
            per_robot: true,
            states: Vec::new(),
        })
    );
    assert_eq!(
        map.object("sample").and_then(|o| o.holder.as_deref()),
        Some("nurse_1")
    );
    assert_eq!(map.actions.len(), 4);
    assert_eq!(
        map.action("deposit", "sample"),
        Some(&MapAction {
            name: "deposit".into(),
            object: "sample".into(),
            by: "nurse".into(),
            from: vec!["with-nurse".into()],
            to: Some("in-drawer".into()),
            duration_s: 8.0,
            near: Some(Near::Robot),
            requires: [("locked_drawer".to_string(), "open".to_string())]
                .into_iter()
                .collect(),
            holder: Some(NewHolder::Robot),
            event: Some("sample-deposited".into()),
            ..MapAction::default()
        })
    );
    let take = map.action("take", "sample").expect("take is declared");
    assert_eq!(take.near, Some(Near::Place("lab".into())));
    assert_eq!(take.holder, Some(NewHolder::Actor));
    assert_eq!(take.duration_s, 0.0, "duration_s defaults to 0");
    let report = map
        .action("report", "lab_status")
        .expect("report is declared");
    assert_eq!(
        (report.to.as_deref(), report.near.clone()),
        (None, Some(Near::Holder))
    );
    assert!(report.by_robot() && !take.by_robot());
    assert_eq!(
        map.object_states("sample").into_iter().collect::<Vec<_>>(),
        ["in-drawer", "in-lab", "with-nurse"]
    );
    assert!(map.action("open", "sample").is_none());
}

#[test]
fn a_map_without_objects_has_none() {
    let folder = loaded("plain", "").expect("a plain map loads");
    assert!(folder.map.objects.is_empty() && folder.map.actions.is_empty());
}

#[test]
fn unknown_fields_are_located() {
    assert_eq!(
        errors(
            "object-field",
            "objects:\n  glass: { state: empty, colour: blue }\n"
        ),
        [
            "map.yaml:5:26: unknown field `colour`; expected one of: state, holder, per_robot, states; remove or rename it"
        ]
    );
    let list = errors(
        "action-field",
        "objects:\n  glass: { state: empty }\nactions:\n  - { name: pour, object: glass, by: robot, to: full, speed: 3 }\n",
    );
    assert_eq!(list.len(), 1, "{list:?}");
    assert!(
        list[0].starts_with("map.yaml:7:55: unknown field `speed`"),
        "{list:?}"
    );
}

#[test]
fn an_action_on_an_unknown_object_is_refused() {
    assert_eq!(
        errors(
            "unknown-object",
            "objects:\n  glass: { state: empty }\nactions:\n  - { name: pour, object: glas, by: robot, to: full }\n"
        ),
        [
            "map.yaml:7:27: action `pour` names unknown object `glas`; declare it under `objects:` or use one of: glass"
        ]
    );
}

#[test]
fn near_and_holder_places_must_be_on_the_map() {
    let list = errors(
        "places",
        "objects:\n  glass: { state: empty }\nactions:\n  - { name: pour, object: glass, by: robot, to: full, near: kitchen, holder: sink }\n",
    );
    assert_eq!(
        list,
        [
            "map.yaml:7:61: unknown place `kitchen`; add it under `places:` in map.yaml or use one of: `robot`, `holder`, home, lab",
            "map.yaml:7:78: unknown place `sink`; add it under `places:` in map.yaml or use one of: `robot`, `actor`, `none`, home, lab",
        ]
    );
}

#[test]
fn states_must_be_words() {
    let list = errors(
        "words",
        "objects:\n  glass: { state: Empty }\nactions:\n  - { name: pour, object: glass, by: robot, from: [half full], to: full- }\n",
    );
    assert_eq!(list.len(), 3, "{list:?}");
    assert!(
        list[0].starts_with("map.yaml:5:19: state `Empty` is not a state name"),
        "{list:?}"
    );
    assert!(
        list[1].starts_with("map.yaml:7:52: state `half full` is not a state name"),
        "{list:?}"
    );
    assert!(
        list[2].starts_with("map.yaml:7:68: state `full-` is not a state name"),
        "{list:?}"
    );
}

#[test]
fn a_name_and_object_pair_is_declared_once() {
    let list = errors(
        "duplicate",
        "objects:\n  glass: { state: empty }\n  cup: { state: empty }\nactions:\n  - { name: pour, object: glass, by: robot, to: full }\n  - { name: pour, object: cup, by: robot, to: full }\n  - { name: pour, object: glass, by: robot, to: full }\n",
    );
    assert_eq!(list.len(), 1, "{list:?}");
    assert!(
        list[0]
            .starts_with("map.yaml:10:13: action `pour` on `glass` is declared twice (first at ")
            && list[0].contains("map.yaml:8:13"),
        "{list:?}"
    );
}

#[test]
fn by_is_robot_or_a_kind_of_person() {
    let list = errors(
        "by",
        "objects:\n  glass: { state: empty }\nactions:\n  - { name: pour, object: glass, by: waiter, from: [empty], to: full }\n",
    );
    assert_eq!(
        list,
        [
            "map.yaml:7:38: `by: waiter` is neither `robot` nor a kind of person (inpatient, visitor, nurse, kitchen_assistant, technician, resident, caregiver, receptionist, entrance_manager, healthcare_operator, pharmacist)"
        ]
    );
}

#[test]
fn an_event_must_be_one_of_the_maps_events_when_they_are_listed() {
    let actions = "objects:\n  glass: { state: empty }\nactions:\n  - { name: pour, object: glass, by: robot, to: full, event: glass-filled }\n";
    assert!(
        loaded("event-free", actions).is_ok(),
        "without `events:` any kebab-case event is accepted"
    );
    assert_eq!(
        errors("event-listed", &format!("events: [meal-loaded]\n{actions}")),
        [
            "map.yaml:8:62: unknown event `glass-filled`; declare it under `events:` in map.yaml or use one of: meal-loaded"
        ]
    );
    let list = errors(
        "event-case",
        "objects:\n  glass: { state: empty }\nactions:\n  - { name: pour, object: glass, by: robot, to: full, event: Glass_Filled }\n",
    );
    assert!(
        list.len() == 1 && list[0].contains("event `Glass_Filled` is not a kebab-case name"),
        "{list:?}"
    );
}

#[test]
fn from_and_requires_name_states_the_object_can_be_in() {
    let list = errors(
        "reachable",
        "objects:\n  glass: { state: empty }\n  tap: { state: off }\nactions:\n  - { name: pour, object: glass, by: robot, from: [emtpy], to: full, requires: { tap: on, sink: on } }\n",
    );
    assert_eq!(list.len(), 3, "{list:?}");
    assert!(
        list[0].starts_with(
            "map.yaml:8:52: object `glass` is never in state `emtpy`: its states are empty, full"
        ),
        "{list:?}"
    );
    assert!(
        list[1]
            .starts_with("map.yaml:8:87: object `tap` is never in state `on`: its states are off"),
        "{list:?}"
    );
    assert!(
        list[2].starts_with("map.yaml:8:91: `requires` names unknown object `sink`"),
        "{list:?}"
    );
    // A state listed under `states:` (set by a scenario) may be named.
    assert!(
        loaded(
            "states",
            "objects:\n  glass: { state: empty }\n  tap: { state: off, states: [on] }\nactions:\n  - { name: pour, object: glass, by: robot, from: [empty], to: full, requires: { tap: on } }\n"
        )
        .is_ok()
    );
}

#[test]
fn objects_are_snake_case() {
    // The meal is data like any other object (food delivery declares it).
    let list = errors(
        "object-names",
        "objects:\n  meal: { state: ready }\n  Lab-Status: { state: free }\n",
    );
    assert_eq!(list.len(), 1, "{list:?}");
    assert!(
        list[0].starts_with("map.yaml:6:3: object name `Lab-Status` is not snake_case"),
        "{list:?}"
    );
}

#[test]
fn a_per_robot_object_has_no_holder() {
    let list = errors(
        "per-robot",
        "objects:\n  drawer: { state: closed, per_robot: true, holder: home }\nactions:\n  - { name: move, object: drawer, by: robot, to: moved, holder: lab }\n",
    );
    assert_eq!(list.len(), 2, "{list:?}");
    assert!(
        list[0].starts_with("map.yaml:5:53: object `drawer` is per_robot"),
        "{list:?}"
    );
    assert!(
        list[1].starts_with("map.yaml:7:65: object `drawer` is per_robot and stays with its robot"),
        "{list:?}"
    );
}

#[test]
fn a_persons_action_must_end_itself() {
    let list = errors(
        "person",
        "objects:\n  glass: { state: empty }\nactions:\n  - { name: drink, object: glass, by: resident, from: [empty] }\n  - { name: fill, object: glass, by: nurse, to: full }\n  - { name: refill, object: glass, by: nurse, from: [full, empty], to: full }\n",
    );
    assert_eq!(list.len(), 3, "{list:?}");
    assert!(
        list[0].starts_with("map.yaml:7:13: action `drink` is taken by a resident by themselves whenever it is enabled: give it a `to` state"),
        "{list:?}"
    );
    assert!(
        list[1].starts_with("map.yaml:8:49: action `fill`"),
        "{list:?}"
    );
    assert!(
        list[2].starts_with("map.yaml:9:72: action `refill`"),
        "{list:?}"
    );
}

#[test]
fn names_fit_the_world_state_and_durations_are_durations() {
    let list = errors(
        "limits",
        "objects:\n  glass: { state: a-state-name-that-is-far-too-long-for-it }\nactions:\n  - { name: pour, object: glass, by: robot, to: full, duration_s: -1 }\n",
    );
    assert_eq!(list.len(), 2, "{list:?}");
    assert!(
        list[0].starts_with(
            "map.yaml:5:19: state `a-state-name-that-is-far-too-long-for-it` is 40 bytes long"
        ),
        "{list:?}"
    );
    assert!(
        list[1].starts_with("map.yaml:7:67: `duration_s` -1 is not a duration"),
        "{list:?}"
    );
}

const TAKE: &str = "\
rooms:
  ward: { min: [-1, -1], max: [6, 1] }
objects:
  meal: { state: on-tray }
actions:
  - name: take
    object: meal
    by: [inpatient, visitor]
    who:
      - { kind: inpatient, status: [self-sufficient], posture: [standing, by-table], approach: true }
      - { kind: visitor, in_room: ward, still: false }
    from: [on-tray]
    to: taken
    holder: actor
    robot: { has: [tray], at: lab, within_m: 0.6, arrived: true }
    duration_s: [2, 5]
  - { name: pick, object: meal, by: robot, robot: { has: [arm], holds: true }, near: holder, reach_m: 1.2, from: [on-tray], to: held }
";

#[test]
fn actions_carry_who_the_robot_a_drawn_duration_and_a_reach() {
    use adaptask_mission::map::{PersonCondition, RobotCondition};
    let folder = loaded("take", TAKE).expect("the map loads");
    let take = folder.map.action("take", "meal").expect("take");
    assert_eq!(take.by, "inpatient, visitor");
    assert_eq!(take.kinds().collect::<Vec<_>>(), ["inpatient", "visitor"]);
    assert!(!take.by_robot());
    assert_eq!((take.duration_s, take.duration_max_s), (2.0, Some(5.0)));
    assert_eq!(
        take.who,
        [
            PersonCondition {
                kinds: vec!["inpatient".into()],
                status: vec!["self-sufficient".into()],
                posture: vec!["standing".into(), "by-table".into()],
                in_room: None,
                still: true,
                approach: true,
            },
            PersonCondition {
                kinds: vec!["visitor".into()],
                status: Vec::new(),
                posture: Vec::new(),
                in_room: Some("ward".into()),
                still: false,
                approach: false,
            },
        ]
    );
    assert_eq!(
        take.robot,
        Some(RobotCondition {
            has: vec!["tray".into()],
            at: Some("lab".into()),
            within_m: 0.6,
            arrived: true,
            holds: false,
        })
    );
    let pick = folder.map.action("pick", "meal").expect("pick");
    assert_eq!((pick.reach_m, pick.duration_max_s), (Some(1.2), None));
    assert_eq!(pick.kinds().count(), 0);
    let robot = pick.robot.as_ref().expect("robot conditions");
    assert!(robot.holds && robot.at.is_none() && robot.within_m == 1.5);
}

#[test]
fn bad_conditions_are_located() {
    let bad = TAKE
        .replace("by: [inpatient, visitor]", "by: [inpatient]")
        .replace(
            "posture: [standing, by-table]",
            "posture: [standing, sitting]",
        )
        .replace("has: [tray]", "has: [gripper]")
        .replace("in_room: ward", "in_room: attic")
        .replace("at: lab,", "at: moon,")
        .replace("duration_s: [2, 5]", "duration_s: [5, 2]")
        .replace("reach_m: 1.2", "reach_m: 0");
    let list = errors("bad-conditions", &bad);
    let expected = [
        "map.yaml:13:75: unknown posture `sitting`; use one of: standing, in-bed, by-table",
        "map.yaml:14:17: `who` names `visitor`, which `by` does not list (inpatient); add it to `by`",
        "map.yaml:14:35: unknown room `attic`; rooms of the map: ward",
        "map.yaml:18:20: unknown equipment `gripper`; use one of: tray, arm",
        "map.yaml:18:34: unknown place `moon`; add it under `places:` in map.yaml or use one of: home, lab",
        "map.yaml:19:17: `duration_s: [5, 2]`: the longest is shorter than the shortest; write `[2, 5]`",
        "map.yaml:20:103: `reach_m` 0 is not a distance; give metres above 0",
    ];
    assert_eq!(list, expected);
    let robot_who = errors(
        "robot-who",
        "objects:\n  cup: { state: a }\nactions:\n  - { name: pour, object: cup, by: robot, to: b, who: [{ kind: nurse }] }\n",
    );
    assert!(
        robot_who[0].contains("is a robot's: `who` says which people may take a person's action"),
        "{robot_who:?}"
    );
}
