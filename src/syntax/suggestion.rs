//! "Did you mean …?": the nearest known word by edit distance.

/// The candidate nearest to `word`, if it is near enough to be a likely typo: at most a third of
/// the word's length in edits (and at least one). Words of one or two letters get no
/// suggestion: every other short name is one edit away.
#[must_use]
pub fn suggest<'a>(word: &str, candidates: impl IntoIterator<Item = &'a str>) -> Option<String> {
    if word.chars().count() < 3 {
        return None;
    }
    let limit = (word.chars().count() / 3).max(1);
    candidates
        .into_iter()
        .filter(|candidate| *candidate != word)
        .map(|candidate| (edit_distance(word, candidate), candidate))
        .filter(|(distance, _)| *distance <= limit)
        .min_by_key(|(distance, _)| *distance)
        .map(|(_, candidate)| candidate.to_owned())
}

/// The edit distance between `a` and `b`, in characters, ignoring ASCII case: insertions,
/// deletions, substitutions and swaps of two neighbours (`boyd` → `body`) count one each
/// (the optimal string alignment distance, as `strsim` computes it).
#[must_use]
pub fn edit_distance(a: &str, b: &str) -> usize {
    strsim::osa_distance(&a.to_ascii_lowercase(), &b.to_ascii_lowercase())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distances() {
        assert_eq!(edit_distance("rotate", "rotate"), 0);
        assert_eq!(edit_distance("rotat", "rotate"), 1);
        assert_eq!(edit_distance("globl", "global"), 1);
        assert_eq!(edit_distance("", "abc"), 3);
        assert_eq!(edit_distance("boyd", "body"), 1);
    }

    #[test]
    fn suggests_only_near_words() {
        assert_eq!(suggest("rotat", ["rotate", "frame"]).as_deref(), Some("rotate"));
        assert_eq!(suggest("LOCAL", ["global", "local"]).as_deref(), Some("local"));
        assert_eq!(suggest("banana", ["rotate", "frame"]), None);
        assert_eq!(suggest("b", ["x", "a"]), None);
    }
}
