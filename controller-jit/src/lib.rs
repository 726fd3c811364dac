//! A register program ([`controller_symbolic::program::Program`]) compiled to machine
//! code for this host at run time, with Cranelift: the law of a declaration read at run
//! time (`controller_codegen::interpret::Interpreter::programs`) at the speed of the
//! generated code. The compiled code performs the program's instructions in its order and
//! calls the elementary functions of `controller_core::math`, the ones generated code
//! calls, so it answers as the generated code does.
//!
//! # Example
//!
//! ```
//! use controller_jit::Compiled;
//! use controller_symbolic::program::ProgramBuilder;
//! use controller_symbolic::{Arena, Func};
//!
//! let mut arena = Arena::new();
//! let x = arena.var("x");
//! let sin_x = arena.call(Func::Sin, x);
//! let y = arena.mul(sin_x, x);
//! let mut builder = ProgramBuilder::new(&arena);
//! builder.input(x, 0);
//! let outputs = builder.emit(&[y]);
//! let program = builder.finish(1, &outputs);
//! let compiled = Compiled::new(&program)?;
//! let mut out = [0.0];
//! compiled.run(&[0.5], &mut out);
//! assert_eq!(out, [0.5f64.sin() * 0.5]);
//! # Ok::<(), String>(())
//! ```

// the one place the crate needs `unsafe`: calling the machine code it compiled, and
// freeing it
#![allow(unsafe_code)]

use std::collections::BTreeMap;
use std::sync::Arc;

use controller_core::math;
use controller_symbolic::program::{Op, Program};
use controller_symbolic::{Func, Func2};
use cranelift_codegen::ir::condcodes::FloatCC;
use cranelift_codegen::ir::{types, AbiParam, FuncRef, InstBuilder, MemFlags, UserFuncName, Value};
use cranelift_codegen::settings::{self, Configurable};
use cranelift_frontend::{FunctionBuilder, FunctionBuilderContext};
use cranelift_jit::{JITBuilder, JITModule};
use cranelift_module::{default_libcall_names, FuncId, Linkage, Module};

/// The compiled function: inputs in, outputs out.
type Entry = unsafe extern "C" fn(*const f64, *mut f64);

/// A program compiled to machine code.
#[derive(Clone)]
pub struct Compiled {
    entry: Entry,
    inputs: usize,
    outputs: usize,
    _code: Arc<Code>,
}

impl std::fmt::Debug for Compiled {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Compiled")
            .field("inputs", &self.inputs)
            .field("outputs", &self.outputs)
            .finish_non_exhaustive()
    }
}

/// The module holding the machine code, freed when the last [`Compiled`] goes.
struct Code(Option<JITModule>);

// SAFETY: once finalised the module is never touched again but to free it: the code is
// immutable, at a fixed address, and reads and writes only what its caller passes, so it
// may be called from any thread and the module dropped from any.
unsafe impl Send for Code {}
// SAFETY: as above: nothing in the module is mutated after it is finalised.
unsafe impl Sync for Code {}

impl Drop for Code {
    fn drop(&mut self) {
        if let Some(module) = self.0.take() {
            // SAFETY: the last `Compiled` holding the entry point is being dropped, so no
            // pointer into the code outlives this.
            unsafe { module.free_memory() }
        }
    }
}

impl Compiled {
    /// Compiles `program` for this host.
    ///
    /// # Errors
    ///
    /// The host is not one Cranelift compiles for, or the compilation fails (the
    /// message says why).
    pub fn new(program: &Program) -> Result<Self, String> {
        Self::specialized(program, &[])
    }

