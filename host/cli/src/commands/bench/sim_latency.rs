//! One-way world-state latency between two processes: iceoryx2 against a Unix
//! domain socket carrying a payload of the same size, both as ping-pong
//! (round trip / 2) with the peer being this binary
//! (`adaptask bench sim --peer <transport>-<wait> ...`), each measured with
//! both ends waiting the same way ([`Wait`]).

use std::io::{ErrorKind, Read, Write};
use std::os::unix::net::{UnixListener, UnixStream};
use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use adaptask_sim_ipc::{RobotLink, ServiceNames, SimLink, WorldState};
use anyhow::{Context, bail};

/// The step value that tells an iceoryx2 peer to stop.
const STOP: u64 = u64::MAX;
/// A peer that hears nothing for this long exits; a ping unanswered this long fails.
const WATCHDOG: Duration = Duration::from_secs(30);

/// How both ends of a measurement wait for the next message.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Wait {
    /// Sleep until woken: the iceoryx2 event listener (`RobotLink::wait_world`,
    /// woken by `SimLink::wake`) / a blocking socket read. The product's path.
    Block,
    /// Poll in a loop (iceoryx2 `receive()` / a non-blocking socket read),
    /// `spin_loop` between polls: only with the ends pinned to separate cores.
    Spin,
    /// Poll in a loop, `yield_now` between polls: when the ends may share a
    /// core (pure spinning there costs a scheduler slice, ≈ 4 ms, per hop).
    Yield,
}

impl Wait {
    /// The name used on the peer's command line.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Block => "block",
            Self::Spin => "spin",
            Self::Yield => "yield",
        }
    }

    fn parse(text: &str) -> Option<Self> {
        [Self::Block, Self::Spin, Self::Yield]
            .into_iter()
            .find(|w| w.as_str() == text)
    }

    /// Between two empty polls.
    fn idle(self) {
        match self {
            Self::Spin => std::hint::spin_loop(),
            Self::Yield | Self::Block => std::thread::yield_now(),
        }
    }
}

/// Size of the payload both transports carry.
pub fn payload_size() -> usize {
    std::mem::size_of::<WorldState>()
}

/// Pins this process to `core` with `taskset`; false when that is not possible.
pub fn pin_self(core: usize) -> bool {
    Command::new("taskset")
        .args(["-cp", &core.to_string(), &std::process::id().to_string()])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .is_ok_and(|s| s.success())
}

/// Lets this process run on every core again.
pub fn unpin_self() {
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let _ = Command::new("taskset")
        .args([
            "-cp",
            &format!("0-{}", cores - 1),
            &std::process::id().to_string(),
        ])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status();
}

/// Spawns `adaptask bench sim --peer <transport>-<wait> --endpoint <endpoint>`,
/// pinned to `core` when given.
fn spawn_peer(
    transport: &str,
    wait: Wait,
    endpoint: &str,
    pin: Option<usize>,
) -> anyhow::Result<Child> {
    let exe = std::env::current_exe().context("locate the adaptask binary")?;
    let mut command = match pin {
        Some(core) => {
            let mut c = Command::new("taskset");
            c.arg("-c").arg(core.to_string()).arg(exe);
            c
        }
        None => Command::new(exe),
    };
    let kind = format!("{transport}-{}", wait.as_str());
    command
        .args([
            "bench",
            "sim",
            "--json",
            "--peer",
            &kind,
            "--endpoint",
            endpoint,
        ])
        .stdout(Stdio::null())
        .stderr(Stdio::inherit())
        .spawn()
        .with_context(|| format!("spawn the {kind} peer"))
}

/// Runs as the peer named by `kind` (`ipc-<wait>` or `uds-<wait>`).
pub fn peer(kind: &str, endpoint: &str) -> anyhow::Result<()> {
    let parsed = kind
        .split_once('-')
        .and_then(|(transport, wait)| Some((transport, Wait::parse(wait)?)));
    match parsed {
        Some(("ipc", wait)) => ipc_peer(endpoint, wait),
        Some(("uds", wait)) => uds_peer(endpoint, wait),
        _ => bail!("unknown peer kind `{kind}`"),
    }
}

