//! The recording read by the reference Python reader (`mcap` from PyPI,
//! `mcap.reader.make_reader`): the same channels, schemas, encodings and
//! message counts as the Rust reader's. Needs `ADAPTASK_PYTHON_MCAP`, a
//! Python with `mcap` installed (`.ci/run` makes one); without it the test
//! prints `skipped: …`.

use std::io::Write;
use std::path::Path;
use std::process::Command;

use adaptask_trace::Recording;
use serde_json::Value;

mod common;
use common::bedridden_alone;

#[test]
fn the_python_mcap_reader_reads_what_the_rust_reader_reads() {
    let Some(python) = std::env::var_os("ADAPTASK_PYTHON_MCAP") else {
        let _ = writeln!(
            std::io::stderr(),
            "skipped: ADAPTASK_PYTHON_MCAP is not set (a Python with `pip install mcap`)"
        );
        return;
    };
    let (_dir, path, _, _) = bedridden_alone();
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/python/read_mcap.py");
    let out = Command::new(&python)
        .arg(&script)
        .arg(&path)
        .output()
        .expect("the Python reader runs");
    assert!(
        out.status.success(),
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    let python: Value = serde_json::from_slice(&out.stdout).expect("the reader prints JSON");
    let rust = Recording::read(&path).expect("the Rust reader reads it");
    let channels = python["channels"].as_object().expect("channels");
    assert_eq!(
        channels.keys().collect::<Vec<_>>(),
        rust.channels.keys().collect::<Vec<_>>(),
        "the same topics"
    );
    let mut total = 0;
    for (topic, channel) in &rust.channels {
        let seen = &channels[topic];
        assert_eq!(seen["schema"], channel.schema.as_str(), "{topic}");
        assert_eq!(
            seen["schema_encoding"],
            channel.schema_encoding.as_str(),
            "{topic}"
        );
        assert_eq!(
            seen["message_encoding"],
            channel.message_encoding.as_str(),
            "{topic}"
        );
        assert_eq!(seen["messages"], channel.messages, "{topic}");
        total += channel.messages;
    }
    assert_eq!(python["messages"], total);
    assert_eq!(
        python["summary_messages"], total,
        "the summary's statistics"
    );
}
