//! A small delaying TCP proxy: a link with latency and loss, for machines
//! without `tc netem`.
//!
//! Each accepted connection is relayed to the target, each direction by a
//! reader and a writer thread: every chunk read (one `read`, up to 16 KiB)
//! is written [`Impairment::delay`] after it was read.
//!
//! **Loss on a byte stream (decision).** The proxy sees TCP's byte stream,
//! not packets, so it cannot drop anything: dropped bytes would corrupt the
//! stream and Zenoh would close the link, which is not what a lossy link
//! does to a TCP connection. On a real link TCP retransmits a lost segment
//! after a retransmission timeout and its receiver holds back everything
//! behind it meanwhile. The proxy emulates loss the way the application on
//! top of TCP experiences it: a chunk is "lost" with probability
//! [`Impairment::loss`] (a seeded ChaCha8 stream per direction of each
//! connection) and then written [`Impairment::retransmit`] later (200 ms,
//! Linux's minimum RTO), and order is kept: no chunk is written before the
//! one read before it, so the chunks behind a lost one wait too
//! (head-of-line blocking). Which chunks are lost depends on how the
//! stream is cut into reads, so the seed fixes the draws, not the bytes.

use std::io::{Read as _, Write as _};
use std::net::{Shutdown, SocketAddr, TcpListener, TcpStream};
use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::mpsc;
use std::time::{Duration, Instant};

use rand::{Rng as _, SeedableRng as _};
use rand_chacha::ChaCha8Rng;

/// What the proxy does to the link.
#[derive(Debug, Clone, Copy)]
pub struct Impairment {
    /// One-way latency, added to every chunk.
    pub delay: Duration,
    /// The share of chunks that are "lost" (0 to 1).
    pub loss: f64,
    /// How much later a lost chunk arrives (a retransmission timeout).
    pub retransmit: Duration,
    /// The seed of the loss draws.
    pub seed: u64,
}

/// What the proxy relayed.
#[derive(Debug, Default)]
pub struct Stats {
    /// Connections accepted.
    pub connections: AtomicU64,
    /// Chunks relayed, both directions.
    pub chunks: AtomicU64,
    /// Chunks held back as lost.
    pub lost: AtomicU64,
}

impl std::fmt::Display for Stats {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} connections, {} chunks, {} lost",
            self.connections.load(Ordering::Relaxed),
            self.chunks.load(Ordering::Relaxed),
            self.lost.load(Ordering::Relaxed)
        )
    }
}

/// Accepts connections on `listener` for ever, relaying each to `target`.
pub fn serve(listener: TcpListener, target: SocketAddr, impairment: Impairment, stats: Arc<Stats>) {
    for (index, client) in listener.incoming().enumerate() {
        let Ok(client) = client else { continue };
        stats.connections.fetch_add(1, Ordering::Relaxed);
        let stats = stats.clone();
        std::thread::spawn(move || relay(client, target, impairment, index as u64, stats));
    }
}

/// Relays one connection both ways.
fn relay(
    client: TcpStream,
    target: SocketAddr,
    impairment: Impairment,
    index: u64,
    stats: Arc<Stats>,
) {
    let Ok(server) = TcpStream::connect(target) else {
        let _ = client.shutdown(Shutdown::Both);
        return;
    };
    for stream in [&client, &server] {
        let _ = stream.set_nodelay(true);
    }
    let (Ok(client2), Ok(server2)) = (client.try_clone(), server.try_clone()) else {
        return;
    };
    let seed = impairment.seed.wrapping_add(index.wrapping_mul(2));
    let up_stats = stats.clone();
    let up = std::thread::spawn(move || pipe(client, server, impairment, seed, &up_stats));
    pipe(server2, client2, impairment, seed.wrapping_add(1), &stats);
    let _ = up.join();
}

/// Copies `from` to `to`, each chunk delayed (and some held back as lost),
/// in order; then closes `to` for writing.
fn pipe(mut from: TcpStream, mut to: TcpStream, impairment: Impairment, seed: u64, stats: &Stats) {
    let (chunks, due) = mpsc::channel::<(Instant, Vec<u8>)>();
    let Ok(reader_end) = from.try_clone() else {
        return;
    };
    let writer = std::thread::spawn(move || {
        for (at, chunk) in due {
            if let Some(wait) = at.checked_duration_since(Instant::now()) {
                std::thread::sleep(wait);
            }
            if to.write_all(&chunk).is_err() {
                break;
            }
        }
        // The other side went away or the stream ended: pass it on.
        let _ = to.shutdown(Shutdown::Write);
        let _ = reader_end.shutdown(Shutdown::Read);
    });
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut last = Instant::now();
    let mut buffer = vec![0u8; 16 << 10];
    loop {
        let n = match from.read(&mut buffer) {
            Ok(0) | Err(_) => break,
            Ok(n) => n,
        };
        let mut at = Instant::now() + impairment.delay;
        if rng.random_bool(impairment.loss) {
            at += impairment.retransmit;
            stats.lost.fetch_add(1, Ordering::Relaxed);
        }
        // In order: never before the chunk read before this one.
        at = at.max(last);
        last = at;
        stats.chunks.fetch_add(1, Ordering::Relaxed);
        if chunks.send((at, buffer[..n].to_vec())).is_err() {
            break;
        }
    }
    drop(chunks);
    let _ = writer.join();
}
