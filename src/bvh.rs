//! The BVH motion-capture format (Biovision hierarchy): a parser that names the line of every problem and bounds
//! every allocation, and a writer.
//!
//! Semantics used on both sides (the common reading of the format, as Blender's importer): a joint's frame is its
//! parent's, moved by OFFSET plus any position channels, then rotated by its rotation channels composed in the
//! order listed (channels "Xrotation Zrotation Yrotation" with values a, b, c give R = Rx(a) Rz(b) Ry(c), degrees).
//! With every channel zero the skeleton stands in its rest pose, every joint frame aligned with the world's.

use std::fmt;

use serde::Serialize;

use crate::math::{axis_rotation, Quat, Vec3};

/// Limits that keep a hostile file from exhausting memory or the stack.
pub const MAX_JOINTS: usize = 256;
pub const MAX_DEPTH: usize = 64;
pub const MAX_FRAMES: usize = 1_000_000;
/// Frames times channels: 10 million numbers (80 MB) at most.
pub const MAX_VALUES: usize = 10_000_000;
/// Largest magnitude a channel value or offset may have (degrees or length units).
pub const MAX_ABS_VALUE: f64 = 1e7;
/// Longest frame time accepted (s).
pub const MAX_FRAME_TIME: f64 = 10.0;
const MAX_NAME_LEN: usize = 128;
/// Most characters of a file's word that a problem quotes.
const QUOTED_CHARS: usize = 40;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Channel {
    Xposition,
    Yposition,
    Zposition,
    Xrotation,
    Yrotation,
    Zrotation,
}

impl Channel {
    fn parse(s: &str) -> Option<Self> {
        Some(match s.to_ascii_lowercase().as_str() {
            "xposition" => Self::Xposition,
            "yposition" => Self::Yposition,
            "zposition" => Self::Zposition,
            "xrotation" => Self::Xrotation,
            "yrotation" => Self::Yrotation,
            "zrotation" => Self::Zrotation,
            _ => return None,
        })
    }

    pub fn name(self) -> &'static str {
        match self {
            Self::Xposition => "Xposition",
            Self::Yposition => "Yposition",
            Self::Zposition => "Zposition",
            Self::Xrotation => "Xrotation",
            Self::Yrotation => "Yrotation",
            Self::Zrotation => "Zrotation",
        }
    }

    /// The coordinate axis (0 = x, 1 = y, 2 = z) and whether the channel is a rotation.
    fn axis(self) -> (usize, bool) {
        match self {
            Self::Xposition => (0, false),
            Self::Yposition => (1, false),
            Self::Zposition => (2, false),
            Self::Xrotation => (0, true),
            Self::Yrotation => (1, true),
            Self::Zrotation => (2, true),
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Joint {
    pub name: String,
    pub parent: Option<usize>,
    pub offset: [f64; 3],
    pub channels: Vec<Channel>,
    /// Offset of the joint's End Site, if it has one.
    pub end_site: Option<[f64; 3]>,
}

/// A parsed BVH file: joints in file order (parents before children) and the frames' channel values.
#[derive(Clone, Debug, PartialEq)]
pub struct Bvh {
    pub joints: Vec<Joint>,
    /// s.
    pub frame_time: f64,
    /// Frame-major: frame f holds `values[f * channel_count .. (f + 1) * channel_count]`, in joint order.
    pub values: Vec<f64>,
    pub channel_count: usize,
}

/// What a word the parser reads stands for, as data (for the words of [`BvhProblem`]).
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Item {
    /// One of the format's keywords or braces, as the format spells it.
    Word {
        word: String,
    },
    ChannelCount,
    FrameCount,
    FrameTime,
    /// One coordinate ("x", "y" or "z") of an OFFSET.
    Offset {
        axis: String,
    },
    /// A channel value of frame `frame` (counted from 1).
    FrameValue {
        frame: usize,
    },
    /// The '}' that closes joint `joint`.
    Closing {
        joint: String,
    },
}

impl fmt::Display for Item {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Item::Word { word } => write!(f, "'{word}'"),
            Item::ChannelCount => write!(f, "the channel count"),
            Item::FrameCount => write!(f, "the frame count"),
            Item::FrameTime => write!(f, "frame time"),
            Item::Offset { axis } => write!(f, "OFFSET {axis}"),
            Item::FrameValue { frame } => write!(f, "frame {frame}"),
            Item::Closing { joint } => write!(f, "'}}' closing joint '{joint}'"),
        }
    }
}

