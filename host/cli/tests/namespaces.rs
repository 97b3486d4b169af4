//! The distributed mission on real, separate network stacks (issue 16,
//! item 5): the coordinator, the simulator and each robot in a network
//! namespace of its own (`common/netns.rs`), started with the commands a
//! user gives on separate hosts (`adaptask coordinator`, `simulator`,
//! `robot`). Every food-delivery scenario; a hot deploy from the
//! coordinator's host; a robot's link cut while it drives; a link with
//! latency and loss through a proxy (`common/proxy.rs`) that runs as a
//! child process in the coordinator's namespace (`proxy_child`).
//!
//! Needs root and iproute2: without them each test prints `skipped:
//! <reason>` on stderr and returns (stable Rust cannot mark a test
//! skipped). Every wait is bounded by a watchdog; the one wall-clock bound
//! asserted is the issue's: a cut-off robot is reported within its lease +
//! 500 ms (plus the margin [`SCHEDULING_MARGIN`] explains).

mod common;
#[path = "common/netns.rs"]
mod netns;
#[path = "common/process.rs"]
mod process;
#[path = "common/proxy.rs"]
mod proxy;

use std::io::{Read, Write as _};
use std::net::{Ipv4Addr, SocketAddr, TcpListener};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::Arc;
use std::time::{Duration, Instant};

use netns::Network;
use process::Process;

/// The longest any single wait may take.
const WATCHDOG: Duration = Duration::from_secs(120);
/// Every participant's link lease (`--lease-ms`).
const LEASE: Duration = Duration::from_millis(1000);
/// The simulator's pace: simulated seconds per wall second.
const SPEED: &str = "20";
/// The coordinator's port, and the proxy's in front of it.
const PORT: u16 = 7447;
const PROXY_PORT: u16 = 7448;
/// The bound on noticing a cut-off robot, beyond its lease.
const NOTICE: Duration = Duration::from_millis(500);
/// What the test's measurement adds to the bound. The bound covers
/// the product: Zenoh expires a silent link a lease after the last frame it
/// got (keep-alives every lease / 4), closes it and withdraws the robot's
/// token, and the coordinator sees that at its next 2 ms tick (measured
/// here: 0.97–1.25 s). The test adds the `ip link set down` returning, the
/// coordinator's stdout pipe and this process's reader thread, on 2 cores
/// shared by the ~7 processes of this run and those of the test alongside,
/// where a thread that becomes runnable may wait a few scheduler periods
/// (12 ms on 2 cores) before it runs: 250 ms is twenty of them.
const SCHEDULING_MARGIN: Duration = Duration::from_millis(250);

/// How every participant reaches the coordinator: QUIC with the mission's
/// certificates (`--certs`), as docs/runtime.md says; or, through the
/// delaying proxy (a TCP proxy: it cannot carry QUIC's UDP), plaintext TCP
/// allowed off loopback by `--insecure`.
fn endpoint(secure: bool, address: Ipv4Addr, port: u16) -> String {
    match secure {
        true => format!("quic/{address}:{port}"),
        false => format!("tcp/{address}:{port}"),
    }
}

/// The operator of the runs, with an operator certificate.
const OPERATOR: &str = "alice";

/// Makes the mission CA and the certificates of the coordinator, the
/// simulator, every robot of the fleet and [`OPERATOR`] in `dir` (with
/// `adaptask certs`, as a user does), and a stranger's CA in `dir/../stranger`.
fn make_certificates(dir: &Path, fleet: &adaptask_mission::MissionFolder) {
    let certs = |args: &[&str]| {
        let out = Command::new(env!("CARGO_BIN_EXE_adaptask"))
            .arg("certs")
            .args(args)
            .output()
            .expect("adaptask certs");
        assert!(
            out.status.success(),
            "certs {args:?}: {}",
            common::text(&out)
        );
    };
    let at = dir.display().to_string();
    certs(&["init", &at]);
    let mut names = vec!["coordinator".to_string(), "simulator".to_string()];
    names.extend(fleet.robots.iter().map(|r| r.id.clone()));
    for name in &names {
        certs(&["issue", &at, "--name", name]);
    }
    certs(&["issue", &at, "--name", OPERATOR, "--operator"]);
    let stranger = dir.with_file_name("stranger").display().to_string();
    certs(&["init", &stranger]);
    certs(&["issue", &stranger, "--name", "turtlebot1"]);
}