/// Median of the samples (sorted in place).
pub fn median(samples: &mut [f64]) -> f64 {
    samples.sort_by(f64::total_cmp);
    samples.get(samples.len() / 2).copied().unwrap_or(f64::NAN)
}

fn pong_prefix(prefix: &str) -> String {
    format!("{prefix}-pong")
}

/// The step of the newest world state received, if any arrived.
fn receive_step(link: &mut RobotLink) -> anyhow::Result<Option<u64>> {
    let mut seen = None;
    link.receive_world(|w| seen = Some(w.step))?;
    Ok(seen)
}

/// Publishes `step`, waking the other end when it sleeps on wake-ups.
fn publish_step(link: &SimLink, step: u64, wait: Wait) -> anyhow::Result<()> {
    link.publish_world(|w| w.step = step)?;
    if wait == Wait::Block {
        link.wake()?;
    }
    Ok(())
}

/// Waits for the next world state: sleeps on the wake-up or polls once.
fn pause(link: &mut RobotLink, wait: Wait, sleep: Duration) -> anyhow::Result<()> {
    match wait {
        Wait::Block => {
            link.wait_world(sleep)?;
        }
        Wait::Spin | Wait::Yield => wait.idle(),
    }
    Ok(())
}

/// The iceoryx2 peer: echoes every world state's step on the pong service.
fn ipc_peer(prefix: &str, wait: Wait) -> anyhow::Result<()> {
    let mut ping = RobotLink::ipc(&ServiceNames::new(prefix))?;
    let pong = SimLink::ipc(&ServiceNames::new(&pong_prefix(prefix)))?;
    let mut last_heard = Instant::now();
    loop {
        match receive_step(&mut ping)? {
            Some(STOP) => return Ok(()),
            Some(step) => {
                publish_step(&pong, step, wait)?;
                last_heard = Instant::now();
            }
            None if last_heard.elapsed() > WATCHDOG => bail!("no ping for {WATCHDOG:?}"),
            None => pause(&mut ping, wait, Duration::from_millis(100))?,
        }
    }
}

/// Median one-way iceoryx2 latency in ns over `samples` round trips, both
/// ends waiting as `wait` says; the peer is pinned to `pin` when given.
pub fn ipc_latency(
    prefix: &str,
    samples: usize,
    wait: Wait,
    pin: Option<usize>,
) -> anyhow::Result<f64> {
    let prefix = format!("{prefix}-{}", wait.as_str());
    let ping = SimLink::ipc(&ServiceNames::new(&prefix))?;
    let mut pong = RobotLink::ipc(&ServiceNames::new(&pong_prefix(&prefix)))?;
    let mut child = spawn_peer("ipc", wait, &prefix, pin)?;
    let result = (|| {
        // Handshake: repeat step 0 until it comes back (samples sent before
        // the peer subscribed are lost).
        let started = Instant::now();
        'handshake: loop {
            publish_step(&ping, 0, wait)?;
            let until = Instant::now() + Duration::from_millis(5);
            while Instant::now() < until {
                if receive_step(&mut pong)? == Some(0) {
                    break 'handshake;
                }
                pause(&mut pong, wait, Duration::from_millis(1))?;
                std::thread::yield_now();
            }
            if started.elapsed() > WATCHDOG {
                bail!("the iceoryx2 peer did not answer within {WATCHDOG:?}");
            }
        }
        let warmup = samples / 10;
        let mut rtts = Vec::with_capacity(samples);
        for i in 1..=(samples + warmup) as u64 {
            let t0 = Instant::now();
            publish_step(&ping, i, wait)?;
            while receive_step(&mut pong)? != Some(i) {
                if t0.elapsed() > WATCHDOG {
                    bail!("lost ping {i}");
                }
                pause(&mut pong, wait, WATCHDOG)?;
            }
            if i as usize > warmup {
                rtts.push(t0.elapsed().as_nanos() as f64 / 2.0);
            }
        }
        Ok(median(&mut rtts))
    })();
    let _ = publish_step(&ping, STOP, wait);
    if result.is_err() {
        let _ = child.kill();
    }
    let _ = child.wait();
    result
}