/// What is wrong in a BVH file, as data, for a page that words it in its own language (frames counted from 1).
/// `Display` gives the command line's English.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum BvhProblem {
    /// The file ends where `expected` should come.
    Truncated {
        expected: Item,
    },
    /// The keyword `expected` should come here; `found` does.
    Unexpected {
        expected: String,
        found: String,
    },
    NotANumber {
        item: Item,
        text: String,
    },
    /// A number past [`MAX_ABS_VALUE`] (or infinite), as written.
    TooLarge {
        item: Item,
        text: String,
        max: f64,
    },
    TooDeep {
        max: usize,
    },
    TooManyJoints {
        max: usize,
    },
    RepeatedJoint {
        joint: String,
    },
    ChannelCount {
        text: String,
    },
    ChannelsListed {
        joint: String,
        declared: usize,
        listed: usize,
    },
    UnknownChannel {
        channel: String,
    },
    RepeatedChannel {
        joint: String,
        channel: String,
    },
    TwoEndSites {
        joint: String,
    },
    /// Inside joint `joint` something other than JOINT, End Site or '}'.
    NotInJoint {
        joint: String,
        found: String,
    },
    UnnamedJoint,
    /// A joint name longer than the parser keeps, or a brace (its first characters).
    BadJointName {
        name: String,
    },
    SecondRoot,
    NoMotion {
        found: String,
    },
    FrameCountRange {
        count: u64,
        max: usize,
    },
    FrameCountNotWhole {
        text: String,
    },
    TooManyValues {
        frames: usize,
        channels: usize,
        max: usize,
    },
    FrameTime {
        value: f64,
        max: f64,
    },
    /// The file ends after `read` of the `declared` frames.
    TooFewFrames {
        read: usize,
        declared: usize,
    },
    ExtraValues {
        frame: usize,
        channels: usize,
    },
    MissingValues {
        frame: usize,
        got: usize,
        channels: usize,
    },
    ExtraFrames {
        declared: usize,
    },
}

impl fmt::Display for BvhProblem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        use BvhProblem::*;
        match self {
            Truncated { expected } => write!(f, "the file ends where {expected} was expected (truncated?)"),
            Unexpected { expected, found } => write!(f, "expected '{expected}', found '{found}'"),
            NotANumber { item, text } => write!(f, "{item}: '{text}' is not a number"),
            TooLarge { item, text, max } => {
                write!(f, "{item}: {text} is not a finite number of magnitude at most {max:e}")
            }
            TooDeep { max } => write!(f, "the hierarchy nests deeper than {max} joints"),
            TooManyJoints { max } => write!(f, "more than {max} joints"),
            RepeatedJoint { joint } => write!(f, "joint name '{joint}' appears twice"),
            ChannelCount { text } => write!(f, "channel count must be a whole number from 0 to 6, got '{text}'"),
            ChannelsListed { joint, declared, listed } => {
                write!(f, "joint '{joint}' declares {declared} channels but lists {listed}")
            }
            UnknownChannel { channel } => write!(f, "unknown channel '{channel}' (expected Xposition .. Zrotation)"),
            RepeatedChannel { joint, channel } => write!(f, "joint '{joint}' lists channel {channel} twice"),
            TwoEndSites { joint } => write!(f, "joint '{joint}' has two End Sites"),
            NotInJoint { joint, found } => {
                write!(f, "expected JOINT, End Site or '}}' in joint '{joint}', found '{found}'")
            }
            UnnamedJoint => write!(f, "a joint without a name"),
            BadJointName { name } => write!(f, "bad joint name '{name}'"),
            SecondRoot => write!(f, "a second ROOT: only one skeleton per file is supported"),
            NoMotion { found } => write!(f, "expected MOTION after the hierarchy, found '{found}'"),
            FrameCountRange { count, max } => write!(f, "frame count {count} is outside 1..{max}"),
            FrameCountNotWhole { text } => write!(f, "frame count '{text}' is not a whole number"),
            TooManyValues { frames, channels, max } => {
                write!(f, "{frames} frames of {channels} channels exceed the limit of {max} values")
            }
            FrameTime { value, max } => write!(f, "frame time must be in (0, {max}] s, got {value}"),
            TooFewFrames { read, declared } => {
                write!(f, "the file ends after {read} of {declared} frames (truncated, or Frames: is wrong)")
            }
            ExtraValues { frame, channels } => {
                write!(f, "frame {frame} has more than the {channels} values the channels need")
            }
            MissingValues { frame, got, channels } => {
                write!(f, "frame {frame} has {got} values; the channels need {channels}")
            }
            ExtraFrames { declared } => write!(f, "more frame lines than the {declared} that Frames: declares"),
        }
    }
}