/// The proxy child's settings (environment variables; unset in a normal run).
const PROXY_LISTEN: &str = "ADAPTASK_NS_TEST_PROXY_LISTEN";
const PROXY_TARGET: &str = "ADAPTASK_NS_TEST_PROXY_TARGET";
const PROXY_SEED: &str = "ADAPTASK_NS_TEST_PROXY_SEED";
/// 20 ms one-way latency and 2 % loss, a lost chunk 200 ms late.
const IMPAIRMENT: proxy::Impairment = proxy::Impairment {
    delay: Duration::from_millis(20),
    loss: 0.02,
    retransmit: Duration::from_millis(200),
    seed: 0,
};

fn mission() -> PathBuf {
    common::repo().join("missions/food-delivery")
}

/// A line on the real stderr, shown even when the harness captures output.
fn say(line: &str) {
    let _ = writeln!(std::io::stderr(), "{line}");
}

/// Whether this machine can make test networks; says `skipped: …` if not.
fn networks_possible() -> bool {
    match Network::new(&["probe"]) {
        Ok(_) => true,
        Err(reason) => {
            say(&format!("skipped: {reason}"));
            false
        }
    }
}

/// What a run starts with.
#[derive(Debug, Clone, Copy)]
struct Setup {
    /// The scenario's file stem.
    scenario: &'static str,
    /// An alternative the coordinator starts without.
    without: Option<&'static str>,
    /// Robots connect through the proxy, with this seed.
    proxy_seed: Option<u64>,
}

impl Setup {
    fn scenario(scenario: &'static str) -> Self {
        Self {
            scenario,
            without: None,
            proxy_seed: None,
        }
    }
}

/// One distributed run: its processes, its network, its folders (dropped
/// in this order: processes first).
struct Run {
    setup: Setup,
    label: String,
    started: Instant,
    coordinator: Process,
    others: Vec<Process>,
    /// The scenario's robots and their hosts' roles (`r1`…).
    robots: Vec<(String, String)>,
    /// The flags every participant takes with its endpoint.
    security: Vec<String>,
    /// The coordinator's endpoint.
    listen: String,
    net: Network,
    dir: tempfile::TempDir,
}

