//! Seeded scenario generation: N scenario files of a mission, each with free
//! start poses (anywhere in the rooms, on and next to places too: idle robots
//! make way in the simulation), an inpatient whose posture fits their
//! condition, a visitor or nurse or nobody — some of them on a schedule: a
//! visitor who leaves, a nurse who walks in, both before the carrier can
//! reach the room —, the kitchen assistant, and its expected alternative
//! from the decision table evaluated on the people at the moment of the
//! decision (written beside them in `cases.csv`).

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use adaptask_mission::map::Map;
use adaptask_sim::{
    DEFAULT_DT, Grid, HUMAN_RADIUS, HumanSpec, MoveAction, RobotModel, RobotSpec, ScheduledMove,
    World, WorldSpec, settled_humans, start_pose_obstacle,
};
use adaptask_sim_ipc::{HumanKind, HumanPosture, HumanStatus};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::cases::{CASES_CSV, CaseSpec, Companion, conditions_header};
use crate::decision::{DecisionTable, Mobility};
use crate::error::ExperimentError;

/// Tries to find a free spot for one person or robot before giving up.
const TRIES: usize = 10_000;
/// Extra room kept around a person besides their own disc, metres.
const PERSON_MARGIN: f64 = 0.05;
/// A standing person keeps this far (beyond their own radius) from every
/// place of the map, so that nobody stands on a robot's goal.
const PLACE_CLEARANCE: f64 = 0.45;
/// Where a scheduled visitor leaves and a scheduled nurse comes in.
const ROOM_DOOR: &str = "patient_room_door";
/// Scheduled moves start within this window, seconds: they are over (a walk
/// of at most 10 m at 0.8 m/s) well before the carrier, which has to load
/// the meal in the kitchen (2 s or more) and drive at most 0.22 m/s over the
/// 13 m from the kitchen to the door, can decide at the room (about 60 s).
const SCHEDULE_WINDOW_S: (f64, f64) = (5.0, 30.0);

/// Whether the visitor or nurse is there all along or on a schedule.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Visit {
    /// There from the start to the end.
    Stays,
    /// There at the start, walks out through the door.
    Leaves,
    /// Walks in through the door.
    WalksIn,
}

/// One generated case.
#[derive(Debug, Clone, PartialEq)]
pub struct GeneratedCase {
    /// Its conditions and expected alternative.
    pub spec: CaseSpec,
    /// The scenario file's text.
    pub yaml: String,
}

/// Generates `cases` scenarios of the mission at `mission_dir` from `seed`.
///
/// Case `i` depends only on `seed` and `i` (its own ChaCha stream), so the
/// first 8 cases of `--cases 40` are the cases of `--cases 8`.
pub fn generate(
    mission_dir: &Path,
    cases: usize,
    seed: u64,
) -> Result<Vec<GeneratedCase>, ExperimentError> {
    let folder = adaptask_mission::load(mission_dir).map_err(|e| ExperimentError::Mission {
        dir: mission_dir.to_path_buf(),
        reason: e.to_string(),
    })?;
    let table = DecisionTable::load(mission_dir)?;
    let mission = |reason: String| ExperimentError::Mission {
        dir: mission_dir.to_path_buf(),
        reason,
    };
    let map = &folder.map;
    let robots: Vec<(String, RobotModel)> = folder
        .robots
        .iter()
        .map(|r| {
            RobotModel::named(&r.model)
                .map(|m| (r.id.clone(), m))
                .ok_or_else(|| mission(format!("robot `{}`: unknown model `{}`", r.id, r.model)))
        })
        .collect::<Result<_, _>>()?;
    for room in ["kitchen", table.room.as_str()] {
        if !map.rooms.contains_key(room) {
            return Err(mission(format!("map.yaml has no room `{room}`")));
        }
    }
    if !map.places.contains_key(ROOM_DOOR) {
        return Err(mission(format!("map.yaml has no place `{ROOM_DOOR}`")));
    }
    (0..cases)
        .map(|i| generate_case(map, &robots, &table, seed, i))
        .collect()
}