/// A problem in a BVH file and the line (1-based) it is on.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct BvhError {
    pub line: usize,
    pub problem: BvhProblem,
}

impl fmt::Display for BvhError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "BVH line {}: {}", self.line, self.problem)
    }
}

impl std::error::Error for BvhError {}

fn err<T>(line: usize, problem: BvhProblem) -> Result<T, BvhError> {
    Err(BvhError { line, problem })
}

/// Whitespace-separated words with their line numbers, read lazily.
struct Words<'a> {
    lines: std::iter::Enumerate<std::str::Lines<'a>>,
    current: std::str::SplitWhitespace<'a>,
    line: usize,
}

impl<'a> Words<'a> {
    fn new(text: &'a str) -> Self {
        Self { lines: text.lines().enumerate(), current: "".split_whitespace(), line: 0 }
    }

    fn next(&mut self) -> Option<(&'a str, usize)> {
        loop {
            if let Some(w) = self.current.next() {
                return Some((w, self.line));
            }
            let (i, l) = self.lines.next()?;
            self.line = i + 1;
            self.current = l.split_whitespace();
        }
    }

    /// The next word, or an error saying what was expected when the file ends.
    fn expect_any(&mut self, what: impl FnOnce() -> Item) -> Result<(&'a str, usize), BvhError> {
        match self.next() {
            Some(w) => Ok(w),
            None => err(self.line.max(1), BvhProblem::Truncated { expected: what() }),
        }
    }

    fn expect(&mut self, word: &str) -> Result<usize, BvhError> {
        let (w, line) = self.expect_any(|| Item::Word { word: word.into() })?;
        if w.eq_ignore_ascii_case(word) {
            Ok(line)
        } else {
            err(line, BvhProblem::Unexpected { expected: word.into(), found: clipped(w) })
        }
    }

    fn number(&mut self, what: impl Fn() -> Item) -> Result<f64, BvhError> {
        let (w, line) = self.expect_any(&what)?;
        parse_value(w, line, what)
    }

    /// Remaining words of the current line, then moves to the next line.
    fn rest_of_line(&mut self) -> (Vec<&'a str>, usize) {
        let words = self.current.by_ref().collect();
        (words, self.line)
    }
}

fn parse_value(w: &str, line: usize, what: impl FnOnce() -> Item) -> Result<f64, BvhError> {
    match w.parse::<f64>() {
        Ok(v) if v.is_finite() && v.abs() <= MAX_ABS_VALUE => Ok(v),
        Ok(_) => err(line, BvhProblem::TooLarge { item: what(), text: clipped(w), max: MAX_ABS_VALUE }),
        Err(_) => err(line, BvhProblem::NotANumber { item: what(), text: clipped(w) }),
    }
}

/// A word of the file as a problem quotes it: its first [`QUOTED_CHARS`] characters.
fn clipped(w: &str) -> String {
    w.chars().take(QUOTED_CHARS).collect()
}

