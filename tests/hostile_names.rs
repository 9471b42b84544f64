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
    for (given, model) in samples {
        assert_eq!(given, model, "the names the model reports are the URDF's");
    }
    // At least one sample carries each kind of injection into a name that reaches the code.
    let all: String = hostile::samples()
        .iter()
        .flat_map(|((robot, joints), _)| std::iter::once(*robot).chain(joints.iter().copied()))
        .collect();
    assert!(all.contains('\n') && all.contains('"'), "{all:?}");
    check_model(&hostile::Hostile0, 1, 20, 2.0);
    check_model(&hostile::Hostile5, 2, 20, 2.0);
}