    /// Compiles `program` with the inputs `fixed` (slot, value) built in as constants:
    /// the compiled code reads only the other slots, and computes what depends on the
    /// fixed ones alone as the program would — an integer power of a fixed exponent as
    /// the runtime's `powi` multiplies, written out.
    ///
    /// # Errors
    ///
    /// As [`Compiled::new`].
    pub fn specialized(program: &Program, fixed: &[(u32, f64)]) -> Result<Self, String> {
        let mut flags = settings::builder();
        for (flag, value) in [("opt_level", "speed"), ("is_pic", "false")] {
            flags.set(flag, value).map_err(|e| e.to_string())?;
        }
        let isa = cranelift_native::builder()
            .map_err(|e| format!("this host is not supported: {e}"))?
            .finish(settings::Flags::new(flags))
            .map_err(|e| e.to_string())?;
        let mut builder = JITBuilder::with_isa(isa, default_libcall_names());
        for (name, address) in functions() {
            builder.symbol(name, address);
        }
        let mut module = JITModule::new(builder);
        let id = define(&mut module, program, fixed)?;
        module.finalize_definitions().map_err(|e| e.to_string())?;
        let address = module.get_finalized_function(id);
        // SAFETY: the function at `address` was compiled with the signature
        // `extern "C" fn(*const f64, *mut f64)` (the host's default calling convention,
        // that of `extern "C"`).
        let entry = unsafe { std::mem::transmute::<*const u8, Entry>(address) };
        Ok(Compiled {
            entry,
            inputs: read_inputs(program, fixed),
            outputs: program.outputs.len(),
            _code: Arc::new(Code(Some(module))),
        })
    }

    /// Runs the program: `outputs` gets its outputs for `inputs` (the slots not fixed
    /// when it was compiled; those past the last one it reads may be left out).
    ///
    /// # Panics
    ///
    /// If `inputs` ends before the last slot it reads, or `outputs` is shorter than its
    /// outputs.
    #[inline]
    pub fn run(&self, inputs: &[f64], outputs: &mut [f64]) {
        assert!(inputs.len() >= self.inputs && outputs.len() >= self.outputs);
        // SAFETY: the code reads `self.inputs` doubles from the first pointer and writes
        // `self.outputs` through the second, which the lengths above allow; it is alive
        // while `self` holds the module.
        unsafe { (self.entry)(inputs.as_ptr(), outputs.as_mut_ptr()) }
    }
}

/// How many input slots the code reads: up to the last one not fixed.
fn read_inputs(program: &Program, fixed: &[(u32, f64)]) -> usize {
    program
        .ops
        .iter()
        .filter_map(|op| match op {
            Op::Input(slot) if !fixed.iter().any(|(f, _)| f == slot) => Some(*slot as usize + 1),
            _ => None,
        })
        .max()
        .unwrap_or(0)
}

