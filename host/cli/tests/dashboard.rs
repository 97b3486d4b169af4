//! The dashboard in a real browser (Chromium over the DevTools protocol):
//! an operator watches the bedridden-alone run, deploys `bed_table_service`
//! through the page's upload form and sees it chosen; a page opened without
//! the token can view but cannot deploy, and the HTTP API refuses every
//! deploy and retract without the token.
//!
//! Needs Chromium (`.ci/run` installs Debian's `chromium`); without it
//! each test prints a skip line. The screenshot of the operator's page is
//! saved as a test artefact (`target/tmp/dashboard.png`).

mod common;

use std::io::{Read as _, Write as _};
use std::net::TcpStream;
use std::path::PathBuf;
use std::time::{Duration, Instant};

use common::repo;
use common::running::{Running, WATCHDOG, adaptask};
use headless_chrome::protocol::cdp::Page::CaptureScreenshotFormatOption;
use headless_chrome::{Browser, LaunchOptions, Tab};

/// Debian's Chromium, or `ADAPTASK_CHROMIUM`.
fn chromium() -> Option<PathBuf> {
    std::env::var_os("ADAPTASK_CHROMIUM")
        .map(PathBuf::from)
        .into_iter()
        .chain(["/usr/bin/chromium", "/usr/bin/chromium-browser"].map(PathBuf::from))
        .find(|p| p.exists())
}

fn browser(path: PathBuf) -> Browser {
    let options = LaunchOptions::default_builder()
        .path(Some(path))
        .sandbox(false)
        .window_size(Some((1500, 1100)))
        .idle_browser_timeout(WATCHDOG)
        .build()
        .expect("launch options");
    Browser::new(options).expect("Chromium starts")
}

/// The bedridden-alone run without `bed_table_service`, at twice real
/// time, with the dashboard on a free loopback port; and the page's URL.
fn start_run(dir: &std::path::Path) -> (Running, String) {
    let mut command = adaptask(dir);
    command
        .arg("run")
        .arg(repo().join("missions/food-delivery"))
        .args([
            "--scenario",
            "bedridden-alone",
            "--without",
            "bed_table_service",
        ])
        .args([
            "--speed",
            "2",
            "--dashboard",
            "127.0.0.1:0",
            "--dashboard-exit",
        ]);
    let mut running = Running::start(command);
    let line = running.wait_for("the dashboard's URL", |l| {
        l.starts_with("dashboard: http://")
    });
    let url = line.split_whitespace().nth(1).expect("a URL").to_string();
    (running, url)
}

/// Evaluates `js` in the page until it gives a truthy value, which it returns as text.
fn wait_until(tab: &Tab, what: &str, js: &str) -> String {
    let deadline = Instant::now() + WATCHDOG;
    loop {
        let value = tab.evaluate(js, false).ok().and_then(|o| o.value);
        match value {
            Some(serde_json::Value::Null | serde_json::Value::Bool(false)) | None => {}
            Some(serde_json::Value::String(s)) if s.is_empty() => {}
            Some(serde_json::Value::String(s)) => return s,
            Some(other) => return other.to_string(),
        }
        assert!(
            Instant::now() < deadline,
            "watchdog: the page never showed {what}"
        );
        std::thread::sleep(Duration::from_millis(100));
    }
}

/// Opens `url`, waits until the map shows the four robots and people, and
/// deploys `bed_table_service` through the page's form; returns the answer the page shows.
fn deploy_from_page(tab: &Tab, url: &str) -> String {
    tab.navigate_to(url).expect("navigates");
    tab.wait_until_navigated().expect("the page loads");
    let robots = wait_until(
        tab,
        "the four robots on the map",
        "document.querySelectorAll('#map g.robot').length === 4 && \
         [...document.querySelectorAll('#map g.robot')].map(g => g.dataset.robot).sort().join(',')",
    );
    assert_eq!(robots, "turtlebot1,turtlebot2,turtlebot3,turtlebot4");
    wait_until(
        tab,
        "the patient",
        "document.querySelectorAll('#map .human-mark').length > 0",
    );
    wait_until(
        tab,
        "the mission tree with running tasks",
        "document.querySelector('#mission .state.running') !== null",
    );
    let alternative = repo().join("missions/food-delivery/alternatives/bed_table_service.yaml");
    let alternative = alternative.canonicalize().expect("the alternative exists");
    tab.wait_for_element("#alternative-file")
        .expect("the upload form")
        .set_input_files(&[alternative.to_str().expect("a UTF-8 path")])
        .expect("chooses the file");
    tab.wait_for_element("#deploy-button")
        .expect("the deploy button")
        .click()
        .expect("clicks deploy");
    wait_until(
        tab,
        "the deploy's answer",
        "!document.querySelector('#change-answer').hidden && document.querySelector('#change-answer').textContent",
    )
}

