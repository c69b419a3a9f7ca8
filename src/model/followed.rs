//! What `plot FRAME speed|norm|angles` follows of a frame through its motions. Each quantity is
//! described here once: its word, the curves it draws and what they are called, its view's title
//! and range, and its value at a tick. A new one is a variant and its arms in this file, and a
//! function in the table of functions if `expect` should read it.

use glam::DQuat;

use crate::math;

/// A quantity of a frame that a plot follows through the frame's motions.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Followed {
    /// The angle turned per animation frame, in degrees.
    Speed,
    /// The quaternion's norm `|q|`.
    Norm,
    /// Its yaw, pitch and roll (the intrinsic z, y′, x″ angles), in degrees: three curves.
    Angles,
}

/// How far above a view's greatest value its scalar range goes, as a factor: the top quarter
/// of a plot is the legend's, and a curve that rises to its end ends in that corner.
pub const LEGEND_HEADROOM: f64 = 1.4;

/// How the view of a followed quantity sets its scalar range.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Range {
    /// From zero to `headroom` times the greatest value its view shows, at least `at_least`, or
    /// to `if_zero` if every value is zero: so that a rate reads as a rate, and a norm of 1 as 1.
    FromZero {
        /// The margin above the greatest value, as a factor.
        headroom: f64,
        /// The least the top may be.
        at_least: f64,
        /// The top when there is nothing above zero.
        if_zero: f64,
    },
    /// A fixed range, whatever the values.
    Fixed(f64, f64),
}

impl Followed {
    /// Every quantity, in the order the docs give them.
    pub const ALL: [Followed; 3] = [Followed::Speed, Followed::Norm, Followed::Angles];

    /// Its word in `plot FRAME WORD`.
    #[must_use]
    pub fn word(self) -> &'static str {
        match self {
            Self::Speed => "speed",
            Self::Norm => "norm",
            Self::Angles => "angles",
        }
    }

    /// How many curves it draws.
    #[must_use]
    pub fn curves(self) -> usize {
        match self {
            Self::Speed | Self::Norm => 1,
            Self::Angles => 3,
        }
    }

    /// Whether its values are angles, in degrees.
    #[must_use]
    pub fn in_degrees(self) -> bool {
        match self {
            Self::Speed | Self::Angles => true,
            Self::Norm => false,
        }
    }

    /// The value of curve `curve` at a tick where the frame's quantity is `now`, and was
    /// `before` a tick earlier (if it existed then). `None` where it has none.
    #[must_use]
    pub fn value(self, curve: usize, before: Option<DQuat>, now: DQuat) -> Option<f64> {
        self.values(before, now).get(curve).copied().flatten()
    }

    /// The values of all its curves at once (as [`Followed::value`]), the first
    /// [`Followed::curves`] of three.
    #[must_use]
    pub fn values(self, before: Option<DQuat>, now: DQuat) -> [Option<f64>; 3] {
        match self {
            Self::Speed => [before.map(|before| math::rotation_angle_between(before, now).to_degrees()), None, None],
            Self::Norm => [Some(now.length()), None, None],
            Self::Angles => {
                let yaw_pitch_roll = math::euler::Sequence([2, 1, 0]);
                let q = math::normalized_or_identity(now);
                let angles = math::euler::from_quat(math::euler::Order::Intrinsic, yaw_pitch_roll, q);
                angles.map(|angle| Some(angle.to_degrees()))
            }
        }
    }

    /// Whether a value needs the tick before it ([`Followed::value`]'s `before`).
    #[must_use]
    pub fn needs_before(self) -> bool {
        self == Self::Speed
    }

    /// The group of views it is shown in for `frame`, below `/plots`: one view for every
    /// frame's speeds, one for the norms, one for each frame's three angles.
    #[must_use]
    pub fn group(self, frame: &str) -> String {
        match self {
            Self::Speed | Self::Norm => self.word().to_owned(),
            Self::Angles => format!("angles/{frame}"),
        }
    }

    /// Where curve `curve` of `frame` is, below `/plots`.
    #[must_use]
    pub fn path(self, frame: &str, curve: usize) -> String {
        match self {
            Self::Speed | Self::Norm => format!("{}/{frame}", self.word()),
            Self::Angles => format!("angles/{frame}/{curve}"),
        }
    }

    /// The title of its view.
    #[must_use]
    pub fn title(self, frame: &str) -> String {
        match self {
            Self::Speed => "Degrees turned per frame".into(),
            Self::Norm => "Quaternion norm |q|".into(),
            Self::Angles => format!("{frame}: yaw, pitch, roll (degrees)"),
        }
    }

    /// The name of curve `curve` of `frame` in the legend: the frame's alone where the view's
    /// title says what is plotted.
    #[must_use]
    pub fn label(self, frame: &str, curve: usize) -> String {
        match self {
            Self::Speed | Self::Norm => frame.to_owned(),
            Self::Angles => ["yaw ψ (z)", "pitch θ (y′)", "roll φ (x″)"][curve].into(),
        }
    }

    /// The axis (0, 1, 2 for x, y, z) whose colour curve `curve` has, if not the frame's own:
    /// yaw turns about z, pitch about y′, roll about x″.
    #[must_use]
    pub fn axis_color(self, curve: usize) -> Option<usize> {
        match self {
            Self::Speed | Self::Norm => None,
            Self::Angles => Some(2 - curve),
        }
    }

    /// Its view's scalar range.
    #[must_use]
    pub fn range(self) -> Range {
        match self {
            // From zero, so a speed reads as a speed, to well above the fastest: the legend
            // stands in the top right corner, where a curve that ends at its greatest ends.
            Self::Speed => Range::FromZero { headroom: LEGEND_HEADROOM, at_least: 0.0, if_zero: 1.0 },
            // From zero, so that a norm of 1 reads as 1, to well above 1 or the longest.
            Self::Norm => {
                Range::FromZero { headroom: LEGEND_HEADROOM, at_least: LEGEND_HEADROOM, if_zero: LEGEND_HEADROOM }
            }
            // Angles over their whole range, so that a wrap from +180° to −180° reads as one.
            Self::Angles => Range::Fixed(-180.0, 180.0),
        }
    }
}

impl Range {
    /// The range for a view whose greatest value is `largest()`, which is found only if the
    /// range depends on it: finding it walks every plot of the view.
    #[must_use]
    pub fn for_largest(self, largest: impl FnOnce() -> f64) -> (f64, f64) {
        match self {
            Self::FromZero { headroom, at_least, if_zero } => {
                let largest = largest();
                (0.0, if largest > 0.0 { (headroom * largest).max(at_least) } else { if_zero })
            }
            Self::Fixed(low, high) => (low, high),
        }
    }
}