/// Generates the cases and writes them to `out` (`case-001.yaml`, … and
/// `cases.csv`); each file is checked to build a world. Returns the cases.
pub fn write_cases(
    mission_dir: &Path,
    cases: usize,
    seed: u64,
    out: &Path,
) -> Result<Vec<CaseSpec>, ExperimentError> {
    let generated = generate(mission_dir, cases, seed)?;
    let io = |path: &Path, e: std::io::Error| ExperimentError::Io {
        path: path.to_path_buf(),
        reason: e.to_string(),
    };
    std::fs::create_dir_all(out).map_err(|e| io(out, e))?;
    let mut csv = conditions_header();
    csv.push('\n');
    let mut specs = Vec::new();
    for case in generated {
        let path = out.join(&case.spec.name);
        std::fs::write(&path, &case.yaml).map_err(|e| io(&path, e))?;
        let mut config = adaptask_run::RunConfig::new(mission_dir);
        config.scenario = Some(path.clone());
        adaptask_run::build_world(&config).map_err(|e| ExperimentError::Invalid {
            path: path.clone(),
            reason: format!("the generated scenario does not build a world: {e}"),
        })?;
        csv.push_str(&case.spec.csv_conditions());
        csv.push('\n');
        specs.push(CaseSpec { path, ..case.spec });
    }
    let path = out.join(CASES_CSV);
    std::fs::write(&path, csv).map_err(|e| io(&path, e))?;
    Ok(specs)
}

fn round2(v: f64) -> f64 {
    (v * 100.0).round() / 100.0
}

fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

fn clear_of_places(map: &Map, p: [f64; 2], radius: f64) -> bool {
    map.places
        .values()
        .all(|q| dist(p, [q.x, q.y]) >= radius + PLACE_CLEARANCE)
}

/// A disc of `radius` at `p` is free of walls, people and `placed`, inside a
/// room (the simulator's own start-pose check).
fn free(
    map: &Map,
    humans: &[HumanSpec],
    placed: &[RobotSpec],
    p: [f64; 2],
    model: RobotModel,
) -> bool {
    let probe = RobotSpec {
        id: "probe".into(),
        model,
        x: p[0],
        y: p[1],
        theta: 0.0,
    };
    start_pose_obstacle(map, humans, placed, &probe).is_none()
}

fn person_model() -> RobotModel {
    RobotModel {
        radius: HUMAN_RADIUS + PERSON_MARGIN,
        ..adaptask_sim::BURGER
    }
}

struct Sampler<'a> {
    map: &'a Map,
    rng: ChaCha8Rng,
    case: usize,
}

impl Sampler<'_> {
    fn point(&mut self, min: [f64; 2], max: [f64; 2]) -> [f64; 2] {
        [
            round2(self.rng.random_range(min[0]..=max[0])),
            round2(self.rng.random_range(min[1]..=max[1])),
        ]
    }

    /// A spot for a standing person in `[min, max]`, clear of places and everyone.
    fn person(
        &mut self,
        what: &str,
        min: [f64; 2],
        max: [f64; 2],
        humans: &[HumanSpec],
        clear: bool,
    ) -> Result<[f64; 2], ExperimentError> {
        for _ in 0..TRIES {
            let p = self.point(min, max);
            if free(self.map, humans, &[], p, person_model())
                && (!clear || clear_of_places(self.map, p, HUMAN_RADIUS))
            {
                return Ok(p);
            }
        }
        Err(ExperimentError::NoFreeSpot {
            case: self.case,
            what: what.into(),
            tries: TRIES,
        })
    }

    /// A start pose for a robot anywhere in the rooms (area-weighted), on a
    /// place or not, clear of people and robots placed before it.
    fn robot(
        &mut self,
        id: &str,
        model: RobotModel,
        humans: &[HumanSpec],
        placed: &[RobotSpec],
        world: &mut World,
    ) -> Result<RobotSpec, ExperimentError> {
        let rooms: Vec<_> = self.map.rooms.values().copied().collect();
        let areas: Vec<f64> = rooms
            .iter()
            .map(|r| (r.max[0] - r.min[0]) * (r.max[1] - r.min[1]))
            .collect();
        let total: f64 = areas.iter().sum();
        for _ in 0..TRIES {
            let mut pick = self.rng.random_range(0.0..total);
            let mut room = rooms[rooms.len() - 1];
            for (r, a) in rooms.iter().zip(&areas) {
                if pick < *a {
                    room = *r;
                    break;
                }
                pick -= a;
            }
            let p = self.point(room.min, room.max);
            let theta = round2(
                self.rng
                    .random_range(-std::f64::consts::PI..std::f64::consts::PI),
            );
            if free(self.map, humans, placed, p, model)
                && reaches_every_place(world, self.map, p, model.radius)
            {
                return Ok(RobotSpec {
                    id: id.into(),
                    model,
                    x: p[0],
                    y: p[1],
                    theta,
                });
            }
        }
        Err(ExperimentError::NoFreeSpot {
            case: self.case,
            what: format!("robot `{id}`"),
            tries: TRIES,
        })
    }
}