fn parse_offset(words: &mut Words) -> Result<[f64; 3], BvhError> {
    words.expect("OFFSET")?;
    let axis = |a: &'static str| move || Item::Offset { axis: a.into() };
    Ok([words.number(axis("x"))?, words.number(axis("y"))?, words.number(axis("z"))?])
}

/// Parses the body of a ROOT or JOINT after its name: `{ OFFSET .. CHANNELS .. children }`.
fn parse_joint(
    words: &mut Words,
    joints: &mut Vec<Joint>,
    name: String,
    parent: Option<usize>,
    depth: usize,
    line: usize,
) -> Result<(), BvhError> {
    if depth > MAX_DEPTH {
        return err(line, BvhProblem::TooDeep { max: MAX_DEPTH });
    }
    if joints.len() >= MAX_JOINTS {
        return err(line, BvhProblem::TooManyJoints { max: MAX_JOINTS });
    }
    if joints.iter().any(|j| j.name == name) {
        return err(line, BvhProblem::RepeatedJoint { joint: name });
    }
    words.expect("{")?;
    let offset = parse_offset(words)?;
    let cline = words.expect("CHANNELS")?;
    let (count_word, count_line) = words.expect_any(|| Item::ChannelCount)?;
    let count: usize = match count_word.parse() {
        Ok(n) if n <= 6 => n,
        _ => return err(count_line, BvhProblem::ChannelCount { text: clipped(count_word) }),
    };
    let (names, names_line) = words.rest_of_line();
    if names.len() != count {
        let listed = names.len();
        return err(names_line.max(cline), BvhProblem::ChannelsListed { joint: name, declared: count, listed });
    }
    let mut channels = Vec::with_capacity(count);
    for n in names {
        let Some(c) = Channel::parse(n) else {
            return err(names_line, BvhProblem::UnknownChannel { channel: clipped(n) });
        };
        if channels.contains(&c) {
            return err(names_line, BvhProblem::RepeatedChannel { joint: name, channel: c.name().into() });
        }
        channels.push(c);
    }
    let index = joints.len();
    joints.push(Joint { name: name.clone(), parent, offset, channels, end_site: None });
    loop {
        let (w, wl) = words.expect_any(|| Item::Closing { joint: name.clone() })?;
        match w.to_ascii_uppercase().as_str() {
            "}" => return Ok(()),
            "JOINT" => {
                let child = joint_name(words, wl)?;
                parse_joint(words, joints, child, Some(index), depth + 1, wl)?;
            }
            "END" => {
                words.expect("Site")?;
                words.expect("{")?;
                let o = parse_offset(words)?;
                words.expect("}")?;
                if joints[index].end_site.replace(o).is_some() {
                    return err(wl, BvhProblem::TwoEndSites { joint: name });
                }
            }
            _ => return err(wl, BvhProblem::NotInJoint { joint: name, found: clipped(w) }),
        }
    }
}

fn joint_name(words: &mut Words, line: usize) -> Result<String, BvhError> {
    let (parts, l) = words.rest_of_line();
    let name = parts.join(" ");
    if name.is_empty() {
        return err(line, BvhProblem::UnnamedJoint);
    }
    if name.len() > MAX_NAME_LEN || name == "{" {
        return err(l, BvhProblem::BadJointName { name: clipped(&name) });
    }
    Ok(name)
}