#[test]
fn an_operator_deploys_bed_table_service_from_the_page_and_sees_it_chosen() {
    let Some(chromium) = chromium() else {
        println!("skipped: no Chromium (install Debian's chromium, or set ADAPTASK_CHROMIUM)");
        return;
    };
    let dir = tempfile::tempdir().expect("temp dir");
    let (running, url) = start_run(dir.path());
    assert!(
        url.contains("?token="),
        "the printed URL carries the token: {url}"
    );
    let browser = browser(chromium);
    let tab = browser.new_tab().expect("a tab");
    let answer = deploy_from_page(&tab, &url);
    assert!(
        answer.starts_with("added alternative `bed_table_service` of `deliver_meal`"),
        "the page shows the deploy report as `adaptask deploy` prints it: {answer}"
    );
    assert!(
        answer.contains("selection: bed_table_service > assistant_places_meal > tray_handover")
    );
    wait_until(
        &tab,
        "bed_table_service chosen",
        "document.querySelector('.alternative.chosen[data-alternative=\"bed_table_service\"]') !== null",
    );
    let trigger = wait_until(
        &tab,
        "the trigger's answer",
        "document.querySelector('.alternative[data-alternative=\"bed_table_service\"] .answer')?.textContent",
    );
    assert!(trigger.starts_with("trigger: holds"), "{trigger}");
    // The chosen alternative's tasks run, with their robots, in the tree.
    wait_until(
        &tab,
        "the alternative's tasks under way",
        "document.querySelector('.alternative.chosen [data-task=\"unfold_bed_table\"] .who') !== null",
    );
    tab.evaluate("window.scrollTo(0, 0)", false)
        .expect("scrolls up");
    let screenshot = tab
        .capture_screenshot(CaptureScreenshotFormatOption::Png, None, None, true)
        .expect("a screenshot");
    let artefact = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("dashboard.png");
    std::fs::write(&artefact, &screenshot).expect("saves the screenshot");
    println!("screenshot: {}", artefact.display());
    let outcome = wait_until(
        &tab,
        "the outcome",
        "!document.querySelector('#outcome').hidden && document.querySelector('#outcome').textContent",
    );
    assert!(outcome.starts_with("mission completed"), "{outcome}");
    assert!(
        outcome.contains("deliver_meal → bed_table_service"),
        "{outcome}"
    );
    let (success, output) = running.finish();
    assert!(success, "the run completes: {output}");
    assert!(
        output.contains("chosen: deliver_meal → bed_table_service"),
        "{output}"
    );
}

/// One HTTP/1.1 request to `addr`; the status code and the body.
fn http(
    addr: &str,
    method: &str,
    path: &str,
    headers: &[(&str, &str)],
    body: &[u8],
) -> (u16, String) {
    let mut stream = TcpStream::connect(addr).expect("connects");
    stream
        .set_read_timeout(Some(WATCHDOG))
        .expect("a read watchdog");
    let mut request = format!(
        "{method} {path} HTTP/1.1\r\nHost: {addr}\r\nConnection: close\r\nContent-Length: {}\r\n",
        body.len()
    );
    for (name, value) in headers {
        request.push_str(&format!("{name}: {value}\r\n"));
    }
    request.push_str("\r\n");
    stream.write_all(request.as_bytes()).expect("sends");
    stream.write_all(body).expect("sends the body");
    let mut reply = Vec::new();
    stream.read_to_end(&mut reply).expect("reads the reply");
    let reply = String::from_utf8_lossy(&reply).into_owned();
    let code = reply
        .split_whitespace()
        .nth(1)
        .and_then(|c| c.parse().ok())
        .expect("a status line");
    let body = reply
        .split_once("\r\n\r\n")
        .map(|(_, b)| b.to_string())
        .unwrap_or_default();
    (code, body)
}

