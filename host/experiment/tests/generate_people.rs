//! Generated cases: robots start on and next to places, self-sufficient
//! patients lie in bed too, visitors leave and nurses walk in on a schedule,
//! and each case's expected alternative is that of the people at the moment
//! of the decision (after their scheduled moves).

use std::path::PathBuf;

use adaptask_experiment::{ExperimentSpec, generate, load_folder};

fn mission_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../missions/food-delivery")
}

#[test]
fn generated_cases_have_schedules_beds_and_starts_on_places() {
    let dir = mission_dir();
    let folder = load_folder(&dir).expect("mission loads");
    let spec = ExperimentSpec::load(&dir, &folder).expect("experiment.yaml loads");
    let company = spec.observation("company").expect("observed");
    let companions = spec.observation("companions").expect("observed");
    let cases = generate(&dir, 120, 7).expect("cases");
    let leaves: Vec<_> = cases.iter().filter(|c| c.yaml.contains("leave:")).collect();
    let walks_in: Vec<_> = cases
        .iter()
        .filter(|c| c.yaml.contains("enter: true"))
        .collect();
    assert!(!leaves.is_empty() && !walks_in.is_empty());
    // Whoever leaves is gone at the decision; whoever walks in is there.
    for c in &leaves {
        assert_eq!(c.spec.observed[company], "alone", "{}", c.yaml);
        assert_eq!(c.spec.observed[companions], "none");
    }
    for c in &walks_in {
        assert_eq!(c.spec.observed[company], "accompanied", "{}", c.yaml);
        assert_eq!(c.spec.observed[companions], "nurse");
    }
    assert!(
        cases.iter().any(|c| c
            .yaml
            .contains("state: self-sufficient\n    posture: in-bed")),
        "a self-sufficient patient in bed"
    );
    // Some robot starts within 0.45 m of a place (the old generator kept
    // every start 0.45 m + its radius away).
    let near_place = cases.iter().any(|c| {
        c.yaml
            .lines()
            .filter_map(|l| {
                let l = l.trim();
                let rest = l.strip_prefix("turtlebot")?.split_once("{ x: ")?.1;
                let (x, rest) = rest.split_once(", y: ")?;
                let (y, _) = rest.split_once(',')?;
                Some((x.parse::<f64>().ok()?, y.parse::<f64>().ok()?))
            })
            .any(|(x, y)| {
                folder
                    .map
                    .places
                    .values()
                    .any(|p| (p.x - x).hypot(p.y - y) < 0.45)
            })
    });
    assert!(near_place, "no robot starts on or next to a place");
    // Every scenario parses and builds (the generator writes only what the
    // simulator accepts).
    let out = tempfile::Builder::new()
        .prefix("adaptask-generate-people-")
        .tempdir()
        .expect("temp dir");
    let written = adaptask_experiment::write_cases(&dir, 40, 7, out.path()).expect("written");
    assert_eq!(written.len(), 40);
}
