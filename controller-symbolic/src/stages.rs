//! Emission in stages, for any output language: the scheduling, naming and pruning of
//! bindings that the Rust emitter ([`crate::Emitter`]) and the C emitter
//! ([`crate::c::CEmitter`]) share.

use crate::count::{count_schedule, OpCount};
use crate::form::Precedence;
use crate::node::ExprId;
use crate::render::{Target, Walker};
use crate::schedule::{live_bindings, Binding, Schedule};
use crate::Arena;

/// The names a language's code gives nodes, which of them the code writes, and the
/// names written since last taken.
pub(crate) struct Names<C> {
    /// The code that stands for each node, where one does.
    pub(crate) names: Vec<Option<C>>,
    /// Which names the emitted code writes.
    pub(crate) used: Vec<bool>,
    /// The names written since last taken.
    pub(crate) trace: Vec<ExprId>,
}

impl<C: Clone> Names<C> {
    pub(crate) fn new(len: usize) -> Self {
        Names {
            names: vec![None; len],
            used: vec![false; len],
            trace: Vec::new(),
        }
    }

    /// The name of `id`, recorded as written, if it has one.
    pub(crate) fn write(&mut self, id: ExprId) -> Option<C> {
        let name = self.names[id.index()].clone()?;
        self.trace.push(id);
        Some(name)
    }
}

/// A language code is emitted in: how a binding is named and written.
pub(crate) trait Language {
    /// A piece of code: an expression, a name or a statement.
    type Code: Clone;
    /// The names of the nodes.
    fn names(&mut self) -> &mut Names<Self::Code>;
    /// The `index`-th binding of `value`: the statement that binds it, and the name
    /// later code writes for it.
    fn bind(&mut self, index: usize, value: Self::Code) -> (Self::Code, Self::Code);
}

/// What one stage emitted.
pub(crate) struct Stage<C> {
    /// The bindings, in dependency order.
    pub(crate) bindings: Vec<C>,
    /// One expression per root.
    pub(crate) outputs: Vec<C>,
    /// Operations the stage performs, each shared node counted once.
    pub(crate) count: OpCount,
}

/// Emits stages of code in the language `L`, each referring to what earlier ones bound.
pub(crate) struct Stages<'a, L> {
    pub(crate) arena: &'a Arena,
    pub(crate) language: L,
    groups: Vec<ExprId>,
    bound: usize,
}

impl<'a, L> Stages<'a, L>
where
    L: Language,
    for<'x> &'x mut L: Target<Out = L::Code>,
{
    pub(crate) fn new(arena: &'a Arena, language: L) -> Self {
        Stages {
            arena,
            language,
            groups: Vec::new(),
            bound: 0,
        }
    }

    /// Lets later stages write a sum (product) with one of `groups` in its place.
    pub(crate) fn share(&mut self, groups: &[ExprId]) {
        self.groups.extend_from_slice(groups);
    }

    /// Makes `id` available as `code`.
    pub(crate) fn define(&mut self, id: ExprId, code: L::Code) {
        self.language.names().names[id.index()] = Some(code);
    }

    /// The next stage, followed by one computing `later`: bindings for the shared nodes
    /// of `roots` not yet available (a node `later` uses too is bound here), and an
    /// expression for each root.
    pub(crate) fn emit_before(&mut self, roots: &[ExprId], later: &[ExprId]) -> Stage<L::Code> {
        let known: Vec<bool> = self
            .language
            .names()
            .names
            .iter()
            .map(Option::is_some)
            .collect();
        let schedule = Schedule::with_known(
            self.arena,
            roots,
            Binding::Shared,
            &known,
            &self.groups,
            later,
        );
        let mut walker = Walker {
            arena: self.arena,
            schedule: &schedule,
            target: &mut self.language,
        };
        // each binding with the names it writes, so that one no output needs is dropped
        // (a reciprocal a product divides by instead)
        let mut written = Vec::new();
        for id in schedule.bound_nodes() {
            let value = walker.definition(id);
            let refs = core::mem::take(&mut walker.target.names().trace);
            let (binding, name) = walker.target.bind(self.bound, value);
            self.bound += 1;
            written.push((id, binding, refs));
            walker.target.names().names[id.index()] = Some(name);
        }
        let outputs = roots
            .iter()
            .map(|&root| walker.reference(root, Precedence::Sum))
            .collect();
        let output_refs = core::mem::take(&mut walker.target.names().trace);
        let live = live_bindings(
            written.iter().map(|(id, _, refs)| (*id, refs.as_slice())),
            &output_refs,
            !later.is_empty(),
        );
        let names = self.language.names();
        let mut bindings = Vec::new();
        for (id, binding, _) in written {
            if live.contains(&id) {
                bindings.push(binding);
            } else {
                names.names[id.index()] = None;
            }
        }
        for id in &live {
            names.used[id.index()] = true;
        }
        let count = count_schedule(self.arena, &schedule, roots, !later.is_empty());
        Stage {
            bindings,
            outputs,
            count,
        }
    }
}
