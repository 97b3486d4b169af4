//! Scripted people: the kitchen assistant loads the meal onto a carrier's
//! tray; a self-sufficient inpatient or a companion takes it from a tray at
//! the patient table (a self-sufficient inpatient in bed first gets up and
//! walks to the carrier). Delays are drawn from the world's seeded generator.

use adaptask_sim_ipc::{EventKind, HumanKind, HumanPosture, HumanStatus, NavStatus};
use rand::Rng;
use rand_chacha::ChaCha8Rng;

use crate::commands::{KITCHEN_PLACE, TABLE_PLACE};
use crate::nav::dist;
use crate::world::{Meal, World};

/// How close to the kitchen / table place a robot must stand, metres.
pub const SERVE_RANGE: f64 = 0.6;
/// Name of the room whose people count as companions of the inpatient.
pub const PATIENT_ROOM: &str = "patient_room";

/// Timers of the scripted people.
#[derive(Debug, Clone)]
pub(crate) struct Behaviour {
    load_delay: u32,
    take_delay: u32,
    waited: Vec<u32>,
}

impl Behaviour {
    pub(crate) fn new(rng: &mut ChaCha8Rng) -> Self {
        Self {
            load_delay: rng.random_range(40..=100),
            take_delay: rng.random_range(40..=100),
            waited: Vec::new(),
        }
    }
}

fn standing_at(world: &World, index: usize, place: &str) -> bool {
    let r = &world.robots[index];
    let Some(p) = world.map.places.get(place) else {
        return false;
    };
    r.status != NavStatus::Moving && r.v.abs() < 1e-3 && dist([r.x, r.y], [p.x, p.y]) <= SERVE_RANGE
}

/// Whether robot `index` drove to `place` on its own command (arrived at a
/// goal within the serving range of it): a robot that merely stands there
/// (it started there, or made way to there) is not served.
fn came_to(world: &World, index: usize, place: &str) -> bool {
    let r = &world.robots[index];
    let Some(p) = world.map.places.get(place) else {
        return false;
    };
    r.status == NavStatus::Arrived && dist(r.goal, [p.x, p.y]) <= SERVE_RANGE
}

/// Who would take the meal at the table: a self-sufficient inpatient out of
/// bed and standing still, else a companion present in the patient room.
fn taker(world: &World) -> Option<usize> {
    let mut people = world.humans.iter().zip(&world.people);
    let patient = people.position(|(h, p)| {
        h.kind == HumanKind::Inpatient
            && h.status == HumanStatus::SelfSufficient
            && h.posture != HumanPosture::InBed
            && p.resting()
    });
    patient.or_else(|| {
        let room = world.map.rooms.get(PATIENT_ROOM)?;
        world.humans.iter().zip(&world.people).position(|(h, p)| {
            matches!(h.kind, HumanKind::Visitor | HumanKind::Nurse)
                && p.present
                && room.contains(h.x, h.y)
        })
    })
}

/// A self-sufficient inpatient in bed, with nobody else to take the meal,
/// gets up and walks to the carrier `index` standing at the table.
fn call_patient(world: &mut World, index: usize) {
    let walking = world.humans.iter().zip(&world.people).any(|(h, p)| {
        h.kind == HumanKind::Inpatient
            && h.status == HumanStatus::SelfSufficient
            && p.walk.is_some()
    });
    if walking {
        return;
    }
    if let Some(patient) = crate::people::patient_in_bed(world)
        && !crate::people::get_up_to(world, patient, index)
    {
        tracing::info!(step = world.step, person = %world.humans[patient].id, "the patient finds no way to the table");
    }
}

pub(crate) fn run(world: &mut World) {
    let count = world.robots.len();
    if world.behaviour.waited.len() != count {
        world.behaviour.waited = vec![0; count];
    }
    let has_assistant = world
        .humans
        .iter()
        .any(|h| h.kind == HumanKind::KitchenAssistant);
    for index in 0..count {
        let waiting = match world.meal {
            Meal::InKitchen if has_assistant && world.robots[index].model.has_tray => {
                standing_at(world, index, KITCHEN_PLACE) && came_to(world, index, KITCHEN_PLACE)
            }
            Meal::OnTray(r) if r == index && standing_at(world, index, TABLE_PLACE) => {
                if taker(world).is_none() {
                    call_patient(world, index);
                }
                taker(world).is_some()
            }
            _ => false,
        };
        if !waiting {
            world.behaviour.waited[index] = 0;
            continue;
        }
        world.behaviour.waited[index] += 1;
        let waited = world.behaviour.waited[index];
        match world.meal {
            Meal::InKitchen if waited >= world.behaviour.load_delay => {
                world.meal = Meal::OnTray(index);
                world.behaviour.waited[index] = 0;
                tracing::debug!(step = world.step, robot = %world.robots[index].id, "meal loaded");
                world.event(
                    EventKind::MealLoaded,
                    index,
                    0,
                    world.robots[index].status,
                    "kitchen_assistant",
                );
            }
            Meal::OnTray(_) if waited >= world.behaviour.take_delay => {
                if let Some(person) = taker(world) {
                    world.meal = Meal::Taken(person);
                    world.behaviour.waited[index] = 0;
                    let id = world.humans[person].id.clone();
                    tracing::debug!(step = world.step, robot = %world.robots[index].id, by = %id, "meal taken");
                    world.event(
                        EventKind::MealTaken,
                        index,
                        0,
                        world.robots[index].status,
                        &id,
                    );
                }
            }
            _ => {}
        }
    }
}