impl Run {
    /// Starts the coordinator in its namespace, then (robots connecting
    /// through the proxy if asked) the simulator and each robot it expects.
    fn start(setup: Setup) -> Self {
        let started = Instant::now();
        let label = setup.scenario.to_string();
        let dir = tempfile::tempdir().expect("temp dir");
        let net = Network::new(&["coord", "sim"])
            .unwrap_or_else(|e| panic!("{label}: the test network: {e}"));
        let coordinator_ip = net.host("coord").address;
        let secure = setup.proxy_seed.is_none();
        let listen = endpoint(secure, coordinator_ip, PORT);
        let mission = mission();
        let fleet = adaptask_mission::load(&mission)
            .unwrap_or_else(|e| panic!("the mission folder loads: {e}"));
        let certs = dir.path().join("certs");
        let security: Vec<String> = if secure {
            make_certificates(&certs, &fleet);
            vec!["--certs".into(), certs.display().to_string()]
        } else {
            vec!["--insecure".into()]
        };
        let scenario = mission
            .join("scenarios")
            .join(format!("{}.yaml", setup.scenario));
        let lease_ms = LEASE.as_millis().to_string();
        let mut command = adaptask(&net, "coord", dir.path());
        command
            .arg("coordinator")
            .arg(&mission)
            .args(["--listen", &listen])
            .args(&security)
            .arg("--scenario")
            .arg(&scenario)
            .args(["--lease-ms", &lease_ms, "--max-wall-s", "600"]);
        if let Some(alternative) = setup.without {
            command.args(["--without", alternative]);
        }
        if secure {
            command.args(["--operator", OPERATOR]);
        }
        let mut run = Self {
            setup,
            label,
            started,
            coordinator: Process::start("coordinator", command),
            others: Vec::new(),
            robots: Vec::new(),
            security,
            listen: listen.clone(),
            net,
            dir,
        };
        let (_, listening) = run.wait("the listening line", |l| {
            l.starts_with("coordinator of mission ")
        });
        let ids: Vec<String> = listening
            .rsplit_once("(robots: ")
            .map(|(_, list)| list.trim_end_matches(')'))
            .unwrap_or_default()
            .split(", ")
            .filter(|id| !id.is_empty())
            .map(str::to_string)
            .collect();
        assert!(!ids.is_empty(), "no robots in `{listening}`");
        let robots_connect = match setup.proxy_seed {
            None => listen.clone(),
            Some(seed) => {
                let exe = std::env::current_exe().expect("the test binary");
                let mut command = run.net.command("coord", exe);
                command
                    .args([
                        "--exact",
                        "proxy_child",
                        "--nocapture",
                        "--test-threads",
                        "1",
                    ])
                    .env(PROXY_LISTEN, format!("{coordinator_ip}:{PROXY_PORT}"))
                    .env(PROXY_TARGET, format!("{coordinator_ip}:{PORT}"))
                    .env(PROXY_SEED, seed.to_string());
                run.others.push(Process::start("proxy", command));
                // After the harness's `test proxy_child ... `.
                run.wait_other(0, "the proxy's listening line", |l| {
                    l.contains("proxy listening on ")
                });
                endpoint(false, coordinator_ip, PROXY_PORT)
            }
        };
        let mut command = adaptask(&run.net, "sim", run.dir.path());
        command
            .arg("simulator")
            .arg(&mission)
            .arg("--scenario")
            .arg(&scenario)
            .args(["--connect", &listen])
            .args(&run.security)
            .args(["--speed", SPEED, "--lease-ms", &lease_ms]);
        run.others.push(Process::start("simulator", command));
        for (index, id) in ids.iter().enumerate() {
            let role = format!("r{}", index + 1);
            run.net.add_host(&role);
            let robot = adaptask_run::robot_config(&fleet, id, false)
                .unwrap_or_else(|| panic!("robot `{id}` is not in robots.yaml"));
            let mut command = adaptask(&run.net, &role, run.dir.path());
            command
                .arg("robot")
                .args(["--id", id])
                .args(["--skills", &robot.skills.join(",")])
                .args(["--battery", &robot.battery.to_string()])
                .args(["--state", &robot.state])
                .args(["--connect", &robots_connect])
                .args(&run.security)
                .args(["--lease-ms", &lease_ms]);
            run.others
                .push(Process::start(&format!("robot {id}"), command));
            run.robots.push((id.clone(), role));
        }
        run
    }

    /// Panics with `what` and everyone's output.
    fn fail(&mut self, what: &str) -> ! {
        let report = self.report();
        panic!("{}: {what}\n{report}", self.label)
    }

    /// Everyone's output, for a failure message.
    fn report(&mut self) -> String {
        let mut out = vec![
            format!("=== run {}", self.label),
            self.coordinator.tail(400),
        ];
        for other in &mut self.others {
            out.push(other.tail(40));
        }
        out.join("\n")
    }

    /// The coordinator's next line satisfying `wanted`; panics with the report.
    fn wait(&mut self, what: &str, wanted: impl Fn(&str) -> bool) -> (Instant, String) {
        match self.coordinator.wait_for(what, WATCHDOG, wanted) {
            Ok(found) => found,
            Err(e) => self.fail(&e),
        }
    }