/// A multipart body with the alternative file.
fn multipart(boundary: &str, name: &str, file: &str, content: &[u8]) -> Vec<u8> {
    let mut body = format!(
        "--{boundary}\r\nContent-Disposition: form-data; name=\"{name}\"; filename=\"{file}\"\r\n\
         Content-Type: application/octet-stream\r\n\r\n"
    )
    .into_bytes();
    body.extend_from_slice(content);
    body.extend_from_slice(format!("\r\n--{boundary}--\r\n").as_bytes());
    body
}

#[test]
fn a_page_without_the_token_views_but_cannot_deploy_and_the_api_refuses_without_it() {
    let Some(chromium) = chromium() else {
        println!("skipped: no Chromium (install Debian's chromium, or set ADAPTASK_CHROMIUM)");
        return;
    };
    let dir = tempfile::tempdir().expect("temp dir");
    let (running, url) = start_run(dir.path());
    let (page, token) = url.split_once("?token=").expect("a URL with the token");
    let addr = page
        .trim_start_matches("http://")
        .trim_end_matches('/')
        .to_string();
    let browser = browser(chromium);
    let tab = browser.new_tab().expect("a tab");
    let answer = deploy_from_page(&tab, page);
    assert!(
        answer.starts_with("refused: deploy and retract need the run's token"),
        "{answer}"
    );
    assert!(
        tab.evaluate("document.querySelector('#access').textContent", false)
            .ok()
            .and_then(|o| o.value)
            .is_some_and(|v| v.to_string().contains("view only")),
        "the page says it is view only"
    );

    // Viewing needs no token.
    let (code, status) = http(&addr, "GET", "/api/status", &[], b"");
    assert_eq!(code, 200, "{status}");
    let status: serde_json::Value = serde_json::from_str(&status).expect("status JSON");
    assert_eq!(status["mission"], "food-delivery");
    let alternatives = &status["adaptable"][0]["alternatives"];
    assert!(
        !alternatives.to_string().contains("bed_table_service"),
        "nothing was deployed: {alternatives}"
    );

    // Every deploy and retract without the run's token is refused.
    let yaml =
        std::fs::read(repo().join("missions/food-delivery/alternatives/bed_table_service.yaml"))
            .expect("the alternative");
    let boundary = "adaptask-test-boundary";
    let body = multipart(boundary, "alternative", "bed_table_service.yaml", &yaml);
    let form = format!("multipart/form-data; boundary={boundary}");
    let wrong = format!("Bearer {}", "0".repeat(32));
    let refusals = [
        (
            "POST",
            "/api/deploy".to_string(),
            vec![("Content-Type", form.as_str())],
        ),
        (
            "POST",
            "/api/deploy?token=not-the-token".to_string(),
            vec![("Content-Type", form.as_str())],
        ),
        (
            "POST",
            "/api/deploy".to_string(),
            vec![
                ("Content-Type", form.as_str()),
                ("Authorization", wrong.as_str()),
            ],
        ),
        (
            "POST",
            "/api/retract?name=assistant_places_meal".to_string(),
            vec![],
        ),
        (
            "POST",
            "/api/retract?name=assistant_places_meal".to_string(),
            vec![("Authorization", wrong.as_str())],
        ),
    ];
    for (method, path, headers) in &refusals {
        let (code, reply) = http(&addr, method, path, headers, &body);
        assert_eq!(
            code, 401,
            "{method} {path} without the token is refused: {reply}"
        );
        assert!(reply.contains("refused"), "{reply}");
    }
    let (_, status) = http(&addr, "GET", "/api/status", &[], b"");
    assert!(
        !status.contains("\"bed_table_service\""),
        "still nothing deployed"
    );

    // With the token (as a bearer, or in the query) the same requests are answered.
    let bearer = format!("Bearer {token}");
    let (code, reply) = http(
        &addr,
        "POST",
        "/api/deploy",
        &[
            ("Content-Type", form.as_str()),
            ("Authorization", bearer.as_str()),
        ],
        &body,
    );
    assert_eq!(code, 200, "{reply}");
    assert!(
        reply.contains("added alternative `bed_table_service`"),
        "{reply}"
    );
    let (code, reply) = http(
        &addr,
        "POST",
        &format!("/api/retract?name=assistant_places_meal&token={token}"),
        &[],
        b"",
    );
    assert_eq!(code, 200, "{reply}");
    assert!(reply.contains("retracted"), "{reply}");
    // A refusal of the run itself comes back with its reason, as `adaptask deploy` prints it.
    let (code, reply) = http(
        &addr,
        "POST",
        &format!("/api/retract?name=no_such_alternative&token={token}"),
        &[],
        b"",
    );
    assert_eq!(code, 422, "{reply}");
    assert!(reply.contains("no_such_alternative"), "{reply}");
    running.kill_and_output();
}

