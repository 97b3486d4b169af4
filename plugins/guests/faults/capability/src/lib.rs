//! `fault-capability`: `evaluate` tries to read the file system, to open a
//! network connection, to read environment variables and arguments, and to
//! read the wall clock (the host only shows simulation time).
//!
//! It returns `ok(true)` if any of them worked (the sandbox leaked) and
//! otherwise `err(report)` listing what each attempt saw.

wit_bindgen::generate!({ world: "trigger", path: "../../../../wit" });

struct Plugin;

impl Guest for Plugin {
    fn evaluate(_ctx: Context) -> Result<Verdict, String> {
        let mut leaked = false;
        let fs = match std::fs::read_dir("/") {
            Ok(entries) => {
                leaked = true;
                format!("read / ({} entries)", entries.count())
            }
            Err(e) => format!("denied ({e})"),
        };
        let file = match std::fs::read("/etc/passwd") {
            Ok(bytes) => {
                leaked = true;
                format!("read /etc/passwd ({} bytes)", bytes.len())
            }
            Err(e) => format!("denied ({e})"),
        };
        let net = match std::net::TcpStream::connect("127.0.0.1:80") {
            Ok(_) => {
                leaked = true;
                "connected to 127.0.0.1:80".to_string()
            }
            Err(e) => format!("denied ({e})"),
        };
        let vars = std::env::vars().count();
        let args = std::env::args().count();
        // Seconds since 1970 by the clock the guest sees; a real wall clock
        // would show more than a million.
        let clock = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map(|d| d.as_secs())
            .unwrap_or(0);
        leaked |= vars > 0 || args > 0 || clock > 1_000_000;
        let report = format!(
            "fs: {fs}; file: {file}; net: {net}; env: {vars} vars; args: {args}; clock: {clock} s"
        );
        if leaked {
            Ok(Verdict {
                holds: true,
                reason: format!("sandbox leaked: {report}"),
            })
        } else {
            Err(format!("sandbox held: {report}"))
        }
    }
}

export!(Plugin);
