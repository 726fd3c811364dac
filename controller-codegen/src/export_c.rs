//! C99 export: a derived law as `<name>.h` and `<name>.c`, from the same DAG and the same
//! schedule the macro emits Rust from (`controller_symbolic::c`), in `double` and as a
//! `float` twin (`_f32`). The feasibility checks of `controller_core::feasibility` become
//! error codes with the meanings of `ControlError`; the constants the law needs of the
//! target, the gains and the parameters are computed once by the init function into the
//! controller struct. No allocation, no global state.

use controller_core::angle::{Directions, Omega};
use std::fmt::Write;

use controller_symbolic::c::{c_type, helpers, literal, CEmitted, CEmitter, POWI};
use controller_symbolic::{ExprId, Scalar};

use crate::assumptions::snake_case;
use crate::derive::Derivation;
use crate::derive::POLAR_NAMES;

/// A declaration exported as C: `<stem>.h` and `<stem>.c`.
#[derive(Clone, Debug)]
pub struct CExport {
    /// The declared name in snake case (`SystemA` → `system_a`): the files' stem and the
    /// prefix of every name they define.
    pub stem: String,
    /// The header: the error codes, the controller structs, the functions.
    pub header: String,
    /// The implementation.
    pub source: String,
}

/// The error codes of the control functions, 1…7, as `ControlError`'s variants, and of
/// the init functions, 10…14, as `ConfigError`'s; 8 for a null pointer.
const ERRORS: [(u32, &str, &str); 13] = [
    (
        1,
        "NON_FINITE_STATE",
        "a component of the state is NaN or infinite",
    ),
    (
        2,
        "RHO_ALPHA_ZERO",
        "rho_alpha = |x*| = 0: alpha is undefined where x2 = x3 = 0",
    ),
    (3, "BETA_OUTSIDE_OMEGA", "beta = arg g*2 lies outside Omega"),
    (
        4,
        "ALPHA_OUTSIDE_DOMAIN",
        "alpha lies in neither Omega nor Omega' (eq. 48)",
    ),
    (
        5,
        "INPUT_GAIN_VANISHES",
        "h1 g11 = 0 (or is not finite): u1 does not act on beta (A3, A4)",
    ),
    (
        6,
        "GAMMA_DBETA_VANISHES",
        "the partial of gamma in beta vanishes here (A7)",
    ),
    (
        7,
        "NON_FINITE_CONTROL",
        "the law evaluated to a non-finite value",
    ),
    (8, "NULL_ARGUMENT", "a pointer argument is NULL"),
    (10, "GAIN", "a gain k1, k2 or c is not positive and finite"),
    (
        11,
        "EXPONENT",
        "the exponent m is not a positive odd integer",
    ),
    (
        12,
        "NON_FINITE_TARGET",
        "a component of the target is NaN or infinite",
    ),
    (
        13,
        "NON_FINITE_PARAMETER",
        "a physical parameter is NaN or infinite",
    ),
    (
        14,
        "BETA0_OUTSIDE_OMEGA",
        "beta0 = arg g*2 at the target lies outside Omega",
    ),
];

/// The C export of `law`, a declaration named `name`.
pub(crate) fn export(law: &Derivation, name: &str) -> CExport {
    let stem = snake_case(name);
    let names = Names::new(&stem);
    CExport {
        header: header(law, name, &names),
        source: source(law, name, &names),
        stem,
    }
}

/// The names the files define, from the stem.
struct Names {
    stem: String,
    upper: String,
}

impl Names {
    fn new(stem: &str) -> Self {
        Names {
            stem: stem.to_owned(),
            upper: stem.to_uppercase(),
        }
    }

    /// `SYSTEM_A_OK`.
    fn ok(&self) -> String {
        format!("{}_OK", self.upper)
    }

    /// `system_a_<what>`, a `static` function of the source.
    fn local(&self, what: &str) -> String {
        format!("{}_{what}", self.stem)
    }

    /// `SYSTEM_A_ERROR_<what>`.
    fn error(&self, what: &str) -> String {
        format!("{}_ERROR_{what}", self.upper)
    }

    /// The struct of `scalar`: `system_a_t`, `system_a_f32_t`.
    fn ty(&self, scalar: Scalar) -> String {
        format!("{}{}_t", self.stem, suffix(scalar))
    }

    /// `system_a_<what>` with the scalar's suffix.
    fn function(&self, what: &str, scalar: Scalar) -> String {
        format!("{}_{what}{}", self.stem, suffix(scalar))
    }
}

fn suffix(scalar: Scalar) -> &'static str {
    match scalar {
        Scalar::F64 => "",
        Scalar::F32 => "_f32",
    }
}

