//! The data-driven world: map.yaml's objects and actions, a scenario's
//! overrides, facts and expectations. A small ward: a robot with its own
//! locked drawer (per_robot), a sample the nurse holds, and the nurse who
//! deposits it by herself into the open drawer of the robot beside her.

use std::path::{Path, PathBuf};

use adaptask_sim::{Expected, ObjectOverride, World, load_world, parse_scenario, world_spec};
use adaptask_sim_ipc::{CommandKind, EventKind, HumanKind, HumanStatus, RobotCommand, SimEvent};

const MAP: &str = "\
places:
  dock: { x: 1.0, y: 1.0 }
  ward: { x: 5.0, y: 1.0 }
  lab:  { x: 8.5, y: 1.0 }
routes:
  - [dock, ward]
  - [ward, lab]
events: [sample-deposited]
rooms:
  ward: { min: [0.0, 0.0], max: [10.0, 4.0] }
walls:
  - { from: [0.0, 0.0], to: [10.0, 0.0] }
  - { from: [10.0, 0.0], to: [10.0, 4.0] }
  - { from: [10.0, 4.0], to: [0.0, 4.0] }
  - { from: [0.0, 4.0], to: [0.0, 0.0] }
objects:
  locked_drawer: { state: closed, per_robot: true }
  sample: { state: with-nurse, holder: nurse }
  lab_status: { state: arm-free, holder: lab, states: [arm-busy] }
actions:
  - { name: open, object: locked_drawer, by: robot, from: [closed], to: open, duration_s: 2 }
  - { name: close, object: locked_drawer, by: robot, from: [open], to: closed, duration_s: 2 }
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
  - { name: unload, object: sample, by: robot, from: [in-drawer], to: at-lab, near: lab, holder: lab }
  - { name: stow, object: sample, by: robot, from: [in-drawer], to: stowed, near: robot, requires: { locked_drawer: open }, holder: robot, duration_s: 1 }
";

const MISSION: &str = "\
name: ward
roles:
  courier: { managed: true }
  nurse: { managed: false }
root:
  task: fetch
  method: m
  order: sequential
  subtasks:
    - { task: go, role: courier, skill: navigate, params: { place: ward } }
    - { task: deposit_sample, role: nurse, done_when: sample-deposited }
    - { task: hand_over, role: courier, adaptable: true }
";

const ALTERNATIVE: &str = "\
name: unload_at_lab
refines: hand_over
priority: 1
default: true
trigger: { plugin: trigger-always }
roles:
  courier: { managed: true }
root: { task: unload_sample, role: courier, skill: navigate, params: { place: lab } }
";

const ROBOTS: &str = "\
robots:
  - { id: r1, model: burger, max_speed: 0.22, skills: [navigate], battery: 100, pose: { place: dock }, state: ready }
  - { id: r2, model: burger, max_speed: 0.22, skills: [navigate], battery: 100, pose: { x: 1.0, y: 3.0, theta: 0.0 }, state: ready }
";

const SKILLS: &str =
    "skills:\n  navigate: { plugin: skill-navigate, cost: navigation, energy_per_s: 0.0 }\n";

const SCENARIO: &str = "\
seed: 7
people:
  - { id: nurse, kind: nurse, position: { x: 5.0, y: 2.0 } }
  - { id: resident, kind: resident, mobility: needs-help, position: { x: 8.0, y: 3.0 } }
objects:
  lab_status: arm-busy
knowledge:
  resident.conditions: \"diabetes,heart_failure\"
  visitor.needs_help: true
expect: { hand_over: unload_at_lab }
";

/// A mission folder with the ward's files under the system temp dir, removed when dropped.
struct Folder(PathBuf);

