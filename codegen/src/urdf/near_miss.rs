//! Near misses of element names: a misspelt or wrongly-cased element is not an error of XML, and URDF
//! readers ignore unknown elements, so `<Inertial>`, `<time_varyng>` or `<Origin>` would silently drop what
//! they hold. The parser refuses the ones that are one slip away from an element it reads.

/// The name among `known` that `name` is a near miss of: the same but for case or `-` for `_`, or within
/// one edit (two for names of eight or more letters) of a name of at least four letters, the fewest edits
/// away (the first of those in `known`'s order): `joint_6` is not taken for `joint_1` because both are in
/// reach of `jont_6`. An exact match is not a near miss.
pub fn near_miss<'k>(name: &str, known: &[&'k str]) -> Option<&'k str> {
    near_misses(name, known).first().copied()
}

/// Every name among `known` that `name` is a near miss of at the fewest edits, in `known`'s order: the
/// one of [`near_miss`] and those as close as it (`joint9` is one edit from each of `joint1` … `joint8`,
/// and which was meant is the user's to say).
pub fn near_misses<'k>(name: &str, known: &[&'k str]) -> Vec<&'k str> {
    if known.contains(&name) {
        return Vec::new();
    }
    let normal = normalise(name);
    if let Some(k) = known.iter().find(|k| normalise(k) == normal) {
        return vec![*k];
    }
    let within: Vec<(usize, &'k str)> = known
        .iter()
        .filter(|k| k.len() >= 4)
        .filter_map(|k| {
            let budget = if k.len() >= 8 { 2 } else { 1 };
            let distance = edit_distance(&normal, k, budget);
            (distance <= budget).then_some((distance, *k))
        })
        .collect();
    let fewest = within.iter().map(|&(d, _)| d).min();
    within
        .into_iter()
        .filter(|&(d, _)| Some(d) == fewest)
        .map(|(_, k)| k)
        .collect()
}

fn normalise(name: &str) -> String {
    name.chars()
        .map(|c| {
            if c == '-' {
                '_'
            } else {
                c.to_ascii_lowercase()
            }
        })
        .collect()
}

/// The optimal-string-alignment distance (insertions, deletions, substitutions and adjacent
/// transpositions) between `a` and `b`, or `budget + 1` once it is sure to exceed `budget`.
fn edit_distance(a: &str, b: &str, budget: usize) -> usize {
    let (a, b): (Vec<char>, Vec<char>) = (a.chars().collect(), b.chars().collect());
    if a.len().abs_diff(b.len()) > budget {
        return budget + 1;
    }
    // d[i][j]: distance between a[..i] and b[..j].
    let mut d = vec![vec![0usize; b.len() + 1]; a.len() + 1];
    for (i, row) in d.iter_mut().enumerate() {
        row[0] = i;
    }
    for j in 0..=b.len() {
        d[0][j] = j;
    }
    for i in 1..=a.len() {
        for j in 1..=b.len() {
            let cost = usize::from(a[i - 1] != b[j - 1]);
            let mut best = (d[i - 1][j] + 1)
                .min(d[i][j - 1] + 1)
                .min(d[i - 1][j - 1] + cost);
            if i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] {
                best = best.min(d[i - 2][j - 2] + 1);
            }
            d[i][j] = best;
        }
    }
    d[a.len()][b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    const LINK: &[&str] = &["inertial", "visual", "collision", "time_varying"];

    /// Names as close as the first are all offered: which of the numbered joints was meant is not for the
    /// reader to guess.
    #[test]
    fn every_name_as_close_is_a_near_miss() {
        let joints = ["joint1", "joint2", "joint8", "gripper"];
        assert_eq!(
            near_misses("joint9", &joints),
            ["joint1", "joint2", "joint8"]
        );
        assert_eq!(near_miss("joint9", &joints), Some("joint1"));
        assert_eq!(near_misses("Joint8", &joints), ["joint8"], "case alone");
        assert!(near_misses("joint8", &joints).is_empty(), "an exact match");
        assert!(near_misses("elbow", &joints).is_empty());
    }

    /// Numbered names are each other's near misses: the closest is meant, not the first in reach.
    #[test]
    fn the_closest_name_is_the_one_meant() {
        let joints = ["arm_1_joint", "arm_2_joint", "arm_6_joint", "arm_7_joint"];
        assert_eq!(near_miss("arm_6_jont", &joints), Some("arm_6_joint"));
        let fingers = ["bravo_finger1_joint", "bravo_finger2_joint"];
        assert_eq!(
            near_miss("bravo_finger_2_joint", &fingers),
            Some("bravo_finger2_joint")
        );
        assert_eq!(
            near_miss("arm_9_joint", &joints),
            Some("arm_1_joint"),
            "ties: the first"
        );
    }

    #[test]
    fn slips_are_near_misses() {
        for (slip, meant) in [
            ("time_varyng", "time_varying"),
            ("Time_Varying", "time_varying"),
            ("time-varying", "time_varying"),
            ("timevarying", "time_varying"),
            ("time_vayring", "time_varying"),
            ("Inertial", "inertial"),
            ("inertail", "inertial"),
            ("VISUAL", "visual"),
        ] {
            assert_eq!(near_miss(slip, LINK), Some(meant), "{slip}");
        }
        assert_eq!(
            near_miss("Mass", &["mass", "inertia", "origin"]),
            Some("mass")
        );
        assert_eq!(near_miss("axes", &["axis", "limit"]), Some("axis"));
    }

    #[test]
    fn other_names_are_not() {
        for name in [
            "inertial",
            "gazebo",
            "sensor",
            "self_collide",
            "material",
            "x",
        ] {
            assert_eq!(near_miss(name, LINK), None, "{name}");
        }
        // Short names need an exact spelling up to case: "ax" is not "axis".
        assert_eq!(near_miss("ax", &["axis"]), None);
        assert_eq!(edit_distance("abc", "abcdef", 1), 2);
    }
}
