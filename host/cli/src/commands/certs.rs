//! `adaptask certs init DIR` / `adaptask certs issue DIR --name NAME
//! [--operator]`: a mission's CA and its participants' keys and
//! certificates (`adaptask_zenoh::certs`), for `--certs DIR` of the
//! coordinator, the simulator, robots and operators. Nothing is ever
//! overwritten.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use adaptask_zenoh::certs::{self, Role};

/// Arguments of `adaptask certs`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, clap::Subcommand)]
enum Command {
    /// Make a mission CA in DIR: ca.pem (its certificate, for every host)
    /// and ca.key (its private key, mode 0600, for this host only).
    Init {
        /// The certificates directory (created if missing).
        dir: PathBuf,
    },
    /// Make a participant's key and certificate, signed by DIR's CA:
    /// DIR/NAME.pem and DIR/NAME.key (mode 0600).
    Issue {
        /// The certificates directory holding the mission CA.
        dir: PathBuf,
        /// The participant: a robot's id, `coordinator`, `simulator` or an
        /// operator's name (its certificate's common name).
        #[arg(long)]
        name: String,
        /// An operator's certificate (OU=operator): it may deploy and
        /// retract through the coordinator that names it with --operator.
        #[arg(long)]
        operator: bool,
    },
}

/// Runs `adaptask certs`.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    match args.command {
        Command::Init { dir } => init(&dir),
        Command::Issue {
            dir,
            name,
            operator,
        } => issue(&dir, &name, operator),
    }
}

fn init(dir: &Path) -> anyhow::Result<ExitCode> {
    let written = certs::init(dir)?;
    println!(
        "wrote {} (the mission CA's certificate: copy it to every host)",
        written.certificate.display()
    );
    println!(
        "wrote {} (its private key, mode 0600: it stays on this host, never copy it)",
        written.key.display()
    );
    let d = dir.display();
    println!(
        "next: `adaptask certs issue {d} --name coordinator`, `--name simulator`, `--name ID` for each robot, `--name NAME --operator` for each operator"
    );
    Ok(ExitCode::SUCCESS)
}

fn issue(dir: &Path, name: &str, operator: bool) -> anyhow::Result<ExitCode> {
    let role = if operator {
        Role::Operator
    } else {
        Role::Participant
    };
    let written = certs::issue(dir, name, role)?;
    let marked = match role {
        Role::Operator => format!(", OU={}", certs::OPERATOR_UNIT),
        Role::Participant => String::new(),
    };
    println!(
        "wrote {} (the certificate of `{name}`: CN={name}{marked}, role {role})",
        written.certificate.display()
    );
    println!(
        "wrote {} (its private key, mode 0600)",
        written.key.display()
    );
    println!(
        "copy to {name}'s host, into the directory it is given as --certs: {}, {}, {} (never {})",
        dir.join(certs::CA_CERTIFICATE).display(),
        written.certificate.display(),
        written.key.display(),
        certs::CA_KEY
    );
    Ok(ExitCode::SUCCESS)
}
