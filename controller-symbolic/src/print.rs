//! A readable printer, for documentation of generated code and for tests.

use std::fmt::Write;

use crate::form::Precedence;
use crate::node::{ExprId, Node};
use crate::render::{BinaryOp, Target, Walker};
use crate::schedule::{Binding, Schedule};
use crate::Arena;

impl Arena {
    /// `expr` written out in full, in plain math notation (`x^2`, `sin(x)`, `a / b`).
    ///
    /// # Example
    ///
    /// ```
    /// use controller_symbolic::Arena;
    ///
    /// let mut arena = Arena::new();
    /// let x = arena.var("x");
    /// let one = arena.constant(1.0);
    /// let sum = arena.add(x, one);
    /// let sum2 = arena.pow(sum, 2);
    /// let e = arena.div(one, sum2);
    /// assert_eq!(arena.print(e), "1 / (1 + x)^2");
    /// ```
    pub fn print(&self, expr: ExprId) -> String {
        let schedule = Schedule::new(self, &[expr], Binding::Inline);
        let mut walker = Walker {
            arena: self,
            schedule: &schedule,
            target: Text { names: Vec::new() },
        };
        walker.reference(expr, Precedence::Sum)
    }

    /// The named expressions `outputs` as a listing: one line `tₖ = …` per shared node,
    /// then one line `name = …` per output, as the emitted code computes them.
    ///
    /// # Example
    ///
    /// ```
    /// use controller_symbolic::{Arena, Func};
    ///
    /// let mut arena = Arena::new();
    /// let x = arena.var("x");
    /// let sin_x = arena.call(Func::Sin, x);
    /// let sin2 = arena.pow(sin_x, 2);
    /// let y = arena.add(sin_x, sin2);
    /// assert_eq!(arena.print_listing(&[("y", y)]), "t0 = sin(x)\ny = t0 + t0^2\n");
    /// ```
    pub fn print_listing(&self, outputs: &[(&str, ExprId)]) -> String {
        let roots: Vec<ExprId> = outputs.iter().map(|&(_, id)| id).collect();
        let schedule = Schedule::new(self, &roots, Binding::Shared);
        let names = vec![None; self.len()];
        let mut walker = Walker {
            arena: self,
            schedule: &schedule,
            target: Text { names },
        };
        let mut listing = String::new();
        for (k, id) in schedule.bound_nodes().enumerate() {
            let value = walker.definition(id);
            let _ = writeln!(listing, "t{k} = {value}");
            walker.target.names[id.index()] = Some(format!("t{k}"));
        }
        for &(name, id) in outputs {
            let value = walker.reference(id, Precedence::Sum);
            let _ = writeln!(listing, "{name} = {value}");
        }
        listing
    }
}

/// Writes plain text.
struct Text {
    names: Vec<Option<String>>,
}

impl Target for Text {
    type Out = String;

    fn named(&mut self, arena: &Arena, id: ExprId) -> String {
        if let Some(Some(name)) = self.names.get(id.index()) {
            return name.clone();
        }
        match arena.node(id) {
            Node::Var(symbol) => arena.name(*symbol).to_owned(),
            Node::Const(c) => c.value().to_string(),
            _ => unreachable!("bound node {id:?} printed before its binding"),
        }
    }

    fn number(&mut self, value: f64) -> String {
        value.to_string()
    }

    fn binary(&mut self, lhs: String, op: BinaryOp, rhs: String) -> String {
        let op = match op {
            BinaryOp::Add => '+',
            BinaryOp::Sub => '-',
            BinaryOp::Mul => '*',
            BinaryOp::Div => '/',
        };
        format!("{lhs} {op} {rhs}")
    }

    fn neg(&mut self, operand: String) -> String {
        format!("-{operand}")
    }

    fn call(&mut self, name: &'static str, args: Vec<String>) -> String {
        format!("{name}({})", args.join(", "))
    }

    fn power(&mut self, base: String, n: u32) -> String {
        format!("{base}^{n}")
    }

    fn reciprocal_trig(&self) -> bool {
        false
    }

    fn power_base_context(&self) -> Precedence {
        Precedence::Atom
    }

    fn repeats_small_powers(&self) -> bool {
        false
    }

    fn parenthesize(&mut self, inner: String) -> String {
        format!("({inner})")
    }

    fn select(&mut self, [lhs, rhs, then, otherwise]: [String; 4]) -> String {
        format!("if {lhs} < {rhs} {{ {then} }} else {{ {otherwise} }}")
    }
}
