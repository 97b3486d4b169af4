//! A byte form of the payloads for transports without shared memory (Zenoh):
//! little-endian fields in declaration order, and of a [`WorldState`] only
//! the valid entries, so a food-delivery state is a few hundred bytes where
//! the shared-memory sample is 30 kB. Decoding never panics: a short,
//! oversized or inconsistent buffer is a [`BytesError`].

use crate::detail::{DETAIL_CAPACITY, Detail};
use crate::name::{NAME_CAPACITY, Name};
use crate::payload::{
    HumanState, MAX_HUMANS, MAX_OBJECTS, MAX_ROBOTS, ObjectState, RobotCommand, RobotState,
    SimEvent, WorldState,
};

/// First bytes of every encoded payload: `AS` and a format version.
const MAGIC: [u8; 3] = *b"AS1";

/// Why a buffer is not a payload.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum BytesError {
    /// It ends before the payload does.
    #[error("the {what} ends after {len} bytes")]
    Short {
        /// What was being read.
        what: &'static str,
        /// The buffer's length.
        len: usize,
    },
    /// It does not start with this format's mark.
    #[error("not an adaptask simulation payload (format AS1)")]
    Magic,
    /// A count exceeds its array, or bytes are left over.
    #[error("inconsistent {what}: {detail}")]
    Inconsistent {
        /// What was being read.
        what: &'static str,
        /// What was wrong.
        detail: String,
    },
}

struct Writer<'a>(&'a mut Vec<u8>);

impl Writer<'_> {
    fn u8(&mut self, v: u8) {
        self.0.push(v);
    }
    fn u32(&mut self, v: u32) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    fn u64(&mut self, v: u64) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    fn f64(&mut self, v: f64) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    fn text(&mut self, text: &str) {
        self.u8(text.len() as u8);
        self.0.extend_from_slice(text.as_bytes());
    }
    fn name(&mut self, name: &Name) {
        self.text(name.as_str());
    }
}

struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
    what: &'static str,
}

impl<'a> Reader<'a> {
    fn new(bytes: &'a [u8], what: &'static str) -> Result<Self, BytesError> {
        if bytes.len() < MAGIC.len() {
            return Err(BytesError::Short {
                what,
                len: bytes.len(),
            });
        }
        if bytes[..MAGIC.len()] != MAGIC {
            return Err(BytesError::Magic);
        }
        Ok(Self {
            bytes,
            at: MAGIC.len(),
            what,
        })
    }
    fn take(&mut self, n: usize) -> Result<&'a [u8], BytesError> {
        let end = self.at.checked_add(n).filter(|&e| e <= self.bytes.len());
        let Some(end) = end else {
            return Err(BytesError::Short {
                what: self.what,
                len: self.bytes.len(),
            });
        };
        let slice = &self.bytes[self.at..end];
        self.at = end;
        Ok(slice)
    }
    fn array<const N: usize>(&mut self) -> Result<[u8; N], BytesError> {
        let mut out = [0; N];
        out.copy_from_slice(self.take(N)?);
        Ok(out)
    }
    fn u8(&mut self) -> Result<u8, BytesError> {
        Ok(self.take(1)?[0])
    }
    fn u32(&mut self) -> Result<u32, BytesError> {
        Ok(u32::from_le_bytes(self.array()?))
    }
    fn u64(&mut self) -> Result<u64, BytesError> {
        Ok(u64::from_le_bytes(self.array()?))
    }
    fn f64(&mut self) -> Result<f64, BytesError> {
        Ok(f64::from_le_bytes(self.array()?))
    }
    fn text(&mut self, capacity: usize) -> Result<&'a str, BytesError> {
        let len = usize::from(self.u8()?);
        if len > capacity {
            return Err(self.inconsistent(format!("a text of {len} bytes (at most {capacity})")));
        }
        let bytes = self.take(len)?;
        std::str::from_utf8(bytes).map_err(|_| self.inconsistent("a text that is not UTF-8".into()))
    }
    fn name(&mut self) -> Result<Name, BytesError> {
        let text = self.text(NAME_CAPACITY)?;
        Name::new(text).ok_or_else(|| self.inconsistent(format!("name `{text}` too long")))
    }
    fn count(&mut self, max: usize, of: &str) -> Result<usize, BytesError> {
        let n = self.u32()? as usize;
        if n > max {
            return Err(self.inconsistent(format!("{n} {of} (at most {max})")));
        }
        Ok(n)
    }
    fn finish(self) -> Result<(), BytesError> {
        if self.at != self.bytes.len() {
            return Err(
                self.inconsistent(format!("{} bytes left over", self.bytes.len() - self.at))
            );
        }
        Ok(())
    }
    fn inconsistent(&self, detail: String) -> BytesError {
        BytesError::Inconsistent {
            what: self.what,
            detail,
        }
    }
}

