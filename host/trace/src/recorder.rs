//! [`Recorder`]: records an embedded run into an MCAP file, step by step
//! (a [`StepObserver`]): the mission and its map at time 0, then after
//! every step the world, the scene, the poses, the bus messages, the log
//! lines and the decisions.

use std::collections::BTreeSet;
use std::path::Path;

use adaptask_coordinator::AnswerStatus;
use adaptask_protocol::Tapped;
use adaptask_run::{EmbeddedRun, StepObserver};

use crate::error::TraceError;
use crate::records::{BusRecord, DecisionRecord, MissionRecord};
use crate::scene::{self, SceneState, nanos};
use crate::topics;
use crate::writer::McapFile;

/// Records a run into an MCAP file.
#[derive(Debug)]
pub struct Recorder {
    /// `None` once ended.
    file: Option<McapFile>,
    scene: SceneState,
    /// Adaptable tasks whose decision is recorded.
    decided: BTreeSet<String>,
}

/// Starts recording `run` into `path` (an MCAP file, created or replaced),
/// titled `title`; the recording ends with [`EmbeddedRun::end_observing`].
pub fn record(run: &mut EmbeddedRun, path: &Path, title: &str) -> Result<(), TraceError> {
    let recorder = Recorder::create(run, path, title)?;
    run.observe(Box::new(recorder));
    Ok(())
}

impl Recorder {
    /// Creates the file and writes the mission, its map and the world at time 0
    /// (with the log lines so far and the tasks decided at synthesis time).
    pub fn create(run: &mut EmbeddedRun, path: &Path, title: &str) -> Result<Self, TraceError> {
        let mut file = McapFile::create(path)?;
        let mission = MissionRecord {
            mission: run.coordinator().folder().mission.name.clone(),
            title: title.to_string(),
            dt_s: run.world().dt(),
            map: run.world().map().clone(),
        };
        file.write(&topics::MISSION, 0, &mission)?;
        file.write(&topics::MAP_SCENE, 0, &scene::map_scene(&mission.map))?;
        let mut recorder = Self {
            file: Some(file),
            scene: SceneState::default(),
            decided: BTreeSet::new(),
        };
        if let Some(early) = run.early_decision().cloned() {
            for choice in early.choices {
                recorder.decided.insert(choice.task.clone());
                recorder.write(
                    &topics::DECISIONS,
                    0,
                    &DecisionRecord {
                        time_s: 0.0,
                        task: choice.task,
                        robot: String::new(),
                        choice: choice.chosen,
                        early: true,
                        answers: choice.answers.iter().map(AnswerStatus::from).collect(),
                    },
                )?;
            }
        }
        recorder.record_step(run, &[])?;
        Ok(recorder)
    }

    fn write(
        &mut self,
        topic: &topics::Topic,
        ns: u64,
        message: &impl serde::Serialize,
    ) -> Result<(), TraceError> {
        match self.file.as_mut() {
            Some(file) => file.write(topic, ns, message),
            None => Ok(()),
        }
    }

    /// The run as it stands: world, scene, poses, messages, log, new decisions.
    fn record_step(&mut self, run: &mut EmbeddedRun, sent: &[Tapped]) -> Result<(), TraceError> {
        let snapshot = run.world().snapshot();
        let ns = nanos(snapshot.time_s);
        self.write(&topics::WORLD, ns, &snapshot)?;
        let update = self.scene.update(&snapshot);
        self.write(&topics::SCENE, ns, &update)?;
        self.write(&topics::TF, ns, &scene::transforms(&snapshot))?;
        for message in sent {
            let record = BusRecord::of(message).map_err(|e| TraceError::Io {
                path: self
                    .file
                    .as_ref()
                    .map(|f| f.path().to_path_buf())
                    .unwrap_or_default(),
                reason: format!("cannot encode a message from {}: {e}", message.from),
            })?;
            self.write(&topics::BUS, ns, &record)?;
        }
        let coordinator = run.coordinator();
        for line in coordinator.log() {
            self.write(&topics::LOG, nanos(line.time_s), &scene::log_line(&line))?;
        }
        let new: Vec<DecisionRecord> = coordinator
            .decisions()
            .iter()
            .filter(|(task, _)| !self.decided.contains(*task))
            .map(|(task, d)| DecisionRecord {
                time_s: snapshot.time_s,
                task: task.clone(),
                robot: d.robot.clone(),
                choice: d.alternative.clone(),
                early: false,
                answers: d.answers.iter().map(AnswerStatus::from).collect(),
            })
            .collect();
        for decision in new {
            self.decided.insert(decision.task.clone());
            self.write(&topics::DECISIONS, ns, &decision)?;
        }
        Ok(())
    }
}

impl StepObserver for Recorder {
    fn stepped(&mut self, run: &mut EmbeddedRun, sent: &[Tapped]) -> Result<(), String> {
        self.record_step(run, sent).map_err(|e| e.to_string())
    }

    fn end(&mut self, run: &mut EmbeddedRun) -> Result<(), String> {
        let Some(file) = self.file.as_mut() else {
            return Ok(());
        };
        for line in run.coordinator().log() {
            file.write(&topics::LOG, nanos(line.time_s), &scene::log_line(&line))
                .map_err(|e| e.to_string())?;
        }
        match self.file.take() {
            Some(file) => file.finish().map_err(|e| e.to_string()),
            None => Ok(()),
        }
    }
}
