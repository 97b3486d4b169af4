//! Seeded case generation from a mission's `experiment.yaml`: each case
//! draws its factors' levels, the records and objects, then puts its people
//! where their spots say (free of walls and of each other, clear of places,
//! reachable from a door…) with their comings and goings, then every robot
//! at its start (anywhere in its rooms, on and next to places too: idle
//! robots make way in the simulation). Its expected alternatives are those
//! of its world once every scheduled move is made. Cases are generated in
//! memory, on every core; [`write_cases`] writes them as scenario files.

use std::path::{Path, PathBuf};

use adaptask_mission::MissionFolder;
use adaptask_mission::map::Map;
use adaptask_mission::model::Pose;
use adaptask_sim::{
    Disc, GOAL_TOLERANCE, Grid, HUMAN_RADIUS, HumanSpec, MoveAction, RobotModel, RobotSpec,
    ScheduledMove, person_start_obstacle, start_pose_obstacle,
};
use adaptask_sim_ipc::{HumanPosture, HumanStatus};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::cases::{CASES_CSV, CaseSpec, conditions_header};
use crate::error::ExperimentError;
use crate::observe::View;
use crate::spec::Rect;
use crate::spec::{ExperimentSpec, Level, Move, PersonSpec, RobotStart};

/// Tries to find a free spot for one person or robot before giving up.
const TRIES: usize = 10_000;
/// Extra room kept around a person besides their own disc, metres.
const PERSON_MARGIN: f64 = 0.05;
/// A person who keeps clear of places keeps this far (beyond their own
/// radius) from every place of the map, so that nobody stands on a robot's goal.
const PLACE_CLEARANCE: f64 = 0.45;
/// How close to a point a person walking there must be able to get, metres.
const WALK_TOLERANCE: f64 = 0.3;

/// One generated case.
#[derive(Debug, Clone, PartialEq)]
pub struct GeneratedCase {
    /// Its observations and expectations.
    pub spec: CaseSpec,
    /// The scenario file's text.
    pub yaml: String,
}

/// A robot of robots.yaml as generation places it.
struct Robot {
    id: String,
    model: RobotModel,
    start: RobotStart,
    /// Its robots.yaml pose (x, y, theta).
    pose: (f64, f64, f64),
}

/// What every case of one generation shares: the experiment, the map, the
/// robots and the walls' occupancy grids (built once).
pub struct Generator<'a> {
    spec: &'a ExperimentSpec,
    map: &'a Map,
    robots: Vec<Robot>,
    /// The walls grid for each robot footprint, by radius.
    walls: Vec<(f64, Grid)>,
    /// The walls grid for a person walking.
    walking: Grid,
    seed: u64,
}

fn round2(v: f64) -> f64 {
    (v * 100.0).round() / 100.0
}

fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

fn person_model() -> RobotModel {
    RobotModel {
        radius: HUMAN_RADIUS + PERSON_MARGIN,
        ..adaptask_sim::BURGER
    }
}

fn enters_later(h: &HumanSpec) -> bool {
    h.schedule
        .first()
        .is_some_and(|m| m.action == MoveAction::Enter)
}

impl<'a> Generator<'a> {
    /// The generator of `spec`'s cases of the mission `folder` from `seed`.
    pub fn new(
        folder: &'a MissionFolder,
        spec: &'a ExperimentSpec,
        seed: u64,
    ) -> Result<Self, ExperimentError> {
        let map = &folder.map;
        let mut robots = Vec::new();
        for (id, start) in &spec.robots {
            let Some(entry) = folder.robot(id) else {
                continue;
            };
            if matches!(start, RobotStart::Absent) {
                continue;
            }
            let model =
                RobotModel::named(&entry.model).ok_or_else(|| ExperimentError::Mission {
                    dir: folder.dir.clone(),
                    reason: format!("robot `{id}`: unknown model `{}`", entry.model),
                })?;
            let pose = match &entry.pose {
                Pose::Place { place } => {
                    let p = map
                        .places
                        .get(place)
                        .ok_or_else(|| ExperimentError::Mission {
                            dir: folder.dir.clone(),
                            reason: format!("robot `{id}`: unknown place `{place}`"),
                        })?;
                    (p.x, p.y, 0.0)
                }
                Pose::Coordinates { x, y, theta } => (*x, *y, *theta),
            };
            robots.push(Robot {
                id: id.clone(),
                model,
                start: start.clone(),
                pose,
            });
        }
        let mut walls: Vec<(f64, Grid)> = Vec::new();
        for r in &robots {
            if matches!(r.start, RobotStart::Rooms(_))
                && !walls.iter().any(|(radius, _)| *radius == r.model.radius)
            {
                walls.push((r.model.radius, Grid::build(map, r.model.radius, &[])));
            }
        }
        Ok(Self {
            spec,
            map,
            robots,
            walls,
            walking: Grid::build(map, HUMAN_RADIUS, &[]),
            seed,
        })
    }

