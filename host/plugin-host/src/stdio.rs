//! The guest's stdout and stderr, forwarded line by line to `tracing`; the
//! last lines of stderr are kept so a trap can quote the guest's panic message.

use std::pin::Pin;
use std::sync::{Arc, Mutex, PoisonError};
use std::task::{Context, Poll};

use bytes::Bytes;
use wasmtime_wasi::cli::{IsTerminal, StdoutStream};
use wasmtime_wasi::p2::{OutputStream, Pollable, StreamResult};

/// Longest line forwarded; longer output is cut into pieces of this size.
const MAX_LINE: usize = 1024;
/// How much of the latest stderr output is kept for error messages.
const TAIL: usize = 2048;

/// Which stream.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Stream {
    Stdout,
    Stderr,
}

/// One plugin instance's stream: a line buffer, the kept tail of stderr.
#[derive(Debug, Clone)]
pub(crate) struct TracingPipe {
    plugin: Arc<str>,
    stream: Stream,
    line: Arc<Mutex<Vec<u8>>>,
    tail: Arc<Mutex<String>>,
}

impl TracingPipe {
    pub(crate) fn new(plugin: Arc<str>, stream: Stream) -> Self {
        Self {
            plugin,
            stream,
            line: Arc::default(),
            tail: Arc::default(),
        }
    }

    /// The latest output (stderr: the panic message of a trapped guest), trimmed.
    pub(crate) fn take_tail(&self) -> String {
        self.flush_line();
        let mut tail = self.tail.lock().unwrap_or_else(PoisonError::into_inner);
        std::mem::take(&mut *tail).trim().to_string()
    }

    fn write_bytes(&self, bytes: &[u8]) {
        let mut line = self.line.lock().unwrap_or_else(PoisonError::into_inner);
        for &b in bytes {
            if b == b'\n' || line.len() >= MAX_LINE {
                let text = String::from_utf8_lossy(&line).into_owned();
                line.clear();
                self.emit(text);
                if b == b'\n' {
                    continue;
                }
            }
            line.push(b);
        }
    }

    fn flush_line(&self) {
        let mut line = self.line.lock().unwrap_or_else(PoisonError::into_inner);
        if !line.is_empty() {
            let text = String::from_utf8_lossy(&line).into_owned();
            line.clear();
            drop(line);
            self.emit(text);
        }
    }

    fn emit(&self, text: String) {
        if text.trim().is_empty() {
            return;
        }
        match self.stream {
            Stream::Stdout => tracing::info!(plugin = %self.plugin, "stdout: {text}"),
            Stream::Stderr => {
                tracing::warn!(plugin = %self.plugin, "stderr: {text}");
                let mut tail = self.tail.lock().unwrap_or_else(PoisonError::into_inner);
                tail.push_str(&text);
                tail.push('\n');
                if tail.len() > TAIL {
                    let mut cut = tail.len() - TAIL;
                    while !tail.is_char_boundary(cut) {
                        cut += 1;
                    }
                    tail.drain(..cut);
                }
            }
        }
    }
}

impl IsTerminal for TracingPipe {
    fn is_terminal(&self) -> bool {
        false
    }
}

impl StdoutStream for TracingPipe {
    fn p2_stream(&self) -> Box<dyn OutputStream> {
        Box::new(self.clone())
    }
    fn async_stream(&self) -> Box<dyn tokio::io::AsyncWrite + Send + Sync> {
        Box::new(self.clone())
    }
}

impl OutputStream for TracingPipe {
    fn write(&mut self, bytes: Bytes) -> StreamResult<()> {
        self.write_bytes(&bytes);
        Ok(())
    }
    fn flush(&mut self) -> StreamResult<()> {
        Ok(())
    }
    fn check_write(&mut self) -> StreamResult<usize> {
        Ok(64 * 1024)
    }
}

#[async_trait::async_trait]
impl Pollable for TracingPipe {
    async fn ready(&mut self) {}
}

impl tokio::io::AsyncWrite for TracingPipe {
    fn poll_write(
        self: Pin<&mut Self>,
        _cx: &mut Context<'_>,
        buf: &[u8],
    ) -> Poll<std::io::Result<usize>> {
        self.write_bytes(buf);
        Poll::Ready(Ok(buf.len()))
    }
    fn poll_flush(self: Pin<&mut Self>, _cx: &mut Context<'_>) -> Poll<std::io::Result<()>> {
        Poll::Ready(Ok(()))
    }
    fn poll_shutdown(self: Pin<&mut Self>, _cx: &mut Context<'_>) -> Poll<std::io::Result<()>> {
        Poll::Ready(Ok(()))
    }
}
