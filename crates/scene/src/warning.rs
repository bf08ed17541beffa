//! Warnings: non-fatal remarks about a scene, each with a stable code and name.
//!
//! Codes continue the numbering of the font checker (`W01xx` fonts, `W02xx` encodings in
//! `prismtext-ppf`): `W03xx` are the scene reader's. The message is the kind's `Display`.

use std::fmt;

use crate::model::Location;

/// A non-fatal remark about the scene (something accepted that the original would not, or that
/// looks like a mistake), at the record it concerns.
#[derive(Clone, Debug, PartialEq)]
pub struct Warning {
    /// Where.
    pub location: Location,
    /// What.
    pub kind: WarningKind,
}

impl fmt::Display for Warning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: warning: {}", self.location, self.kind)
    }
}

/// What a [`Warning`] is about. `Display` gives the message: one line, no trailing period.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum WarningKind {
    /// The scene or a data file is not UTF-8 and was decoded as Latin-1.
    Latin1,
    /// A record ran over more than one line (usually a missing number that made the reader take
    /// the next line's first number).
    RecordContinues {
        /// The record, e.g. "sphere" or "Eye".
        record: String,
        /// The line the record started on.
        start_line: u32,
        /// The line where reading it ended.
        end_line: u32,
    },
    /// The Objects list is empty.
    NoObjects,
    /// A section header line that looks like data (it is skipped all the same).
    HeaderLooksLikeData {
        /// The section: "View", "Colors", "Lights", ...
        section: &'static str,
        /// The start of the line (up to 40 characters).
        line: String,
    },
    /// A view half-angle in 0..90 but outside the original's 0.5..89.5.
    ViewAngleRange {
        /// "horizontal" or "vertical".
        which: &'static str,
        /// The angle, degrees.
        angle: f64,
    },
    /// A refraction index below 1, which the original refuses.
    RefractionBelowOne {
        /// The index.
        index: f64,
    },
    /// A cone whose apex radius exceeds its base radius, which the original refuses.
    ConeApexWider {
        /// Apex radius.
        apex_radius: f64,
        /// Base radius.
        base_radius: f64,
    },
    /// An all-zero transform matrix, ignored as the original does.
    ZeroTransform,
    /// A transform whose 3x3 part is singular: the object collapses.
    SingularTransform,
    /// A list (`67 0` .. `67 1`) of fewer than two objects, which the original refuses.
    ShortList {
        /// Line of the `67 0` record.
        opened_line: u32,
        /// Objects in the list.
        objects: usize,
    },
    /// A text object without an `AT` command.
    TextWithoutAt,
    /// A `SCALE` with depth 0.
    FlatText,
    /// An `AT` command with an empty string.
    EmptyString,
    /// More vertices than the index records use.
    UnusedVertices {
        /// "patch" or "polygon".
        record: &'static str,
        /// Vertices given.
        given: usize,
        /// Vertices used (the highest index).
        used: usize,
    },
    /// A texture's colour map file could not be read; the texture keeps its default colours.
    ColourMapUnreadable {
        /// Why, with the file and every place tried.
        reason: String,
    },
    /// A texture's colour map file does not hold 256 lines `r g b`.
    ColourMapInvalid {
        /// Where and how reading it failed.
        reason: String,
    },
}

impl WarningKind {
    /// Stable code, e.g. `W0302`.
    pub fn code(&self) -> &'static str {
        self.code_and_name().0
    }

    /// Kebab-case name of the code, e.g. `record-continues`.
    pub fn name(&self) -> &'static str {
        self.code_and_name().1
    }

    fn code_and_name(&self) -> (&'static str, &'static str) {
        match self {
            WarningKind::Latin1 => ("W0301", "latin1-file"),
            WarningKind::RecordContinues { .. } => ("W0302", "record-continues"),
            WarningKind::NoObjects => ("W0303", "no-objects"),
            WarningKind::HeaderLooksLikeData { .. } => ("W0304", "header-looks-like-data"),
            WarningKind::ViewAngleRange { .. } => ("W0305", "view-angle-range"),
            WarningKind::RefractionBelowOne { .. } => ("W0306", "refraction-below-one"),
            WarningKind::ConeApexWider { .. } => ("W0307", "cone-apex-wider"),
            WarningKind::ZeroTransform => ("W0308", "zero-transform"),
            WarningKind::SingularTransform => ("W0309", "singular-transform"),
            WarningKind::ShortList { .. } => ("W0310", "short-list"),
            WarningKind::TextWithoutAt => ("W0311", "text-without-at"),
            WarningKind::FlatText => ("W0312", "flat-text"),
            WarningKind::EmptyString => ("W0313", "empty-string"),
            WarningKind::UnusedVertices { .. } => ("W0314", "unused-vertices"),
            WarningKind::ColourMapUnreadable { .. } => ("W0315", "colour-map-unreadable"),
            WarningKind::ColourMapInvalid { .. } => ("W0316", "colour-map-invalid"),
        }
    }
}

