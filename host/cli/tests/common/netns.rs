//! Test hosts on real, separate network stacks: one Linux network namespace
//! per participant, joined by a bridge in a hub namespace of their own.
//!
//! A [`Network`] is a hub namespace with a bridge (`br0`) and one host
//! namespace per role, each with a veth pair: `eth0` in the host, the other
//! end a port of the hub's bridge. Hosts get `10.X.Y.n/24`, the subnet
//! chosen per network (from the process id and a counter), and `lo` is up
//! in every namespace. The veth ends are created directly inside their
//! namespaces, so nothing is added to the root namespace and no traffic
//! leaves the namespaces made here. Names are `atns<pid>-<n>-<role>`.
//!
//! Dropping a [`Network`] (also while a test panics) ends every process
//! left in its namespaces, by id, and deletes them. The first network of a
//! test process also deletes the namespaces of this prefix that an earlier
//! run left behind (its process is gone: it crashed or was killed).

use std::ffi::OsStr;
use std::io::Write as _;
use std::net::Ipv4Addr;
use std::process::{Command, Output};
use std::sync::Once;
use std::sync::atomic::{AtomicU32, Ordering};

/// The prefix of every namespace made here.
const PREFIX: &str = "atns";
/// A host namespace's end of its veth pair.
pub const HOST_LINK: &str = "eth0";
/// The hub's bridge.
const BRIDGE: &str = "br0";

static NEXT_NETWORK: AtomicU32 = AtomicU32::new(0);
static CLEAN_STALE: Once = Once::new();

/// One participant's namespace.
#[derive(Debug, Clone)]
pub struct Host {
    /// The role it was made for (`coord`, `sim`, `r1`…).
    pub role: String,
    /// The namespace's name.
    pub netns: String,
    /// Its address on the network.
    pub address: Ipv4Addr,
}

/// A hub and its hosts; removed on drop.
#[derive(Debug)]
pub struct Network {
    name: String,
    subnet: [u8; 2],
    hub: String,
    hosts: Vec<Host>,
}

/// Runs `ip args…`: its output, or what went wrong (with its stderr).
fn ip<S: AsRef<OsStr>>(args: &[S]) -> Result<Output, String> {
    let shown: Vec<String> = args
        .iter()
        .map(|a| a.as_ref().to_string_lossy().into_owned())
        .collect();
    let out = Command::new("ip")
        .args(args)
        .output()
        .map_err(|e| format!("cannot run `ip` (iproute2): {e}"))?;
    if out.status.success() {
        Ok(out)
    } else {
        Err(format!(
            "`ip {}` failed ({}): {}",
            shown.join(" "),
            out.status,
            String::from_utf8_lossy(&out.stderr).trim()
        ))
    }
}

/// A line on the real stderr (the test harness does not capture it).
fn say(line: &str) {
    let _ = writeln!(std::io::stderr(), "{line}");
}

/// Ends every process in namespace `netns` (by id) and deletes it.
fn remove(netns: &str) {
    if let Ok(out) = ip(&["netns", "pids", netns]) {
        for pid in String::from_utf8_lossy(&out.stdout).split_whitespace() {
            let _ = Command::new("kill").args(["-KILL", pid]).status();
        }
    }
    if let Err(e) = ip(&["netns", "delete", netns]) {
        say(&format!("warning: {e}"));
    }
}

/// Deletes namespaces of [`PREFIX`] whose creating process is gone.
fn clean_stale() {
    let Ok(out) = ip(&["netns", "list"]) else {
        return;
    };
    let own = std::process::id();
    let binary = std::env::current_exe()
        .ok()
        .and_then(|p| p.file_name().map(|n| n.to_string_lossy().into_owned()))
        .and_then(|n| n.split('-').next().map(str::to_string))
        .unwrap_or_default();
    for line in String::from_utf8_lossy(&out.stdout).lines() {
        let Some(name) = line.split_whitespace().next() else {
            continue;
        };
        let Some(pid) = name
            .strip_prefix(PREFIX)
            .and_then(|rest| rest.split('-').next())
            .and_then(|pid| pid.parse::<u32>().ok())
        else {
            continue;
        };
        // Alive and a run of this test binary: another run's, leave it.
        let alive = pid == own
            || std::fs::read_link(format!("/proc/{pid}/exe")).is_ok_and(|exe| {
                exe.file_name()
                    .is_some_and(|n| n.to_string_lossy().starts_with(&binary))
            });
        if !alive {
            say(&format!(
                "removing namespace {name}, left by an earlier run (process {pid})"
            ));
            remove(name);
        }
    }
}

