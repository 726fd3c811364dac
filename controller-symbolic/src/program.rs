//! A register program from a DAG, in stages: the operations the Rust and C emitters write,
//! in their order, as a flat list of instructions each computing one register — for a
//! back end that compiles at run time (a JIT) or evaluates it directly.

use crate::node::{ExprId, Node};
use crate::render::{BinaryOp, Target};
use crate::stages::{Language, Names, Stages};
use crate::{Arena, Func, Func2};

/// A register: the index of the instruction that computes it.
pub type Reg = u32;

/// One instruction; each computes the register of its index.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Op {
    /// The program's input `slot`.
    Input(u32),
    /// A number.
    Const(f64),
    /// `a + b`.
    Add(Reg, Reg),
    /// `a − b`.
    Sub(Reg, Reg),
    /// `a · b`.
    Mul(Reg, Reg),
    /// `a / b`.
    Div(Reg, Reg),
    /// `−a`.
    Neg(Reg),
    /// `f(a)`, as `controller_core::math` defines it.
    Call(Func, Reg),
    /// `f(a, b)`.
    Call2(Func2, Reg, Reg),
    /// `aⁿ` by repeated squaring (`controller_core::math::powi`).
    Powi(Reg, i32),
    /// `a^n` for the integer held by register `n` (the gain m of cos^m).
    PowiBy(Reg, Reg),
    /// `if a < b { c } else { d }`.
    Select([Reg; 4]),
}

/// A straight-line program: `inputs` slots in, one register per instruction, `outputs`
/// registers out.
#[derive(Clone, Debug, PartialEq)]
pub struct Program {
    /// The instructions, in order.
    pub ops: Vec<Op>,
    /// How many input slots it reads.
    pub inputs: usize,
    /// The registers it returns.
    pub outputs: Vec<Reg>,
}

impl Program {
    /// The outputs for `inputs`, evaluated instruction by instruction (the reference a
    /// compiled program is held to).
    ///
    /// # Panics
    ///
    /// If `inputs` holds fewer than [`Program::inputs`] values.
    pub fn eval(&self, inputs: &[f64]) -> Vec<f64> {
        assert!(
            inputs.len() >= self.inputs,
            "the program reads {} inputs",
            self.inputs
        );
        let mut registers: Vec<f64> = Vec::with_capacity(self.ops.len());
        for op in &self.ops {
            let r = |reg: &Reg| registers[*reg as usize];
            let value = match op {
                Op::Input(slot) => inputs[*slot as usize],
                Op::Const(value) => *value,
                Op::Add(a, b) => r(a) + r(b),
                Op::Sub(a, b) => r(a) - r(b),
                Op::Mul(a, b) => r(a) * r(b),
                Op::Div(a, b) => r(a) / r(b),
                Op::Neg(a) => -r(a),
                Op::Call(f, a) => f.apply(r(a)),
                Op::Call2(f, a, b) => f.apply(r(a), r(b)),
                Op::Powi(a, n) => powi(r(a), *n),
                Op::PowiBy(a, n) => powi(r(a), r(n) as i32),
                Op::Select([a, b, then, otherwise]) => {
                    if r(a) < r(b) {
                        r(then)
                    } else {
                        r(otherwise)
                    }
                }
            };
            registers.push(value);
        }
        self.outputs
            .iter()
            .map(|&o| registers[o as usize])
            .collect()
    }
}

/// `xⁿ` as `controller_core::math::powi` computes it: straight-line for 1 and 3, else by
/// repeated squaring.
pub fn powi(x: f64, n: i32) -> f64 {
    match n {
        1 => return x,
        3 => return x * x * x,
        _ => {}
    }
    let mut base = if n < 0 { 1.0 / x } else { x };
    let mut exponent = n.unsigned_abs();
    let mut result = 1.0;
    while exponent > 0 {
        if exponent & 1 == 1 {
            result *= base;
        }
        base *= base;
        exponent >>= 1;
    }
    result
}

/// Builds a [`Program`] in stages, as [`Emitter`](crate::Emitter) writes Rust: the same
/// schedule and written forms, so the same operations in the same order.
///
/// # Example
///
/// ```
/// use controller_symbolic::program::ProgramBuilder;
/// use controller_symbolic::{Arena, Func};
///
/// let mut arena = Arena::new();
/// let x = arena.var("x");
/// let sin_x = arena.call(Func::Sin, x);
/// let y = arena.mul(sin_x, sin_x);
/// let mut builder = ProgramBuilder::new(&arena);
/// builder.input(x, 0);
/// let outputs = builder.emit(&[y]);
/// let program = builder.finish(1, &outputs);
/// assert_eq!(program.eval(&[0.5]), [0.5f64.sin() * 0.5f64.sin()]);
/// ```
pub struct ProgramBuilder<'a> {
    stages: Stages<'a, Ops>,
}

impl<'a> ProgramBuilder<'a> {
    /// A builder for nodes of `arena`.
    pub fn new(arena: &'a Arena) -> Self {
        let language = Ops {
            ops: Vec::new(),
            names: Names::new(arena.len()),
        };
        ProgramBuilder {
            stages: Stages::new(arena, language),
        }
    }

    /// Makes `id` the input `slot`.
    pub fn input(&mut self, id: ExprId, slot: u32) {
        let reg = self.stages.language.push(Op::Input(slot));
        self.stages.define(id, reg);
    }

