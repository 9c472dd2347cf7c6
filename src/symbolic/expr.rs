//! Polynomials in sines and cosines of joint-angle sums and DH constants: the entries of
//! closed-form forward kinematics.
//!
//! An [`Expr`] is a sum of [`Term`]s, each `coefficient x factor x factor x ...`, where a factor is
//! `cos(A)`, `sin(A)` of an angle sum `A` (e.g. `theta_2 + theta_3`, written `c23`) or a DH length
//! (`a_2`, `d_4`). This is all that products of DH link matrices need; it is deliberately not a
//! computer-algebra system. Simplification merges like terms, drops zero coefficients, and applies
//! the angle-sum identities `c_A c_B - s_A s_B = c_{A+B}`, `s_A c_B + c_A s_B = s_{A+B}` (and their
//! difference forms), which is what makes parallel joint axes show up as `c23`, `s123`, ...

use std::cmp::Ordering;

/// Two coefficients closer than this are treated as equal when combining terms, and a
/// coefficient this close to 0, 1 or -1 is snapped to it (cos(pi/2) is 6e-17 in floating point).
pub const COEFFICIENT_TOLERANCE: f64 = 1e-12;

/// The most joints a symbolic chain may have: [`crate::limits::MAX_SYMBOLIC_JOINTS`] (angles
/// are fixed-size arrays, so factors are `Copy` and cheap to compare).
pub const MAX_JOINTS: usize = crate::limits::MAX_SYMBOLIC_JOINTS;

/// A signed sum of joint angles `sum_j n_j theta_j`: `self.0[j - 1]` is the multiple `n_j` of
/// joint j (1-based). Kept with a positive first multiple (cos is even, sin odd), so `c_{A}` and
/// `c_{-A}` are one factor.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Angle(pub [i8; MAX_JOINTS]);

impl Angle {
    /// The single joint angle `theta_j` (j is 1-based, at most [`MAX_JOINTS`]).
    pub fn joint(j: u8) -> Angle {
        Angle::sum(&[j])
    }

    /// The sum of joint angles `theta_{j1} + theta_{j2} + ...` (1-based; others are ignored).
    pub fn sum(joints: &[u8]) -> Angle {
        let mut a = [0i8; MAX_JOINTS];
        for &j in joints {
            if j >= 1 && (j as usize) <= MAX_JOINTS {
                a[j as usize - 1] += 1;
            }
        }
        Angle(a)
    }

    /// `self + sign * other`.
    fn plus(&self, other: &Angle, sign: i8) -> Angle {
        let mut a = self.0;
        for (x, y) in a.iter_mut().zip(other.0.iter()) {
            *x += sign * y;
        }
        Angle(a)
    }

    /// True for the zero angle (an empty sum).
    pub fn is_zero(&self) -> bool {
        self.0.iter().all(|&n| n == 0)
    }

    /// Whether the first multiple is negative (then cos(A) = cos(-A), sin(A) = -sin(-A)).
    fn is_negative(&self) -> bool {
        self.0.iter().find(|&&n| n != 0).is_some_and(|&n| n < 0)
    }

    fn negated(&self) -> Angle {
        Angle(self.0.map(|n| -n))
    }

    /// The joints with non-zero multiples, as (joint 1-based, multiple).
    fn terms(&self) -> impl Iterator<Item = (usize, i8)> + '_ {
        self.0
            .iter()
            .enumerate()
            .filter(|(_, &n)| n != 0)
            .map(|(i, &n)| (i + 1, n))
    }

    /// The value for joint angles `theta` (`theta[j - 1]` is theta_j, radians).
    pub fn value(&self, theta: &[f64]) -> f64 {
        self.terms()
            .map(|(j, n)| n as f64 * theta.get(j - 1).copied().unwrap_or(0.0))
            .sum()
    }

    /// The subscript as the lecture writes it: `23` for theta_2 + theta_3; joints from 10 on are
    /// separated by commas (`9,10`); other multiples are spelled out (`2-4`, `2\cdot1`).
    pub fn subscript(&self) -> String {
        let simple = self.terms().all(|(_, n)| n == 1);
        let wide = self.terms().any(|(j, _)| j >= 10);
        let mut s = String::new();
        for (i, (j, n)) in self.terms().enumerate() {
            if simple {
                if wide && i > 0 {
                    s.push(',');
                }
            } else if n < 0 {
                s.push('-');
            } else if i > 0 {
                s.push('+');
            }
            if !simple && n.abs() != 1 {
                s.push_str(&n.abs().to_string());
            }
            s.push_str(&j.to_string());
        }
        s
    }
}