impl Folder {
    fn new(tag: &str, scenario: &str) -> Self {
        let dir = std::env::temp_dir().join(format!(
            "adaptask-data-actions-{tag}-{}",
            std::process::id()
        ));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(dir.join("alternatives")).expect("temp dir is writable");
        for (name, text) in [
            ("map.yaml", MAP),
            ("mission.yaml", MISSION),
            ("alternatives/unload_at_lab.yaml", ALTERNATIVE),
            ("robots.yaml", ROBOTS),
            ("skills.yaml", SKILLS),
            ("scenario.yaml", scenario),
        ] {
            std::fs::write(dir.join(name), text).expect("writes");
        }
        Folder(dir)
    }

    fn scenario(&self) -> PathBuf {
        self.0.join("scenario.yaml")
    }

    fn world(&self) -> World {
        load_world(&self.0, &self.scenario()).expect("the ward loads")
    }

    /// The error of loading the scenario, with the folder replaced by `dir`.
    fn error(&self) -> String {
        let err = world_spec(&self.0, &self.scenario()).expect_err("the scenario is refused");
        err.to_string()
            .replace(&self.0.display().to_string(), "dir")
    }
}

impl Drop for Folder {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// A seen event: (step, kind, seq, robot, detail).
type Seen = (u64, EventKind, u64, String, String);

fn seen(e: &SimEvent) -> Seen {
    (
        e.step,
        e.event_kind().expect("valid kind"),
        e.seq,
        e.robot.as_str().to_string(),
        e.detail.as_str().to_string(),
    )
}

/// Steps the world `steps` times, collecting its events.
fn run(world: &mut World, steps: u64, log: &mut Vec<Seen>) {
    log.extend(world.drain_events().iter().map(seen));
    for _ in 0..steps {
        world.step();
        log.extend(world.drain_events().iter().map(seen));
    }
}

/// The data object `name` (of robot `holder` when given) in the world state: (state, holder, x, y).
fn object(world: &World, name: &str, holder: Option<&str>) -> (String, String, f64, f64) {
    let state = world.state();
    let o = state
        .objects()
        .iter()
        .find(|o| o.name.as_str() == name && holder.is_none_or(|h| o.holder.as_str() == h))
        .unwrap_or_else(|| panic!("object {name} in the world state"));
    (
        o.state.as_str().to_string(),
        o.holder.as_str().to_string(),
        o.x,
        o.y,
    )
}

/// The ward's script: r1 drives to the ward and opens its drawer; the nurse
/// deposits the sample; r1 tries to open it again (refused), and unloads the
/// sample too far from the lab (refused). Returns every event.
fn ward_run(world: &mut World) -> Vec<Seen> {
    let mut log = Vec::new();
    world.apply(&RobotCommand::new(
        1,
        "r1",
        CommandKind::GoToPlace,
        "ward",
        0.0,
        0.0,
    ));
    run(world, 600, &mut log);
    world.apply(&RobotCommand::act(2, "r1", "open", "locked_drawer"));
    run(world, 300, &mut log);
    world.apply(&RobotCommand::act(3, "r1", "open", "locked_drawer"));
    world.apply(&RobotCommand::act(4, "r1", "unload", "sample"));
    world.apply(&RobotCommand::act(5, "r1", "deposit", "sample"));
    world.apply(&RobotCommand::act(6, "r1", "open", "glass"));
    run(world, 1, &mut log);
    log
}

#[test]
fn the_world_state_carries_the_data_objects() {
    let folder = Folder::new("state", SCENARIO);
    let world = folder.world();
    let state = world.state();
    let names: Vec<(&str, &str)> = state
        .objects()
        .iter()
        .map(|o| (o.name.as_str(), o.holder.as_str()))
        .collect();
    assert_eq!(
        names,
        [
            ("lab_status", "lab"),
            ("locked_drawer", "r1"),
            ("locked_drawer", "r2"),
            ("sample", "nurse"),
        ]
    );
    // The scenario's override; positions are the holder's.
    assert_eq!(
        object(&world, "lab_status", None),
        ("arm-busy".into(), "lab".into(), 8.5, 1.0)
    );
    assert_eq!(
        object(&world, "sample", None),
        ("with-nurse".into(), "nurse".into(), 5.0, 2.0)
    );
    assert_eq!(
        object(&world, "locked_drawer", Some("r2")),
        ("closed".into(), "r2".into(), 1.0, 3.0)
    );
}

#[test]
fn the_robot_opens_its_drawer_and_the_nurse_deposits_the_sample_by_herself() {
    let folder = Folder::new("deposit", SCENARIO);
    let mut world = folder.world();
    let log = ward_run(&mut world);
    let arrived = log
        .iter()
        .find(|e| e.1 == EventKind::Arrived && e.2 == 1)
        .expect("r1 reaches the ward")
        .0;
    // The act is applied at step 600, once r1 stands at the ward.
    let opened = log
        .iter()
        .find(|e| e.2 == 2)
        .expect("the act is answered")
        .clone();
    assert!(arrived < 600, "r1 arrives before it acts (step {arrived})");
    assert_eq!(
        opened,
        (640, EventKind::ActionDone, 2, "r1".into(), "open".into()),
        "opening takes duration_s 2 = 40 steps"
    );
    let deposited = log
        .iter()
        .find(|e| e.1 == EventKind::Happened)
        .expect("the nurse deposits the sample")
        .clone();
    assert_eq!(
        deposited,
        (
            800,
            EventKind::Happened,
            0,
            "r1".into(),
            "sample-deposited".into()
        ),
        "8 s after the drawer of the robot beside her opened"
    );
    let (state, holder, x, y) = object(&world, "sample", None);
    assert_eq!((state.as_str(), holder.as_str()), ("in-drawer", "r1"));
    let (rx, ry, _) = world.pose(0).expect("r1");
    assert_eq!((x, y), (rx, ry), "the sample is where its holder is");
    assert_eq!(
        object(&world, "locked_drawer", Some("r1")).0,
        "open",
        "r1's own drawer"
    );
    assert_eq!(object(&world, "locked_drawer", Some("r2")).0, "closed");
}

#[test]
fn an_act_that_does_not_apply_is_refused_at_once_with_a_reason() {
    let folder = Folder::new("refused", SCENARIO);
    let mut world = folder.world();
    let log = ward_run(&mut world);
    let answers: Vec<&Seen> = log.iter().filter(|e| e.2 >= 3).collect();
    assert_eq!(
        answers,
        [
            &(
                900,
                EventKind::ActionFailed,
                3,
                "r1".into(),
                "locked_drawer is open, not closed".into()
            ),
            &(
                900,
                EventKind::ActionFailed,
                4,
                "r1".into(),
                "too far from lab".into()
            ),
            &(
                900,
                EventKind::ActionFailed,
                5,
                "r1".into(),
                "deposit is for a nurse".into()
            ),
            &(
                900,
                EventKind::ActionFailed,
                6,
                "r1".into(),
                "unknown object glass".into()
            ),
        ]
    );
    // Nothing changed.
    assert_eq!(object(&world, "sample", None).0, "in-drawer");
}

#[test]
fn near_robot_makes_the_robot_standing_by_the_robot_at_hand() {
    let folder = Folder::new("stow", SCENARIO);
    let mut world = folder.world();
    let mut log = ward_run(&mut world);
    // r2 comes to stand beside r1, which holds the sample in its drawer.
    world.apply(&RobotCommand::new(
        10,
        "r2",
        CommandKind::GoToPoint,
        "",
        3.9,
        1.0,
    ));
    run(&mut world, 600, &mut log);
    assert!(log.iter().any(|e| e.1 == EventKind::Arrived && e.2 == 10));
    world.apply(&RobotCommand::act(11, "r1", "stow", "sample"));
    run(&mut world, 1, &mut log);
    world.apply(&RobotCommand::act(12, "r2", "open", "locked_drawer"));
    run(&mut world, 40, &mut log);
    world.apply(&RobotCommand::act(13, "r1", "stow", "sample"));
    run(&mut world, 20, &mut log);
    let answers: Vec<(EventKind, u64, String)> = log
        .iter()
        .filter(|e| e.2 >= 11)
        .map(|e| (e.1, e.2, e.4.clone()))
        .collect();
    assert_eq!(
        answers,
        [
            (
                EventKind::ActionFailed,
                11,
                "locked_drawer is closed, not open".into()
            ),
            (EventKind::ActionDone, 12, "open".into()),
            (EventKind::ActionDone, 13, "stow".into()),
        ],
        "r2's drawer is the one that must be open"
    );
    let (state, holder, _, _) = object(&world, "sample", None);
    assert_eq!((state.as_str(), holder.as_str()), ("stowed", "r2"));
}

#[test]
fn a_robot_busy_with_an_act_refuses_another() {
    let folder = Folder::new("busy", SCENARIO);
    let mut world = folder.world();
    world.apply(&RobotCommand::act(1, "r2", "open", "locked_drawer"));
    world.apply(&RobotCommand::act(2, "r2", "close", "locked_drawer"));
    let mut log = Vec::new();
    run(&mut world, 40, &mut log);
    assert_eq!(
        log,
        [
            (
                0,
                EventKind::ActionFailed,
                2,
                "r2".into(),
                "busy with open locked_drawer".into()
            ),
            (40, EventKind::ActionDone, 1, "r2".into(), "open".into()),
        ]
    );
}

#[test]
fn two_runs_give_the_same_events_at_the_same_steps_and_the_trace_replays() {
    let folder = Folder::new("determinism", SCENARIO);
    let mut first = folder.world();
    let mut second = folder.world();
    let a = ward_run(&mut first);
    let b = ward_run(&mut second);
    assert_eq!(a, b);
    assert!(a.iter().any(|e| e.1 == EventKind::Happened));
    assert_eq!(first.trace_text(), second.trace_text());
    // The act commands replay from the trace (their object is recorded).
    let replayed = adaptask_sim::replay(folder.world(), first.trace_text(), 901).expect("replays");
    assert_eq!(replayed, first.trace_text());
}

#[test]
fn the_scenarios_facts_people_and_expectation_reach_the_world() {
    let folder = Folder::new("facts", SCENARIO);
    let (spec, scenario) = world_spec(&folder.0, &folder.scenario()).expect("loads");
    assert_eq!(
        scenario.expect.get("hand_over").map(|e| (**e).clone()),
        Some(Expected::Alternative("unload_at_lab".into()))
    );
    assert_eq!(scenario.expected("hand_over"), Some(Some("unload_at_lab")));
    assert_eq!(scenario.expected("other"), None);
    let resident = spec
        .humans
        .iter()
        .find(|h| h.id == "resident")
        .expect("resident");
    assert_eq!(
        (resident.kind, resident.status),
        (HumanKind::Resident, HumanStatus::NeedsHelp)
    );
    let world = folder.world();
    let facts: Vec<(&str, &str)> = world
        .knowledge()
        .iter()
        .map(|(k, v)| (k.as_str(), v.as_str()))
        .collect();
    assert_eq!(
        facts,
        [
            ("resident.conditions", "diabetes,heart_failure"),
            ("visitor.needs_help", "true")
        ]
    );
}

#[test]
fn scenario_objects_take_a_state_or_a_state_and_holder() {
    let text = "seed: 1\nobjects:\n  lab_status: arm-busy\n  sample: { state: in-drawer, holder: r2 }\n  glass: { holder: dock }\n";
    let s = parse_scenario(Path::new("s.yaml"), text).expect("valid");
    let data: Vec<(&str, ObjectOverride)> = s
        .objects
        .data
        .iter()
        .map(|(k, v)| (k.as_str(), (**v).clone()))
        .collect();
    let set = |state: Option<&str>, holder: Option<&str>| ObjectOverride {
        state: state.map(str::to_string),
        holder: holder.map(str::to_string),
    };
    assert_eq!(
        data,
        [
            ("glass", set(None, Some("dock"))),
            ("lab_status", set(Some("arm-busy"), None)),
            ("sample", set(Some("in-drawer"), Some("r2"))),
        ]
    );
    let err = parse_scenario(
        Path::new("s.yaml"),
        "seed: 1\nobjects:\n  sample: { state: open, colour: red }\n",
    )
    .expect_err("unknown field");
    assert!(err.to_string().starts_with("s.yaml:3:"), "{err}");
    assert!(err.to_string().contains("colour"), "{err}");
}

#[test]
fn people_of_the_new_kinds_parse_and_an_inpatient_has_no_mobility() {
    let text = "seed: 1\npeople:\n  - { id: t, kind: technician, place: lab }\n  - { id: e, kind: entrance_manager, place: lab }\n  - { id: h, kind: healthcare_operator, mobility: bedridden, place: lab }\n";
    let s = parse_scenario(Path::new("s.yaml"), text).expect("valid");
    let kinds: Vec<HumanKind> = s.people.iter().map(|p| p.kind.human_kind()).collect();
    assert_eq!(
        kinds,
        [
            HumanKind::Technician,
            HumanKind::EntranceManager,
            HumanKind::HealthcareOperator
        ]
    );
    let err = parse_scenario(
        Path::new("s.yaml"),
        "seed: 1\npeople:\n  - id: p\n    kind: inpatient\n    state: bedridden\n    mobility: bedridden\n    place: lab\n",
    )
    .expect_err("mobility on an inpatient");
    assert_eq!(
        err.to_string(),
        "s.yaml:6:15: person `p`: an inpatient's mobility is its `state`; remove `mobility`"
    );
    let err = parse_scenario(
        Path::new("s.yaml"),
        "seed: 1\npeople:\n  - { id: r, kind: resident, mobility: needs-help, place: lab }\nknowledge:\n  r.mobility: bedridden\n",
    )
    .expect_err("a fact given twice");
    assert_eq!(
        err.to_string(),
        "s.yaml:5:15: knowledge `r.mobility` is also given by person `r`'s `mobility`; give it once"
    );
}

#[test]
fn bad_scenario_entries_are_located() {
    let cases = [
        (
            "unknown-object",
            "seed: 1\nobjects:\n  drawer: open\n",
            "dir/scenario.yaml:3:11: unknown object `drawer`; a scenario sets the objects of map.yaml (lab_status, locked_drawer, sample)",
        ),
        (
            "bad-state",
            "seed: 1\nobjects:\n  lab_status: Arm Busy\n",
            "dir/scenario.yaml:3:15: object `lab_status`: `Arm Busy` is not a state name; use lowercase letters and digits in words joined by single `-` or `_`, starting with a letter, at most 31 bytes",
        ),
        (
            "unknown-holder",
            "seed: 1\nobjects:\n  sample: { state: with-nurse, holder: nurse_9 }\n",
            "dir/scenario.yaml:3:11: object `sample`: holder `nurse_9` is no robot or person of this scenario and no place of map.yaml",
        ),
        (
            "per-robot-holder",
            "seed: 1\npeople:\n  - { id: nurse, kind: nurse, place: ward }\nobjects:\n  locked_drawer: { holder: r2 }\n",
            "dir/scenario.yaml:5:18: object `locked_drawer` is per_robot: each robot holds its own instance, so it takes no `holder`",
        ),
        (
            "expect-task",
            "seed: 1\npeople:\n  - { id: nurse, kind: nurse, place: ward }\nexpect: { go: none }\n",
            "dir/scenario.yaml:4:15: `expect` names `go`, which is not an adaptable task of mission `ward` (adaptable tasks: hand_over)",
        ),
    ];
    for (tag, scenario, expected) in cases {
        assert_eq!(Folder::new(tag, scenario).error(), expected, "case {tag}");
    }
    // The map's holder `nurse` must be a person of the scenario.
    assert_eq!(
        Folder::new("no-nurse", "seed: 1\n").error(),
        "dir/map.yaml: object `sample`: holder `nurse` is no robot or person of scenario dir/scenario.yaml and no place of the map; add the person to the scenario, or set the object's holder there"
    );
    let none = Folder::new(
        "expect-none",
        "seed: 1\npeople:\n  - { id: nurse, kind: nurse, place: ward }\nexpect: { hand_over: none }\n",
    );
    let (_, scenario) = world_spec(&none.0, &none.scenario()).expect("`none` is an expectation");
    assert_eq!(scenario.expected("hand_over"), Some(None));
    // An alternative the folder does not hold (yet) may be expected: a run
    // can deploy it later.
    let later = Folder::new(
        "expect-later",
        "seed: 1\npeople:\n  - { id: nurse, kind: nurse, place: ward }\nexpect: { hand_over: unload_at_home }\n",
    );
    let (_, scenario) = world_spec(&later.0, &later.scenario()).expect("loads");
    assert_eq!(scenario.expected("hand_over"), Some(Some("unload_at_home")));
}

#[test]
fn food_delivery_carries_its_meal_and_bed_table_as_data_objects() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../missions/food-delivery");
    let world = load_world(&dir, &dir.join("scenarios/self-sufficient.yaml")).expect("loads");
    assert_eq!(world.state().object_count, 2);
    assert_eq!(
        world.data_objects(),
        [("bed_table", "folded", ""), ("meal", "in-kitchen", "")]
    );
    assert!(world.knowledge().is_empty());
}

