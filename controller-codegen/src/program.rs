//! The law as register programs (`controller_symbolic::program`): what the generated
//! `control` and `new` compute, from the same schedule, for a back end that compiles at
//! run time. Both programs read one input layout ([`slot`]).

use controller_symbolic::program::{Op, Program, ProgramBuilder, Reg};

use crate::derive::Derivation;

/// Where each input of the programs sits: ξ, ξd, k1, k2, c, m, the parameters in the
/// order declared, then the controller constants.
pub mod slot {
    /// ξ1, ξ2, ξ3.
    pub const STATE: usize = 0;
    /// ξd1, ξd2, ξd3.
    pub const TARGET: usize = 3;
    /// k1.
    pub const K1: usize = 6;
    /// k2.
    pub const K2: usize = 7;
    /// c.
    pub const C: usize = 8;
    /// m, as a number.
    pub const M: usize = 9;
    /// The first parameter; the constants follow the last.
    pub const PARAMS: usize = 10;
}

/// The outputs of [`ControlPrograms::control`], in order.
pub const CONTROL_OUTPUTS: [&str; 9] = [
    "rho_alpha",
    "g22",
    "g23",
    "x2",
    "x3",
    "u1",
    "u2",
    "h1_g11",
    "gamma_dbeta",
];

/// A declaration's law as programs.
#[derive(Clone, Debug, PartialEq)]
pub struct ControlPrograms {
    /// From ξ, ξd, the gains, the parameters and the constants: the values the
    /// feasibility checks test and the control, [`CONTROL_OUTPUTS`].
    pub control: Program,
    /// From ξd, the gains and the parameters: β0, then the controller constants.
    pub constants: Program,
    /// How many parameters the declaration has.
    pub params: usize,
}

impl ControlPrograms {
    /// The slot of the first constant.
    pub fn first_constant(&self) -> usize {
        slot::PARAMS + self.params
    }
}

/// The programs of `law`.
pub(crate) fn programs(law: &Derivation) -> ControlPrograms {
    let params = law.system.params.len();
    ControlPrograms {
        control: control(law),
        constants: constants(law),
        params,
    }
}

fn as_slot(slot: usize) -> u32 {
    u32::try_from(slot).expect("fewer than 2³² inputs")
}

/// A builder knowing every input of the layout.
fn builder(law: &Derivation, with_constants: bool) -> (ProgramBuilder<'_>, Reg, usize) {
    let system = &law.system;
    let parts = &law.parts;
    let mut builder = ProgramBuilder::new(&system.arena);
    for i in 0..3 {
        builder.input(system.state[i], as_slot(slot::STATE + i));
        builder.input(system.target[i], as_slot(slot::TARGET + i));
    }
    for (var, slot) in [
        (parts.k1, slot::K1),
        (parts.k2, slot::K2),
        (parts.c, slot::C),
    ] {
        builder.input(var, as_slot(slot));
    }
    let m = builder.push(Op::Input(as_slot(slot::M)));
    for (i, (_, var)) in system.params.iter().enumerate() {
        builder.input(*var, as_slot(slot::PARAMS + i));
    }
    let first_constant = slot::PARAMS + system.params.len();
    if with_constants {
        for (i, &constant) in law.constants.iter().enumerate() {
            builder.input(constant, as_slot(first_constant + i));
        }
        builder.share(&law.constants);
    }
    let inputs = first_constant
        + if with_constants {
            law.constants.len()
        } else {
            0
        };
    (builder, m, inputs)
}

/// The generated `control`'s two stages: the polar coordinates and the vectors the checks
/// test, cos^m, then the law.
fn control(law: &Derivation) -> Program {
    let roots = &law.from_state;
    let (mut builder, m, inputs) = builder(law, true);
    builder.share(&roots.groups);
    let polar = builder.emit_before(&roots.polar, &roots.law);
    for (&id, &reg) in roots.polar.iter().zip(&polar) {
        builder.define(id, reg);
    }
    let cos_m = builder.push(Op::PowiBy(polar[2], m));
    builder.define(law.parts.cos_m, cos_m);
    let values = builder.emit(&roots.law);
    let outputs = [
        polar[0], polar[5], polar[6], polar[3], polar[4], values[0], values[1], values[2],
        values[3],
    ];
    builder.finish(inputs, &outputs)
}

/// The generated `new`'s β0 and constants.
fn constants(law: &Derivation) -> Program {
    let (mut builder, _, inputs) = builder(law, false);
    let roots: Vec<_> = std::iter::once(law.parts.beta0_at_target)
        .chain(law.constants.iter().copied())
        .collect();
    let outputs = builder.emit(&roots);
    builder.finish(inputs, &outputs)
}
