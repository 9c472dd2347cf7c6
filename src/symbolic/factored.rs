//! The lecture's factored form of an entry, as Craig prints the Puma's:
//! `r_11 = c_1 [c_23 (c_4 c_5 c_6 - s_4 s_6) - s_23 s_5 c_6] - s_1 (s_4 c_5 c_6 + c_4 s_6)`.
//!
//! Greedy: of the sines and cosines in two terms or more of an expanded sum, the one of the lowest
//! joint is taken out of those terms, and both the bracket and the remaining terms are factored the same
//! way. A group whose terms are all negative is written `- f (...)` with its signs turned. Lengths
//! are never taken out, so `c_1 (a_2 c_2 + a_3 c_23 - d_4 s_23)` keeps its lengths inside.

use super::expr::{Expr, Factor, Term};

/// An expression as a sum of parts, each either terms left expanded or a factor times a bracket.
#[derive(Debug, Clone, PartialEq)]
pub enum Factored {
    /// Terms written out (one or more, or none for 0).
    Expanded(Expr),
    /// `sign factor (inner)`; `negative` writes `- factor (...)`.
    Group {
        negative: bool,
        factor: Factor,
        inner: Box<Factored>,
    },
    /// Parts added in order.
    Sum(Vec<Factored>),
}

/// The factored form of `e` (see the module docs).
pub fn factored(e: &Expr) -> Factored {
    // of the trigonometric factors in two terms or more, the one of the lowest joint (cos before
    // sin), as the lecture groups by joint 1, then 2 + 3, ...
    let mut best: Option<(Factor, usize)> = None;
    for t in &e.terms {
        for f in &t.factors {
            if matches!(f, Factor::Param { .. }) {
                continue;
            }
            let n = e.terms.iter().filter(|u| u.factors.contains(f)).count();
            if n >= 2 && best.map_or(true, |(b, _)| *f < b) {
                best = Some((*f, n));
            }
        }
    }
    let Some((f, _)) = best else {
        return Factored::Expanded(e.clone());
    };
    let (mut with, mut rest) = (Vec::new(), Vec::new());
    for t in &e.terms {
        match t.factors.iter().position(|x| *x == f) {
            Some(i) => {
                let mut factors = t.factors.clone();
                factors.remove(i);
                with.push(Term {
                    coefficient: t.coefficient,
                    factors,
                });
            }
            None => rest.push(t.clone()),
        }
    }
    let negative = with.iter().all(|t| t.coefficient < 0.0);
    if negative {
        for t in &mut with {
            t.coefficient = -t.coefficient;
        }
    }
    let group = Factored::Group {
        negative,
        factor: f,
        inner: Box::new(factored(&Expr { terms: with })),
    };
    if rest.is_empty() {
        return group;
    }
    match factored(&Expr { terms: rest }) {
        Factored::Sum(mut parts) => {
            parts.insert(0, group);
            Factored::Sum(parts)
        }
        other => Factored::Sum(vec![group, other]),
    }
}

impl Factored {
    /// The value at joint angles `theta` and DH lengths `a`, `d` (as [`Expr::value`]).
    pub fn value(&self, theta: &[f64], a: &[f64], d: &[f64]) -> f64 {
        match self {
            Factored::Expanded(e) => e.value(theta, a, d),
            Factored::Group {
                negative,
                factor,
                inner,
            } => {
                let v = factor.value(theta, a, d) * inner.value(theta, a, d);
                if *negative {
                    -v
                } else {
                    v
                }
            }
            Factored::Sum(parts) => parts.iter().map(|p| p.value(theta, a, d)).sum(),
        }
    }

    /// The same part with its leading sign turned (for writing `a - b` as `a` minus `b`'s rest).
    fn first_sign_turned(&self) -> Factored {
        match self {
            Factored::Expanded(e) => {
                let mut e = e.clone();
                if let Some(t) = e.terms.first_mut() {
                    t.coefficient = -t.coefficient;
                }
                Factored::Expanded(e)
            }
            Factored::Group {
                negative,
                factor,
                inner,
            } => Factored::Group {
                negative: !negative,
                factor: *factor,
                inner: inner.clone(),
            },
            Factored::Sum(parts) => {
                let mut parts = parts.clone();
                if let Some(first) = parts.first_mut() {
                    *first = first.first_sign_turned();
                }
                Factored::Sum(parts)
            }
        }
    }