#[test]
fn the_missions_kinds_of_people_and_name_limit_are_the_simulations() {
    let kinds: Vec<&str> = HumanKind::ALL.iter().map(|k| k.as_str()).collect();
    assert_eq!(kinds, adaptask_mission::world_data::PERSON_KINDS);
    let limit = adaptask_mission::world_data::NAME_LIMIT;
    assert!(adaptask_sim_ipc::Name::new(&"a".repeat(limit)).is_some());
    assert!(adaptask_sim_ipc::Name::new(&"a".repeat(limit + 1)).is_none());
}

/// A robot disabled (its host lost) keeps what it holds; its action in
/// progress is dropped unanswered; enabled again, it acts as before.
#[test]
fn a_disabled_robot_keeps_what_it_holds_and_drops_its_action_in_progress() {
    let folder = Folder::new("disabled", SCENARIO);
    let mut world = folder.world();
    ward_run(&mut world);
    assert_eq!(object(&world, "sample", None).0, "in-drawer");
    assert_eq!(object(&world, "sample", None).1, "r1");
    world.apply(&RobotCommand::act(7, "r1", "close", "locked_drawer"));
    let mut log = Vec::new();
    run(&mut world, 10, &mut log);
    assert!(world.disable_robot("r1"));
    world.apply(&RobotCommand::act(8, "r1", "close", "locked_drawer"));
    run(&mut world, 200, &mut log);
    let answered: Vec<u64> = log.iter().filter(|e| e.3 == "r1").map(|e| e.2).collect();
    assert!(answered.is_empty(), "answered while disabled: {answered:?}");
    assert_eq!(
        object(&world, "locked_drawer", Some("r1")).0,
        "open",
        "the dropped close did not happen"
    );
    let (state, holder, ..) = object(&world, "sample", None);
    assert_eq!((state.as_str(), holder.as_str()), ("in-drawer", "r1"));
    assert!(world.enable_robot("r1"));
    world.apply(&RobotCommand::act(9, "r1", "close", "locked_drawer"));
    run(&mut world, 60, &mut log);
    let closed = log
        .iter()
        .find(|e| e.2 == 9)
        .expect("the close is answered");
    assert_eq!(
        (closed.1, closed.4.as_str()),
        (EventKind::ActionDone, "close")
    );
    assert_eq!(object(&world, "locked_drawer", Some("r1")).0, "closed");
}