/// Fills `buf` from the stream; `Ok(false)` when the other end closed it.
fn read_full(stream: &mut UnixStream, buf: &mut [u8], wait: Wait) -> std::io::Result<bool> {
    let started = Instant::now();
    let mut filled = 0;
    while filled < buf.len() {
        match stream.read(&mut buf[filled..]) {
            Ok(0) => return Ok(false),
            Ok(n) => filled += n,
            Err(e) if e.kind() == ErrorKind::WouldBlock => {
                if started.elapsed() > WATCHDOG {
                    return Err(ErrorKind::TimedOut.into());
                }
                wait.idle();
            }
            Err(e) if e.kind() == ErrorKind::Interrupted => {}
            Err(e) => return Err(e),
        }
    }
    Ok(true)
}

/// Writes all of `buf`, polling when the socket is non-blocking and full.
fn write_full(stream: &mut UnixStream, buf: &[u8], wait: Wait) -> std::io::Result<()> {
    let started = Instant::now();
    let mut written = 0;
    while written < buf.len() {
        match stream.write(&buf[written..]) {
            Ok(n) => written += n,
            Err(e) if e.kind() == ErrorKind::WouldBlock => {
                if started.elapsed() > WATCHDOG {
                    return Err(ErrorKind::TimedOut.into());
                }
                wait.idle();
            }
            Err(e) if e.kind() == ErrorKind::Interrupted => {}
            Err(e) => return Err(e),
        }
    }
    Ok(())
}

/// Blocking reads with a watchdog, or a non-blocking socket for polling.
fn configure(stream: &UnixStream, wait: Wait) -> std::io::Result<()> {
    match wait {
        Wait::Block => stream.set_read_timeout(Some(WATCHDOG)),
        Wait::Spin | Wait::Yield => stream.set_nonblocking(true),
    }
}

/// The Unix-socket peer: echoes fixed-size messages.
fn uds_peer(path: &str, wait: Wait) -> anyhow::Result<()> {
    let mut stream = UnixStream::connect(path).with_context(|| format!("connect {path}"))?;
    configure(&stream, wait)?;
    let mut buf = vec![0u8; payload_size()];
    loop {
        match read_full(&mut stream, &mut buf, wait) {
            Ok(true) => write_full(&mut stream, &buf, wait)?,
            Ok(false) => return Ok(()), // closed by the bench
            Err(e) => bail!("read a ping: {e}"),
        }
    }
}

/// Median one-way Unix-domain-socket latency in ns for the same payload size,
/// both ends waiting as `wait` says; the peer is pinned to `pin` when given.
pub fn uds_latency(
    dir: &Path,
    samples: usize,
    wait: Wait,
    pin: Option<usize>,
) -> anyhow::Result<f64> {
    let path = dir.join(format!(
        "adaptask-bench-{}-{}.sock",
        std::process::id(),
        wait.as_str()
    ));
    let _ = std::fs::remove_file(&path);
    let listener = UnixListener::bind(&path).with_context(|| format!("bind {}", path.display()))?;
    let path_text = path.to_string_lossy().into_owned();
    let mut child = spawn_peer("uds", wait, &path_text, pin)?;
    let result = (|| {
        let (mut stream, _) = listener.accept().context("accept the peer")?;
        configure(&stream, wait)?;
        let mut buf = vec![0u8; payload_size()];
        let warmup = samples / 10;
        let mut rtts = Vec::with_capacity(samples);
        for i in 0..samples + warmup {
            buf[..8].copy_from_slice(&(i as u64).to_le_bytes());
            let t0 = Instant::now();
            write_full(&mut stream, &buf, wait)?;
            if !read_full(&mut stream, &mut buf, wait)? {
                bail!("the socket peer closed the connection");
            }
            if i >= warmup {
                rtts.push(t0.elapsed().as_nanos() as f64 / 2.0);
            }
        }
        Ok(median(&mut rtts))
    })();
    if result.is_err() {
        let _ = child.kill();
    }
    drop(listener);
    let _ = child.wait();
    let _ = std::fs::remove_file(&path);
    result
}