    /// The next line of `self.others[index]` satisfying `wanted`.
    fn wait_other(&mut self, index: usize, what: &str, wanted: impl Fn(&str) -> bool) {
        if let Err(e) = self.others[index].wait_for(what, WATCHDOG, wanted) {
            self.fail(&e);
        }
    }

    /// Waits for the simulator's clock to start: every coalition robot holds its plans.
    fn wait_for_clock(&mut self) {
        let index = self
            .others
            .iter()
            .position(|p| p.name == "simulator")
            .expect("a simulator");
        self.wait_other(index, "the start of the clock", |l| {
            l.contains("the simulator's clock starts")
        });
    }

    /// The longest a coalition robot took from its assignment to holding
    /// its plans (fetching and compiling its plugins), by the coordinator's
    /// lines: how close the start came to the 5 s heartbeat backstop.
    fn slowest_start(&self) -> Option<Duration> {
        self.robots
            .iter()
            .filter_map(|(id, _)| {
                let assigned = self.coordinator.arrival(&format!("{id}: assigned: "))?;
                let holds = self
                    .coordinator
                    .arrival(&format!("{id}: holds plan revision"))?;
                Some(holds.saturating_duration_since(assigned))
            })
            .max()
    }

    /// The host role of robot `id`.
    fn role_of(&self, id: &str) -> &str {
        self.robots
            .iter()
            .find(|(robot, _)| robot == id)
            .map(|(_, role)| role.as_str())
            .unwrap_or_else(|| panic!("{}: no robot `{id}`", self.label))
    }

    /// `adaptask args…` on the coordinator's host (its runtime directory:
    /// its control socket).
    fn on_coordinator_host(&self, args: &[&str]) -> std::process::Output {
        self.on_host("coord", args)
    }

    /// `adaptask <args>` on the host `role`, to its end.
    fn on_host(&self, role: &str, args: &[&str]) -> std::process::Output {
        adaptask(&self.net, role, self.dir.path())
            .args(args)
            .stdin(Stdio::null())
            .output()
            .expect("adaptask runs")
    }

    /// The coordinator's status (`adaptask status --json`), `Null` while it has none.
    fn status(&self) -> serde_json::Value {
        let out = self.on_coordinator_host(&["status", "--json"]);
        serde_json::from_slice(&out.stdout).unwrap_or(serde_json::Value::Null)
    }

    /// Waits for the coordinator only: (success, its output).
    fn finish_coordinator(&mut self) -> (bool, String) {
        match self.coordinator.finish(Instant::now() + WATCHDOG) {
            Ok(status) => (status.success(), self.coordinator.text(0)),
            Err(e) => self.fail(&e),
        }
    }

    /// Waits for the coordinator to end, then for every other process to
    /// end by itself (the proxy once its input closes): the coordinator's
    /// exit and output, and the other processes that did not exit with success.
    fn finish(&mut self) -> Ended {
        let deadline = Instant::now() + WATCHDOG;
        let status = match self.coordinator.finish(deadline) {
            Ok(status) => status,
            Err(e) => self.fail(&e),
        };
        let mut unsuccessful = Vec::new();
        let mut proxy = None;
        // The proxy last: the robots' links go through it.
        self.others.sort_by_key(|other| other.name == "proxy");
        for other in &mut self.others {
            drop(other.child.stdin.take());
            match other.finish(deadline) {
                Ok(exit) if exit.success() => {}
                Ok(exit) => unsuccessful.push(format!("the {} exited with {exit}", other.name)),
                Err(e) => unsuccessful.push(e),
            }
            if other.name == "proxy" {
                proxy = other
                    .seen
                    .iter()
                    .find_map(|(_, l)| l.split_once("proxy: ").map(|(_, stats)| stats))
                    .map(str::to_string);
            }
        }
        Ended {
            success: status.success(),
            output: self.coordinator.text(0),
            unsuccessful,
            proxy,
        }
    }
}

