//! The arena that owns every node: interning (hash-consing) and the symbol table.

use std::collections::HashMap;

use crate::node::{ExprId, Node, Real, Symbol};

/// Owner of an expression DAG.
///
/// Every node is interned: building the same expression twice yields the same
/// [`ExprId`], so equality is an integer comparison and shared subterms are stored once.
/// Nodes are only ever added, and children are added before their parents.
///
/// # Example
///
/// ```
/// use controller_symbolic::Arena;
///
/// let mut arena = Arena::new();
/// let x = arena.var("x");
/// let y = arena.var("y");
/// let a = arena.add(x, y);
/// let b = arena.add(y, x);
/// assert_eq!(a, b);
/// ```
#[derive(Debug, Default)]
pub struct Arena {
    nodes: Vec<Node>,
    index: HashMap<Node, ExprId>,
    names: Vec<String>,
    symbols: HashMap<String, Symbol>,
    pub(crate) derivatives: HashMap<(ExprId, Symbol), ExprId>,
}

impl Arena {
    /// An empty arena.
    pub fn new() -> Self {
        Self::default()
    }

    /// The node behind `id`.
    pub fn node(&self, id: ExprId) -> &Node {
        &self.nodes[id.index()]
    }

    /// Number of distinct nodes stored.
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// Whether the arena holds no node.
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    /// The interned variable named `name`.
    pub fn var(&mut self, name: &str) -> ExprId {
        let symbol = self.symbol(name);
        self.intern(Node::Var(symbol))
    }

    /// The symbol named `name`, created on first use.
    pub fn symbol(&mut self, name: &str) -> Symbol {
        if let Some(&symbol) = self.symbols.get(name) {
            return symbol;
        }
        let symbol = Symbol(u32::try_from(self.names.len()).expect("symbol table overflow"));
        self.names.push(name.to_owned());
        self.symbols.insert(name.to_owned(), symbol);
        symbol
    }

    /// The symbol named `name`, if it was ever created.
    pub fn find_symbol(&self, name: &str) -> Option<Symbol> {
        self.symbols.get(name).copied()
    }

    /// Name of `symbol`.
    pub fn name(&self, symbol: Symbol) -> &str {
        &self.names[symbol.index()]
    }

    /// Number of symbols: the length of an evaluation environment.
    pub fn symbol_count(&self) -> usize {
        self.names.len()
    }

    /// The constant `value`.
    pub fn constant(&mut self, value: f64) -> ExprId {
        self.intern(Node::Const(Real::new(value)))
    }

    /// The value of `id` if it is a constant.
    pub fn as_constant(&self, id: ExprId) -> Option<f64> {
        match self.node(id) {
            Node::Const(c) => Some(c.value()),
            _ => None,
        }
    }

    /// The symbol of `id` if it is a variable.
    pub fn as_var(&self, id: ExprId) -> Option<Symbol> {
        match self.node(id) {
            Node::Var(s) => Some(*s),
            _ => None,
        }
    }

    /// Stores `node` unless an equal node exists, and returns its id. Callers must pass a
    /// node already in canonical form; the public constructors do.
    pub(crate) fn intern(&mut self, node: Node) -> ExprId {
        if let Some(&id) = self.index.get(&node) {
            return id;
        }
        let id = ExprId(u32::try_from(self.nodes.len()).expect("arena overflow"));
        self.nodes.push(node.clone());
        self.index.insert(node, id);
        id
    }

    /// Whether `expr` contains the variable `symbol`.
    pub fn depends_on(&self, expr: ExprId, symbol: Symbol) -> bool {
        let mut seen = vec![false; expr.index() + 1];
        let mut stack = vec![expr];
        while let Some(id) = stack.pop() {
            if std::mem::replace(&mut seen[id.index()], true) {
                continue;
            }
            match self.node(id) {
                Node::Var(s) if *s == symbol => return true,
                node => stack.extend_from_slice(node.children()),
            }
        }
        false
    }

    /// Every node reachable from `roots`, in topological order (children first).
    pub fn reachable(&self, roots: &[ExprId]) -> Vec<ExprId> {
        self.reachable_until(roots, |_| false)
    }

    /// Every node reachable from `roots` without passing through a node where `stop`
    /// holds (such nodes are included, their children are not), in topological order.
    pub fn reachable_until(&self, roots: &[ExprId], stop: impl Fn(ExprId) -> bool) -> Vec<ExprId> {
        let Some(max) = roots.iter().max() else {
            return Vec::new();
        };
        let mut seen = vec![false; max.index() + 1];
        let mut stack = roots.to_vec();
        while let Some(id) = stack.pop() {
            if !std::mem::replace(&mut seen[id.index()], true) && !stop(id) {
                stack.extend_from_slice(self.node(id).children());
            }
        }
        (0..seen.len())
            .filter(|&i| seen[i])
            .map(|i| ExprId(i as u32))
            .collect()
    }
}
