//! Which nodes of a DAG are bound to a name when it is written out.

use crate::node::{ExprId, Node};
use crate::Arena;

/// How shared nodes are written.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Binding {
    /// Every compound node used more than once is bound once (emitted code, listings).
    Shared,
    /// Nothing is bound: each expression is written out in full (readable printing).
    Inline,
}

/// The nodes reachable from some roots, in topological order, and which are bound.
#[derive(Debug)]
pub(crate) struct Schedule {
    order: Vec<ExprId>,
    bound: Vec<bool>,
    known: Vec<bool>,
}

impl Schedule {
    pub(crate) fn new(arena: &Arena, roots: &[ExprId], binding: Binding) -> Self {
        Self::with_known(arena, roots, binding, &[])
    }

    /// A schedule in which the nodes flagged in `known` (indexed by id) are already
    /// available by name: they and what lies below them are not written again.
    pub(crate) fn with_known(
        arena: &Arena,
        roots: &[ExprId],
        binding: Binding,
        known: &[bool],
    ) -> Self {
        let is_known = |id: ExprId| known.get(id.index()).copied().unwrap_or(false);
        let order = arena.reachable_until(roots, is_known);
        let size = order.last().map_or(0, |id| id.index() + 1);
        let known: Vec<bool> = (0..size).map(|i| is_known(ExprId(i as u32))).collect();
        let mut bound = vec![false; size];
        if binding == Binding::Shared {
            let uses = count_uses(arena, &order, roots, &known);
            for &id in order.iter().filter(|id| !known[id.index()]) {
                let node = arena.node(id);
                bound[id.index()] =
                    matches!(node, Node::Select(_)) || (uses[id.index()] > 1 && !is_leaf(node));
            }
        }
        Schedule {
            order,
            bound,
            known,
        }
    }

    /// Whether `id` gets a `let` binding in this schedule.
    pub(crate) fn is_bound(&self, id: ExprId) -> bool {
        self.bound[id.index()]
    }

    /// Whether `id` is written by a name of its own: bound here or known from before.
    pub(crate) fn is_opaque(&self, id: ExprId) -> bool {
        self.bound[id.index()] || self.known[id.index()]
    }

    /// Whether `id` is written by name: bound here, known from before, or a leaf.
    pub(crate) fn is_named(&self, arena: &Arena, id: ExprId) -> bool {
        self.bound[id.index()] || self.known[id.index()] || is_leaf(arena.node(id))
    }

    /// The bound nodes, each after every node it depends on.
    pub(crate) fn bound_nodes(&self) -> impl Iterator<Item = ExprId> + '_ {
        self.order.iter().copied().filter(|id| self.is_bound(*id))
    }
}

/// Whether a node is written as itself (a name or a literal), never bound.
pub(crate) fn is_leaf(node: &Node) -> bool {
    matches!(node, Node::Const(_) | Node::Var(_))
}

/// How many times each node is written: once per parent and once per root, and once per
/// repetition where a small power `b²`, `b³` is written as `b * b`, `b * b * b`.
fn count_uses(arena: &Arena, order: &[ExprId], roots: &[ExprId], known: &[bool]) -> Vec<u32> {
    let mut uses = vec![0u32; order.last().map_or(0, |id| id.index() + 1)];
    for &root in roots {
        uses[root.index()] += 1;
    }
    for &id in order.iter().filter(|id| !known[id.index()]) {
        let node = arena.node(id);
        for child in node.children() {
            uses[child.index()] += 1;
        }
        if let Node::Pow(base, n) = node {
            if crate::form::is_small_power(n.unsigned_abs()) {
                uses[base.index()] += n.unsigned_abs() - 1;
            }
        }
    }
    uses
}