/// The navigation grid (walls and people, inflated by the footprint) has
/// the start's own cell free and a path from it to every place of the map:
/// no robot starts in a pocket it cannot drive out of.
fn reaches_every_place(world: &mut World, map: &Map, p: [f64; 2], radius: f64) -> bool {
    world.is_free_for(radius, p[0], p[1])
        && map
            .places
            .values()
            .all(|q| world.plan_path(radius, p, [q.x, q.y]).is_some())
}

fn human(
    id: &str,
    kind: HumanKind,
    status: HumanStatus,
    posture: HumanPosture,
    p: [f64; 2],
) -> HumanSpec {
    HumanSpec {
        id: id.into(),
        kind,
        status,
        posture,
        x: p[0],
        y: p[1],
        schedule: Vec::new(),
    }
}

fn generate_case(
    map: &Map,
    robots: &[(String, RobotModel)],
    table: &DecisionTable,
    seed: u64,
    i: usize,
) -> Result<GeneratedCase, ExperimentError> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    rng.set_stream(i as u64);
    let mut s = Sampler {
        map,
        rng,
        case: i + 1,
    };
    let scenario_seed: u32 = s.rng.random();
    let mobility = Mobility::ALL[s.rng.random_range(0..3)];
    let (companion, visit) = match s.rng.random_range(0..6) {
        0 => (Companion::Visitor, Visit::Stays),
        1 => (Companion::Nurse, Visit::Stays),
        2 => (Companion::Visitor, Visit::Leaves),
        3 => (Companion::Nurse, Visit::WalksIn),
        _ => (Companion::None, Visit::Stays),
    };
    let mut humans = Vec::new();
    // The kitchen assistant, by the kitchen's west counters (off the carrier's route).
    let kitchen = map.rooms["kitchen"];
    let assistant = s.person(
        "the kitchen assistant",
        [kitchen.min[0] + 0.3, kitchen.min[1] + 0.3],
        [kitchen.min[0] + 2.3, kitchen.max[1] - 0.3],
        &humans,
        true,
    )?;
    humans.push(human(
        "kitchen_assistant",
        HumanKind::KitchenAssistant,
        HumanStatus::NotApplicable,
        HumanPosture::Standing,
        assistant,
    ));
    // The inpatient: bedridden in bed; needs help in bed or by the table;
    // self-sufficient in bed (gets up when the meal comes) or by the table
    // (sitting or standing).
    let in_bed = match mobility {
        Mobility::Bedridden => true,
        Mobility::NeedsHelp => s.rng.random_bool(0.5),
        Mobility::SelfSufficient => s.rng.random_bool(1.0 / 3.0),
    };
    let (posture, patient) = if in_bed {
        // Inside the bed's frame (x -1.4..0.2, y 2.7..4.1 in food-delivery).
        (HumanPosture::InBed, s.point([-1.1, 3.0], [-0.1, 3.8]))
    } else {
        let posture = if mobility == Mobility::SelfSufficient && s.rng.random_bool(0.5) {
            HumanPosture::Standing
        } else {
            HumanPosture::ByTable
        };
        // West, north or south of the patient table (its east side is the
        // carrier's place `patient_table`).
        let side = s.rng.random_range(0..3);
        let (min, max) = match side {
            0 => ([-0.05, 5.75], [0.3, 6.35]),
            1 => ([0.6, 6.72], [1.3, 6.95]),
            _ => ([0.6, 5.15], [1.3, 5.38]),
        };
        (
            posture,
            s.person("the inpatient", min, max, &humans, false)?,
        )
    };
    humans.push(human(
        &table.patient,
        HumanKind::Inpatient,
        match mobility {
            Mobility::SelfSufficient => HumanStatus::SelfSufficient,
            Mobility::NeedsHelp => HumanStatus::NeedsHelp,
            Mobility::Bedridden => HumanStatus::Bedridden,
        },
        posture,
        patient,
    ));
    let room = map.rooms[&table.room];
    if let Some(kind) = companion.kind() {
        // A spot a person can walk to from the door (not inside the bed's frame).
        let walls = Grid::build(map, HUMAN_RADIUS, &[]);
        let door = map.places[ROOM_DOOR];
        let mut p = None;
        for _ in 0..TRIES {
            let q = s.person(
                companion.as_str(),
                [room.min[0] + 0.3, room.min[1] + 0.3],
                [room.max[0] - 0.3, room.max[1] - 0.3],
                &humans,
                true,
            )?;
            if walls.is_free(q[0], q[1]) && walls.plan([door.x, door.y], q, 0.3).is_some() {
                p = Some(q);
                break;
            }
        }
        let p = p.ok_or_else(|| ExperimentError::NoFreeSpot {
            case: i + 1,
            what: companion.as_str().into(),
            tries: TRIES,
        })?;
        let mut person = human(
            companion.as_str(),
            kind,
            HumanStatus::NotApplicable,
            HumanPosture::Standing,
            p,
        );
        let at_s = round2(
            s.rng
                .random_range(SCHEDULE_WINDOW_S.0..=SCHEDULE_WINDOW_S.1),
        );
        let door = map.places[ROOM_DOOR];
        let door = [door.x, door.y];
        match visit {
            Visit::Stays => {}
            Visit::Leaves => {
                person.schedule = vec![ScheduledMove {
                    at_s,
                    action: MoveAction::Leave {
                        x: door[0],
                        y: door[1],
                    },
                }];
            }
            Visit::WalksIn => {
                (person.x, person.y) = (door[0], door[1]);
                person.schedule = vec![
                    ScheduledMove {
                        at_s,
                        action: MoveAction::Enter,
                    },
                    ScheduledMove {
                        at_s,
                        action: MoveAction::GoTo { x: p[0], y: p[1] },
                    },
                ];
            }
        }
        humans.push(person);
    }
    // The world of the people alone, for its navigation grids.
    let mut world = World::new(WorldSpec {
        map: map.clone(),
        robots: Vec::new(),
        humans: humans.clone(),
        seed,
        dt: DEFAULT_DT,
    })
    .map_err(|e| ExperimentError::Invalid {
        path: PathBuf::from("map.yaml"),
        reason: format!("case {}: the people do not fit the map: {e}", i + 1),
    })?;
    let mut placed = Vec::new();
    for (id, model) in robots {
        let robot = s.robot(id, *model, &humans, &placed, &mut world)?;
        placed.push(robot);
    }
    // The decision comes after every scheduled move (SCHEDULE_WINDOW_S).
    let at_decision = settled_humans(&humans);
    let spec = CaseSpec::from_world(format!("case-{:03}.yaml", i + 1), map, table, &at_decision)
        .ok_or_else(|| ExperimentError::Invalid {
            path: PathBuf::from(crate::decision::DECISION_TABLE),
            reason: format!("no rule gives an alternative for case {}", i + 1),
        })?;
    let yaml = render(seed, i, u64::from(scenario_seed), &spec, &humans, &placed);
    Ok(GeneratedCase { spec, yaml })
}