    /// Makes `id` the value of `reg`.
    pub fn define(&mut self, id: ExprId, reg: Reg) {
        self.stages.define(id, reg);
    }

    /// Appends `op`, returning its register.
    pub fn push(&mut self, op: Op) -> Reg {
        self.stages.language.push(op)
    }

    /// Lets later stages write a sum (product) with one of `groups` in its place.
    pub fn share(&mut self, groups: &[ExprId]) {
        self.stages.share(groups);
    }

    /// The next stage: instructions for `roots` not yet available; their registers.
    pub fn emit(&mut self, roots: &[ExprId]) -> Vec<Reg> {
        self.emit_before(roots, &[])
    }

    /// [`emit`](Self::emit) for a stage followed by one computing `later`.
    pub fn emit_before(&mut self, roots: &[ExprId], later: &[ExprId]) -> Vec<Reg> {
        self.stages.emit_before(roots, later).outputs
    }

    /// The program reading `inputs` slots and returning `outputs`.
    pub fn finish(self, inputs: usize, outputs: &[Reg]) -> Program {
        Program {
            ops: self.stages.language.ops,
            inputs,
            outputs: outputs.to_vec(),
        }
    }
}

/// Writes instructions.
struct Ops {
    ops: Vec<Op>,
    names: Names<Reg>,
}

impl Ops {
    fn push(&mut self, op: Op) -> Reg {
        self.ops.push(op);
        Reg::try_from(self.ops.len() - 1).expect("fewer than 2³² instructions")
    }
}

impl Language for Ops {
    type Code = Reg;

    fn names(&mut self) -> &mut Names<Reg> {
        &mut self.names
    }

    fn bind(&mut self, _: usize, value: Reg) -> (Reg, Reg) {
        (value, value)
    }
}

impl Target for &mut Ops {
    type Out = Reg;

    fn named(&mut self, arena: &Arena, id: ExprId) -> Reg {
        if let Some(reg) = self.names.write(id) {
            return reg;
        }
        match arena.node(id) {
            Node::Const(c) => self.push(Op::Const(c.value())),
            node => unreachable!("{node:?} is used before it is defined"),
        }
    }

    fn number(&mut self, value: f64) -> Reg {
        self.push(Op::Const(value))
    }

    fn binary(&mut self, lhs: Reg, op: BinaryOp, rhs: Reg) -> Reg {
        self.push(match op {
            BinaryOp::Add => Op::Add(lhs, rhs),
            BinaryOp::Sub => Op::Sub(lhs, rhs),
            BinaryOp::Mul => Op::Mul(lhs, rhs),
            BinaryOp::Div => Op::Div(lhs, rhs),
        })
    }

    fn neg(&mut self, operand: Reg) -> Reg {
        self.push(Op::Neg(operand))
    }

    fn call(&mut self, name: &'static str, args: Vec<Reg>) -> Reg {
        let op = match args[..] {
            [a] => Op::Call(Func::from_name(name).expect("a unary function"), a),
            [a, b] => Op::Call2(Func2::from_name(name).expect("a binary function"), a, b),
            _ => unreachable!("functions take one or two arguments"),
        };
        self.push(op)
    }

    fn power(&mut self, base: Reg, n: u32) -> Reg {
        self.push(Op::Powi(base, i32::try_from(n).unwrap_or(i32::MAX)))
    }

    fn parenthesize(&mut self, inner: Reg) -> Reg {
        inner
    }

    fn select(&mut self, operands: [Reg; 4]) -> Reg {
        self.push(Op::Select(operands))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{emit, MathPath};

    #[test]
    fn the_program_performs_the_operations_the_rust_writes() {
        let mut arena = Arena::new();
        let [x, y] = ["x", "y"].map(|name| arena.var(name));
        let sin_x = arena.call(Func::Sin, x);
        let angle = arena.call2(Func2::Atan2, y, x);
        let cube = arena.pow(sin_x, 5);
        let ratio = arena.div(angle, y);
        let sum = arena.add(cube, ratio);
        let root = arena.sub(sum, sin_x);
        let mut builder = ProgramBuilder::new(&arena);
        builder.input(x, 0);
        builder.input(y, 1);
        let outputs = builder.emit(&[root]);
        let program = builder.finish(2, &outputs);
        let (xv, yv) = (0.7_f64, -1.3_f64);
        // as the emitted Rust writes it: sin bound once, the power by squaring
        let s = xv.sin();
        let expected = powi(s, 5) + yv.atan2(xv) / yv - s;
        assert_eq!(program.eval(&[xv, yv]), [expected]);
        let rust = emit(&arena, &[root], &MathPath::default());
        let calls = program
            .ops
            .iter()
            .filter(|op| matches!(op, Op::Call(..) | Op::Call2(..) | Op::Powi(..)));
        assert_eq!(calls.count(), rust.count.calls);
    }

    #[test]
    fn powi_is_the_runtimes() {
        for n in [-3, -1, 0, 1, 2, 3, 4, 5, 7, 10] {
            let x = 1.0 + 1e-3;
            assert!(
                (powi(x, n) - x.powi(n)).abs() <= 1e-15 * x.powi(n).abs(),
                "n = {n}"
            );
        }
        assert_eq!(powi(2.0, 3), 8.0);
    }
}
