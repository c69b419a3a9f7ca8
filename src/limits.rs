//! Every limit a lesson is held to, in one place.
//!
//! Each guards against a lesson that would take minutes, gigabytes or the whole stack, and each
//! is reported as an error that names it, before the work is done.

/// The most bytes a lesson file may have.
pub const MAX_LESSON_BYTES: u64 = 16 << 20;

/// After this many errors a lesson is not read further: the first ones are what a teacher
/// fixes first, and a file of garbage must not take minutes to reject.
pub const MAX_ERRORS: usize = 100;

/// How deeply expressions may nest (brackets, signs, powers, calls). A chain of terms
/// (`1 + 1 + …`, `2 2 2 …`) is a list, not a nesting, so it may be as long as the file.
pub const MAX_DEPTH: usize = 64;

/// The most animation frames one lesson may ask for.
pub const MAX_TICKS: u64 = 2_000_000;

/// The most small rotations one `drift` may compose.
pub const MAX_DRIFT_STEPS: u64 = 10_000_000;

/// The most steps one lesson may have.
pub const MAX_STEPS: usize = 2_000;

/// The most frames, vectors, `let`s and `symbol`s one lesson may define.
pub const MAX_NAMES: usize = 1_000;

/// The largest angle a rotation may have: a thousand turns.
pub const MAX_ANGLE_DEG: f64 = 360_000.0;

/// The most points a traced path keeps, whatever the number of frames.
pub const MAX_PATH_POINTS: u64 = 181;

/// The most terms a product in an `expand` may have, and so the most partial products listed
/// for one factor.
pub const MAX_EXPAND_TERMS: usize = 400;

/// The most factors a power in an `expand` may multiply out.
pub const MAX_EXPAND_POWER: u32 = 8;

/// The most factors one `expand` writes out, one paragraph each.
pub const MAX_EXPAND_FACTORS: usize = 64;

/// The largest whole power of a quaternion, either sign, written out as a product; past it, and
/// for any other real power, `q^t = exp(t log q)`.
pub const MAX_QUAT_POWER: u32 = 64;

/// The most times a `repeat` repeats.
pub const MAX_REPEAT: u64 = 10_000;

/// The most statements a lesson carries out in all, counting each time round a `repeat`: about
/// as many as a file within [`MAX_LESSON_BYTES`] can hold written out (a million motions keep
/// about 300 MB, and take half a second).
pub const MAX_EVALUATIONS: u64 = 1_000_000;

/// The most bytes of tables of samples (`data … from FILE`) a lesson may read, in one table or
/// in all: a million rows of ten columns, with room to spare.
pub const MAX_DATA_BYTES: u64 = 256 << 20;

/// The most terms the `expect … throughout` checks of a lesson evaluate in all, counting each
/// check's terms once a frame: ten terms at every one of [`MAX_TICKS`] frames. So neither a long
/// check, nor a long motion, nor a check in a `repeat` can multiply the work without bound.
pub const MAX_THROUGHOUT_TERMS: u64 = 10 * MAX_TICKS;

/// The most motions that leave a traced path. Each path is an entity, a chunk of its own, which
/// the recording's footer indexes (about 16 kB each until the file is written), so past this a
/// motion still plays, but is not traced.
pub const MAX_PATHS: usize = 2_000;

/// The most terms one call of a lesson's function may evaluate, counting those of the functions
/// its body calls: a hundred times a long formula, and far below what doubling a body through
/// a few definitions would reach.
pub const MAX_DEFINITION_TERMS: u64 = 10_000;

/// How deeply a lesson's functions may call each other: a body that calls a function whose body
/// calls another is three deep. With [`MAX_DEPTH`] within each body, this bounds how deep a
/// call evaluates.
pub const MAX_DEFINITION_DEPTH: usize = 8;

/// The most parameters a lesson's function may take.
pub const MAX_PARAMETERS: usize = 16;

/// The most operations on `answer` an `ask … accept` condition may hold: a page works each one
/// out for every answer, and its tree is as deep as it is long.
pub const MAX_CONDITION_TERMS: usize = 256;