    /// Case `i` (0-based): its own ChaCha stream of the seed, so that case
    /// `i` depends only on the seed and `i`.
    pub fn case(&self, i: usize) -> Result<GeneratedCase, ExperimentError> {
        let mut rng = ChaCha8Rng::seed_from_u64(self.seed);
        rng.set_stream(i as u64);
        let mut s = Sampler {
            g: self,
            rng,
            case: i + 1,
        };
        let scenario_seed: u32 = s.rng.random();
        // The factors' levels, then the records and objects, before anyone is placed.
        let mut levels: Vec<&Level> = Vec::new();
        for factor in &self.spec.factors {
            if let Some(level) = factor.levels.draw(&mut s.rng) {
                levels.push(level);
            }
        }
        let mut knowledge: Vec<(String, String)> = Vec::new();
        let mut objects: Vec<(String, String)> = Vec::new();
        let sources = std::iter::once((&self.spec.knowledge, &self.spec.objects))
            .chain(levels.iter().map(|l| (&l.knowledge, &l.objects)));
        for (facts, states) in sources {
            for (key, choice) in facts {
                knowledge.retain(|(k, _)| k != key);
                if let Some(Some(value)) = choice.draw(&mut s.rng) {
                    knowledge.push((key.clone(), value.clone()));
                }
            }
            for (name, choice) in states {
                if let Some(state) = choice.draw(&mut s.rng) {
                    objects.retain(|(n, _)| n != name);
                    objects.push((name.clone(), state.clone()));
                }
            }
        }
        let mut humans: Vec<HumanSpec> = Vec::new();
        let people = self
            .spec
            .people
            .iter()
            .chain(levels.iter().flat_map(|l| &l.people));
        for person in people {
            let human = s.person(person, &humans)?;
            humans.push(human);
        }
        // Robots that keep their robots.yaml pose first, then the others in
        // robots.yaml's order, each clear of those placed before it.
        let mut placed: Vec<RobotSpec> = Vec::new();
        let mut slots: Vec<Option<RobotSpec>> = vec![None; self.robots.len()];
        for (j, robot) in self.robots.iter().enumerate() {
            if matches!(robot.start, RobotStart::Fixed) {
                let spec = RobotSpec {
                    id: robot.id.clone(),
                    model: robot.model,
                    x: robot.pose.0,
                    y: robot.pose.1,
                    theta: robot.pose.2,
                };
                placed.push(spec.clone());
                slots[j] = Some(spec);
            }
        }
        let mut reach: Vec<(f64, Option<Grid>)> = Vec::new();
        for (j, robot) in self.robots.iter().enumerate() {
            let RobotStart::Rooms(rooms) = &robot.start else {
                continue;
            };
            let r = robot.model.radius;
            if !reach.iter().any(|(radius, _)| *radius == r) {
                let grid = self.reach_grid(r, &humans);
                reach.push((r, grid));
            }
            let grid = reach
                .iter()
                .find(|(radius, _)| *radius == r)
                .and_then(|(_, g)| g.as_ref());
            let spec = s.robot(robot, rooms, &humans, &placed, grid)?;
            placed.push(spec.clone());
            slots[j] = Some(spec);
        }
        let placed: Vec<RobotSpec> = slots.into_iter().flatten().collect();
        let mut facts = std::collections::BTreeMap::new();
        facts.extend(knowledge.iter().cloned());
        let mut start_objects = View::objects_of(self.map);
        for (name, state) in &objects {
            if let Some(o) = start_objects.iter_mut().find(|(n, _)| n == name) {
                o.1 = state.clone();
            }
        }
        let view = View::settled(&humans, start_objects, &facts);
        let spec = CaseSpec::from_view(
            format!("case-{:03}.yaml", i + 1),
            PathBuf::new(),
            self.spec,
            self.map,
            &view,
        );
        let yaml = crate::render::scenario(
            self.spec,
            self.seed,
            i,
            u64::from(scenario_seed),
            &spec,
            &humans,
            &placed,
            &self
                .robots
                .iter()
                .map(|r| matches!(r.start, RobotStart::Fixed))
                .collect::<Vec<_>>(),
            &knowledge,
            &objects,
        );
        Ok(GeneratedCase { spec, yaml })
    }