/// Parses a BVH file (a leading byte-order mark skipped). Every failure names its line.
pub fn parse(text: &str) -> Result<Bvh, BvhError> {
    let mut words = Words::new(crate::text::without_bom(text));
    words.expect("HIERARCHY")?;
    let root_line = words.expect("ROOT")?;
    let root_name = joint_name(&mut words, root_line)?;
    let mut joints = Vec::new();
    parse_joint(&mut words, &mut joints, root_name, None, 1, root_line)?;
    let channel_count: usize = joints.iter().map(|j| j.channels.len()).sum();

    let (w, l) = words.expect_any(|| Item::Word { word: "MOTION".into() })?;
    if w.eq_ignore_ascii_case("ROOT") {
        return err(l, BvhProblem::SecondRoot);
    }
    if !w.eq_ignore_ascii_case("MOTION") {
        return err(l, BvhProblem::NoMotion { found: clipped(w) });
    }
    let frames_line = words.expect("Frames:")?;
    let (fw, fl) = words.expect_any(|| Item::FrameCount)?;
    let frames: usize = match fw.parse::<u64>() {
        Ok(n) if n >= 1 && n <= MAX_FRAMES as u64 => n as usize,
        Ok(n) => return err(fl, BvhProblem::FrameCountRange { count: n, max: MAX_FRAMES }),
        Err(_) => return err(fl.max(frames_line), BvhProblem::FrameCountNotWhole { text: clipped(fw) }),
    };
    if frames.saturating_mul(channel_count) > MAX_VALUES {
        return err(fl, BvhProblem::TooManyValues { frames, channels: channel_count, max: MAX_VALUES });
    }
    words.expect("Frame")?;
    words.expect("Time:")?;
    let ft_line = words.line;
    let frame_time = words.number(|| Item::FrameTime)?;
    if !(frame_time > 0.0 && frame_time <= MAX_FRAME_TIME) {
        return err(ft_line, BvhProblem::FrameTime { value: frame_time, max: MAX_FRAME_TIME });
    }
    let _ = words.rest_of_line();

    // Each value takes at least two characters: never reserve more than the text can hold.
    let mut values = Vec::with_capacity((frames * channel_count).min(text.len() / 2));
    let mut lines = words.lines;
    for f in 0..frames {
        // Skip blank lines between frames.
        let (i, line) = loop {
            match lines.next() {
                Some((_, l)) if l.trim().is_empty() => continue,
                Some(x) => break x,
                None => return err(words.line.max(1), BvhProblem::TooFewFrames { read: f, declared: frames }),
            }
        };
        let n = i + 1;
        words.line = n;
        let before = values.len();
        for w in line.split_whitespace() {
            if values.len() - before == channel_count {
                return err(n, BvhProblem::ExtraValues { frame: f + 1, channels: channel_count });
            }
            values.push(parse_value(w, n, || Item::FrameValue { frame: f + 1 })?);
        }
        let got = values.len() - before;
        if got != channel_count {
            return err(n, BvhProblem::MissingValues { frame: f + 1, got, channels: channel_count });
        }
    }
    if let Some((i, _)) = lines.find(|(_, l)| !l.trim().is_empty()) {
        return err(i + 1, BvhProblem::ExtraFrames { declared: frames });
    }
    Ok(Bvh { joints, frame_time, values, channel_count })
}

/// Rotation of one joint's rotation channels, composed in the listed order.
pub fn channel_rotation(channels: &[Channel], values: &[f64]) -> Quat<f64> {
    let mut q = Quat::identity();
    for (c, v) in channels.iter().zip(values) {
        let (axis, rotation) = c.axis();
        if rotation {
            q *= axis_rotation(axis, v.to_radians());
        }
    }
    q
}

/// A joint's world pose in one frame: rotation and position.
#[derive(Clone, Copy, Debug)]
pub struct JointPose {
    pub rotation: Quat<f64>,
    pub position: Vec3<f64>,
}

impl Bvh {
    pub fn frame_count(&self) -> usize {
        self.values.len().checked_div(self.channel_count).unwrap_or(0)
    }

    /// Index of a joint by name.
    pub fn joint(&self, name: &str) -> Option<usize> {
        self.joints.iter().position(|j| j.name == name)
    }

