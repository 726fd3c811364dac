//! Every state gets an answer: finite controls or a typed error, the error the state
//! calls for where it says which (a non-finite component, ρα = 0), never a panic — for the original law (from ξ and from x) and the
//! hybrid law in both modes, at 100,000 states per system, inside and outside the
//! feasible set and on every singular set exactly.

use controller_core::hybrid::{Hybrid, Mode};
use controller_core::simulate::ClosedLoop;
use controller_core::{Control, ControlError, Gains, PolarSystem};
use proptest::prelude::*;
use systems::{SystemA, SystemA32, SystemB, SystemB32};

const TARGET: [f64; 3] = [3.0, 2.0, 4.0];
const CASES: u32 = 100_000;

/// One component: ordinary, large, or a special value.
fn component() -> impl Strategy<Value = f64> {
    prop_oneof![
        8 => -10.0..10.0f64,
        2 => -1e6..1e6f64,
        1 => prop::sample::select(vec![
            0.0, -0.0, f64::NAN, f64::INFINITY, f64::NEG_INFINITY, f64::MAX, f64::MIN_POSITIVE, 1e-300, -1e6, 1e6,
        ]),
    ]
}

/// The kinds of state that stress the law.
#[derive(Clone, Copy, Debug)]
enum Kind {
    /// Anything.
    Any,
    /// ρα = 0 exactly.
    OnTarget,
    /// α = β exactly: x* a power of two times g*2.
    OnTheLine,
    /// α = β ⊕ π: x* a negative power of two times g*2.
    OnTheOppositeLine,
    /// α on ∂Ω or ∂Ω′ exactly: x* along an axis.
    OnAnAxis(usize, bool),
}

fn kind() -> impl Strategy<Value = Kind> {
    prop_oneof![
        4 => Just(Kind::Any),
        1 => Just(Kind::OnTarget),
        2 => Just(Kind::OnTheLine),
        2 => Just(Kind::OnTheOppositeLine),
        2 => (1..3usize, any::<bool>()).prop_map(|(axis, positive)| Kind::OnAnAxis(axis, positive)),
    ]
}

/// A state of `kind` built from the components `xi` and an exponent `k` for scale.
fn state<S: PolarSystem>(system: &S, kind: Kind, xi: [f64; 3], k: i32) -> [f64; 3] {
    let scale = 2f64.powi(k);
    let g2 = system.g2(&xi);
    match kind {
        Kind::Any => xi,
        Kind::OnTarget => [xi[0], TARGET[1], TARGET[2]],
        Kind::OnTheLine => [xi[0], TARGET[1] + scale * g2[1], TARGET[2] + scale * g2[2]],
        Kind::OnTheOppositeLine => [xi[0], TARGET[1] - scale * g2[1], TARGET[2] - scale * g2[2]],
        Kind::OnAnAxis(axis, positive) => {
            let mut at = [xi[0], TARGET[1], TARGET[2]];
            at[axis] += if positive { scale } else { -scale };
            at
        }
    }
}

/// An `Ok` holds finite controls. The laws check that themselves before they return
/// `Ok`, so this half is the no-panic test it reads as.
fn assert_answer(answer: Result<Control, ControlError>, xi: [f64; 3]) {
    if let Ok(control) = answer {
        assert!(
            control.u1.is_finite() && control.u2.is_finite(),
            "{control:?} at {xi:?}"
        );
    }
}

/// The error a state must get, where the state alone says which: the first non-finite
/// component, or ρα = 0 off the target itself.
fn expected_error(kind: Kind, xi: [f64; 3]) -> Option<ControlError> {
    if let Some(index) = xi.iter().position(|v| !v.is_finite()) {
        return Some(ControlError::NonFiniteState {
            index,
            value: xi[index],
        });
    }
    (matches!(kind, Kind::OnTarget) && xi[0] != TARGET[0]).then_some(ControlError::RhoAlphaZero)
}

/// The law from ξ refuses a state of `kind` with the error the state calls for (in f64:
/// a single-precision law sees other components overflow).
fn assert_refused_as_expected<S: PolarSystem>(system: &S, kind: Kind, xi: [f64; 3]) {
    let Some(expected) = expected_error(kind, xi) else {
        return;
    };
    match (system.control(&xi), expected) {
        // NaN ≠ NaN: compare the variant and the index
        (
            Err(ControlError::NonFiniteState { index, .. }),
            ControlError::NonFiniteState { index: want, .. },
        ) => assert_eq!(index, want, "at {xi:?}"),
        (got, want) => assert_eq!(got, Err(want), "at {xi:?}"),
    }
}

/// Every law at `xi`: from ξ, from x, and the hybrid law in both modes.
fn assert_every_law_answers<S: PolarSystem>(system: &S, xi: [f64; 3]) {
    assert_answer(system.control(&xi), xi);
    let x = [0, 1, 2].map(|i| xi[i] - TARGET[i]);
    assert_answer(system.control_from_error(&x), xi);
    let hybrid = ClosedLoop::new(system).with_hybrid(Hybrid::switch(1e-3).unwrap());
    for mode in [Mode::Polar, Mode::Local] {
        assert_answer(hybrid.control(&xi, Some(mode)), xi);
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: CASES, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn system_a_always_answers(kind in kind(), xi in [component(), component(), component()], k in -60..20i32) {
        let system = SystemA::new(TARGET, Gains::PAPER).unwrap();
        let at = state(&system, kind, xi, k);
        assert_every_law_answers(&system, at);
        assert_refused_as_expected(&system, kind, at);
        // on either singular line, at an ordinary distance, System A is feasible: the
        // answer must be a control, not merely not a NaN
        if matches!(kind, Kind::OnTheLine | Kind::OnTheOppositeLine) && xi[0].abs() < 1e3 && (-30..10).contains(&k) {
            prop_assert!(system.control(&at).is_ok(), "{:?} at {at:?}", system.control(&at));
        }
    }

    #[test]
    fn system_b_always_answers(kind in kind(), xi in [component(), component(), component()], k in -60..20i32) {
        let system = SystemB::new(TARGET, Gains::PAPER).unwrap();
        let at = state(&system, kind, xi, k);
        assert_every_law_answers(&system, at);
        assert_refused_as_expected(&system, kind, at);
    }

    /// The single-precision controllers too: f32 overflows where f64 does not (a state
    /// of 1e39 is infinite in f32), and must still answer with a control or an error.
    #[test]
    fn single_precision_systems_always_answer(kind in kind(), xi in [component(), component(), component()], k in -60..20i32) {
        let a = SystemA32::new(TARGET, Gains::PAPER).unwrap();
        assert_every_law_answers(&a, state(&a, kind, xi, k));
        let b = SystemB32::new(TARGET, Gains::PAPER).unwrap();
        assert_every_law_answers(&b, state(&b, kind, xi, k));
    }
}

#[test]
fn the_singular_line_is_hit_exactly() {
    // the construction of `state` puts α on β exactly; check it does
    let system = SystemA::new(TARGET, Gains::PAPER).unwrap();
    for (xi1, k) in [(1.0, -3), (0.5, 0), (-2.0, 4)] {
        let xi = state(&system, Kind::OnTheLine, [xi1, 0.0, 0.0], k);
        let polar = system.polar(&xi);
        assert_eq!(polar.alpha, polar.beta, "{xi:?}");
        assert!(system.control(&xi).is_ok());
    }
}
