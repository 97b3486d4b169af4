//! Times each stage on a mission folder: load, coalition, synthesis, plan
//! checks, and parsing + adding one alternative to the running mission.
//!
//! How to run: `cargo run --release -p adaptask-mission --example scale -- <mission dir> [alternative.yaml]`

use std::time::Instant;

use adaptask_mission::load::parse_alternative;
use adaptask_mission::{RunningMission, check_plans, form, load, synthesize};

fn median_ms(mut samples: Vec<f64>) -> f64 {
    samples.sort_by(f64::total_cmp);
    samples[samples.len() / 2]
}

fn time<T>(runs: usize, mut f: impl FnMut() -> T) -> (f64, T) {
    let mut samples = Vec::with_capacity(runs);
    let mut last = None;
    for _ in 0..runs {
        let start = Instant::now();
        let out = f();
        samples.push(start.elapsed().as_secs_f64() * 1e3);
        last = Some(out);
    }
    (median_ms(samples), last.expect("runs > 0"))
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let dir = args
        .next()
        .ok_or("usage: scale <mission dir> [alternative.yaml]")?;
    let alt_path = args.next();
    let (load_ms, folder) = time(3, || load(&dir));
    let folder = folder?;
    let mut leaves = 0;
    folder
        .mission
        .root
        .walk(&mut |t| leaves += usize::from(t.role().is_some()));
    println!("{leaves} leaf tasks, {} robots", folder.robots.len());
    println!("load:        {load_ms:9.3} ms");
    let (form_ms, coalition) = time(5, || form(&folder));
    let coalition = coalition?;
    println!(
        "coalition:   {form_ms:9.3} ms ({} roles)",
        coalition.assignments.len()
    );
    let (synth_ms, plans) = time(5, || synthesize(&folder, &coalition));
    println!("synthesis:   {synth_ms:9.3} ms");
    let (check_ms, checked) = time(3, || check_plans(&folder, &plans));
    checked?;
    println!("plan checks: {check_ms:9.3} ms");
    if let Some(path) = alt_path {
        let text = std::fs::read_to_string(&path)?;
        let running = RunningMission::new(folder.clone(), coalition.clone());
        let (parse_ms, alt) = time(21, || parse_alternative(&path, &text, running.folder()));
        let alt = alt?;
        println!("parse alternative:  {parse_ms:9.3} ms");
        let mut samples = Vec::new();
        for _ in 0..21 {
            let mut copy = running.clone();
            let alt = alt.clone();
            let start = Instant::now();
            let update = copy.add_alternative(alt)?;
            samples.push(start.elapsed().as_secs_f64() * 1e3);
            std::hint::black_box(update);
        }
        println!("add alternative:    {:9.3} ms", median_ms(samples));
    }
    Ok(())
}
