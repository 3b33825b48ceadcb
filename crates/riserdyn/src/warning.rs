//! Warnings: what a case allows but is more likely a slip than meant, or what setting up
//! a run found worth a second look. Each is typed, with the case key it concerns, so
//! that front ends and tests tell them apart by kind, not by their words.

use std::fmt;

/// What a warning is about.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum WarningKind {
    /// A regular wave above the breaking height (Miche): linear kinematics overstate it.
    BreakingWave,
    /// `waves.stretching = "none"` with a pin above the mean water level: extrapolated
    /// kinematics between the mean level and the crests.
    ExtrapolatedKinematics,
    /// A pin's prescribed motion takes it below the sea floor.
    PinBelowSeaFloor,
    /// A motion's ramp under a tenth of its period: an almost sudden start.
    AbruptRamp,
    /// A riser so much shorter than the distance between its pins that it starts
    /// stretched beyond steel's yield strain.
    StretchedBeyondYield,
    /// A seabed shallower than the sea the waves take.
    ShallowSeabed,
    /// An implicit step of fewer than ten per period of the shortest forcing.
    CoarseTimeStep,
    /// The bore pressure falls below the sea's somewhere on the initial shape.
    NetExternalPressure,
    /// Slugs shorter than two elements: the mesh sees them aliased.
    AliasedSlugs,
    /// A free-hanging riser below the sea floor, with no seabed to hold it.
    BelowSeaFloor,
}

impl WarningKind {
    /// A short stable name (kebab-case), as summary.json writes it.
    pub fn name(self) -> &'static str {
        match self {
            WarningKind::BreakingWave => "breaking-wave",
            WarningKind::ExtrapolatedKinematics => "extrapolated-kinematics",
            WarningKind::PinBelowSeaFloor => "pin-below-sea-floor",
            WarningKind::AbruptRamp => "abrupt-ramp",
            WarningKind::StretchedBeyondYield => "stretched-beyond-yield",
            WarningKind::ShallowSeabed => "shallow-seabed",
            WarningKind::CoarseTimeStep => "coarse-time-step",
            WarningKind::NetExternalPressure => "net-external-pressure",
            WarningKind::AliasedSlugs => "aliased-slugs",
            WarningKind::BelowSeaFloor => "below-sea-floor",
        }
    }
}

/// One warning: its kind, the dotted case key it concerns, and what is odd, with values
/// and units.
#[derive(Clone, Debug, PartialEq)]
pub struct Warning {
    /// What it is about.
    pub kind: WarningKind,
    /// The case key it concerns, e.g. `contents.slug_wavelength`.
    pub key: String,
    /// The message, with the values and units.
    pub message: String,
}

impl Warning {
    /// A warning of `kind` on `key`.
    pub fn new(kind: WarningKind, key: impl Into<String>, message: impl Into<String>) -> Self {
        Self {
            kind,
            key: key.into(),
            message: message.into(),
        }
    }
}

impl fmt::Display for Warning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}