    /// True if the part is written with a leading minus.
    fn leads_negative(&self) -> bool {
        match self {
            Factored::Expanded(e) => e.terms.first().is_some_and(|t| t.coefficient < 0.0),
            Factored::Group { negative, .. } => *negative,
            Factored::Sum(parts) => parts.first().is_some_and(|p| p.leads_negative()),
        }
    }
}

/// How to write a factored form: the expanded terms, one factor, brackets, the signs.
pub struct Notation {
    pub expanded: fn(&Expr) -> String,
    pub factor: fn(&Factor) -> String,
    pub open: &'static str,
    pub close: &'static str,
    pub times: &'static str,
    pub plus: &'static str,
    pub minus: &'static str,
}

/// Writes `f` in `notation`. `nested` brackets go round sums inside a group.
pub fn write(f: &Factored, notation: &Notation) -> String {
    match f {
        Factored::Expanded(e) => (notation.expanded)(e),
        Factored::Group {
            negative,
            factor,
            inner,
        } => {
            let inside = write(inner, notation);
            let single = matches!(&**inner, Factored::Expanded(e) if e.terms.len() == 1)
                || matches!(&**inner, Factored::Group { .. });
            let body = if single && !inner.leads_negative() {
                format!("{}{}{inside}", (notation.factor)(factor), notation.times)
            } else {
                format!(
                    "{}{}{}{inside}{}",
                    (notation.factor)(factor),
                    notation.times,
                    notation.open,
                    notation.close
                )
            };
            if *negative {
                format!("{}{body}", notation.minus.trim())
            } else {
                body
            }
        }
        Factored::Sum(parts) => {
            let mut s = String::new();
            for (i, p) in parts.iter().enumerate() {
                if i == 0 {
                    s.push_str(&write(p, notation));
                } else if p.leads_negative() {
                    // the part's own leading minus becomes the joining one
                    s.push_str(notation.minus);
                    s.push_str(&write(&p.first_sign_turned(), notation));
                } else {
                    s.push_str(notation.plus);
                    s.push_str(&write(p, notation));
                }
            }
            s
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::chain::presets::preset;
    use crate::symbolic::render::{factored_latex, factored_mathml, factored_plain};
    use crate::symbolic::symbolic_fkine;

    #[test]
    fn the_puma_in_the_lecture_s_factored_form_has_the_same_values_as_its_forward_kinematics() {
        let puma = preset("puma560").unwrap();
        let fk = symbolic_fkine(&puma).unwrap();
        let r11 = factored_plain(&fk.total[0][0]);
        // Craig's r11 = c1[c23(c4c5c6 - s4s6) - s23s5c6] - s1(s4c5c6 + c4s6), up to the order of terms
        assert!(r11.starts_with("c1*(") && r11.contains(" - s1*("), "{r11}");
        assert!(factored_latex(&fk.total[0][0]).contains("c_{1} \\left("));
        assert!(factored_mathml(&fk.total[0][0]).contains("<mo>(</mo>"));
        // every entry, factored, has the value of the numerical forward kinematics
        let mut seed = 3u64;
        for _ in 0..200 {
            let q: Vec<f64> = (0..6)
                .map(|_| {
                    seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1);
                    ((seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 6.0
                })
                .collect();
            let (theta, a, d) = fk.values(&q).unwrap();
            // the total without base and tool: base^-1 fkine tool^-1
            let t = crate::transform::transform_inverse(&puma.base)
                * puma.fkine(&q).unwrap()
                * crate::transform::transform_inverse(&puma.tool);
            for r in 0..3 {
                for c in 0..4 {
                    let f = factored(&fk.total[r][c]);
                    let v = f.value(&theta, &a, &d);
                    assert!(
                        (v - t[(r, c)]).abs() < 1e-12,
                        "entry {r}{c}: {v} vs {}",
                        t[(r, c)]
                    );
                }
            }
        }
    }

    #[test]
    fn signs_are_written_once_and_single_terms_need_no_brackets() {
        let e = Expr::c(&[1])
            .mul(&Expr::c(&[2]))
            .add(&Expr::c(&[1]).mul(&Expr::s(&[3])))
            .sub(&Expr::s(&[1]).mul(&Expr::s(&[4])))
            .sub(&Expr::s(&[1]).mul(&Expr::c(&[5])));
        assert_eq!(factored_plain(&e), "c1*(c2 + s3) - s1*(s4 + c5)");
        let single = Expr::c(&[1]).mul(&Expr::s(&[2])).sub(&Expr::s(&[3]));
        assert_eq!(factored_plain(&single), "c1*s2 - s3");
    }
}
