//! Writing expressions as LaTeX, MathML (Presentation MathML, which browsers typeset without a
//! library) and plain text, in the lecture's notation: `c_{1}` for cos(theta_1), `s_{23}` for
//! sin(theta_2 + theta_3), `a_{2}`, `d_{4}` for the DH lengths.

use super::expr::{Expr, Factor, Length, Term};

/// A coefficient as text: integers without a decimal point, others to 6 decimals, trailing zeros
/// dropped (the exact values come from cosines of constant DH angles; 6 decimals is display only).
pub fn number(x: f64) -> String {
    if (x - x.round()).abs() < 1e-12 {
        return format!("{}", x.round() as i64);
    }
    let s = format!("{x:.6}");
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}

/// `(letter, subscript)` of a factor: `("c", "23")`, `("a", "2")`.
fn parts(f: &Factor) -> (&'static str, String) {
    match f {
        Factor::Cos(a) => ("c", a.subscript()),
        Factor::Sin(a) => ("s", a.subscript()),
        Factor::Param {
            kind: Length::A,
            label,
            ..
        } => ("a", label.to_string()),
        Factor::Param {
            kind: Length::D,
            label,
            ..
        } => ("d", label.to_string()),
    }
}

/// Splits a term into its sign and the text of its magnitude's coefficient ("" for 1).
fn coefficient(t: &Term) -> (bool, Option<String>) {
    let negative = t.coefficient < 0.0;
    let m = t.coefficient.abs();
    let text = if (m - 1.0).abs() < 1e-12 && !t.factors.is_empty() {
        None
    } else {
        Some(number(m))
    };
    (negative, text)
}

/// Joins the terms of `e` with `+` and `-`, writing each term's magnitude with `term`.
fn join(
    e: &Expr,
    plus: &str,
    minus: &str,
    first_minus: &str,
    zero: &str,
    mut term: impl FnMut(Option<String>, &[Factor]) -> String,
) -> String {
    if e.terms.is_empty() {
        return zero.to_string();
    }
    let mut s = String::new();
    for (i, t) in e.terms.iter().enumerate() {
        let (neg, k) = coefficient(t);
        s.push_str(match (i, neg) {
            (0, false) => "",
            (0, true) => first_minus,
            (_, false) => plus,
            (_, true) => minus,
        });
        s.push_str(&term(k, &t.factors));
    }
    s
}

/// LaTeX: `c_{1} c_{23} - s_{1} s_{4}`.
pub fn latex(e: &Expr) -> String {
    join(e, " + ", " - ", "-", "0", |k, factors| {
        let mut parts_out: Vec<String> = k.into_iter().collect();
        parts_out.extend(factors.iter().map(latex_factor));
        parts_out.join(" ")
    })
}

/// Plain text: `c1*c23 - s1*s4` (joints from 10 on are comma-separated inside a subscript).
pub fn plain(e: &Expr) -> String {
    join(e, " + ", " - ", "-", "0", |k, factors| {
        let mut parts_out: Vec<String> = k.into_iter().collect();
        parts_out.extend(factors.iter().map(plain_factor));
        parts_out.join("*")
    })
}

/// A subscript as MathML tokens: digits as `<mn>`, `+ - ,` as `<mo>`.
fn mathml_subscript(sub: &str) -> String {
    let mut out = String::new();
    let mut digits = String::new();
    let flush = |digits: &mut String, out: &mut String| {
        if !digits.is_empty() {
            out.push_str(&format!("<mn>{digits}</mn>"));
            digits.clear();
        }
    };
    let mut tokens = 0;
    for ch in sub.chars() {
        if ch.is_ascii_digit() {
            digits.push(ch);
        } else {
            flush(&mut digits, &mut out);
            tokens += 1;
            out.push_str(&format!(
                "<mo>{}</mo>",
                if ch == '-' {
                    "&#x2212;".to_string()
                } else {
                    ch.to_string()
                }
            ));
        }
    }
    flush(&mut digits, &mut out);
    if tokens > 0 {
        format!("<mrow>{out}</mrow>")
    } else {
        out
    }
}

/// Presentation MathML of an expression (an `<mrow>`, no `<math>` wrapper).
pub fn mathml(e: &Expr) -> String {
    let body = join(
        e,
        "<mo>+</mo>",
        "<mo>&#x2212;</mo>",
        "<mo>&#x2212;</mo>",
        "<mn>0</mn>",
        |k, factors| {
            let mut items: Vec<String> = k.into_iter().map(|k| format!("<mn>{k}</mn>")).collect();
            items.extend(factors.iter().map(mathml_factor));
            // U+2062 INVISIBLE TIMES tells the typesetter (and screen readers) these are products.
            items.join("<mo>&#x2062;</mo>")
        },
    );
    format!("<mrow>{body}</mrow>")
}