/// The program as the function `law(inputs, outputs)` of `module`, `fixed` inputs built in.
fn define(
    module: &mut JITModule,
    program: &Program,
    fixed: &[(u32, f64)],
) -> Result<FuncId, String> {
    let pointer = module.target_config().pointer_type();
    let mut signature = module.make_signature();
    signature.params.push(AbiParam::new(pointer));
    signature.params.push(AbiParam::new(pointer));
    let id = module
        .declare_function("law", Linkage::Export, &signature)
        .map_err(|e| e.to_string())?;
    let imports = declare_imports(module, program)?;
    let mut context = module.make_context();
    context.func.signature = signature;
    context.func.name = UserFuncName::user(0, id.as_u32());
    let mut function_context = FunctionBuilderContext::new();
    {
        let mut b = FunctionBuilder::new(&mut context.func, &mut function_context);
        let refs: BTreeMap<&'static str, FuncRef> = imports
            .iter()
            .map(|(&name, &import)| (name, module.declare_func_in_func(import, b.func)))
            .collect();
        let block = b.create_block();
        b.append_block_params_for_function_params(block);
        b.switch_to_block(block);
        let (inputs, outputs) = (b.block_params(block)[0], b.block_params(block)[1]);
        let flags = MemFlags::trusted();
        let mut registers: Vec<Value> = Vec::with_capacity(program.ops.len());
        // the registers whose value is known when compiling: the fixed inputs
        let mut known: Vec<Option<f64>> = Vec::with_capacity(program.ops.len());
        for op in &program.ops {
            let fixed_input = match *op {
                Op::Input(slot) => fixed.iter().find(|(f, _)| *f == slot).map(|&(_, v)| v),
                _ => None,
            };
            known.push(fixed_input);
            let r = |reg: &u32| registers[*reg as usize];
            let call = |b: &mut FunctionBuilder<'_>, name: &'static str, args: &[Value]| {
                let inst = b.ins().call(refs[name], args);
                b.inst_results(inst)[0]
            };
            let value = match *op {
                Op::Input(_) if fixed_input.is_some() => {
                    b.ins().f64const(fixed_input.unwrap_or_default())
                }
                Op::Input(slot) => b.ins().load(types::F64, flags, inputs, offset(slot)),
                Op::Const(value) => b.ins().f64const(value),
                Op::Add(x, y) => b.ins().fadd(r(&x), r(&y)),
                Op::Sub(x, y) => b.ins().fsub(r(&x), r(&y)),
                Op::Mul(x, y) => b.ins().fmul(r(&x), r(&y)),
                Op::Div(x, y) => b.ins().fdiv(r(&x), r(&y)),
                Op::Neg(x) => b.ins().fneg(r(&x)),
                // correctly rounded, as the std's and so the generated code's
                Op::Call(Func::Sqrt, x) => b.ins().sqrt(r(&x)),
                Op::Call(Func::Abs, x) => b.ins().fabs(r(&x)),
                Op::Call(f, x) => call(&mut b, unary_name(f), &[r(&x)]),
                Op::Call2(f, x, y) => call(&mut b, binary_name(f), &[r(&x), r(&y)]),
                Op::Powi(x, n) => powi(&mut b, r(&x), n),
                Op::PowiBy(x, n) => match known[n as usize] {
                    Some(n) => powi(&mut b, r(&x), n as i32),
                    None => {
                        let n = b.ins().fcvt_to_sint_sat(types::I32, r(&n));
                        call(&mut b, POWI, &[r(&x), n])
                    }
                },
                Op::Select([x, y, then, otherwise]) => {
                    let less = b.ins().fcmp(FloatCC::LessThan, r(&x), r(&y));
                    b.ins().select(less, r(&then), r(&otherwise))
                }
            };
            registers.push(value);
        }
        for (i, &reg) in program.outputs.iter().enumerate() {
            b.ins()
                .store(flags, registers[reg as usize], outputs, offset(i as u32));
        }
        b.ins().return_(&[]);
        b.seal_all_blocks();
        b.finalize();
    }
    module
        .define_function(id, &mut context)
        .map_err(|e| e.to_string())?;
    module.clear_context(&mut context);
    Ok(id)
}

/// `xⁿ` for a known `n`, written out as `controller_core::math::powi` multiplies:
/// straight-line for 1 and 3, else repeated squaring from the exponent's low bit.
fn powi(b: &mut FunctionBuilder<'_>, x: Value, n: i32) -> Value {
    match n {
        1 => return x,
        3 => {
            let square = b.ins().fmul(x, x);
            return b.ins().fmul(square, x);
        }
        _ => {}
    }
    let mut base = if n < 0 {
        let one = b.ins().f64const(1.0);
        b.ins().fdiv(one, x)
    } else {
        x
    };
    let mut exponent = n.unsigned_abs();
    let mut result = b.ins().f64const(1.0);
    while exponent > 0 {
        if exponent & 1 == 1 {
            result = b.ins().fmul(result, base);
        }
        base = b.ins().fmul(base, base);
        exponent >>= 1;
    }
    result
}

/// The byte offset of the `slot`-th double.
fn offset(slot: u32) -> i32 {
    i32::try_from(slot as usize * std::mem::size_of::<f64>()).expect("a small slot")
}

