//! [`ControlServer`]: the control socket, served by a tokio task that reads
//! one request line per connection, reads the files it names, hands the
//! driver a [`ControlCall`] through [`ControlCalls`] and writes the reply.
//!
//! The driver (tick-driven) takes pending calls without blocking
//! ([`ControlCalls::try_next`]) or waits up to its tick period
//! ([`ControlCalls::next_timeout`]) and answers through the [`Responder`].

use std::fs;
use std::os::unix::fs::PermissionsExt;
use std::path::{Path, PathBuf};
use std::sync::mpsc;
use std::time::Duration;

use tokio::io::{AsyncBufReadExt, AsyncReadExt, AsyncWriteExt, BufReader};
use tokio::net::{UnixListener, UnixStream};
use tokio::sync::oneshot;

use super::rundir::{create_private_dir, current_uid, socket_in};
use super::{ControlCall, ControlError, ControlReply, ControlRequest, client};
use crate::deploy::DeployRequest;

/// The longest request line read (a request names files; it never carries them).
const MAX_REQUEST_BYTES: u64 = 1 << 20;

/// A call taken from the socket, and where its reply goes.
type Pending = (ControlCall, Responder);

/// The control socket of one run. Dropping it stops serving and removes
/// the socket file and (when empty) the run directory.
#[derive(Debug)]
pub struct ControlServer {
    dir: PathBuf,
    socket: PathBuf,
    task: tokio::task::JoinHandle<()>,
}

/// The calls the server has read, for the driver to answer.
#[derive(Debug)]
pub struct ControlCalls {
    rx: mpsc::Receiver<Pending>,
    tx: mpsc::Sender<Pending>,
}

/// Hands the driver calls from elsewhere than the socket (the dashboard's
/// HTTP API): they are answered in turn with the socket's.
#[derive(Debug, Clone)]
pub struct CallSubmitter {
    tx: mpsc::Sender<Pending>,
}

impl CallSubmitter {
    /// Queues `call`; the receiver gets the reply, or an error if the
    /// driver went away without answering.
    pub fn submit(&self, call: ControlCall) -> oneshot::Receiver<ControlReply> {
        let (tx, rx) = oneshot::channel();
        // A driver that went away drops the responder: the receiver says so.
        let _ = self.tx.send((call, Responder { tx }));
        rx
    }
}

/// Where the reply to one call goes.
#[derive(Debug)]
pub struct Responder {
    tx: oneshot::Sender<ControlReply>,
}

impl Responder {
    /// Sends the reply (a caller that went away is ignored).
    pub fn reply(self, reply: ControlReply) {
        let _ = self.tx.send(reply);
    }
}

impl ControlCalls {
    /// Calls with no socket behind them, for a run whose control endpoint
    /// could not start: only [`ControlCalls::submitter`]s feed them.
    pub fn standalone() -> ControlCalls {
        let (tx, rx) = mpsc::channel();
        ControlCalls { rx, tx }
    }

    /// A handle that queues calls to be answered with these.
    pub fn submitter(&self) -> CallSubmitter {
        CallSubmitter {
            tx: self.tx.clone(),
        }
    }

    /// The next pending call, if any, without blocking.
    pub fn try_next(&self) -> Option<Pending> {
        self.rx.try_recv().ok()
    }

    /// The next call, waiting at most `timeout`.
    pub fn next_timeout(&self, timeout: Duration) -> Option<Pending> {
        self.rx.recv_timeout(timeout).ok()
    }
}

impl ControlServer {
    /// Creates the run directory `dir` (mode 0700), replaces a stale socket
    /// (one nobody listens on), binds `dir/control.sock` (mode 0600) and
    /// serves it on the current tokio runtime. A socket with a live listener
    /// is [`ControlError::AlreadyRunning`]. Must be called within a tokio runtime.
    pub fn start(dir: &Path) -> Result<(ControlServer, ControlCalls), ControlError> {
        let runtime = tokio::runtime::Handle::try_current().map_err(|_| ControlError::NoRuntime)?;
        create_private_dir(dir)?;
        let socket = socket_in(dir);
        if fs::symlink_metadata(&socket).is_ok() {
            if client::is_live(&socket) {
                return Err(ControlError::AlreadyRunning {
                    mission: dir.file_name().map_or_else(
                        || dir.display().to_string(),
                        |n| n.to_string_lossy().into_owned(),
                    ),
                    socket,
                });
            }
            fs::remove_file(&socket).map_err(|source| ControlError::Io {
                path: socket.clone(),
                what: "removing the stale socket",
                source,
            })?;
        }
        let listener = {
            let _entered = runtime.enter();
            UnixListener::bind(&socket)
        }
        .map_err(|source| ControlError::Io {
            path: socket.clone(),
            what: "binding the control socket",
            source,
        })?;
        if let Err(source) = fs::set_permissions(&socket, fs::Permissions::from_mode(0o600)) {
            let _ = fs::remove_file(&socket);
            return Err(ControlError::Io {
                path: socket,
                what: "making the control socket private",
                source,
            });
        }
        let uid = current_uid()?;
        let (tx, rx) = mpsc::channel();
        let task = runtime.spawn(accept(listener, tx.clone(), uid));
        tracing::info!(socket = %socket.display(), "control endpoint listening");
        Ok((
            ControlServer {
                dir: dir.to_path_buf(),
                socket,
                task,
            },
            ControlCalls { rx, tx },
        ))
    }

