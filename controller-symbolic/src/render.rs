//! Walks written forms in precedence order for one output target.

use crate::form::{form_of, Form, Precedence};
use crate::node::{is_small_power, ExprId};
use crate::schedule::Schedule;
use crate::Arena;

/// A binary operator of the written form.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum BinaryOp {
    Add,
    Sub,
    Mul,
    Div,
}

/// An output the walker writes into: code tokens, text or an operation count.
pub(crate) trait Target {
    type Out;
    /// A variable, a constant or a bound node, by name.
    fn named(&mut self, arena: &Arena, id: ExprId) -> Self::Out;
    /// A number; a negative one is a literal the compiler folds, not a negation.
    fn number(&mut self, value: f64) -> Self::Out;
    fn binary(&mut self, lhs: Self::Out, op: BinaryOp, rhs: Self::Out) -> Self::Out;
    fn neg(&mut self, operand: Self::Out) -> Self::Out;
    fn call(&mut self, name: &'static str, args: Vec<Self::Out>) -> Self::Out;
    /// `baseⁿ` for `n > 3`, or for every `n ≥ 2` where the target has a power notation.
    fn power(&mut self, base: Self::Out, n: u32) -> Self::Out;
    /// Whether `cot`, `sec` and `csc` are written as reciprocals of `tan`, `cos`, `sin`
    /// (as code computes them; the text printer writes them by name).
    fn reciprocal_trig(&self) -> bool {
        true
    }
    /// How tightly the base of [`Target::power`] must bind (a call's argument, for code).
    fn power_base_context(&self) -> Precedence {
        Precedence::Sum
    }
    /// Whether `b²` and `b³` are written as repeated products (as code computes them).
    fn repeats_small_powers(&self) -> bool {
        true
    }
    fn parenthesize(&mut self, inner: Self::Out) -> Self::Out;
    /// `if lhs < rhs { then } else { otherwise }`.
    fn select(&mut self, operands: [Self::Out; 4]) -> Self::Out;
}

/// Writes forms of one schedule into a target.
pub(crate) struct Walker<'a, T> {
    pub(crate) arena: &'a Arena,
    pub(crate) schedule: &'a Schedule,
    pub(crate) target: T,
}

impl<T: Target> Walker<'_, T> {
    /// The full definition of `id`, ignoring whether it is bound itself.
    pub(crate) fn definition(&mut self, id: ExprId) -> T::Out {
        let form = form_of(self.arena, self.schedule, id, self.target.reciprocal_trig());
        self.form(&form, Precedence::Sum)
    }

    /// `id` as used from a parent: by name when bound or a leaf, else in full.
    pub(crate) fn reference(&mut self, id: ExprId, context: Precedence) -> T::Out {
        if self.schedule.is_named(self.arena, id) {
            return self.target.named(self.arena, id);
        }
        let form = form_of(self.arena, self.schedule, id, self.target.reciprocal_trig());
        self.form(&form, context)
    }

    /// `form`, parenthesised if it binds more loosely than `context` requires.
    fn form(&mut self, form: &Form, context: Precedence) -> T::Out {
        if let Form::Ref(id) = form {
            return self.reference(*id, context);
        }
        let out = self.unparenthesized(form);
        if form.precedence(self.target.repeats_small_powers()) < context {
            self.target.parenthesize(out)
        } else {
            out
        }
    }

    fn unparenthesized(&mut self, form: &Form) -> T::Out {
        match form {
            Form::Ref(id) => self.reference(*id, Precedence::Sum),
            Form::Number(value) => self.target.number(*value),
            Form::Sum(terms) => self.sum(terms),
            Form::Product(numerator, denominator) => self.quotient(numerator, denominator),
            Form::Neg(inner) => match **inner {
                Form::Number(value) => self.target.number(-value),
                _ => {
                    let inner = self.form(inner, Precedence::Unary);
                    self.target.neg(inner)
                }
            },
            Form::Call(name, args) => {
                let args = args.iter().map(|a| self.form(a, Precedence::Sum)).collect();
                self.target.call(name, args)
            }
            Form::Power(base, n) => self.power(base, *n),
            Form::Select(args) => {
                let operands = args.map(|id| self.reference(id, Precedence::Sum));
                self.target.select(operands)
            }
        }
    }

    fn sum(&mut self, terms: &[(bool, Form)]) -> T::Out {
        let (first_minus, first) = &terms[0];
        let mut out = if let (true, Form::Number(value)) = (first_minus, first) {
            self.target.number(-value)
        } else if *first_minus {
            let magnitude = self.form(first, Precedence::Unary);
            self.target.neg(magnitude)
        } else {
            self.form(first, Precedence::Sum)
        };
        for (minus, term) in &terms[1..] {
            let term = self.form(term, Precedence::Product);
            let op = if *minus { BinaryOp::Sub } else { BinaryOp::Add };
            out = self.target.binary(out, op, term);
        }
        out
    }

    fn quotient(&mut self, numerator: &[Form], denominator: &[Form]) -> T::Out {
        let top = if numerator.is_empty() {
            self.target.number(1.0)
        } else {
            self.product(numerator)
        };
        if denominator.is_empty() {
            return top;
        }
        let bottom = if let [single] = denominator {
            self.form(single, Precedence::Unary)
        } else {
            let bottom = self.product(denominator);
            self.target.parenthesize(bottom)
        };
        self.target.binary(top, BinaryOp::Div, bottom)
    }

    /// `f₁ * f₂ * …`; every factor but the first is written tighter than a product, so
    /// the grouping (and the rounding) is the one written.
    fn product(&mut self, factors: &[Form]) -> T::Out {
        let mut out = self.form(&factors[0], Precedence::Product);
        for factor in &factors[1..] {
            let factor = self.form(factor, Precedence::Unary);
            out = self.target.binary(out, BinaryOp::Mul, factor);
        }
        out
    }

    fn power(&mut self, base: &Form, n: u32) -> T::Out {
        if !(self.target.repeats_small_powers() && is_small_power(n)) {
            let context = self.target.power_base_context();
            let base = self.form(base, context);
            return self.target.power(base, n);
        }
        let mut out = self.form(base, Precedence::Unary);
        for _ in 1..n {
            let again = self.form(base, Precedence::Unary);
            out = self.target.binary(out, BinaryOp::Mul, again);
        }
        out
    }
}