/// The functions `program` calls, declared as imports of `module`.
fn declare_imports(
    module: &mut JITModule,
    program: &Program,
) -> Result<BTreeMap<&'static str, FuncId>, String> {
    let mut imports = BTreeMap::new();
    for op in &program.ops {
        let (name, params) = match *op {
            Op::Call(Func::Sqrt | Func::Abs, _) => continue,
            Op::Call(f, _) => (unary_name(f), &[types::F64][..]),
            Op::Call2(f, ..) => (binary_name(f), &[types::F64, types::F64][..]),
            Op::Powi(..) | Op::PowiBy(..) => (POWI, &[types::F64, types::I32][..]),
            _ => continue,
        };
        if imports.contains_key(name) {
            continue;
        }
        let mut signature = module.make_signature();
        signature
            .params
            .extend(params.iter().map(|&ty| AbiParam::new(ty)));
        signature.returns.push(AbiParam::new(types::F64));
        let import = module
            .declare_function(name, Linkage::Import, &signature)
            .map_err(|e| e.to_string())?;
        imports.insert(name, import);
    }
    Ok(imports)
}

const POWI: &str = "polar_powi";

fn unary_name(f: Func) -> &'static str {
    match f {
        Func::Sin => "polar_sin",
        Func::Cos => "polar_cos",
        Func::Tan => "polar_tan",
        Func::Cot => "polar_cot",
        Func::Sec => "polar_sec",
        Func::Csc => "polar_csc",
        Func::Asin => "polar_asin",
        Func::Acos => "polar_acos",
        Func::Atan => "polar_atan",
        Func::Sinh => "polar_sinh",
        Func::Cosh => "polar_cosh",
        Func::Tanh => "polar_tanh",
        Func::Asinh => "polar_asinh",
        Func::Acosh => "polar_acosh",
        Func::Atanh => "polar_atanh",
        Func::Exp => "polar_exp",
        Func::Ln => "polar_ln",
        Func::Log2 => "polar_log2",
        Func::Log10 => "polar_log10",
        Func::Sqrt => "polar_sqrt",
        Func::Cbrt => "polar_cbrt",
        Func::Abs => "polar_abs",
        Func::Signum => "polar_signum",
    }
}

fn binary_name(f: Func2) -> &'static str {
    match f {
        Func2::Atan2 => "polar_atan2",
        Func2::Powf => "polar_powf",
    }
}

/// Each function compiled code may call, by name, at its address: `controller_core::math`
/// (the reciprocal trigonometric functions as the generated code writes them).
fn functions() -> Vec<(&'static str, *const u8)> {
    macro_rules! unary {
        ($($f:ident => $body:expr),* $(,)?) => {
            vec![$({
                extern "C" fn wrapper(x: f64) -> f64 {
                    let f: fn(f64) -> f64 = $body;
                    f(x)
                }
                (unary_name(Func::$f), wrapper as *const u8)
            }),*]
        };
    }
    let mut functions = unary! {
        Sin => math::sin, Cos => math::cos, Tan => math::tan,
        Cot => |x| 1.0 / math::tan(x), Sec => |x| 1.0 / math::cos(x), Csc => |x| 1.0 / math::sin(x),
        Asin => math::asin, Acos => math::acos, Atan => math::atan,
        Sinh => math::sinh, Cosh => math::cosh, Tanh => math::tanh,
        Asinh => math::asinh, Acosh => math::acosh, Atanh => math::atanh,
        Exp => math::exp, Ln => math::ln, Log2 => math::log2, Log10 => math::log10,
        Sqrt => math::sqrt, Cbrt => math::cbrt, Abs => math::abs, Signum => math::signum,
    };
    extern "C" fn atan2(y: f64, x: f64) -> f64 {
        math::atan2(y, x)
    }
    extern "C" fn powf(x: f64, y: f64) -> f64 {
        math::powf(x, y)
    }
    extern "C" fn powi(x: f64, n: i32) -> f64 {
        math::powi(x, n)
    }
    functions.push((binary_name(Func2::Atan2), atan2 as *const u8));
    functions.push((binary_name(Func2::Powf), powf as *const u8));
    functions.push((POWI, powi as *const u8));
    functions
}