impl fmt::Display for WarningKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            WarningKind::Latin1 => write!(f, "this file is not UTF-8; it was read as Latin-1"),
            WarningKind::RecordContinues {
                record,
                start_line,
                end_line,
            } => write!(
                f,
                "the {record} record continues on line {end_line}; a number may be missing on \
                 line {start_line}"
            ),
            WarningKind::NoObjects => write!(f, "the scene has no objects"),
            WarningKind::HeaderLooksLikeData { section, line } => write!(
                f,
                "this line is skipped as the {section} header line, but it looks like data: \
                 '{line}'"
            ),
            WarningKind::ViewAngleRange { which, angle } => write!(
                f,
                "the {which} view angle {angle} is outside 0.5..89.5 (the original refuses it)"
            ),
            WarningKind::RefractionBelowOne { index } => write!(
                f,
                "refraction index {index} is below 1 (the original refuses it)"
            ),
            WarningKind::ConeApexWider {
                apex_radius,
                base_radius,
            } => write!(
                f,
                "the cone apex radius {apex_radius} is larger than its base radius \
                 {base_radius} (accepted; the original refuses it: the base comes first)"
            ),
            WarningKind::ZeroTransform => {
                write!(
                    f,
                    "all-zero transform matrix: ignored, as the original does"
                )
            }
            WarningKind::SingularTransform => write!(
                f,
                "the transform's 3x3 part is singular (the object collapses)"
            ),
            WarningKind::ShortList {
                opened_line,
                objects,
            } => write!(
                f,
                "the list opened at line {opened_line} holds {objects} object{} (the original \
                 requires at least 2)",
                if *objects == 1 { "" } else { "s" }
            ),
            WarningKind::TextWithoutAt => {
                write!(f, "this text object has no AT command: it draws nothing")
            }
            WarningKind::FlatText => write!(f, "SCALE depth is 0: the text is flat"),
            WarningKind::EmptyString => write!(f, "empty AT string"),
            WarningKind::UnusedVertices {
                record,
                given,
                used,
            } => write!(
                f,
                "{given} vertices given but the {record}s use only the first {used} (the \
                 original refuses extra vertices)"
            ),
            WarningKind::ColourMapUnreadable { reason } => {
                write!(f, "{reason}; the texture keeps its default colours")
            }
            WarningKind::ColourMapInvalid { reason } => write!(
                f,
                "colour map not used: {reason} (a map has 256 lines 'r g b')"
            ),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn codes_are_distinct_and_in_the_scene_range() {
        let kinds = [
            WarningKind::Latin1,
            WarningKind::RecordContinues {
                record: "sphere".into(),
                start_line: 1,
                end_line: 2,
            },
            WarningKind::NoObjects,
            WarningKind::HeaderLooksLikeData {
                section: "View",
                line: "1".into(),
            },
            WarningKind::ViewAngleRange {
                which: "vertical",
                angle: 0.1,
            },
            WarningKind::RefractionBelowOne { index: 0.5 },
            WarningKind::ConeApexWider {
                apex_radius: 2.0,
                base_radius: 1.0,
            },
            WarningKind::ShortList {
                opened_line: 1,
                objects: 0,
            },
            WarningKind::UnusedVertices {
                record: "patch",
                given: 5,
                used: 4,
            },
            WarningKind::ZeroTransform,
            WarningKind::SingularTransform,
            WarningKind::TextWithoutAt,
            WarningKind::FlatText,
            WarningKind::EmptyString,
            WarningKind::ColourMapUnreadable {
                reason: String::new(),
            },
            WarningKind::ColourMapInvalid {
                reason: String::new(),
            },
        ];
        let mut codes: Vec<&str> = kinds.iter().map(WarningKind::code).collect();
        assert!(codes.iter().all(|c| c.starts_with("W03") && c.len() == 5));
        codes.sort_unstable();
        codes.dedup();
        assert_eq!(codes.len(), kinds.len());
        let mut names: Vec<&str> = kinds.iter().map(WarningKind::name).collect();
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), kinds.len());
        assert_eq!(kinds.len(), 16, "every kind is listed here");
    }
}