/// How a run ended.
struct Ended {
    /// The coordinator exited with success.
    success: bool,
    /// The coordinator's output.
    output: String,
    /// The other processes that did not end with success, and why.
    unsuccessful: Vec<String>,
    /// The proxy's last line (`N connections, M chunks, K lost`).
    proxy: Option<String>,
}

/// `adaptask` in `role`'s namespace, with a home of its own under `dir`
/// (runtime directory, cache), as on a host of its own.
fn adaptask(net: &Network, role: &str, dir: &Path) -> Command {
    let home = dir.join(role);
    std::fs::create_dir_all(home.join("run")).expect("the runtime directory");
    let mut command = net.command(role, env!("CARGO_BIN_EXE_adaptask"));
    command
        .env("XDG_RUNTIME_DIR", home.join("run"))
        .env("XDG_CACHE_HOME", home.join("cache"))
        .env_remove("RUST_LOG");
    command
}

/// Waits for `run` to end and checks it completed with `deliver_meal →
/// expected`: the coordinator's last line, the proxy's figures, how long
/// the robots took to hold their plans and the wall time.
fn completed(mut run: Run, expected: &str) -> String {
    let setup = run.setup;
    let ended = run.finish();
    let wanted = format!("; chosen: deliver_meal → {expected}");
    let last = ended
        .output
        .lines()
        .find(|l| l.starts_with("mission completed: "))
        .unwrap_or_default();
    assert!(
        ended.success && last.ends_with(&wanted),
        "{}: expected `mission completed: …{wanted}`\n{}",
        setup.scenario,
        run.report()
    );
    assert!(
        ended.unsuccessful.is_empty(),
        "{}: {}\n{}",
        setup.scenario,
        ended.unsuccessful.join("; "),
        run.report()
    );
    let proxy = match (setup.proxy_seed, ended.proxy) {
        (None, _) => String::new(),
        (Some(_), None) => panic!(
            "{}: the proxy did not report\n{}",
            setup.scenario,
            run.report()
        ),
        (Some(_), Some(stats)) => {
            // `N connections, M chunks, K lost`
            let numbers: Vec<u64> = stats
                .split(|c: char| !c.is_ascii_digit())
                .filter_map(|n| n.parse().ok())
                .collect();
            assert!(
                matches!(numbers[..], [connections, _, lost] if connections >= run.robots.len() as u64 && lost > 0),
                "{}: every robot went through the proxy and some chunks were lost: {stats}",
                setup.scenario
            );
            format!(" (proxy: {stats})")
        }
    };
    let start = run
        .slowest_start()
        .map_or("?".to_string(), |d| format!("{:.2}", d.as_secs_f64()));
    format!(
        "{}: {last}{proxy}; plans held {start} s after the assignment at the slowest; {:.1} s in all",
        setup.scenario,
        run.started.elapsed().as_secs_f64()
    )
}