impl Network {
    /// Makes the hub and one host per role. `Err` says why namespaces
    /// cannot be made here (no `ip`, not root…): the caller skips.
    pub fn new(roles: &[&str]) -> Result<Self, String> {
        ip(&["-V"])?;
        CLEAN_STALE.call_once(clean_stale);
        let n = NEXT_NETWORK.fetch_add(1, Ordering::Relaxed);
        let name = format!("{PREFIX}{}-{n}", std::process::id());
        // 8 networks per process, 8192 processes before a subnet repeats
        // (harmless then: each network is a bridge of its own).
        let index = (std::process::id().wrapping_mul(8).wrapping_add(n)) % 65536;
        let subnet = [(index >> 8) as u8, (index & 0xff) as u8];
        let hub = format!("{name}-hub");
        ip(&["netns", "add", &hub]).map_err(|e| {
            format!("cannot make a network namespace (these tests need root and iproute2): {e}")
        })?;
        let mut network = Self {
            name,
            subnet,
            hub,
            hosts: Vec::new(),
        };
        // From here on the network is dropped (removed) on any error.
        let hub = network.hub.clone();
        ip(&["-n", &hub, "link", "set", "dev", "lo", "up"])?;
        ip(&["-n", &hub, "link", "add", BRIDGE, "type", "bridge"])?;
        ip(&["-n", &hub, "link", "set", "dev", BRIDGE, "up"])?;
        for role in roles {
            network.try_add_host(role)?;
        }
        Ok(network)
    }

    fn try_add_host(&mut self, role: &str) -> Result<&Host, String> {
        let number = u8::try_from(self.hosts.len() + 1)
            .ok()
            .filter(|n| *n < 255)
            .ok_or("a network holds at most 254 hosts")?;
        let netns = format!("{}-{role}", self.name);
        let port = format!("p-{role}");
        if port.len() > 15 {
            return Err(format!("role `{role}` is too long for an interface name"));
        }
        let address = Ipv4Addr::new(10, self.subnet[0], self.subnet[1], number);
        ip(&["netns", "add", &netns])?;
        // Listed at once, so that a failure below still removes it.
        self.hosts.push(Host {
            role: role.to_string(),
            netns: netns.clone(),
            address,
        });
        let hub = self.hub.as_str();
        ip(&["-n", &netns, "link", "set", "dev", "lo", "up"])?;
        ip(&[
            "link", "add", HOST_LINK, "netns", &netns, "type", "veth", "peer", "name", &port,
            "netns", hub,
        ])?;
        ip(&["-n", hub, "link", "set", "dev", &port, "master", BRIDGE])?;
        ip(&["-n", hub, "link", "set", "dev", &port, "up"])?;
        let cidr = format!("{address}/24");
        ip(&["-n", &netns, "addr", "add", &cidr, "dev", HOST_LINK])?;
        ip(&["-n", &netns, "link", "set", "dev", HOST_LINK, "up"])?;
        Ok(self.hosts.last().expect("just added"))
    }

    /// Adds a host for `role` (panics if it cannot: namespaces worked before).
    pub fn add_host(&mut self, role: &str) -> &Host {
        let name = self.name.clone();
        self.try_add_host(role)
            .unwrap_or_else(|e| panic!("network {name}: host `{role}`: {e}"))
    }

    /// The host of `role`.
    pub fn host(&self, role: &str) -> &Host {
        self.hosts
            .iter()
            .find(|h| h.role == role)
            .unwrap_or_else(|| panic!("network {}: no host `{role}`", self.name))
    }

    /// `program` to be run inside `role`'s namespace (`ip netns exec`).
    pub fn command(&self, role: &str, program: impl AsRef<OsStr>) -> Command {
        let mut command = Command::new("ip");
        command
            .args(["netns", "exec", &self.host(role).netns])
            .arg(program);
        command
    }

    /// Takes `role`'s end of its link down: its cable is cut.
    pub fn cut(&self, role: &str) {
        let netns = &self.host(role).netns;
        ip(&["-n", netns, "link", "set", "dev", HOST_LINK, "down"])
            .unwrap_or_else(|e| panic!("cutting `{role}`'s link: {e}"));
    }

    /// Brings back the link of `role` cut by [`Self::cut`].
    pub fn restore(&self, role: &str) {
        let netns = &self.host(role).netns;
        ip(&["-n", netns, "link", "set", "dev", HOST_LINK, "up"])
            .unwrap_or_else(|e| panic!("restoring `{role}`'s link: {e}"));
    }
}

impl Drop for Network {
    fn drop(&mut self) {
        for host in &self.hosts {
            remove(&host.netns);
        }
        remove(&self.hub);
    }
}