/// Reads `GET /api/stream` until an event satisfies `wanted`; returns its data.
fn stream_until(addr: &str, wanted: impl Fn(&serde_json::Value) -> bool) -> serde_json::Value {
    use std::io::BufRead as _;
    let mut stream = TcpStream::connect(addr).expect("connects");
    stream
        .set_read_timeout(Some(WATCHDOG))
        .expect("a read watchdog");
    write!(stream, "GET /api/stream HTTP/1.1\r\nHost: {addr}\r\n\r\n")
        .expect("asks for the stream");
    for line in std::io::BufReader::new(stream).lines() {
        let line = line.expect("the stream goes on (watchdog)");
        let Some(data) = line.strip_prefix("data: ") else {
            continue;
        };
        let event: serde_json::Value = serde_json::from_str(data).expect("an event is JSON");
        if wanted(&event) {
            return event;
        }
    }
    panic!("the stream ended before the wanted event");
}

#[test]
fn the_dashboard_of_a_processes_run_shows_the_world_from_shared_memory() {
    let dir = tempfile::tempdir().expect("temp dir");
    let mut command = adaptask(dir.path());
    command
        .arg("run")
        .arg(repo().join("missions/food-delivery"))
        .args([
            "--scenario",
            "bedridden-alone",
            "--processes",
            "--speed",
            "4",
        ])
        .args(["--dashboard", "127.0.0.1:0", "--dashboard-exit"]);
    let mut running = Running::start(command);
    let line = running.wait_for("the dashboard's URL", |l| {
        l.starts_with("dashboard: http://")
    });
    let url = line.split_whitespace().nth(1).expect("a URL");
    let addr = url
        .trim_start_matches("http://")
        .split('/')
        .next()
        .expect("an address")
        .to_string();
    // The robots move in the simulator process; the dashboard sees them over iceoryx2.
    let moving = |event: &serde_json::Value| {
        let world = &event["frame"]["world"];
        world["robots"].as_array().is_some_and(|r| r.len() == 4)
            && world["step"].as_u64().is_some_and(|s| s > 40)
            && world["robots"]
                .as_array()
                .is_some_and(|r| r.iter().any(|robot| robot["nav"] == "moving"))
    };
    let event = stream_until(&addr, moving);
    let frame = &event["frame"];
    assert_eq!(frame["status"]["mission"], "food-delivery");
    assert!(
        frame["world"]["humans"]
            .as_array()
            .is_some_and(|h| !h.is_empty()),
        "people are shown: {}",
        frame["world"]
    );
    assert!(
        frame["status"]["tasks"]
            .as_array()
            .is_some_and(|t| t.iter().any(|task| task["state"] == "running")),
        "the tasks carry their states: {}",
        frame["status"]["tasks"]
    );
    let (success, output) = running.finish();
    assert!(success, "the run completes: {output}");
}
