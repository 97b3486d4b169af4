//! The blocking client the CLI uses: [`call`] a run's socket, and
//! [`find_socket`] the run to call.

use std::io::{BufRead, BufReader, Write};
use std::os::unix::net::UnixStream;
use std::path::{Path, PathBuf};
use std::time::Duration;

use super::rundir::{SOCKET_NAME, dir_name, run_root};
use super::{ControlError, ControlReply, ControlRequest};

/// The watchdog of a call: a deploy compiles its plugins, which takes at
/// most seconds; a run that does not answer in this time is reported.
pub const CALL_TIMEOUT: Duration = Duration::from_secs(120);

/// Sends `request` to the run at `socket` and returns its reply (within [`CALL_TIMEOUT`]).
pub fn call(socket: &Path, request: &ControlRequest) -> Result<ControlReply, ControlError> {
    call_with_timeout(socket, request, CALL_TIMEOUT)
}

/// [`call`] with another watchdog.
pub fn call_with_timeout(
    socket: &Path,
    request: &ControlRequest,
    timeout: Duration,
) -> Result<ControlReply, ControlError> {
    let protocol = |reason: String| ControlError::Protocol {
        socket: socket.to_path_buf(),
        reason,
    };
    let io = |what: &'static str| {
        move |source: std::io::Error| {
            if matches!(
                source.kind(),
                std::io::ErrorKind::WouldBlock | std::io::ErrorKind::TimedOut
            ) {
                ControlError::Timeout {
                    socket: socket.to_path_buf(),
                    after: timeout,
                }
            } else {
                ControlError::Io {
                    path: socket.to_path_buf(),
                    what,
                    source,
                }
            }
        }
    };
    let mut stream = UnixStream::connect(socket).map_err(|source| ControlError::Connect {
        socket: socket.to_path_buf(),
        source,
    })?;
    stream
        .set_read_timeout(Some(timeout))
        .and_then(|()| stream.set_write_timeout(Some(timeout)))
        .map_err(io("setting the watchdog"))?;
    let mut line = serde_json::to_string(request).map_err(|e| protocol(e.to_string()))?;
    line.push('\n');
    stream
        .write_all(line.as_bytes())
        .map_err(io("sending the request"))?;
    let mut answer = String::new();
    let read = BufReader::new(stream)
        .read_line(&mut answer)
        .map_err(io("reading the reply"))?;
    if read == 0 {
        return Err(protocol(
            "it closed the connection without answering".to_string(),
        ));
    }
    serde_json::from_str(answer.trim()).map_err(|e| protocol(format!("{e}: {answer}")))
}

/// Whether something listens on `socket`.
pub fn is_live(socket: &Path) -> bool {
    UnixStream::connect(socket).is_ok()
}

/// The socket of the run of `mission`, or — without a name — of the only
/// running mission (in the default run root, see [`super::rundir`]).
pub fn find_socket(mission: Option<&str>) -> Result<PathBuf, ControlError> {
    find_socket_in(&run_root()?, mission)
}

/// [`find_socket`] among the run directories under `root`.
pub fn find_socket_in(root: &Path, mission: Option<&str>) -> Result<PathBuf, ControlError> {
    if let Some(mission) = mission {
        let socket = root.join(dir_name(mission)).join(SOCKET_NAME);
        return if is_live(&socket) {
            Ok(socket)
        } else {
            Err(ControlError::NoRun {
                mission: mission.to_string(),
                socket,
            })
        };
    }
    let mut live: Vec<(String, PathBuf)> = Vec::new();
    if let Ok(entries) = std::fs::read_dir(root) {
        for entry in entries.flatten() {
            let socket = entry.path().join(SOCKET_NAME);
            if is_live(&socket) {
                live.push((entry.file_name().to_string_lossy().into_owned(), socket));
            }
        }
    }
    live.sort();
    match live.len() {
        0 => Err(ControlError::NoMission {
            root: root.to_path_buf(),
        }),
        1 => Ok(live.remove(0).1),
        _ => Err(ControlError::SeveralMissions {
            missions: live.into_iter().map(|(name, _)| name).collect(),
        }),
    }
}