    /// The socket's path.
    pub fn socket(&self) -> &Path {
        &self.socket
    }

    /// The run directory.
    pub fn dir(&self) -> &Path {
        &self.dir
    }
}

impl Drop for ControlServer {
    fn drop(&mut self) {
        self.task.abort();
        let _ = fs::remove_file(&self.socket);
        let _ = fs::remove_dir(&self.dir);
    }
}

async fn accept(listener: UnixListener, tx: mpsc::Sender<Pending>, uid: u32) {
    loop {
        match listener.accept().await {
            Ok((stream, _)) => match stream.peer_cred() {
                Ok(cred) if cred.uid() == uid => {
                    tokio::spawn(serve(stream, tx.clone()));
                }
                Ok(cred) => tracing::warn!(
                    peer_uid = cred.uid(),
                    "control connection from another user refused"
                ),
                Err(error) => {
                    tracing::warn!(%error, "control connection without credentials refused")
                }
            },
            Err(error) => {
                tracing::warn!(%error, "control socket accept failed");
                tokio::time::sleep(Duration::from_millis(50)).await;
            }
        }
    }
}

/// One connection: one request line, one reply line.
async fn serve(stream: UnixStream, tx: mpsc::Sender<Pending>) {
    let (read, mut write) = stream.into_split();
    let mut reader = BufReader::new(read.take(MAX_REQUEST_BYTES));
    let mut line = String::new();
    match reader.read_line(&mut line).await {
        // A liveness probe connects and closes.
        Ok(0) | Err(_) => return,
        Ok(_) => {}
    }
    let reply = answer(&line, &tx).await;
    let mut text = serde_json::to_string(&reply).unwrap_or_else(|error| {
        format!(r#"{{"reply":"error","message":"cannot encode the reply: {error}"}}"#)
    });
    text.push('\n');
    let _ = write.write_all(text.as_bytes()).await;
    let _ = write.shutdown().await;
}

async fn answer(line: &str, tx: &mpsc::Sender<Pending>) -> ControlReply {
    let error = |message: String| ControlReply::Error { message };
    let request: ControlRequest = match serde_json::from_str(line.trim()) {
        Ok(request) => request,
        Err(e) => return error(format!("not a control request: {e}")),
    };
    let call = match resolve(request).await {
        Ok(call) => call,
        Err(message) => return error(message),
    };
    let (reply_tx, reply_rx) = oneshot::channel();
    if tx.send((call, Responder { tx: reply_tx })).is_err() {
        return error("the run is ending; nothing changed".to_string());
    }
    reply_rx
        .await
        .unwrap_or_else(|_| error("the run ended before answering; nothing changed".to_string()))
}

/// Reads the files a request names.
async fn resolve(request: ControlRequest) -> Result<ControlCall, String> {
    match request {
        ControlRequest::Deploy {
            alternative,
            plugins,
        } => {
            absolute(&alternative)?;
            let yaml = tokio::fs::read_to_string(&alternative).await.map_err(|e| {
                format!(
                    "{}: cannot read the alternative: {e}",
                    alternative.display()
                )
            })?;
            let mut given = Vec::with_capacity(plugins.len());
            for path in plugins {
                absolute(&path)?;
                let name = path
                    .file_stem()
                    .and_then(|s| s.to_str())
                    .ok_or_else(|| format!("{}: a plugin file needs a name", path.display()))?
                    .to_string();
                let bytes = tokio::fs::read(&path)
                    .await
                    .map_err(|e| format!("{}: cannot read the plugin: {e}", path.display()))?;
                given.push((name, bytes));
            }
            Ok(ControlCall::Deploy(DeployRequest {
                path: alternative,
                yaml,
                plugins: given,
            }))
        }
        ControlRequest::Retract { alternative } => Ok(ControlCall::Retract(alternative)),
        ControlRequest::Status => Ok(ControlCall::Status),
    }
}

fn absolute(path: &Path) -> Result<(), String> {
    if path.is_absolute() {
        Ok(())
    } else {
        Err(format!(
            "{}: the control endpoint takes absolute paths",
            path.display()
        ))
    }
}
