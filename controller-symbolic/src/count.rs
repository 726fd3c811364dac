//! Operation counts of emitted code.

use std::fmt;
use std::ops::Add;

use crate::form::Precedence;
use crate::node::ExprId;
use crate::render::{BinaryOp, Target, Walker};
use crate::schedule::{live_bindings, Binding, Schedule};
use crate::Arena;

/// The floating-point operations of the code [`emit`](crate::emit()) writes for some
/// expressions, each shared node counted once.
///
/// # Example
///
/// ```
/// use controller_symbolic::{Arena, Func, OpCount};
///
/// let mut arena = Arena::new();
/// let x = arena.var("x");
/// let sin_x = arena.call(Func::Sin, x);
/// let sin2 = arena.pow(sin_x, 2);
/// let root = arena.add(sin_x, sin2); // t0 = sin(x); t0 + t0 * t0
/// let count = OpCount::of(&arena, &[root]);
/// assert_eq!((count.add, count.mul, count.calls), (1, 1, 1));
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct OpCount {
    /// Additions and subtractions.
    pub add: usize,
    /// Multiplications.
    pub mul: usize,
    /// Divisions.
    pub div: usize,
    /// Negations.
    pub neg: usize,
    /// Calls into the math module (including `powi`).
    pub calls: usize,
    /// Comparisons of piecewise expressions (both branches are counted too).
    pub comparisons: usize,
}

impl OpCount {
    /// The count for the code emitted for `roots`.
    pub fn of(arena: &Arena, roots: &[ExprId]) -> OpCount {
        let schedule = Schedule::new(arena, roots, Binding::Shared);
        count_schedule(arena, &schedule, roots, false)
    }

    /// All operations together.
    pub fn total(&self) -> usize {
        self.add + self.mul + self.div + self.neg + self.calls + self.comparisons
    }
}

/// The count of the code a schedule writes for `roots`: its outputs and the bindings
/// they need (all of them with `keep_all`, where a later stage may need any).
pub(crate) fn count_schedule(
    arena: &Arena,
    schedule: &Schedule,
    roots: &[ExprId],
    keep_all: bool,
) -> OpCount {
    let mut walker = Walker {
        arena,
        schedule,
        target: Counter::default(),
    };
    let mut bindings = Vec::new();
    for id in schedule.bound_nodes() {
        let count = walker.definition(id);
        bindings.push((id, count, core::mem::take(&mut walker.target.trace)));
    }
    let outputs = roots
        .iter()
        .map(|&root| walker.reference(root, Precedence::Sum))
        .fold(OpCount::default(), Add::add);
    let output_refs = core::mem::take(&mut walker.target.trace);
    let live = live_bindings(
        bindings.iter().map(|(id, _, refs)| (*id, refs.as_slice())),
        &output_refs,
        keep_all,
    );
    bindings
        .iter()
        .filter(|(id, ..)| live.contains(id))
        .map(|(_, count, _)| *count)
        .fold(outputs, Add::add)
}

impl Add for OpCount {
    type Output = OpCount;

    fn add(self, other: OpCount) -> OpCount {
        OpCount {
            add: self.add + other.add,
            mul: self.mul + other.mul,
            div: self.div + other.div,
            neg: self.neg + other.neg,
            calls: self.calls + other.calls,
            comparisons: self.comparisons + other.comparisons,
        }
    }
}

impl fmt::Display for OpCount {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} ops ({} add, {} mul, {} div, {} neg, {} calls",
            self.total(),
            self.add,
            self.mul,
            self.div,
            self.neg,
            self.calls
        )?;
        if self.comparisons > 0 {
            let plural = if self.comparisons == 1 { "" } else { "s" };
            write!(f, ", {} comparison{plural}", self.comparisons)?;
        }
        write!(f, ")")
    }
}

/// Counts instead of writing, and notes the names written.
#[derive(Default)]
struct Counter {
    trace: Vec<ExprId>,
}

impl Counter {
    fn one(op: BinaryOp) -> OpCount {
        let mut count = OpCount::default();
        match op {
            BinaryOp::Add | BinaryOp::Sub => count.add = 1,
            BinaryOp::Mul => count.mul = 1,
            BinaryOp::Div => count.div = 1,
        }
        count
    }
}

impl Target for Counter {
    type Out = OpCount;

    fn named(&mut self, _: &Arena, id: ExprId) -> OpCount {
        self.trace.push(id);
        OpCount::default()
    }

    fn number(&mut self, _: f64) -> OpCount {
        OpCount::default()
    }

    fn binary(&mut self, lhs: OpCount, op: BinaryOp, rhs: OpCount) -> OpCount {
        lhs + rhs + Counter::one(op)
    }

    fn neg(&mut self, operand: OpCount) -> OpCount {
        operand
            + OpCount {
                neg: 1,
                ..OpCount::default()
            }
    }

    fn call(&mut self, _: &'static str, args: Vec<OpCount>) -> OpCount {
        args.into_iter().fold(
            OpCount {
                calls: 1,
                ..OpCount::default()
            },
            Add::add,
        )
    }

    fn power(&mut self, base: OpCount, _: u32) -> OpCount {
        base + OpCount {
            calls: 1,
            ..OpCount::default()
        }
    }

    fn parenthesize(&mut self, inner: OpCount) -> OpCount {
        inner
    }

    fn select(&mut self, operands: [OpCount; 4]) -> OpCount {
        let comparison = OpCount {
            comparisons: 1,
            ..OpCount::default()
        };
        operands.into_iter().fold(comparison, Add::add)
    }
}
