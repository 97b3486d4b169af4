//! Ending quietly when the reader of stdout (or stderr) goes away, as in
//! `adaptask status | head`: Rust ignores SIGPIPE, so a write to a closed
//! pipe fails with `BrokenPipe`, and `println!` panics on it. Every command
//! ends then, silently and with success (exit code 0), as ripgrep does: the
//! reader has all it asked for.
//!
//! SIGPIPE is not reset to its default instead: `adaptask run` serves the
//! control socket, and a client that hangs up mid-answer would then kill
//! the run.
//!
//! Three paths lead here: a `print!` / `println!` (`eprint!`) that panics
//! (the panic hook), an error of a command whose chain holds a `BrokenPipe`
//! I/O error (`main`), and the run's live log written to stdout ([`Stdout`]).

use std::io::Write;
use std::process::ExitCode;

/// The exit code of a command whose output pipe was closed.
pub const EXIT: ExitCode = ExitCode::SUCCESS;

/// Installs the panic hook that ends the process quietly when the panic is
/// a failed print to a closed stdout or stderr; any other panic is reported
/// as before.
pub fn end_quietly_on_closed_pipes() {
    let report = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        let payload = info.payload();
        let message = payload
            .downcast_ref::<String>()
            .map(String::as_str)
            .or_else(|| payload.downcast_ref::<&str>().copied())
            .unwrap_or_default();
        if is_failed_print_to_closed_pipe(message) {
            end();
        }
        report(info);
    }));
}

/// Whether a panic message is std's failed print to a closed pipe
/// (`failed printing to stdout: Broken pipe (os error 32)`).
fn is_failed_print_to_closed_pipe(message: &str) -> bool {
    let broken = std::io::Error::from(std::io::ErrorKind::BrokenPipe).to_string();
    let os = std::io::Error::from_raw_os_error(32).to_string();
    (message.starts_with("failed printing to stdout")
        || message.starts_with("failed printing to stderr"))
        && (message.contains(&broken) || message.contains(&os))
}

/// Whether a command's error is (caused by) writing to a closed pipe.
pub fn is_closed_pipe(err: &anyhow::Error) -> bool {
    err.chain().any(|cause| {
        cause
            .downcast_ref::<std::io::Error>()
            .is_some_and(|e| e.kind() == std::io::ErrorKind::BrokenPipe)
    })
}

/// Ends the process now, with [`EXIT`].
fn end() -> ! {
    std::process::exit(0)
}

/// stdout for the run's live log: a write to a closed pipe ends the process
/// quietly (the log is all `adaptask run` shows, so nobody reads the run
/// any more).
#[derive(Debug, Clone, Copy)]
pub struct Stdout;

impl Write for Stdout {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        quiet(std::io::stdout().write(buf))
    }

    fn write_all(&mut self, buf: &[u8]) -> std::io::Result<()> {
        quiet(std::io::stdout().write_all(buf))
    }

    fn flush(&mut self) -> std::io::Result<()> {
        quiet(std::io::stdout().flush())
    }
}

fn quiet<T>(result: std::io::Result<T>) -> std::io::Result<T> {
    match result {
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => end(),
        other => other,
    }
}

impl<'a> tracing_subscriber::fmt::MakeWriter<'a> for Stdout {
    type Writer = Stdout;

    fn make_writer(&'a self) -> Self::Writer {
        *self
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_failed_print_panic_is_recognised() {
        assert!(is_failed_print_to_closed_pipe(
            "failed printing to stdout: Broken pipe (os error 32)"
        ));
        assert!(is_failed_print_to_closed_pipe(
            "failed printing to stderr: Broken pipe (os error 32)"
        ));
        assert!(!is_failed_print_to_closed_pipe(
            "failed printing to stdout: No space left on device (os error 28)"
        ));
        assert!(!is_failed_print_to_closed_pipe("index out of bounds"));
    }

    #[test]
    fn a_broken_pipe_anywhere_in_the_chain_is_a_closed_pipe() {
        let io = std::io::Error::from(std::io::ErrorKind::BrokenPipe);
        let err = anyhow::Error::from(io).context("cannot write the table");
        assert!(is_closed_pipe(&err));
        assert!(!is_closed_pipe(&anyhow::anyhow!("something else")));
    }
}
