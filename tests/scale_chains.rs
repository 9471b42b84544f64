//! Scale: generated chains of n = 2 … 12 joints (3-D, axes alternating, one annotated link) generate,
//! compile and pass the property tests of the generator for every n (issue 4, must-show 4).

use tvdyn_tests::evaluation::compare;
use tvdyn_tests::properties::check_model;
use tvdyn_tests::synthetic::chain_urdf;

macro_rules! chains {
    ($($name:ident $n:literal $path:literal $test:ident),* $(,)?) => {
        $(
            #[derive(Debug, tvdyn::Model)]
            #[tvdyn(urdf = $path)]
            struct $name;

            #[test]
            fn $test() {
                check_model(&$name, $n, 60, 2.0);
            }
        )*
    };
}

chains!(
    Chain2 2 "fixtures/chains/chain2.urdf" chain2_properties,
    Chain3 3 "fixtures/chains/chain3.urdf" chain3_properties,
    Chain4 4 "fixtures/chains/chain4.urdf" chain4_properties,
    Chain5 5 "fixtures/chains/chain5.urdf" chain5_properties,
    Chain6 6 "fixtures/chains/chain6.urdf" chain6_properties,
    Chain7 7 "fixtures/chains/chain7.urdf" chain7_properties,
    Chain8 8 "fixtures/chains/chain8.urdf" chain8_properties,
    Chain9 9 "fixtures/chains/chain9.urdf" chain9_properties,
    Chain10 10 "fixtures/chains/chain10.urdf" chain10_properties,
    Chain11 11 "fixtures/chains/chain11.urdf" chain11_properties,
    Chain12 12 "fixtures/chains/chain12.urdf" chain12_properties,
);

/// The 12-joint chain, compiled in the dev profile, equals the library's evaluation of the symbolic model:
/// its regressor (2,035 temporaries) declares its temporaries up front in groups, its other large terms
/// keep them in an array (`tvdyn-codegen`'s `Storage`; the unit test
/// `the_twelve_joint_chain_has_its_regressor_in_segments` pins which is which).
#[test]
fn compiled_chain12_equals_symbolic_evaluation() {
    compare(&Chain12, "tests/fixtures/chains/chain12.urdf", 14, 20);
}

/// The fixtures are what `chain_urdf` writes (regenerate with TVDYN_BLESS=1).
#[test]
fn chain_fixtures_are_up_to_date() {
    for n in 2..=12 {
        let path = format!(
            "{}/fixtures/chains/chain{n}.urdf",
            env!("CARGO_MANIFEST_DIR")
        );
        let text = chain_urdf(n);
        if std::env::var_os("TVDYN_BLESS").is_some() {
            std::fs::write(&path, &text).unwrap();
        }
        assert_eq!(
            std::fs::read_to_string(&path).unwrap(),
            text,
            "{path} is stale: run with TVDYN_BLESS=1"
        );
    }
}

/// The regressor at v = q̇ is emitted on its own while the regressor has at most
/// `TORQUE_REGRESSOR_MAX_OPS` operations (the 12-joint chain's 8754), and past it (the 16-joint chain's
/// 15,011) left to the trait's default, `regressor(q, q̇, q̇, a)`, so that the long chains' builds do not
/// compile a second regressor; both agree with the regressor (`check_model`, above, on the 12-joint chain).
#[test]
fn the_regressor_at_v_equal_qd_is_emitted_up_to_its_limit() {
    for (n, emitted) in [(12, true), (16, false)] {
        let code =
            tvdyn_codegen::generate("chain.urdf", &chain_urdf(n), "Chain", &Default::default())
                .unwrap_or_else(|e| panic!("chain{n}: {e:?}"));
        assert_eq!(
            code.contains("fn torque_regressor<"),
            emitted,
            "chain{n}: torque_regressor emitted should be {emitted}"
        );
        assert_eq!(
            code.contains("//   Yτ: "),
            emitted,
            "chain{n}: the header's choice of form"
        );
    }
}