    /// Every joint's world pose in frame f (forward kinematics in file units).
    pub fn world_poses(&self, f: usize) -> Vec<JointPose> {
        let row = &self.values[f * self.channel_count..(f + 1) * self.channel_count];
        let mut at = 0;
        let mut out: Vec<JointPose> = Vec::with_capacity(self.joints.len());
        for j in &self.joints {
            let vals = &row[at..at + j.channels.len()];
            at += j.channels.len();
            let mut local = Vec3::from(j.offset);
            for (c, v) in j.channels.iter().zip(vals) {
                let (axis, rotation) = c.axis();
                if !rotation {
                    local[axis] += v;
                }
            }
            let r = channel_rotation(&j.channels, vals);
            out.push(match j.parent {
                None => JointPose { rotation: r, position: local },
                Some(p) => {
                    let pp = out[p];
                    let rot = crate::math::rotation_matrix(&pp.rotation);
                    JointPose { rotation: pp.rotation * r, position: pp.position + rot * local }
                }
            });
        }
        out
    }

    /// Every joint's position in the rest pose (all channels zero).
    pub fn rest_positions(&self) -> Vec<Vec3<f64>> {
        let mut out: Vec<Vec3<f64>> = Vec::with_capacity(self.joints.len());
        for j in &self.joints {
            let o = Vec3::from(j.offset);
            out.push(j.parent.map_or(o, |p| out[p] + o));
        }
        out
    }
}

/// Shortest text that reads back as the same f64; never "-0".
fn num(v: f64) -> String {
    if v == 0.0 {
        "0".into()
    } else {
        format!("{v}")
    }
}

