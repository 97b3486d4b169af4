//! One module per subcommand.

pub mod bench;
pub mod certs;
pub mod check;
pub mod coordinator;
pub mod deploy;
pub mod experiment;
pub mod folder;
pub mod graph;
pub mod import;
pub mod network;
pub mod plan;
pub mod plugin;
pub mod plugin_sdk;
pub mod remote;
pub mod retract;
pub mod robot;
pub mod robot_host;
pub mod run;
pub mod run_log;
pub mod scenarios;
pub mod sim;
pub mod sim_host;
pub mod simulator;
pub mod state;
pub mod status;
pub mod wit;