impl Ord for Angle {
    /// The angle with the lowest joint first (`c_1` before `c_{23}`), as the lecture writes
    /// products.
    fn cmp(&self, other: &Self) -> Ordering {
        let key = |a: &Angle| a.0.map(|n| -n);
        key(self).cmp(&key(other))
    }
}

impl PartialOrd for Angle {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

/// Sorts a short slice in place (insertion sort: the slices here hold a handful of factors or
/// terms, and the standard library's sorts would add several KiB of wasm per element type).
pub fn sort_small<T>(v: &mut [T], less: impl Fn(&T, &T) -> bool) {
    for i in 1..v.len() {
        let mut j = i;
        while j > 0 && less(&v[j], &v[j - 1]) {
            v.swap(j, j - 1);
            j -= 1;
        }
    }
}

/// Which DH length a parameter factor is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Length {
    /// A link length `a` (standard DH: a_i; modified DH: a_{i-1}).
    A,
    /// A link offset `d` (the joint variable of a prismatic joint).
    D,
}

/// One factor of a term. Ordered as the lecture and Craig write products: lengths first, then
/// trigonometric factors by their lowest joint, cos before sin of the same angle
/// (`a_2 c_1 s_{23} s_5 c_6`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Factor {
    /// A DH length: `link` is the 0-based row of the DH table it comes from; `label` the
    /// subscript shown (`2` for a_2).
    Param { kind: Length, label: u8, link: u8 },
    /// `cos(A)`.
    Cos(Angle),
    /// `sin(A)`.
    Sin(Angle),
}

impl Ord for Factor {
    fn cmp(&self, other: &Self) -> Ordering {
        match (self, other) {
            (
                Factor::Param {
                    kind: k1,
                    label: l1,
                    ..
                },
                Factor::Param {
                    kind: k2,
                    label: l2,
                    ..
                },
            ) => (k1, l1).cmp(&(k2, l2)),
            (Factor::Param { .. }, _) => Ordering::Less,
            (_, Factor::Param { .. }) => Ordering::Greater,
            (a, b) => {
                let (x, cx) = a.trig_angle().unwrap_or((&ZERO, true));
                let (y, cy) = b.trig_angle().unwrap_or((&ZERO, true));
                // cos (true) before sin (false) of the same angle
                x.cmp(y).then(cy.cmp(&cx))
            }
        }
    }
}

impl PartialOrd for Factor {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

const ZERO: Angle = Angle([0; MAX_JOINTS]);

impl Factor {
    fn trig_angle(&self) -> Option<(&Angle, bool)> {
        match self {
            Factor::Cos(a) => Some((a, true)),
            Factor::Sin(a) => Some((a, false)),
            Factor::Param { .. } => None,
        }
    }

    /// The factor's value: `theta` are the joint angles (theta_j = `theta[j - 1]`), `a` and `d`
    /// the DH lengths by table row.
    pub fn value(&self, theta: &[f64], a: &[f64], d: &[f64]) -> f64 {
        match self {
            Factor::Cos(x) => x.value(theta).cos(),
            Factor::Sin(x) => x.value(theta).sin(),
            Factor::Param {
                kind: Length::A,
                link,
                ..
            } => a.get(*link as usize).copied().unwrap_or(0.0),
            Factor::Param {
                kind: Length::D,
                link,
                ..
            } => d.get(*link as usize).copied().unwrap_or(0.0),
        }
    }
}

/// `coefficient x factors[0] x factors[1] x ...`, factors sorted.
#[derive(Debug, Clone, PartialEq)]
pub struct Term {
    /// A real constant (from the cosines and sines of constant DH angles).
    pub coefficient: f64,
    /// The symbolic factors, sorted (a multiset: a factor may repeat).
    pub factors: Vec<Factor>,
}

impl Term {
    fn new(coefficient: f64, mut factors: Vec<Factor>) -> Term {
        sort_small(&mut factors, |a, b| a < b);
        Term {
            coefficient: snap(coefficient),
            factors,
        }
    }
}

/// A sum of terms; the empty sum is 0.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Expr {
    /// The terms, in canonical order after [`Expr::simplified`].
    pub terms: Vec<Term>,
}