/// Runs `setups` two at a time (a run keeps about a sixth of two cores
/// busy), the second started once the first one's clock runs: starting, a
/// run compiles every robot's plugins, and two starts at once on top of
/// the test alongside can starve a robot past the coordinator's heartbeat
/// backstop (see `Run::slowest_start`).
fn complete_all(setups: &[(Setup, &'static str)]) {
    for pair in setups.chunks(2) {
        let mut runs = Vec::new();
        for &(setup, expected) in pair {
            let mut run = Run::start(setup);
            run.wait_for_clock();
            runs.push((run, expected));
        }
        for (run, expected) in runs {
            say(&completed(run, expected));
        }
    }
}

#[test]
fn every_scenario_completes_with_each_participant_on_a_network_stack_of_its_own() {
    if !networks_possible() {
        return;
    }
    let started = Instant::now();
    complete_all(&[
        (Setup::scenario("self-sufficient"), "tray_handover"),
        (Setup::scenario("needs-help-alone"), "assistant_places_meal"),
        (Setup::scenario("bedridden-alone"), "bed_table_service"),
        (Setup::scenario("needs-help-with-visitor"), "tray_handover"),
        (Setup::scenario("bedridden-with-nurse"), "tray_handover"),
    ]);
    say(&format!(
        "every scenario: {:.1} s",
        started.elapsed().as_secs_f64()
    ));
}

/// From a host of its own: an operator with an operator certificate
/// deploys over Zenoh, and the robots on other hosts select it; a robot with
/// no certificate, or with one of another CA, does not get in.
#[test]
fn an_operators_deploy_from_its_own_host_is_selected_and_strangers_stay_out() {
    if !networks_possible() {
        return;
    }
    let mut run = Run::start(Setup {
        without: Some("bed_table_service"),
        ..Setup::scenario("bedridden-alone")
    });
    run.wait("the coalition", |l| l.contains("coalition formed"));
    run.net.add_host("op");
    let certs = run.dir.path().join("certs").display().to_string();
    let stranger = run.dir.path().join("stranger").display().to_string();
    let listen = run.listen.clone();
    for (label, certs) in [("no certificate", None), ("another CA's", Some(&stranger))] {
        let mut args = vec!["robot", "--id", "turtlebot1", "--skills", "navigate"];
        args.extend(["--connect", &listen, "--connect-timeout-s", "5"]);
        if let Some(dir) = certs {
            args.extend(["--certs", dir.as_str()]);
        }
        let out = run.on_host("op", &args);
        assert!(
            !out.status.success(),
            "a robot with {label} got in: {}\n{}",
            common::text(&out),
            run.report()
        );
    }
    let file = mission().join("alternatives/bed_table_service.yaml");
    let out = run.on_host(
        "op",
        &[
            "deploy",
            &file.display().to_string(),
            "--connect",
            &listen,
            "--certs",
            &certs,
            "--name",
            OPERATOR,
        ],
    );
    let deployed = common::text(&out);
    assert!(
        out.status.success() && deployed.contains("bed_table_service"),
        "deploy: {deployed}\n{}",
        run.report()
    );
    let ended = run.finish();
    assert!(
        ended.success
            && ended
                .output
                .contains("chosen: deliver_meal → bed_table_service"),
        "the deployed alternative is chosen\n{}",
        run.report()
    );
    assert!(
        ended.unsuccessful.is_empty(),
        "{}\n{}",
        ended.unsuccessful.join("; "),
        run.report()
    );
}

/// Waits until the coordinator's status says turtlebot1 drives.
fn wait_until_the_carrier_drives(run: &mut Run) {
    let deadline = Instant::now() + WATCHDOG;
    let driving = |status: &serde_json::Value| {
        status["robots"].as_array().is_some_and(|robots| {
            robots.iter().any(|r| {
                r["robot"] == "turtlebot1"
                    && r["activity"]
                        .as_str()
                        .is_some_and(|a| a.contains("runs navigate"))
            })
        })
    };
    while !driving(&run.status()) {
        if Instant::now() >= deadline {
            run.fail("watchdog: turtlebot1 never reported driving");
        }
        std::thread::sleep(Duration::from_millis(25));
    }
}

/// A link cut for less than the lease loses nothing: the transport holds
/// what was sent meanwhile and delivers it when the link is back, and the
/// mission completes with the same choice.
#[test]
fn a_robot_whose_link_comes_back_within_its_lease_resumes_with_nothing_lost() {
    if !networks_possible() {
        return;
    }
    let mut run = Run::start(Setup::scenario("needs-help-alone"));
    run.wait("the coalition", |l| l.contains("coalition formed"));
    wait_until_the_carrier_drives(&mut run);
    let role = run.role_of("turtlebot1").to_string();
    run.net.cut(&role);
    std::thread::sleep(LEASE / 3);
    run.net.restore(&role);
    // Completed with its choice, and every participant ended well: nobody was lost.
    say(&completed(run, "assistant_places_meal"));
}

#[test]
fn a_robot_whose_link_is_cut_while_it_drives_is_reported_lost_within_its_lease() {
    if !networks_possible() {
        return;
    }
    let mut run = Run::start(Setup::scenario("needs-help-alone"));
    run.wait("the coalition", |l| l.contains("coalition formed"));
    // The carrier drives from the start: wait until the coordinator knows.
    wait_until_the_carrier_drives(&mut run);
    let role = run.role_of("turtlebot1").to_string();
    let before = Instant::now();
    run.net.cut(&role);
    let cut = Instant::now();
    let (at, line) = run.wait("turtlebot1's loss", |l| {
        l.contains("robot `turtlebot1` lost")
    });
    let noticed = at.saturating_duration_since(cut);
    let bound = LEASE + NOTICE + SCHEDULING_MARGIN;
    say(&format!(
        "link cut → coordinator's report: {} ms (the `ip link set down` took {} ms; \
         lease {} ms; issue's bound {} ms, asserted {} ms)",
        noticed.as_millis(),
        cut.duration_since(before).as_millis(),
        LEASE.as_millis(),
        (LEASE + NOTICE).as_millis(),
        bound.as_millis()
    ));
    assert!(
        line.contains(
            "mission failed: robot `turtlebot1` lost: its Zenoh session ended \
             (liveliness token withdrawn)"
        ),
        "the reason is the withdrawn token: {line}\n{}",
        run.report()
    );
    assert!(
        line.contains("turtlebot1 (lost, last report at ") && line.contains("runs navigate"),
        "it was lost while driving: {line}"
    );
    assert!(
        noticed <= bound,
        "reported {} ms after the cut, beyond {} ms\n{}",
        noticed.as_millis(),
        bound.as_millis(),
        run.report()
    );
    let ended = run.finish_coordinator();
    assert!(!ended.0, "the mission fails\n{}", ended.1);
}

#[test]
fn missions_complete_over_a_link_with_latency_and_loss() {
    if !networks_possible() {
        return;
    }
    let started = Instant::now();
    complete_all(&[
        (
            Setup {
                proxy_seed: Some(16),
                ..Setup::scenario("bedridden-alone")
            },
            "bed_table_service",
        ),
        (
            Setup {
                proxy_seed: Some(17),
                ..Setup::scenario("needs-help-alone")
            },
            "assistant_places_meal",
        ),
    ]);
    say(&format!(
        "latency and loss: {:.1} s",
        started.elapsed().as_secs_f64()
    ));
}

/// The proxy as a child process in the coordinator's namespace (started by
/// [`Run::start`]); in a normal run (no [`PROXY_LISTEN`]) it does nothing.
/// It relays until its standard input closes, then prints what it did.
#[test]
fn proxy_child() {
    let Ok(listen) = std::env::var(PROXY_LISTEN) else {
        return;
    };
    let setting = |name: &str| std::env::var(name).unwrap_or_else(|_| panic!("{name} is set"));
    let target: SocketAddr = setting(PROXY_TARGET).parse().expect("a socket address");
    let seed: u64 = setting(PROXY_SEED).parse().expect("a seed");
    let listener =
        TcpListener::bind(&listen).unwrap_or_else(|e| panic!("proxy: cannot bind {listen}: {e}"));
    let stats = Arc::new(proxy::Stats::default());
    let impairment = proxy::Impairment { seed, ..IMPAIRMENT };
    let serving = stats.clone();
    std::thread::spawn(move || proxy::serve(listener, target, impairment, serving));
    println!("proxy listening on {listen}");
    let _ = std::io::stdin().read_to_end(&mut Vec::new());
    println!("proxy: {stats}");
}
