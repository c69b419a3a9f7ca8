//! The colours a lesson may name.

/// A colour a lesson may ask for with `color`; how it looks on screen is the renderer's.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Color {
    /// `orange`
    Orange,
    /// `purple`
    Purple,
    /// `cyan`
    Cyan,
    /// `magenta`
    Magenta,
    /// `gold`
    Gold,
    /// `brown`
    Brown,
    /// `green`
    Green,
    /// `red`
    Red,
    /// `blue`
    Blue,
    /// `pink`
    Pink,
    /// `white`
    White,
    /// `gray`
    Gray,
}

impl Color {
    /// Every colour, in the order the docs list them.
    pub const ALL: [Color; 12] = [
        Self::Orange,
        Self::Purple,
        Self::Cyan,
        Self::Magenta,
        Self::Gold,
        Self::Brown,
        Self::Green,
        Self::Red,
        Self::Blue,
        Self::Pink,
        Self::White,
        Self::Gray,
    ];

    /// The colours vectors without a `color` take, in turn.
    pub const IN_TURN: [Color; 6] = [Self::Orange, Self::Purple, Self::Cyan, Self::Magenta, Self::Gold, Self::Brown];

    /// The name a lesson writes.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Orange => "orange",
            Self::Purple => "purple",
            Self::Cyan => "cyan",
            Self::Magenta => "magenta",
            Self::Gold => "gold",
            Self::Brown => "brown",
            Self::Green => "green",
            Self::Red => "red",
            Self::Blue => "blue",
            Self::Pink => "pink",
            Self::White => "white",
            Self::Gray => "gray",
        }
    }

    /// The colour a lesson's word names.
    #[must_use]
    pub fn from_name(name: &str) -> Option<Color> {
        Self::ALL.into_iter().find(|c| c.name() == name)
    }

    /// The colours that mean x, y and z in every lesson: every frame's axes are drawn in them.
    pub const AXES: [Color; 3] = [Self::Red, Self::Green, Self::Blue];

    /// The axis (0, 1, 2 for x, y, z) this colour means, if it means one.
    #[must_use]
    pub fn axis(self) -> Option<usize> {
        Self::AXES.iter().position(|&c| c == self)
    }

    /// The colour the `n`-th vector without a `color` takes.
    #[must_use]
    pub fn in_turn(n: usize) -> Color {
        Self::IN_TURN[n % Self::IN_TURN.len()]
    }
}
