//! Models generated from URDFs whose names are hostile (newlines, quotes, comment terminators, keywords,
//! Unicode line separators, code to inject; written by `build.rs`) compile, keep every name exactly as the
//! URDF spelled it, and pass the property checks: names reach the generated code only escaped, or as
//! validated identifiers.

#[allow(dead_code, non_camel_case_types)]
mod hostile {
    include!(concat!(env!("OUT_DIR"), "/hostile_names.rs"));
}

use tvdyn_tests::properties::check_model;

#[test]
fn hostile_names_compile_and_round_trip() {
    let samples = hostile::samples();
    assert_eq!(samples.len(), 6);
    let mut carried = 0;
    for (given, (robot, joints, frames, phi0, phi1)) in &samples {
        let [name, base, upper, fore, tool, shoulder, elbow, _mount] = *given;
        assert_eq!(*robot, name, "the robot's name is the URDF's");
        assert_eq!(
            *joints,
            [shoulder, elbow],
            "the joints' names are the URDF's"
        );
        assert_eq!(
            *frames,
            [base, upper, fore, tool],
            "the links' names are the URDF's"
        );
        // Each parameter is `link.field` of the link as written: upper's and fore's constant, the annotated
        // tool's (kept apart though fixed to fore) time-varying.
        let of = |names: &[&str], link: &str| {
            names
                .iter()
                .filter(|p| p.starts_with(&format!("{link}.")))
                .count()
        };
        assert!(of(phi0, upper) > 0 && of(phi0, fore) > 0, "{phi0:?}");
        assert_eq!(of(phi1, tool), 7, "{phi1:?}");
        // The names that reach the code and the one that is lumped away (the fixed joint's).
        let reported: Vec<&str> = std::iter::once(*robot)
            .chain(joints.iter().copied())
            .chain(frames.iter().copied())
            .collect();
        carried += given[..7].iter().filter(|n| reported.contains(n)).count();
    }
    assert_eq!(
        carried,
        6 * 7,
        "every name but the fixed joint's is reported as written"
    );
    // The samples carry the injections into names that reach the code: a newline, a quote, a comment
    // terminator, code.
    let all: String = samples
        .iter()
        .flat_map(|(given, _)| given[..7].iter().copied())
        .collect();
    for piece in ["\n", "\"", "*/", "fn"] {
        assert!(all.contains(piece), "no name carries {piece:?}: {all:?}");
    }
    check_model(&hostile::Hostile0, 1, 20, 2.0);
    check_model(&hostile::Hostile5, 2, 20, 2.0);
}
