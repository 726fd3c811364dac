//! A guard before parsing: the parsers and the derivation recurse once per level of
//! nesting, so text nested deeper than [`MAX_NESTING`] (brackets, or a chain of unary
//! operators) is refused with an error at its token, instead of overflowing the stack
//! (which would abort the program, or kill a Python interpreter); and the reading runs
//! on a thread whose stack holds that many levels in any build.

use crate::error::Diagnostic;

/// The deepest nesting a declaration may have: far beyond any real one.
pub const MAX_NESTING: usize = 2500;

/// The stack reading runs on: a debug build spends about 16 kB per level, a release
/// build a tenth of it; reserved, not committed, until used.
const STACK: usize = 256 << 20;

/// `work`, run on a thread with a stack of [`STACK`] bytes (or, if no thread can be
/// started, on this one); a panic in it is resumed here.
pub(crate) fn on_deep_stack<T: Send>(work: impl FnOnce() -> T + Send) -> T {
    let mut slot = Some(work);
    let done = std::thread::scope(|scope| {
        let pending = &mut slot;
        let spawned = std::thread::Builder::new()
            .name("declaration".to_owned())
            .stack_size(STACK)
            .spawn_scoped(scope, move || pending.take().map(|work| work()));
        spawned.ok().map(|handle| {
            handle
                .join()
                .unwrap_or_else(|panic| std::panic::resume_unwind(panic))
        })
    });
    match (done.flatten(), slot) {
        (Some(value), _) => value,
        (None, Some(work)) => work(),
        (None, None) => unreachable!("the work ran, so it gave a value"),
    }
}

/// The first place in `text` nested deeper than [`MAX_NESTING`], as a diagnostic.
pub(crate) fn too_deep(text: &str, origin: &str) -> Option<Diagnostic> {
    let (mut depth, mut unary) = (0usize, 0usize);
    for (line, content) in text.lines().enumerate() {
        // comments (and doc comments) are text, not nesting
        let code = content.split("//").next().unwrap_or_default();
        for (column, c) in code.chars().enumerate() {
            match c {
                '(' | '[' | '{' => depth += 1,
                ')' | ']' | '}' => depth = depth.saturating_sub(1),
                _ => {}
            }
            match c {
                '-' | '!' => unary += 1,
                c if c.is_whitespace() || c == '(' => {}
                _ => unary = 0,
            }
            let what = if depth > MAX_NESTING {
                "brackets"
            } else if unary > MAX_NESTING {
                "unary operators"
            } else {
                continue;
            };
            return Some(Diagnostic {
                origin: origin.to_owned(),
                line: line + 1,
                column: column + 1,
                message: format!("{what} nested deeper than {MAX_NESTING} levels"),
            });
        }
    }
    None
}

/// The first bracket of `text` that does not close, or closes the wrong one, as a
/// diagnostic at the bracket left open (`unclosed `{` opened here`) or at the stray
/// closer; `None` if every bracket is matched. Comments and string literals are skipped.
pub(crate) fn unbalanced(text: &str, origin: &str) -> Option<Diagnostic> {
    let at = |(line, column): (usize, usize), message: String| Diagnostic {
        origin: origin.to_owned(),
        line,
        column,
        message,
    };
    let mut open: Vec<(char, (usize, usize))> = Vec::new();
    for (line, content) in text.lines().enumerate() {
        let mut in_string = false;
        let mut previous = ' ';
        for (column, c) in content.chars().enumerate() {
            let here = (line + 1, column + 1);
            if in_string {
                in_string = !(c == '"' && previous != '\\');
                previous = c;
                continue;
            }
            if c == '/' && previous == '/' {
                break;
            }
            previous = c;
            match c {
                '"' => in_string = true,
                '(' | '[' | '{' => open.push((c, here)),
                ')' | ']' | '}' => {
                    let expected = match c {
                        ')' => '(',
                        ']' => '[',
                        _ => '{',
                    };
                    match open.pop() {
                        Some((opener, _)) if opener == expected => {}
                        Some((opener, (l, col))) => {
                            return Some(at(
                                here,
                                format!("`{c}` does not close the `{opener}` opened at {l}:{col}"),
                            ))
                        }
                        None => return Some(at(here, format!("`{c}` closes nothing"))),
                    }
                }
                _ => {}
            }
        }
    }
    open.pop().map(|(opener, place)| {
        let closer = match opener {
            '(' => ')',
            '[' => ']',
            _ => '}',
        };
        at(
            place,
            format!("unclosed `{opener}` opened here: the text ends before its `{closer}`"),
        )
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn deep_brackets_and_unary_chains_are_refused_where_they_pass_the_limit() {
        let brackets = "(".repeat(3000) + "x" + &")".repeat(3000);
        let at = too_deep(&brackets, "f.polar").unwrap();
        assert_eq!((at.line, at.column), (1, MAX_NESTING + 1));
        assert!(at.message.contains("brackets"), "{}", at.message);
        let minuses = "- ".repeat(20000) + "x";
        assert!(too_deep(&minuses, "f.polar")
            .unwrap()
            .message
            .contains("unary"));
        let calls = "sin(".repeat(3000) + "x" + &")".repeat(3000);
        assert!(too_deep(&calls, "f.polar").is_some());
    }

    #[test]
    fn an_unclosed_or_mismatched_bracket_is_named_where_it_opened() {
        let cut = "struct A {\n    state: [xi1, xi2, xi3],\n    g1: [1, 0, 0";
        let at = unbalanced(cut, "f.polar").unwrap();
        assert_eq!((at.line, at.column), (3, 9));
        assert_eq!(
            at.message,
            "unclosed `[` opened here: the text ends before its `]`"
        );
        let crossed = unbalanced("g1: [1, (0, 0]", "f.polar").unwrap();
        assert_eq!((crossed.line, crossed.column), (1, 14));
        assert!(crossed
            .message
            .contains("does not close the `(` opened at 1:9"));
        assert!(unbalanced("a)", "f.polar")
            .unwrap()
            .message
            .contains("closes nothing"));
        let quoted = "/// a doc comment with ( in it\nstruct A { name: \"(\" }";
        assert_eq!(unbalanced(quoted, "f.polar"), None);
    }

    #[test]
    fn ordinary_nesting_and_subtraction_pass() {
        let text = "g2: [0, 1, -(xi1 - 3) * -(-xi2)], omega: (-PI / 2, PI / 2)";
        assert_eq!(too_deep(text, "f.polar"), None);
        let comment = format!("/// {}\nstruct A {{}}", "-".repeat(300));
        assert_eq!(too_deep(&comment, "f.polar"), None);
        let balanced = "(".repeat(MAX_NESTING) + &")".repeat(MAX_NESTING);
        assert_eq!(too_deep(&balanced.repeat(50), "f.polar"), None);
    }
}
