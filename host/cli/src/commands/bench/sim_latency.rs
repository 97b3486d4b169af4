//! One-way world-state latency between two processes: iceoryx2 against a Unix
//! domain socket carrying a payload of the same size, both as ping-pong
//! (round trip / 2) with the peer being this binary (`adaptask bench sim --peer ...`).

use std::io::{Read, Write};
use std::os::unix::net::{UnixListener, UnixStream};
use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use adaptask_sim_ipc::{RobotLink, ServiceNames, SimLink, WorldState};
use anyhow::{Context, bail};

/// The step value that tells an iceoryx2 peer to stop.
const STOP: u64 = u64::MAX;
/// A peer that hears nothing for this long exits.
const PEER_WATCHDOG: Duration = Duration::from_secs(30);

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

/// Spawns `adaptask bench sim --peer <kind> --endpoint <endpoint>`, pinned to `core` when `pin`.
pub fn spawn_peer(kind: &str, endpoint: &str, pin: Option<usize>) -> anyhow::Result<Child> {
    let exe = std::env::current_exe().context("locate the adaptask binary")?;
    let mut command = match pin {
        Some(core) => {
            let mut c = Command::new("taskset");
            c.arg("-c").arg(core.to_string()).arg(exe);
            c
        }
        None => Command::new(exe),
    };
    command
        .args([
            "bench",
            "sim",
            "--json",
            "--peer",
            kind,
            "--endpoint",
            endpoint,
        ])
        .stdout(Stdio::null())
        .stderr(Stdio::inherit())
        .spawn()
        .with_context(|| format!("spawn the {kind} peer"))
}

/// Median of the samples (sorted in place).
pub fn median(samples: &mut [f64]) -> f64 {
    samples.sort_by(f64::total_cmp);
    samples.get(samples.len() / 2).copied().unwrap_or(f64::NAN)
}

fn pong_prefix(prefix: &str) -> String {
    format!("{prefix}-pong")
}

/// The iceoryx2 peer: echoes every world state's step on the pong service, busy-polling.
pub fn ipc_peer(prefix: &str) -> anyhow::Result<()> {
    let mut ping = RobotLink::ipc(&ServiceNames::new(prefix))?;
    let pong = SimLink::ipc(&ServiceNames::new(&pong_prefix(prefix)))?;
    let mut last_heard = Instant::now();
    loop {
        let mut seen = None;
        ping.receive_world(|w| seen = Some(w.step))?;
        match seen {
            Some(STOP) => return Ok(()),
            Some(step) => {
                pong.publish_world(|w| w.step = step)?;
                last_heard = Instant::now();
            }
            None if last_heard.elapsed() > PEER_WATCHDOG => bail!("no ping for {PEER_WATCHDOG:?}"),
            None => std::hint::spin_loop(),
        }
    }
}

/// The Unix-socket peer: echoes fixed-size messages.
pub fn uds_peer(path: &str) -> anyhow::Result<()> {
    let mut stream = UnixStream::connect(path).with_context(|| format!("connect {path}"))?;
    stream.set_read_timeout(Some(PEER_WATCHDOG))?;
    let mut buf = vec![0u8; payload_size()];
    loop {
        if stream.read_exact(&mut buf).is_err() {
            return Ok(()); // closed by the bench
        }
        stream.write_all(&buf)?;
    }
}

/// Median one-way iceoryx2 latency in ns over `samples` round trips.
pub fn ipc_latency(prefix: &str, samples: usize, pin: bool) -> anyhow::Result<f64> {
    let ping = SimLink::ipc(&ServiceNames::new(prefix))?;
    let mut pong = RobotLink::ipc(&ServiceNames::new(&pong_prefix(prefix)))?;
    let mut child = spawn_peer("ipc", prefix, pin.then_some(1))?;
    let result = (|| {
        // Handshake: repeat step 0 until it comes back (samples sent before the peer subscribed are lost).
        let started = Instant::now();
        'handshake: loop {
            ping.publish_world(|w| w.step = 0)?;
            let until = Instant::now() + Duration::from_millis(5);
            while Instant::now() < until {
                let mut back = false;
                pong.receive_world(|w| back |= w.step == 0)?;
                if back {
                    break 'handshake;
                }
                std::thread::yield_now();
            }
            if started.elapsed() > Duration::from_secs(30) {
                bail!("the iceoryx2 peer did not answer within 30 s");
            }
        }
        let warmup = samples / 10;
        let mut rtts = Vec::with_capacity(samples);
        for i in 1..=(samples + warmup) as u64 {
            let t0 = Instant::now();
            ping.publish_world(|w| w.step = i)?;
            let mut back = false;
            while !back {
                pong.receive_world(|w| back |= w.step == i)?;
                if !back {
                    if t0.elapsed() > Duration::from_secs(10) {
                        bail!("lost ping {i}");
                    }
                    std::hint::spin_loop();
                }
            }
            if i as usize > warmup {
                rtts.push(t0.elapsed().as_nanos() as f64 / 2.0);
            }
        }
        Ok(median(&mut rtts))
    })();
    let _ = ping.publish_world(|w| w.step = STOP);
    if result.is_err() {
        let _ = child.kill();
    }
    let _ = child.wait();
    result
}

/// Median one-way Unix-domain-socket latency in ns for the same payload size.
pub fn uds_latency(dir: &Path, samples: usize, pin: bool) -> anyhow::Result<f64> {
    let path = dir.join(format!("adaptask-bench-{}.sock", std::process::id()));
    let _ = std::fs::remove_file(&path);
    let listener = UnixListener::bind(&path).with_context(|| format!("bind {}", path.display()))?;
    let path_text = path.to_string_lossy().into_owned();
    let mut child = spawn_peer("uds", &path_text, pin.then_some(1))?;
    let result = (|| {
        let (mut stream, _) = listener.accept().context("accept the peer")?;
        stream.set_read_timeout(Some(Duration::from_secs(10)))?;
        let mut buf = vec![0u8; payload_size()];
        let warmup = samples / 10;
        let mut rtts = Vec::with_capacity(samples);
        for i in 0..samples + warmup {
            buf[..8].copy_from_slice(&(i as u64).to_le_bytes());
            let t0 = Instant::now();
            stream.write_all(&buf)?;
            stream.read_exact(&mut buf)?;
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