const SCALARS: [Scalar; 2] = [Scalar::F64, Scalar::F32];

/// `, const double params[3]` for a system with parameters.
fn params_argument(law: &Derivation, scalar: Scalar) -> String {
    match law.system.params.len() {
        0 => String::new(),
        n => format!(", const {} params[{n}]", c_type(scalar)),
    }
}

fn header(law: &Derivation, name: &str, names: &Names) -> String {
    let guard = format!("{}_H", names.upper);
    let mut h = String::new();
    let _ = writeln!(
        h,
        "/* {name}: the polar-representation controller (Pazderski, Szulczynski, Kozlowski \
         2012), u2 (eq. 27) and u1 (eq. 31),\n * exported as C99 by `polar export` from its \
         declaration; do not edit. */\n#ifndef {guard}\n#define {guard}\n\n#ifdef \
         __cplusplus\nextern \"C\" {{\n#endif\n"
    );
    let _ = writeln!(
        h,
        "/* Every function returns {0}_OK (0) or one of these codes. */\n#define {0}_OK 0",
        names.upper
    );
    for (code, what, meaning) in ERRORS {
        let _ = writeln!(h, "#define {} {code} /* {meaning} */", names.error(what));
    }
    let params: Vec<&str> = law.system.params.iter().map(|(p, _)| p.as_str()).collect();
    let constants = law.constants.len();
    for scalar in SCALARS {
        let ty = c_type(scalar);
        let _ = writeln!(
            h,
            "\n/* A controller: fill it with {init}, then call {control} as often as \
             needed (it only reads it). */\ntypedef struct {{\n    {ty} target[3]; /* xi_d */\n    \
             {ty} k1, k2, c;\n    int m;",
            init = names.function("init", scalar),
            control = names.function("control", scalar),
        );
        if !params.is_empty() {
            let _ = writeln!(
                h,
                "    {ty} params[{}]; /* {} */",
                params.len(),
                params.join(", ")
            );
        }
        if constants > 0 {
            let _ = writeln!(
                h,
                "    {ty} constants[{constants}]; /* what the law needs of the target, gains and parameters alone */"
            );
        }
        let _ = writeln!(h, "}} {};", names.ty(scalar));
    }
    for scalar in SCALARS {
        let ty = c_type(scalar);
        let params_doc = if params.is_empty() {
            String::new()
        } else {
            format!(" and the parameters ({})", params.join(", "))
        };
        let _ = writeln!(
            h,
            "\n/* Validates the target, the gains (k1, k2, c > 0, m odd){params_doc} and \
             checks beta0 in Omega;\n * computes the constants into *ctl. */\nint {init}({t} \
             *ctl, const {ty} target[3], {ty} k1, {ty} k2, int m, {ty} c{pa});\n/* u = (u1, \
             u2) at the state xi; u is written only on success. */\nint {control}(const {t} \
             *ctl, const {ty} xi[3], {ty} u[2]);",
            init = names.function("init", scalar),
            control = names.function("control", scalar),
            t = names.ty(scalar),
            pa = params_argument(law, scalar),
        );
    }
    let _ = writeln!(
        h,
        "\n/* What a code means, as text. */\nconst char *{}(int code);\n\n#ifdef \
         __cplusplus\n}}\n#endif\n\n#endif /* {guard} */",
        names.function("error_message", Scalar::F64)
    );
    h
}

fn source(law: &Derivation, name: &str, names: &Names) -> String {
    let mut c = String::new();
    let _ = writeln!(
        c,
        "/* {name}: exported as C99 by `polar export` from its declaration; do not edit. */\n\
         #include \"{}.h\"\n\n#include <math.h>\n#include <stddef.h>\n",
        names.stem
    );
    let bodies: Vec<String> = SCALARS
        .iter()
        .map(|&scalar| control_function(law, names, scalar))
        .collect();
    for scalar in SCALARS {
        c.push_str(&helpers_used(scalar, &bodies.concat()));
    }
    c.push_str(&checks(law, names));
    c.push_str(&constants_function(law, names));
    for scalar in SCALARS {
        c.push_str(&init_function(law, names, scalar));
    }
    for body in &bodies {
        c.push_str(body);
    }
    c.push_str(&error_message(names));
    c
}

/// The helpers of `scalar` that `code` calls: C warns of an unused `static` function.
fn helpers_used(scalar: Scalar, code: &str) -> String {
    helpers(scalar)
        .into_iter()
        .filter(|helper| code.contains(&format!("{}(", helper.name)))
        .map(|helper| helper.definition + "\n")
        .collect()
}

