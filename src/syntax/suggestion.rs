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
/// (the optimal string alignment distance).
#[must_use]
pub fn edit_distance(a: &str, b: &str) -> usize {
    let a: Vec<char> = a.chars().map(|c| c.to_ascii_lowercase()).collect();
    let b: Vec<char> = b.chars().map(|c| c.to_ascii_lowercase()).collect();
    // d[i][j]: the distance between the first i characters of a and the first j of b.
    let mut d = vec![vec![0; b.len() + 1]; a.len() + 1];
    for (i, row) in d.iter_mut().enumerate() {
        row[0] = i;
    }
    d[0] = (0..=b.len()).collect();
    for i in 1..=a.len() {
        for j in 1..=b.len() {
            let cost = usize::from(a[i - 1] != b[j - 1]);
            d[i][j] = (d[i - 1][j] + 1).min(d[i][j - 1] + 1).min(d[i - 1][j - 1] + cost);
            if i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] {
                d[i][j] = d[i][j].min(d[i - 2][j - 2] + 1);
            }
        }
    }
    d[a.len()][b.len()]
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
