//! The data actions of the map that the WIT's object commands mean: `pick`
//! (the action `pick` on the object), `place` (the robot action on the
//! object whose name starts with `place` and whose `near` is the place) and
//! `unfold` (the action `unfold` on the object, at the place its `near`
//! names). The robot host sends them as `act`; `plugin check --mission`
//! answers with the same lookup.

use adaptask_mission::map::{Map, Near};

/// The action `place(object, place)` takes, or why there is none.
pub fn place_action(map: &Map, object: &str, place: &str) -> Result<String, String> {
    map.actions
        .iter()
        .find(|a| {
            a.by_robot()
                && a.object == object
                && a.name.starts_with("place")
                && a.near == Some(Near::Place(place.to_string()))
        })
        .map(|a| a.name.clone())
        .ok_or_else(|| {
            format!(
                "nothing to place `{object}` on at `{place}`: the map has no robot action `place…` on it near `{place}`"
            )
        })
}

/// Why `unfold(object, place)` is refused before it starts: its action
/// unfolds the object at another place.
pub fn unfold_refusal(map: &Map, object: &str, place: &str) -> Option<String> {
    match &map.action("unfold", object)?.near {
        Some(Near::Place(at)) if at != place => {
            Some(format!("`{object}` unfolds at `{at}`, not `{place}`"))
        }
        _ => None,
    }
}
