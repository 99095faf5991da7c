//! "Did you mean": the allowed name closest to a misspelt one.
//!
//! The distance is the optimal string alignment distance (Levenshtein with
//! adjacent transpositions, so `frnot` is one edit from `front`), compared
//! without regard to case. A candidate is suggested when it is within
//! [`max_distance`] edits, and it is the unique closest one: a tie between
//! two names suggests neither, rather than guess.

/// Names longer than this are not compared: no allowed name is near it,
/// and the comparison is quadratic in the length.
const MAX_LEN: usize = 64;

/// How many edits a name of `len` characters may be from a suggestion:
/// one for short names, a third of the length for longer ones.
fn max_distance(len: usize) -> usize {
    (len / 3).max(1)
}

/// The candidate closest to `name`, when one is close enough and unique.
pub(crate) fn closest<'a>(
    name: &str,
    candidates: impl IntoIterator<Item = &'a str>,
) -> Option<&'a str> {
    let written = name;
    let name: Vec<char> = name.chars().flat_map(char::to_lowercase).collect();
    if name.is_empty() || name.len() > MAX_LEN {
        return None;
    }
    let limit = max_distance(name.len());
    let mut best: Option<(usize, &str)> = None;
    let mut tied = false;
    for candidate in candidates {
        let lower: Vec<char> = candidate.chars().flat_map(char::to_lowercase).collect();
        if lower.len().abs_diff(name.len()) > limit {
            continue;
        }
        let d = distance(&name, &lower);
        // 0 is a name that differs only in case: the best suggestion there is.
        if candidate == written || d > limit {
            continue;
        }
        match best {
            Some((b, _)) if d > b => {}
            Some((b, previous)) if d == b => tied |= previous != candidate,
            _ => {
                best = Some((d, candidate));
                tied = false;
            }
        }
    }
    best.filter(|_| !tied).map(|(_, candidate)| candidate)
}

/// The optimal string alignment distance between `a` and `b`.
fn distance(a: &[char], b: &[char]) -> usize {
    // Three rows: the one before the previous (for transpositions), the
    // previous and the current.
    let mut before: Vec<usize> = vec![0; b.len() + 1];
    let mut previous: Vec<usize> = (0..=b.len()).collect();
    let mut current: Vec<usize> = vec![0; b.len() + 1];
    for i in 1..=a.len() {
        current[0] = i;
        for j in 1..=b.len() {
            let cost = usize::from(a[i - 1] != b[j - 1]);
            let mut d = (previous[j] + 1)
                .min(current[j - 1] + 1)
                .min(previous[j - 1] + cost);
            if i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] {
                d = d.min(before[j - 2] + 1);
            }
            current[j] = d;
        }
        std::mem::swap(&mut before, &mut previous);
        std::mem::swap(&mut previous, &mut current);
    }
    previous[b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn d(a: &str, b: &str) -> usize {
        let a: Vec<char> = a.chars().collect();
        let b: Vec<char> = b.chars().collect();
        distance(&a, &b)
    }

    #[test]
    fn distances() {
        assert_eq!(d("", ""), 0);
        assert_eq!(d("abc", ""), 3);
        assert_eq!(d("kitten", "sitting"), 3);
        assert_eq!(d("frnot", "front"), 1);
        assert_eq!(d("shinyness", "shininess"), 1);
        assert_eq!(d("PerFragmnet", "PerFragment"), 1);
        assert_eq!(d("positon", "position"), 1);
    }

    #[test]
    fn suggestions() {
        let fields = ["ambient", "diffuse", "specular", "emission", "shininess"];
        assert_eq!(closest("shinyness", fields), Some("shininess"));
        assert_eq!(closest("Diffuse", fields), Some("diffuse"));
        assert_eq!(closest("colour", fields), None);
        assert_eq!(
            closest("diffuse", fields),
            None,
            "an exact name needs no help"
        );
        assert_eq!(
            closest("PerFragmnet", ["PerVertex", "PerFragment"]),
            Some("PerFragment")
        );
        // A tie suggests nothing.
        assert_eq!(closest("ab", ["ac", "ad"]), None);
        assert_eq!(closest(&"x".repeat(100), fields), None);
    }
}