/// Appends the byte form of `state` (its valid entries only) to `out`.
pub fn encode_world(state: &WorldState, out: &mut Vec<u8>) {
    out.extend_from_slice(&MAGIC);
    let mut w = Writer(out);
    w.u64(state.step);
    w.f64(state.dt);
    w.u32(state.robots().len() as u32);
    w.u32(state.humans().len() as u32);
    w.u32(state.objects().len() as u32);
    for r in state.robots() {
        w.name(&r.id);
        for v in [r.x, r.y, r.theta, r.v, r.w, r.goal_x, r.goal_y] {
            w.f64(v);
        }
        w.u8(r.nav);
    }
    for h in state.humans() {
        w.name(&h.id);
        w.f64(h.x);
        w.f64(h.y);
        w.u8(h.kind);
        w.u8(h.status);
        w.u8(h.posture);
    }
    for o in state.objects() {
        w.name(&o.name);
        w.name(&o.holder);
        w.name(&o.state);
        w.f64(o.x);
        w.f64(o.y);
    }
}

/// Decodes `bytes` into `state`, which is reset first (so it may be a
/// reused buffer). On error `state` is left reset.
pub fn decode_world_into(bytes: &[u8], state: &mut WorldState) -> Result<(), BytesError> {
    state.reset();
    let result = read_world(bytes, state);
    if result.is_err() {
        state.reset();
    }
    result
}

fn read_world(bytes: &[u8], state: &mut WorldState) -> Result<(), BytesError> {
    let mut r = Reader::new(bytes, "world state")?;
    let step = r.u64()?;
    let dt = r.f64()?;
    let robots = r.count(MAX_ROBOTS, "robots")?;
    let humans = r.count(MAX_HUMANS, "people")?;
    let objects = r.count(MAX_OBJECTS, "objects")?;
    // The counts first: a failed read resets exactly the entries it wrote.
    state.robot_count = robots as u32;
    state.human_count = humans as u32;
    state.object_count = objects as u32;
    for slot in &mut state.robots[..robots] {
        let id = r.name()?;
        let mut v = [0.0; 7];
        for x in &mut v {
            *x = r.f64()?;
        }
        *slot = RobotState {
            id,
            x: v[0],
            y: v[1],
            theta: v[2],
            v: v[3],
            w: v[4],
            goal_x: v[5],
            goal_y: v[6],
            nav: r.u8()?,
            reserved: [0; 7],
        };
    }
    for slot in &mut state.humans[..humans] {
        *slot = HumanState {
            id: r.name()?,
            x: r.f64()?,
            y: r.f64()?,
            kind: r.u8()?,
            status: r.u8()?,
            posture: r.u8()?,
            reserved: [0; 5],
        };
    }
    for slot in &mut state.objects[..objects] {
        *slot = ObjectState {
            name: r.name()?,
            holder: r.name()?,
            reserved: [0; 8],
            state: r.name()?,
            x: r.f64()?,
            y: r.f64()?,
        };
    }
    r.finish()?;
    state.step = step;
    state.dt = dt;
    Ok(())
}

/// The byte form of a command.
pub fn encode_command(command: &RobotCommand) -> Vec<u8> {
    let mut out = MAGIC.to_vec();
    let mut w = Writer(&mut out);
    w.u64(command.seq);
    w.name(&command.robot);
    w.name(&command.target);
    w.f64(command.x);
    w.f64(command.y);
    w.u8(command.kind);
    w.name(&command.object);
    out
}

/// A command from its byte form.
pub fn decode_command(bytes: &[u8]) -> Result<RobotCommand, BytesError> {
    let mut r = Reader::new(bytes, "command")?;
    let command = RobotCommand {
        seq: r.u64()?,
        robot: r.name()?,
        target: r.name()?,
        x: r.f64()?,
        y: r.f64()?,
        kind: r.u8()?,
        reserved: [0; 7],
        object: r.name()?,
    };
    r.finish()?;
    Ok(command)
}