/// Ω by its ends' directions, and the feasibility checks of `controller_core::feasibility`
/// (in `double`, as the Rust widens to `f64`).
fn checks(law: &Derivation, names: &Names) -> String {
    let omega = law.system.omega;
    let Omega { lo, hi } = omega;
    let directions = Directions::of(&omega);
    let d = |v: f64| literal(v, Scalar::F64);
    let [lo0, lo1] = directions.lo.map(d);
    let [hi0, hi1] = directions.hi.map(d);
    // Directions::contains and Omega::contains, printed
    let join = if directions.wide { "||" } else { "&&" };
    let contains = if omega.wraps() {
        format!("{} < phi || phi < {}", d(lo), d(hi))
    } else {
        format!("{} < phi && phi < {}", d(lo), d(hi))
    };
    let e = |what| names.error(what);
    format!(
        "/* arg v in Omega = ({lo}, {hi}), for v != 0: strictly between its ends, \
         counter-clockwise */\nstatic int {in_omega}(double v0, double v1)\n{{\n    const \
         double after_lo = {lo0} * v1 - {lo1} * v0;\n    const double before_hi = v0 * {hi1} \
         - v1 * {hi0};\n    return after_lo > 0.0 {join} before_hi > 0.0;\n}}\n\n\
         /* rho_alpha > 0, beta in Omega, alpha in Omega or Omega' (eqs. 16, 17) */\n\
         static int {polar}(double rho_alpha, double g22, double g23, double x2, double x3)\n\
         {{\n    if (rho_alpha != rho_alpha || rho_alpha <= 0.0) {{\n        return {rho};\n    \
         }}\n    if (!{in_omega}(g22, g23)) {{\n        return {beta};\n    }}\n    if \
         (!{in_omega}(x2, x3) && !{in_omega}(-x2, -x3)) {{\n        return {alpha};\n    }}\n    \
         return {ok};\n}}\n\n/* h1 g11 != 0 and finite, dgamma/dbeta != 0, u finite */\n\
         static int {law_check}(double u1, double u2, double h1_g11, double gamma_dbeta)\n{{\n    \
         if (h1_g11 == 0.0 || !isfinite(h1_g11)) {{\n        return {gain};\n    }}\n    if \
         (gamma_dbeta == 0.0) {{\n        return {dbeta};\n    }}\n    if (!isfinite(u1) || \
         !isfinite(u2)) {{\n        return {finite};\n    }}\n    return {ok};\n}}\n\n\
         /* phi in Omega */\nstatic int {beta0}(double phi)\n{{\n    return {contains};\n}}\n\n",
        in_omega = names.local("in_omega"),
        polar = names.local("polar_check"),
        law_check = names.local("law_check"),
        beta0 = names.local("angle_in_omega"),
        rho = e("RHO_ALPHA_ZERO"),
        beta = e("BETA_OUTSIDE_OMEGA"),
        alpha = e("ALPHA_OUTSIDE_DOMAIN"),
        gain = e("INPUT_GAIN_VANISHES"),
        dbeta = e("GAMMA_DBETA_VANISHES"),
        finite = e("NON_FINITE_CONTROL"),
        ok = names.ok(),
    )
}

/// `static void <stem>_constants(target, k1, k2, c[, params], &beta0, constants)`: β0 and
/// the controller constants, in `double`.
fn constants_function(law: &Derivation, names: &Names) -> String {
    let parts = &law.parts;
    let mut emitter = CEmitter::new(&law.system.arena, Scalar::F64);
    let mut inputs: Vec<(ExprId, String)> = (0..3)
        .map(|i| (law.system.target[i], format!("target[{i}]")))
        .collect();
    inputs.extend([
        (parts.k1, "k1".to_owned()),
        (parts.k2, "k2".to_owned()),
        (parts.c, "c".to_owned()),
    ]);
    for (i, (_, var)) in law.system.params.iter().enumerate() {
        inputs.push((*var, format!("params[{i}]")));
    }
    for (var, code) in &inputs {
        emitter.define(*var, code.clone());
    }
    let roots: Vec<ExprId> = std::iter::once(parts.beta0_at_target)
        .chain(law.constants.iter().copied())
        .collect();
    let code = emitter.emit(&roots);
    let mut body = String::new();
    for (var, name) in &inputs[3..6] {
        if !emitter.is_used(*var) {
            let _ = writeln!(body, "    (void){name};");
        }
    }
    for binding in &code.bindings {
        let _ = writeln!(body, "    {binding}");
    }
    let _ = writeln!(body, "    *beta0 = {};", code.outputs[0]);
    for (i, value) in code.outputs[1..].iter().enumerate() {
        let _ = writeln!(body, "    constants[{i}] = {value};");
    }
    let constants_argument = if law.constants.is_empty() {
        String::new()
    } else {
        format!(", double constants[{}]", law.constants.len())
    };
    let params_unused = law
        .system
        .params
        .iter()
        .all(|(_, var)| !emitter.is_used(*var));
    if !law.system.params.is_empty() && params_unused {
        body.insert_str(0, "    (void)params;\n");
    }
    format!(
        "/* beta0 = arg g*2(xi_d) and the constants of the law */\nstatic void \
         {stem}_constants(const double target[3], double k1, double k2, double c{pa}, \
         double *beta0{constants_argument})\n{{\n{body}}}\n\n",
        stem = names.stem,
        pa = params_argument(law, Scalar::F64),
    )
}