    /// The cells from which a robot of footprint `radius` can drive to
    /// every place of the map, among the people of a case (the walls grid
    /// inflated by the footprint, the people present, still and not in bed
    /// blocked, as the simulation plans): `None` when no start can reach
    /// them all. A start is good when its cell is free here: the
    /// navigation grid's own test (`World::plan_path` to each place
    /// succeeds exactly when the start and the place's goal cell are
    /// connected).
    fn reach_grid(&self, radius: f64, humans: &[HumanSpec]) -> Option<Grid> {
        let walls = self
            .walls
            .iter()
            .find(|(r, _)| *r == radius)
            .map(|(_, g)| g)?;
        let mut grid = walls.clone();
        for h in humans
            .iter()
            .filter(|h| !enters_later(h) && h.posture != HumanPosture::InBed)
        {
            grid.block_disc(
                Disc {
                    x: h.x,
                    y: h.y,
                    r: HUMAN_RADIUS,
                },
                radius,
            );
        }
        let goals: Vec<[f64; 2]> = self
            .map
            .places
            .values()
            .map(|q| grid.nearest_free_point(q.x, q.y, GOAL_TOLERANCE))
            .collect::<Option<_>>()?;
        let Some(first) = goals.first() else {
            return Some(grid);
        };
        let reached = grid.reachable_from(*first);
        goals
            .iter()
            .all(|g| reached.is_free(g[0], g[1]))
            .then_some(reached)
    }
}

struct Sampler<'g, 'a> {
    g: &'g Generator<'a>,
    rng: ChaCha8Rng,
    case: usize,
}

impl Sampler<'_, '_> {
    fn point(&mut self, min: [f64; 2], max: [f64; 2]) -> [f64; 2] {
        [
            round2(self.rng.random_range(min[0]..=max[0])),
            round2(self.rng.random_range(min[1]..=max[1])),
        ]
    }

    fn no_spot(&self, what: String) -> ExperimentError {
        ExperimentError::NoFreeSpot {
            case: self.case,
            what,
            tries: TRIES,
        }
    }

    /// A person of the case, placed among `humans` (the people before them).
    fn person(
        &mut self,
        person: &PersonSpec,
        humans: &[HumanSpec],
    ) -> Result<HumanSpec, ExperimentError> {
        let map = self.g.map;
        let what = format!("person `{}`", person.id);
        let status = *person
            .mobility
            .draw(&mut self.rng)
            .unwrap_or(&HumanStatus::NotApplicable);
        let spot = person
            .spot
            .draw(&mut self.rng)
            .ok_or_else(|| self.no_spot(what.clone()))?;
        let posture = *spot
            .posture
            .draw(&mut self.rng)
            .unwrap_or(&HumanPosture::Standing);
        let (min, max) = *spot
            .area
            .draw(&mut self.rng)
            .ok_or_else(|| self.no_spot(what.clone()))?;
        let fixed = min == max;
        let person_at = |p: [f64; 2]| HumanSpec {
            id: person.id.clone(),
            kind: person.kind,
            status,
            posture,
            x: p[0],
            y: p[1],
            schedule: Vec::new(),
        };
        let mut found = None;
        for _ in 0..(if fixed { 1 } else { TRIES }) {
            let p = if fixed { min } else { self.point(min, max) };
            let ok = if spot.free {
                let probe = RobotSpec {
                    id: "probe".into(),
                    model: person_model(),
                    x: p[0],
                    y: p[1],
                    theta: 0.0,
                };
                start_pose_obstacle(map, humans, &[], &probe).is_none()
                    && (!spot.clear_of_places
                        || map
                            .places
                            .values()
                            .all(|q| dist(p, [q.x, q.y]) >= HUMAN_RADIUS + PLACE_CLEARANCE))
                    && spot.reachable_from.is_none_or(|from| {
                        self.g.walking.is_free(p[0], p[1])
                            && self.g.walking.plan(from, p, WALK_TOLERANCE).is_some()
                    })
            } else {
                // Only what the simulator demands of every person: the
                // centre in a room and the disc off every wall.
                person_start_obstacle(map, &person_at(p)).is_none()
            };
            if ok {
                found = Some(p);
                break;
            }
        }
        let p = found.ok_or_else(|| self.no_spot(what))?;
        let mut human = person_at(p);
        if let Some((a, b)) = person.moves_at_s {
            let at_s = round2(self.rng.random_range(a..=b));
            human.schedule = match person.moves {
                None => Vec::new(),
                Some(Move::Comes(from)) => {
                    (human.x, human.y) = (from[0], from[1]);
                    vec![
                        ScheduledMove {
                            at_s,
                            action: MoveAction::Enter,
                        },
                        ScheduledMove {
                            at_s,
                            action: MoveAction::GoTo { x: p[0], y: p[1] },
                        },
                    ]
                }
                Some(Move::Goes(to)) => vec![ScheduledMove {
                    at_s,
                    action: MoveAction::Leave { x: to[0], y: to[1] },
                }],
                Some(Move::WalksTo(to)) => vec![ScheduledMove {
                    at_s,
                    action: MoveAction::GoTo { x: to[0], y: to[1] },
                }],
            };
        }
        Ok(human)
    }