fn latex_factor(f: &Factor) -> String {
    let (l, sub) = parts(f);
    format!("{l}_{{{sub}}}")
}

fn plain_factor(f: &Factor) -> String {
    let (l, sub) = parts(f);
    format!("{l}{sub}")
}

fn mathml_factor(f: &Factor) -> String {
    let (l, sub) = parts(f);
    format!("<msub><mi>{l}</mi>{}</msub>", mathml_subscript(&sub))
}

/// The lecture's factored form ([`super::factored`]) in LaTeX: `c_{1} \left(c_{23} c_{4} - s_{23}\right) - s_{1} s_{4}`.
pub fn factored_latex(e: &Expr) -> String {
    super::factored::write(
        &super::factored::factored(e),
        &super::factored::Notation {
            expanded: latex,
            factor: latex_factor,
            open: "\\left(",
            close: "\\right)",
            times: " ",
            plus: " + ",
            minus: " - ",
        },
    )
}

/// The factored form in plain text: `c1*(c23*c4 - s23) - s1*s4`.
pub fn factored_plain(e: &Expr) -> String {
    super::factored::write(
        &super::factored::factored(e),
        &super::factored::Notation {
            expanded: plain,
            factor: plain_factor,
            open: "(",
            close: ")",
            times: "*",
            plus: " + ",
            minus: " - ",
        },
    )
}

/// The factored form in Presentation MathML (an `<mrow>`).
pub fn factored_mathml(e: &Expr) -> String {
    let body = super::factored::write(
        &super::factored::factored(e),
        &super::factored::Notation {
            expanded: mathml,
            factor: mathml_factor,
            open: "<mo>(</mo>",
            close: "<mo>)</mo>",
            times: "<mo>&#x2062;</mo>",
            plus: "<mo>+</mo>",
            minus: "<mo>&#x2212;</mo>",
        },
    );
    format!("<mrow>{body}</mrow>")
}

/// LaTeX of a 4x4 matrix `^{pre}T_{post} = [...]` (`name` e.g. `A` or `T`).
pub fn latex_matrix(name: &str, pre: usize, post: usize, m: &[[Expr; 4]; 4]) -> String {
    let rows: Vec<String> = m
        .iter()
        .map(|r| r.iter().map(latex).collect::<Vec<_>>().join(" & "))
        .collect();
    format!(
        "{{}}^{{{pre}}}{name}_{{{post}}} = \\begin{{bmatrix}} {} \\end{{bmatrix}}",
        rows.join(" \\\\ ")
    )
}

/// MathML of a 4x4 matrix `^{pre}T_{post} = [...]`, a complete `<math display="block">` element.
pub fn mathml_matrix(name: &str, pre: usize, post: usize, m: &[[Expr; 4]; 4]) -> String {
    let rows: String = m
        .iter()
        .map(|r| {
            format!(
                "<mtr>{}</mtr>",
                r.iter()
                    .map(|e| format!("<mtd>{}</mtd>", mathml(e)))
                    .collect::<String>()
            )
        })
        .collect();
    format!(
        "<math xmlns=\"http://www.w3.org/1998/Math/MathML\" display=\"block\"><mrow><mmultiscripts><mi>{name}</mi><mn>{post}</mn><none/><mprescripts/><none/><mn>{pre}</mn></mmultiscripts><mo>=</mo><mrow><mo>[</mo><mtable>{rows}</mtable><mo>]</mo></mrow></mrow></math>"
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lecture_notation_in_all_three_forms() {
        let e = Expr::c(&[1])
            .mul(&Expr::c(&[2, 3]))
            .sub(&Expr::s(&[1]).mul(&Expr::s(&[4])).scale(2.0));
        assert_eq!(latex(&e), "c_{1} c_{23} - 2 s_{1} s_{4}");
        assert_eq!(plain(&e), "c1*c23 - 2*s1*s4");
        let m = mathml(&e);
        assert!(
            m.starts_with("<mrow><msub><mi>c</mi><mn>1</mn></msub>"),
            "{m}"
        );
        assert!(m.contains("<mo>&#x2212;</mo><mn>2</mn>"), "{m}");
        assert_eq!(latex(&Expr::zero()), "0");
        assert_eq!(latex(&Expr::constant(-1.0)), "-1");
        assert_eq!(number(std::f64::consts::FRAC_1_SQRT_2), "0.707107");
    }
}