/// Rounds values within [`COEFFICIENT_TOLERANCE`] of 0, 1 or -1 to them.
pub fn snap(x: f64) -> f64 {
    for t in [0.0, 1.0, -1.0] {
        if (x - t).abs() < COEFFICIENT_TOLERANCE {
            return t;
        }
    }
    x
}

fn same(a: f64, b: f64) -> bool {
    (a - b).abs() <= COEFFICIENT_TOLERANCE * (1.0 + a.abs().max(b.abs()))
}

impl Expr {
    /// 0.
    pub fn zero() -> Expr {
        Expr::default()
    }

    /// A real constant.
    pub fn constant(c: f64) -> Expr {
        Expr {
            terms: vec![Term::new(c, Vec::new())],
        }
        .simplified()
    }

    /// One factor with coefficient 1.
    pub fn factor(f: Factor) -> Expr {
        Expr {
            terms: vec![Term::new(1.0, vec![f])],
        }
        .simplified()
    }

    /// `cos(theta_{j1} + theta_{j2} + ...)`.
    pub fn c(joints: &[u8]) -> Expr {
        Expr::factor(Factor::Cos(Angle::sum(joints)))
    }

    /// `sin(theta_{j1} + theta_{j2} + ...)`.
    pub fn s(joints: &[u8]) -> Expr {
        Expr::factor(Factor::Sin(Angle::sum(joints)))
    }

    /// True if the expression is 0 (after simplification).
    pub fn is_zero(&self) -> bool {
        self.terms.is_empty()
    }

    /// `self + other`, simplified.
    pub fn add(&self, other: &Expr) -> Expr {
        let mut terms = self.terms.clone();
        terms.extend(other.terms.iter().cloned());
        Expr { terms }.simplified()
    }

    /// `self - other`, simplified.
    pub fn sub(&self, other: &Expr) -> Expr {
        self.add(&other.scale(-1.0))
    }

    /// `k self`.
    pub fn scale(&self, k: f64) -> Expr {
        Expr {
            terms: self
                .terms
                .iter()
                .map(|t| Term::new(t.coefficient * k, t.factors.clone()))
                .collect(),
        }
        .simplified()
    }

    /// `self * other`, expanded and simplified.
    pub fn mul(&self, other: &Expr) -> Expr {
        let mut terms = Vec::with_capacity(self.terms.len() * other.terms.len());
        for a in &self.terms {
            for b in &other.terms {
                let mut f = a.factors.clone();
                f.extend(b.factors.iter().cloned());
                terms.push(Term::new(a.coefficient * b.coefficient, f));
            }
        }
        Expr { terms }.simplified()
    }

    /// The value for joint angles `theta` (theta_j = `theta[j - 1]`, radians, the full DH angle
    /// including any constant offset) and DH lengths `a`, `d` by table row.
    pub fn value(&self, theta: &[f64], a: &[f64], d: &[f64]) -> f64 {
        self.terms
            .iter()
            .map(|t| {
                t.coefficient
                    * t.factors
                        .iter()
                        .map(|f| f.value(theta, a, d))
                        .product::<f64>()
            })
            .sum()
    }

    /// Canonical form: trigonometric factors of zero or negative angles normalised, like terms
    /// merged, zero terms dropped, angle-sum identities applied until none applies, terms sorted.
    pub fn simplified(&self) -> Expr {
        let mut terms: Vec<Term> = self.terms.iter().filter_map(normalise).collect();
        merge(&mut terms);
        // Each combination removes one term, so this terminates.
        'outer: loop {
            for i in 0..terms.len() {
                for j in i + 1..terms.len() {
                    if let Some(t) = combine(&terms[i], &terms[j]) {
                        terms.remove(j);
                        terms.remove(i);
                        if let Some(t) = normalise(&t) {
                            terms.push(t);
                        }
                        merge(&mut terms);
                        continue 'outer;
                    }
                }
            }
            break;
        }
        sort_small(&mut terms, |a, b| term_order(a, b) == Ordering::Less);
        Expr { terms }
    }
}