/// The byte form of an event.
pub fn encode_event(event: &SimEvent) -> Vec<u8> {
    let mut out = MAGIC.to_vec();
    let mut w = Writer(&mut out);
    w.u64(event.step);
    w.u64(event.seq);
    w.name(&event.robot);
    w.text(event.detail.as_str());
    w.u8(event.kind);
    w.u8(event.status);
    out
}

/// An event from its byte form.
pub fn decode_event(bytes: &[u8]) -> Result<SimEvent, BytesError> {
    let mut r = Reader::new(bytes, "event")?;
    let event = SimEvent {
        step: r.u64()?,
        seq: r.u64()?,
        robot: r.name()?,
        detail: Detail::new(r.text(DETAIL_CAPACITY)?),
        kind: r.u8()?,
        status: r.u8()?,
        reserved: [0; 6],
    };
    r.finish()?;
    Ok(event)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::payload::CommandKind;

    fn sample_world() -> Box<WorldState> {
        let mut state = Box::<WorldState>::default();
        state.step = 42;
        state.dt = 0.05;
        state.robot_count = 3;
        state.human_count = 2;
        state.object_count = 1;
        for (i, r) in state.robots[..3].iter_mut().enumerate() {
            r.id = Name::new(&format!("turtlebot{i}")).expect("short");
            r.x = 1.5 + i as f64;
            r.theta = -0.25;
            r.nav = 2;
        }
        for (i, h) in state.humans[..2].iter_mut().enumerate() {
            h.id = Name::new(&format!("p{i}")).expect("short");
            h.y = 3.0;
            h.posture = 1;
        }
        state.objects[0].name = Name::new("meal").expect("short");
        state.objects[0].holder = Name::new("turtlebot1").expect("short");
        state.objects[0].state = Name::new("on-tray").expect("short");
        state
    }

    #[test]
    fn a_world_state_round_trips_into_a_reused_buffer() {
        let state = sample_world();
        let mut bytes = Vec::new();
        encode_world(&state, &mut bytes);
        let mut back = sample_world();
        back.robots[5].x = 9.0; // beyond the count: reset by the decode
        back.robot_count = 6;
        decode_world_into(&bytes, &mut back).expect("decodes");
        assert!(*back == *state);
        assert!(bytes.len() < 1024, "{} bytes", bytes.len());
    }

    #[test]
    fn every_truncation_of_a_payload_is_an_error_never_a_panic() {
        let mut world = Vec::new();
        encode_world(&sample_world(), &mut world);
        let command = encode_command(&RobotCommand::act(7, "turtlebot1", "pick", "meal"));
        let mut event = SimEvent {
            step: 3,
            seq: 7,
            ..SimEvent::default()
        };
        event.detail = Detail::new("no path");
        let event_bytes = encode_event(&event);
        assert_eq!(decode_event(&event_bytes), Ok(event));
        assert_eq!(
            decode_command(&command).map(|c| c.command_kind()),
            Ok(Some(CommandKind::Act))
        );
        let mut scratch = Box::<WorldState>::default();
        for cut in 0..world.len() {
            assert!(decode_world_into(&world[..cut], &mut scratch).is_err());
            assert!(*scratch == WorldState::default());
        }
        for cut in 0..command.len() {
            assert!(decode_command(&command[..cut]).is_err());
        }
        for cut in 0..event_bytes.len() {
            assert!(decode_event(&event_bytes[..cut]).is_err());
        }
        let mut long = command.clone();
        long.push(0);
        assert!(matches!(
            decode_command(&long),
            Err(BytesError::Inconsistent { .. })
        ));
        assert_eq!(decode_command(b"XX1\0"), Err(BytesError::Magic));
    }

    #[test]
    fn a_count_beyond_the_arrays_is_refused() {
        let mut bytes = MAGIC.to_vec();
        bytes.extend_from_slice(&0u64.to_le_bytes());
        bytes.extend_from_slice(&0.05f64.to_le_bytes());
        bytes.extend_from_slice(&(MAX_ROBOTS as u32 + 1).to_le_bytes());
        bytes.extend_from_slice(&[0; 8]);
        let mut state = Box::<WorldState>::default();
        let err = decode_world_into(&bytes, &mut state).expect_err("too many robots");
        assert!(err.to_string().contains("129 robots"), "{err}");
    }
}