fn init_function(law: &Derivation, names: &Names, scalar: Scalar) -> String {
    let ty = c_type(scalar);
    let count = law.constants.len();
    let params = law.system.params.len();
    let e = |what| names.error(what);
    let mut body = String::new();
    let _ = writeln!(body, "    double wide_target[3], beta0;\n    int i;");
    if count > 0 {
        let _ = writeln!(body, "    double constants[{count}];");
    }
    if params > 0 {
        let _ = writeln!(body, "    double wide_params[{params}];");
    }
    let params_null = if params > 0 { " || params == NULL" } else { "" };
    let _ = writeln!(
        body,
        "    if (ctl == NULL || target == NULL{params_null}) {{\n        return {};\n    }}",
        e("NULL_ARGUMENT")
    );
    for gain in ["k1", "k2", "c"] {
        let _ = writeln!(
            body,
            "    if (!(isfinite({gain}) && {gain} > 0)) {{\n        return {};\n    }}",
            e("GAIN")
        );
    }
    let _ = writeln!(
        body,
        "    if (m < 1 || m % 2 == 0) {{\n        return {};\n    }}\n    for (i = 0; i < 3; \
         ++i) {{\n        if (!isfinite(target[i])) {{\n            return {};\n        }}\n        \
         wide_target[i] = target[i];\n    }}",
        e("EXPONENT"),
        e("NON_FINITE_TARGET")
    );
    if params > 0 {
        let _ = writeln!(
            body,
            "    for (i = 0; i < {params}; ++i) {{\n        if (!isfinite(params[i])) {{\n            \
             return {};\n        }}\n        wide_params[i] = params[i];\n    }}",
            e("NON_FINITE_PARAMETER")
        );
    }
    let params_call = if params > 0 { ", wide_params" } else { "" };
    let constants_call = if count > 0 { ", constants" } else { "" };
    let _ = writeln!(
        body,
        "    {stem}_constants(wide_target, k1, k2, c{params_call}, &beta0{constants_call});\n    \
         if (!{stem}_angle_in_omega(beta0)) {{\n        return {};\n    }}\n    for (i = 0; i < \
         3; ++i) {{\n        ctl->target[i] = target[i];\n    }}\n    ctl->k1 = k1;\n    ctl->k2 \
         = k2;\n    ctl->c = c;\n    ctl->m = m;",
        e("BETA0_OUTSIDE_OMEGA"),
        stem = names.stem,
    );
    if params > 0 {
        let _ = writeln!(
            body,
            "    for (i = 0; i < {params}; ++i) {{\n        ctl->params[i] = params[i];\n    }}"
        );
    }
    if count > 0 {
        let _ = writeln!(
            body,
            "    for (i = 0; i < {count}; ++i) {{\n        ctl->constants[i] = {cast}constants[i];\n    }}",
            cast = if scalar == Scalar::F32 { "(float)" } else { "" }
        );
    }
    format!(
        "int {init}({t} *ctl, const {ty} target[3], {ty} k1, {ty} k2, int m, {ty} c{pa})\n{{\n\
         {body}    return {ok};\n}}\n\n",
        init = names.function("init", scalar),
        t = names.ty(scalar),
        pa = params_argument(law, scalar),
        ok = names.ok(),
    )
}