fn render(
    seed: u64,
    i: usize,
    scenario_seed: u64,
    spec: &CaseSpec,
    humans: &[HumanSpec],
    robots: &[RobotSpec],
) -> String {
    let mut y = String::new();
    let _ = writeln!(
        y,
        "# Generated by `adaptask scenarios` (seed {seed}, case {}); expected alternative {} (cases.csv).",
        i + 1,
        spec.expected
    );
    let _ = writeln!(y, "description: {}", spec.describe());
    let _ = writeln!(y, "seed: {scenario_seed}");
    let _ = writeln!(y, "robots:");
    for r in robots {
        let _ = writeln!(
            y,
            "  {}: {{ x: {:.2}, y: {:.2}, theta: {:.2} }}",
            r.id, r.x, r.y, r.theta
        );
    }
    let _ = writeln!(y, "people:");
    for h in humans {
        let _ = writeln!(y, "  - id: {}", h.id);
        let _ = writeln!(y, "    kind: {}", h.kind.as_str());
        if h.kind == HumanKind::Inpatient {
            let _ = writeln!(y, "    state: {}", spec.mobility.as_str());
            let _ = writeln!(y, "    posture: {}", h.posture.as_str());
        }
        let _ = writeln!(y, "    position: {{ x: {:.2}, y: {:.2} }}", h.x, h.y);
        if !h.schedule.is_empty() {
            let _ = writeln!(y, "    schedule:");
        }
        for m in &h.schedule {
            let _ = match m.action {
                MoveAction::Enter => writeln!(y, "      - {{ at_s: {:.2}, enter: true }}", m.at_s),
                MoveAction::GoTo { x, y: to_y } => writeln!(
                    y,
                    "      - {{ at_s: {:.2}, go_to: {{ x: {x:.2}, y: {to_y:.2} }} }}",
                    m.at_s
                ),
                MoveAction::Leave { x, y: to_y } => writeln!(
                    y,
                    "      - {{ at_s: {:.2}, leave: {{ x: {x:.2}, y: {to_y:.2} }} }}",
                    m.at_s
                ),
            };
        }
    }
    let _ = writeln!(y, "objects:");
    let _ = writeln!(y, "  meal: in-kitchen");
    let _ = writeln!(y, "  bed_table: folded");
    y
}