/// Writes a BVH file. `values[f]` holds frame f's channel values in joint order.
pub fn write(joints: &[Joint], frame_time: f64, values: &[Vec<f64>]) -> String {
    use fmt::Write;
    let mut s = String::from("HIERARCHY\n");
    let children: Vec<Vec<usize>> =
        (0..joints.len()).map(|p| (0..joints.len()).filter(|&c| joints[c].parent == Some(p)).collect()).collect();
    fn write_joint(s: &mut String, joints: &[Joint], children: &[Vec<usize>], i: usize, depth: usize) {
        let pad = "  ".repeat(depth);
        let j = &joints[i];
        let kind = if j.parent.is_none() { "ROOT" } else { "JOINT" };
        let o = j.offset.map(num);
        let ch: Vec<&str> = j.channels.iter().map(|c| c.name()).collect();
        let _ = writeln!(s, "{pad}{kind} {}\n{pad}{{\n{pad}  OFFSET {} {} {}", j.name, o[0], o[1], o[2]);
        let _ = writeln!(s, "{pad}  CHANNELS {} {}", ch.len(), ch.join(" "));
        for &c in &children[i] {
            write_joint(s, joints, children, c, depth + 1);
        }
        if let Some(e) = j.end_site {
            let e = e.map(num);
            let _ = writeln!(s, "{pad}  End Site\n{pad}  {{\n{pad}    OFFSET {} {} {}\n{pad}  }}", e[0], e[1], e[2]);
        }
        let _ = writeln!(s, "{pad}}}");
    }
    for r in (0..joints.len()).filter(|&r| joints[r].parent.is_none()) {
        write_joint(&mut s, joints, &children, r, 0);
    }
    let _ = writeln!(s, "MOTION\nFrames: {}\nFrame Time: {}", values.len(), num(frame_time));
    for row in values {
        let words: Vec<String> = row.iter().map(|&v| num(v)).collect();
        let _ = writeln!(s, "{}", words.join(" "));
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    const SMALL: &str = "HIERARCHY
ROOT Hips
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  JOINT Chest
  {
    OFFSET 0 10 0
    CHANNELS 3 Zrotation Xrotation Yrotation
    End Site
    {
      OFFSET 0 5 0
    }
  }
}
MOTION
Frames: 2
Frame Time: 0.5
1 2 3 0 0 0 0 0 0
0 0 0 90 0 0 0 0 0
";

    #[test]
    fn parses_and_runs_forward_kinematics() {
        let b = parse(SMALL).expect("valid file");
        assert_eq!(b.joints.len(), 2);
        assert_eq!(b.frame_count(), 2);
        assert_eq!(b.joints[1].end_site, Some([0.0, 5.0, 0.0]));
        let p0 = b.world_poses(0);
        assert!((p0[1].position - Vec3::new(1.0, 12.0, 3.0)).norm() < 1e-12);
        // Zrotation 90 on the root turns the chest's +y offset to -x.
        let p1 = b.world_poses(1);
        assert!((p1[1].position - Vec3::new(-10.0, 0.0, 0.0)).norm() < 1e-12);
    }

    #[test]
    fn writes_what_it_reads() {
        let b = parse(SMALL).expect("valid file");
        let rows: Vec<Vec<f64>> = b.values.chunks(b.channel_count).map(<[f64]>::to_vec).collect();
        let again = parse(&write(&b.joints, b.frame_time, &rows)).expect("written file parses");
        assert_eq!(again, b);
    }

    fn line_of(text: &str) -> usize {
        parse(text).expect_err("bad file").line
    }

    #[test]
    fn bad_files_name_their_line() {
        assert_eq!(line_of(&SMALL.replace("0 0 0 90 0 0 0 0 0\n", "")), 19);
        assert_eq!(line_of(&SMALL.replace("1 2 3 0 0 0", "1 2 3 0 0 x")), 19);
        assert_eq!(line_of(&SMALL.replace("CHANNELS 3 Zrotation", "CHANNELS 4 Zrotation")), 9);
        assert_eq!(line_of(&SMALL.replace("Frames: 2", "Frames: 99999999999")), 17);
        let wide = SMALL.replace("End Site", "JOINT Neck\n{\nOFFSET 0 1 0\nCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\nEnd Site").replace("    }\n  }\n}", "    }\n}\n  }\n}");
        let e = parse(&wide).expect_err("a frame too short");
        assert_eq!(e.problem, BvhProblem::MissingValues { frame: 1, got: 9, channels: 15 }, "{e}");
        let e = parse(&wide.replace("Frames: 2", "Frames: 999999")).expect_err("too many values");
        assert_eq!(e.problem, BvhProblem::TooManyValues { frames: 999999, channels: 15, max: MAX_VALUES }, "{e}");
        let e = parse(&SMALL.replace("Frames: 2", "Frames: 999999")).expect_err("truncated");
        assert_eq!(e.problem, BvhProblem::TooFewFrames { read: 2, declared: 999999 }, "{e}");
        let e = parse(&SMALL.replace("OFFSET 0 10 0", "OFFSET 0 1e999 0")).expect_err("infinite");
        let item = Item::Offset { axis: "y".into() };
        assert_eq!(e.problem, BvhProblem::TooLarge { item, text: "1e999".into(), max: MAX_ABS_VALUE }, "{e}");
        let e = parse(&SMALL[..37]).expect_err("truncated in the root");
        assert_eq!(e.problem, BvhProblem::Truncated { expected: Item::Word { word: "CHANNELS".into() } }, "{e}");
        assert_eq!(line_of(&SMALL.replace("1 2 3 0 0 0 0 0 0", "1 2 3 0 0 0 0 0 0 7")), 19);
        assert_eq!(line_of(&SMALL.replace("JOINT Chest", "JOINT Hips")), 6);
        assert_eq!(line_of(&SMALL.replace("Xrotation Yrotation\n  JOINT", "Xrotation Wrotation\n  JOINT")), 5);
        assert_eq!(line_of(&SMALL[..37]), 4);
        assert_eq!(line_of(""), 1);
        assert_eq!(line_of(&SMALL.replace("OFFSET 0 10 0", "OFFSET 0 ten 0")), 8);
        assert_eq!(line_of(&SMALL.replace("Frame Time: 0.5", "Frame Time: -1")), 18);
        assert_eq!(line_of(&format!("{SMALL}1 2 3 0 0 0 0 0 0\n")), 21);
    }

    #[test]
    fn deep_hierarchies_are_refused_without_recursing_far() {
        let mut s = String::from("HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 0\n");
        for i in 0..10_000 {
            s.push_str(&format!("JOINT j{i}\n{{\nOFFSET 0 1 0\nCHANNELS 0\n"));
        }
        let e = parse(&s).expect_err("too deep");
        assert_eq!(e.problem, BvhProblem::TooDeep { max: MAX_DEPTH }, "{e}");
    }
}