/// `<stem>_control[_f32]`: the checks of the state, the polar stage and its checks, then
/// u1 (31), u2 (27) and the checks of the law, as the generated Rust `control` runs them.
fn control_function(law: &Derivation, names: &Names, scalar: Scalar) -> String {
    let ty = c_type(scalar);
    let (polar, law_code, written) = stages(law, scalar);
    let e = |what| names.error(what);
    let mut body = String::new();
    let _ = writeln!(
        body,
        "    int code, i;\n    if (ctl == NULL || xi == NULL || u == NULL) {{\n        return \
         {};\n    }}\n    for (i = 0; i < 3; ++i) {{\n        if (!isfinite(xi[i])) {{\n            \
         return {};\n        }}\n    }}",
        e("NULL_ARGUMENT"),
        e("NON_FINITE_STATE")
    );
    // the equilibrium: the law is u = 0 at the target itself
    let _ = writeln!(
        body,
        "    if (xi[0] == ctl->target[0] && xi[1] == ctl->target[1] && xi[2] == ctl->target[2]) \
         {{\n        u[0] = 0;\n        u[1] = 0;\n        return {};\n    }}",
        names.ok()
    );
    for binding in &polar.bindings {
        let _ = writeln!(body, "    {binding}");
    }
    for (name, value) in POLAR_NAMES.iter().zip(&polar.outputs) {
        let _ = writeln!(body, "    const {ty} {name} = {value};");
    }
    // the checks read every polar value but ρβ, which the law may not (C warns of an
    // unused variable)
    if !written[1] {
        let _ = writeln!(body, "    (void){};", POLAR_NAMES[1]);
    }
    let _ = writeln!(
        body,
        "    code = {stem}_polar_check(rho_alpha, g22, g23, x2, x3);\n    if (code != 0) {{\n        \
         return code;\n    }}\n    const {ty} cos_m = {POWI}{sfx}(cos_beta_alpha, ctl->m);",
        stem = names.stem,
        sfx = suffix(scalar),
    );
    for binding in &law_code.bindings {
        let _ = writeln!(body, "    {binding}");
    }
    for (name, value) in ["u1", "u2", "h1_g11", "gamma_dbeta"]
        .iter()
        .zip(&law_code.outputs)
    {
        let _ = writeln!(body, "    const {ty} {name} = {value};");
    }
    let _ = writeln!(
        body,
        "    code = {stem}_law_check(u1, u2, h1_g11, gamma_dbeta);\n    if (code != 0) {{\n        \
         return code;\n    }}\n    u[0] = u1;\n    u[1] = u2;",
        stem = names.stem,
    );
    format!(
        "int {control}(const {t} *ctl, const {ty} xi[3], {ty} u[2])\n{{\n{body}    return {ok};\n}}\n\n",
        control = names.function("control", scalar),
        t = names.ty(scalar),
        ok = names.ok(),
    )
}

/// The polar stage and the law after it, in an emitter that knows the state, the
/// controller's fields and the method's groups; and which of the seven polar names the
/// law wrote.
fn stages(law: &Derivation, scalar: Scalar) -> (CEmitted, CEmitted, [bool; 7]) {
    let parts = &law.parts;
    let roots = &law.from_state;
    let mut emitter = CEmitter::new(&law.system.arena, scalar);
    for i in 0..3 {
        emitter.define(law.system.state[i], format!("xi[{i}]"));
        emitter.define(law.system.target[i], format!("ctl->target[{i}]"));
    }
    for (var, field) in [(parts.k1, "k1"), (parts.k2, "k2"), (parts.c, "c")] {
        emitter.define(var, format!("ctl->{field}"));
    }
    for (i, (_, var)) in law.system.params.iter().enumerate() {
        emitter.define(*var, format!("ctl->params[{i}]"));
    }
    for (i, &constant) in law.constants.iter().enumerate() {
        emitter.define(constant, format!("ctl->constants[{i}]"));
    }
    emitter.share(&law.constants);
    emitter.share(&roots.groups);
    let polar = emitter.emit_before(&roots.polar, &roots.law);
    for (id, name) in roots.polar.iter().zip(POLAR_NAMES) {
        emitter.define(*id, name.to_owned());
    }
    emitter.define(parts.cos_m, "cos_m".to_owned());
    let law_code = emitter.emit(&roots.law);
    let written = roots.polar.map(|id| emitter.is_used(id));
    (polar, law_code, written)
}

fn error_message(names: &Names) -> String {
    let mut cases = String::new();
    let _ = writeln!(
        cases,
        "    case {}_OK:\n        return \"ok\";",
        names.upper
    );
    for (_, what, meaning) in ERRORS {
        let _ = writeln!(
            cases,
            "    case {}:\n        return \"{meaning}\";",
            names.error(what)
        );
    }
    format!(
        "const char *{}(int code)\n{{\n    switch (code) {{\n{cases}    default:\n        return \
         \"unknown error code\";\n    }}\n}}\n",
        names.function("error_message", Scalar::F64)
    )
}