/// Canonical order of terms: by factors (so `c_1 ...` before `s_1 ...`), then coefficient.
fn term_order(a: &Term, b: &Term) -> Ordering {
    a.factors.cmp(&b.factors).then(
        a.coefficient
            .partial_cmp(&b.coefficient)
            .unwrap_or(Ordering::Equal),
    )
}

/// Rewrites `cos(0) = 1`, `sin(0) = 0`, `cos(-A) = cos(A)`, `sin(-A) = -sin(A)`; `None` if the
/// term is 0.
fn normalise(t: &Term) -> Option<Term> {
    let mut k = t.coefficient;
    let mut factors = Vec::with_capacity(t.factors.len());
    for f in &t.factors {
        match f {
            Factor::Cos(a) if a.is_zero() => {}
            Factor::Sin(a) if a.is_zero() => return None,
            Factor::Cos(a) if a.is_negative() => factors.push(Factor::Cos(a.negated())),
            Factor::Sin(a) if a.is_negative() => {
                k = -k;
                factors.push(Factor::Sin(a.negated()));
            }
            other => factors.push(*other),
        }
    }
    let t = Term::new(k, factors);
    (t.coefficient != 0.0).then_some(t)
}

/// Adds up terms with the same factors and drops those that cancel.
fn merge(terms: &mut Vec<Term>) {
    let mut out: Vec<Term> = Vec::with_capacity(terms.len());
    for t in terms.drain(..) {
        match out.iter_mut().find(|o| o.factors == t.factors) {
            Some(o) => o.coefficient = snap(o.coefficient + t.coefficient),
            None => out.push(t),
        }
    }
    out.retain(|t| t.coefficient.abs() > COEFFICIENT_TOLERANCE * 1e-3);
    *terms = out;
}

/// The factors of `a` not in `b` (multiset difference), or `None` if more than `limit` of them.
fn difference(a: &[Factor], b: &[Factor], limit: usize) -> Option<Vec<Factor>> {
    let mut rest: Vec<&Factor> = b.iter().collect();
    let mut out = Vec::new();
    for f in a {
        match rest.iter().position(|r| *r == f) {
            Some(i) => {
                rest.remove(i);
            }
            None => {
                out.push(*f);
                if out.len() > limit {
                    return None;
                }
            }
        }
    }
    Some(out)
}