    /// A start pose for `robot` in one of `rooms` (chosen by weight), on a
    /// place or not, clear of people and robots placed before it, from
    /// which it can drive to every place (`reach`).
    fn robot(
        &mut self,
        robot: &Robot,
        rooms: &[(Rect, f64)],
        humans: &[HumanSpec],
        placed: &[RobotSpec],
        reach: Option<&Grid>,
    ) -> Result<RobotSpec, ExperimentError> {
        let total: f64 = rooms.iter().map(|(_, w)| w).sum();
        for _ in 0..TRIES {
            let mut pick = self.rng.random_range(0.0..total);
            let mut room = rooms[rooms.len() - 1].0;
            for (r, w) in rooms {
                if pick < *w {
                    room = *r;
                    break;
                }
                pick -= w;
            }
            let p = self.point(room.0, room.1);
            let theta = round2(
                self.rng
                    .random_range(-std::f64::consts::PI..std::f64::consts::PI),
            );
            let probe = RobotSpec {
                id: robot.id.clone(),
                model: robot.model,
                x: p[0],
                y: p[1],
                theta,
            };
            if start_pose_obstacle(self.g.map, humans, placed, &probe).is_none()
                && reach.is_some_and(|grid| grid.is_free(p[0], p[1]))
            {
                return Ok(probe);
            }
        }
        Err(self.no_spot(format!("robot `{}`", robot.id)))
    }
}

/// Generates `cases` cases of the mission at `mission_dir` from `seed`, on
/// every core. Case `i` depends only on `seed` and `i`, so the first 8
/// cases of `--cases 40` are the cases of `--cases 8`.
pub fn generate(
    mission_dir: &Path,
    cases: usize,
    seed: u64,
) -> Result<Vec<GeneratedCase>, ExperimentError> {
    let folder = crate::load_folder(mission_dir)?;
    let spec = ExperimentSpec::load(mission_dir, &folder)?;
    generate_from(&folder, &spec, cases, seed, None)
}

/// [`generate`] for a loaded folder and experiment, on `workers` threads
/// (`None`: one per core).
pub fn generate_from(
    folder: &MissionFolder,
    spec: &ExperimentSpec,
    cases: usize,
    seed: u64,
    workers: Option<usize>,
) -> Result<Vec<GeneratedCase>, ExperimentError> {
    let generator = Generator::new(folder, spec, seed)?;
    crate::workers::map(workers, cases, |i| generator.case(i))
}

/// Writes generated cases to `out` (`case-001.yaml`, … and `cases.csv`),
/// each file's path set in its case; with `check`, each file is built into
/// a world first (`adaptask_run::build_world`, on every core).
pub fn write_generated(
    mission_dir: &Path,
    spec: &ExperimentSpec,
    generated: Vec<GeneratedCase>,
    out: &Path,
    check: bool,
) -> Result<Vec<CaseSpec>, ExperimentError> {
    let io = |path: &Path, e: std::io::Error| ExperimentError::Io {
        path: path.to_path_buf(),
        reason: e.to_string(),
    };
    std::fs::create_dir_all(out).map_err(|e| io(out, e))?;
    let mut csv = conditions_header(spec);
    csv.push('\n');
    let mut specs = Vec::with_capacity(generated.len());
    for case in generated {
        let path = out.join(&case.spec.name);
        std::fs::write(&path, &case.yaml).map_err(|e| io(&path, e))?;
        csv.push_str(&case.spec.csv_conditions());
        csv.push('\n');
        specs.push(CaseSpec { path, ..case.spec });
    }
    let path = out.join(CASES_CSV);
    std::fs::write(&path, csv).map_err(|e| io(&path, e))?;
    if check {
        crate::workers::map(None, specs.len(), |i| {
            let path = &specs[i].path;
            let mut config = adaptask_run::RunConfig::new(mission_dir);
            config.scenario = Some(path.clone());
            adaptask_run::build_world(&config)
                .map(|_| ())
                .map_err(|e| ExperimentError::Invalid {
                    path: path.clone(),
                    reason: format!("the generated scenario does not build a world: {e}"),
                })
        })?;
    }
    Ok(specs)
}

/// Generates the cases and writes them to `out` (`case-001.yaml`, … and
/// `cases.csv`); each file is checked to build a world. Returns the cases.
pub fn write_cases(
    mission_dir: &Path,
    cases: usize,
    seed: u64,
    out: &Path,
) -> Result<Vec<CaseSpec>, ExperimentError> {
    let folder = crate::load_folder(mission_dir)?;
    let spec = ExperimentSpec::load(mission_dir, &folder)?;
    let generated = generate_from(&folder, &spec, cases, seed, None)?;
    write_generated(mission_dir, &spec, generated, out, true)
}
