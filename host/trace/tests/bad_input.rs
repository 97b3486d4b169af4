//! Reading something that is not a recording gives an error naming the
//! file and what is wrong, never a panic: a file that is not MCAP, an MCAP
//! file of other channels, one without world messages, a cut-off recording.

use std::collections::BTreeMap;

use adaptask_trace::{McapFile, Recording, TraceError, topics};

mod common;

#[test]
fn a_file_that_is_not_mcap_is_named() {
    let dir = tempfile::tempdir().expect("temp dir");
    let path = dir.path().join("run.mcap");
    std::fs::write(&path, "{\"type\":\"header\"}\n").expect("writes");
    let err = Recording::read(&path).expect_err("not MCAP");
    assert!(matches!(err, TraceError::NotMcap { .. }), "{err:?}");
    let text = err.to_string();
    assert!(text.starts_with(&path.display().to_string()), "{text}");
    assert!(text.contains("not a readable MCAP file"), "{text}");
    let missing = dir.path().join("nothing.mcap");
    let err = Recording::read(&missing).expect_err("no file");
    assert!(
        err.to_string().contains("nothing.mcap: cannot read it"),
        "{err}"
    );
}

#[test]
fn an_mcap_file_without_the_recordings_channels_is_named() {
    let dir = tempfile::tempdir().expect("temp dir");
    let other = dir.path().join("other.mcap");
    {
        let file = std::fs::File::create(&other).expect("creates");
        let mut writer = mcap::Writer::new(std::io::BufWriter::new(file)).expect("writer");
        let channel = writer
            .add_channel(0, "/camera", "application/octet-stream", &BTreeMap::new())
            .expect("channel");
        writer
            .write_to_known_channel(
                &mcap::records::MessageHeader {
                    channel_id: channel,
                    sequence: 0,
                    log_time: 0,
                    publish_time: 0,
                },
                &[1, 2, 3],
            )
            .expect("a message");
        writer.finish().expect("finishes");
    }
    let err = Recording::read(&other).expect_err("no mission");
    assert_eq!(
        err.to_string(),
        format!(
            "{}: no `/adaptask/mission` messages (not a recording of `adaptask run --trace run.mcap`)",
            other.display()
        )
    );

    // A mission but no world: the recording's channels, only the first message.
    let no_world = dir.path().join("no-world.mcap");
    let mut file = McapFile::create(&no_world).expect("creates");
    let mission = serde_json::json!({
        "mission": "m", "title": "t", "dt_s": 0.05,
        "map": { "places": {}, "routes": [], "walls": [], "rooms": {} },
    });
    file.write(&topics::MISSION, 0, &mission).expect("writes");
    file.finish().expect("finishes");
    let err = Recording::read(&no_world).expect_err("no world");
    assert!(
        matches!(&err, TraceError::Missing { topic, .. } if topic == "/adaptask/world"),
        "{err:?}"
    );

    // A world message that is not a snapshot.
    let bad = dir.path().join("bad-world.mcap");
    let mut file = McapFile::create(&bad).expect("creates");
    file.write(&topics::MISSION, 0, &mission).expect("writes");
    file.write(&topics::WORLD, 0, &serde_json::json!({ "step": "zero" }))
        .expect("writes");
    file.finish().expect("finishes");
    let err = Recording::read(&bad).expect_err("a bad snapshot");
    let text = err.to_string();
    assert!(
        text.contains("bad-world.mcap: /adaptask/world message 0: "),
        "{text}"
    );
}

#[test]
fn a_cut_off_recording_is_an_error_not_a_panic() {
    let (dir, path, _, _) = common::bedridden_alone();
    let bytes = std::fs::read(&path).expect("reads");
    let cut = dir.path().join("cut.mcap");
    std::fs::write(&cut, &bytes[..bytes.len() / 2]).expect("writes");
    let err = Recording::read(&cut).expect_err("cut off");
    assert!(
        err.to_string().starts_with(&cut.display().to_string()),
        "{err}"
    );
}