/// The angle-sum identities on two terms that share all factors but two trigonometric ones:
/// `k M c_A c_B -/+ k M s_A s_B = k M c_{A+/-B}`, `k M s_A c_B +/- k M c_A s_B = k M s_{A+/-B}`.
fn combine(t1: &Term, t2: &Term) -> Option<Term> {
    if t1.factors.len() != t2.factors.len() || !same(t1.coefficient.abs(), t2.coefficient.abs()) {
        return None;
    }
    let d1 = difference(&t1.factors, &t2.factors, 2)?;
    let d2 = difference(&t2.factors, &t1.factors, 2)?;
    if d1.len() != 2 || d2.len() != 2 {
        return None;
    }
    let (x1, y1) = (d1[0].trig_angle()?, d1[1].trig_angle()?);
    // Pair each factor of t1 with the factor of t2 on the same angle.
    let (x2, y2) = {
        let (p, q) = (d2[0].trig_angle()?, d2[1].trig_angle()?);
        if p.0 == x1.0 && q.0 == y1.0 {
            (p, q)
        } else if q.0 == x1.0 && p.0 == y1.0 {
            (q, p)
        } else {
            return None;
        }
    };
    // A == B would give c_{2A}: not needed for DH products, and it reads badly, so leave it.
    if x1.0 == y1.0 || x1.1 == x2.1 || y1.1 == y2.1 {
        return None;
    }
    let (a, b) = (*x1.0, *y1.0);
    let same_sign = t1.coefficient.signum() == t2.coefficient.signum();
    let new = if x1.1 == y1.1 {
        // cos case: one term has c_A c_B, the other s_A s_B.
        let k_cc = if x1.1 { t1.coefficient } else { t2.coefficient };
        (
            k_cc,
            Factor::Cos(if same_sign {
                a.plus(&b, -1)
            } else {
                a.plus(&b, 1)
            }),
        )
    } else {
        // sin case: t1 has s_A c_B or c_A s_B, t2 the other one.
        let k_sc = if !x1.1 {
            t1.coefficient
        } else {
            t2.coefficient
        };
        (
            k_sc,
            Factor::Sin(if same_sign {
                a.plus(&b, 1)
            } else {
                a.plus(&b, -1)
            }),
        )
    };
    let mut rest = difference(&t1.factors, &d1, usize::MAX)?;
    rest.push(new.1);
    Some(Term::new(new.0, rest))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn angle_sum_identities_combine_parallel_axes() {
        // c2 c3 - s2 s3 = c23 and s2 c3 + c2 s3 = s23
        let c23 = Expr::c(&[2])
            .mul(&Expr::c(&[3]))
            .sub(&Expr::s(&[2]).mul(&Expr::s(&[3])));
        assert_eq!(c23, Expr::c(&[2, 3]));
        let s23 = Expr::s(&[2])
            .mul(&Expr::c(&[3]))
            .add(&Expr::c(&[2]).mul(&Expr::s(&[3])));
        assert_eq!(s23, Expr::s(&[2, 3]));
        // and again with a third angle: c23 c4 - s23 s4 = c234
        let c234 = Expr::c(&[2, 3])
            .mul(&Expr::c(&[4]))
            .sub(&Expr::s(&[2, 3]).mul(&Expr::s(&[4])));
        assert_eq!(c234, Expr::c(&[2, 3, 4]));
    }

    #[test]
    fn difference_forms_and_cancellation() {
        // c1 c2 + s1 s2 = c(1-2); s1 c2 - c1 s2 = s(1-2)
        let e = Expr::c(&[1])
            .mul(&Expr::c(&[2]))
            .add(&Expr::s(&[1]).mul(&Expr::s(&[2])));
        let th = [0.3, 1.1];
        assert!((e.value(&th, &[], &[]) - (0.3f64 - 1.1).cos()).abs() < 1e-15);
        assert_eq!(e.terms.len(), 1);
        let mut want = [0i8; MAX_JOINTS];
        want[0] = 1;
        want[1] = -1;
        assert_eq!(e.terms[0].factors, vec![Factor::Cos(Angle(want))]);
        let f = Expr::s(&[1])
            .mul(&Expr::c(&[2]))
            .sub(&Expr::c(&[1]).mul(&Expr::s(&[2])));
        assert!((f.value(&th, &[], &[]) - (0.3f64 - 1.1).sin()).abs() < 1e-15);
        // x - x = 0, and sin of a cancelled angle is 0
        assert!(e.sub(&e).is_zero());
        let z = Expr::factor(Factor::Sin(Angle::sum(&[1]).plus(&Angle::sum(&[1]), -1)));
        assert!(z.is_zero());
    }

    #[test]
    fn simplification_keeps_the_value() {
        // a random-ish product: (c1 + 2 s2)(c2 - s1) (3 - c12)
        let a = Expr::c(&[1]).add(&Expr::s(&[2]).scale(2.0));
        let b = Expr::c(&[2]).sub(&Expr::s(&[1]));
        let c = Expr::constant(3.0).sub(&Expr::c(&[1, 2]));
        let e = a.mul(&b).mul(&c);
        for k in 0..20 {
            let th = [(k as f64 * 0.7).sin() * 3.0, (k as f64 * 1.3).cos() * 2.0];
            let (t1, t2) = (th[0], th[1]);
            let want =
                (t1.cos() + 2.0 * t2.sin()) * (t2.cos() - t1.sin()) * (3.0 - (t1 + t2).cos());
            assert!((e.value(&th, &[], &[]) - want).abs() < 1e-12, "{k}");
        }
    }
}
