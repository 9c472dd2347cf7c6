//! Symbolic forward kinematics: the closed-form entries of each DH link matrix `A_i` and of
//! `0T_n = A_1 ... A_n`, in the lecture's notation (`c_1 = cos theta_1`, `s_{23} = sin(theta_2 +
//! theta_3)`, `c_{123}`, ...), simplified, and written as LaTeX, MathML and plain text.
//!
//! Conventions:
//! - `theta_i` is the full DH joint angle of a revolute joint, `theta + q_i` (CONVENTIONS.md): a
//!   constant offset is part of the symbol and listed in [`SymbolicFk::symbols`].
//! - Lengths are symbols: standard DH names them `a_i`, `d_i`; modified DH (Craig) names a link's
//!   `a` as `a_{i-1}` (the table's column), so Craig's Puma reads `a_2`, `a_3`, `d_3`, `d_4`. A
//!   length that is 0 in the table is dropped. A prismatic joint's `d_i` is its variable.
//! - Constant angles (every `alpha`, and `theta` of a prismatic joint) enter as numbers; cos and
//!   sin of multiples of pi/2 are exact 0, 1, -1.
//! - `0T_n` is `A_1 ... A_n` only: the robot's `base` and `tool` are not included.
//!
//! ```
//! use armature::chain::presets::preset;
//! let fk = armature::symbolic::symbolic_fkine(&preset("planar2").unwrap()).unwrap();
//! assert_eq!(armature::symbolic::latex(&fk.total[0][3]), "a_{1} c_{1} + a_{2} c_{12}");
//! ```

pub mod expr;
pub mod factored;
pub mod render;

pub use expr::{Angle, Expr, Factor, Length, Term};
pub use render::{latex, mathml, plain};

use crate::chain::{Convention, Joint, Robot};
use crate::error::Result;
use nalgebra::Matrix4;

/// The most terms one entry of an intermediate `0T_k` may have (see [`symbolic_fkine`]):
/// [`crate::limits::MAX_SYMBOLIC_TERMS`].
pub const MAX_TERMS: usize = crate::limits::MAX_SYMBOLIC_TERMS;

/// A 4x4 matrix of expressions, as rows.
pub type SymbolicMatrix = [[Expr; 4]; 4];

/// A named symbol of the result and its value in the robot (for a joint variable, the constant
/// offset added to q: `theta_i = q_i + value`, `d_i = q_i + value`).
#[derive(Debug, Clone, PartialEq)]
pub struct Symbol {
    /// Plain name: `theta_2`, `a_3`, `d_4`.
    pub name: String,
    /// LaTeX: `\theta_{2}`, `a_{3}`.
    pub latex: String,
    /// The constant's value, or a joint variable's offset.
    pub value: f64,
    /// True for the joint variables.
    pub variable: bool,
}

/// The symbolic forward kinematics of a DH chain.
#[derive(Debug, Clone, PartialEq)]
pub struct SymbolicFk {
    /// `A_1, ..., A_n`.
    pub links: Vec<SymbolicMatrix>,
    /// `0T_n = A_1 ... A_n`, simplified after each product.
    pub total: SymbolicMatrix,
    /// The symbols that appear, with their values.
    pub symbols: Vec<Symbol>,
    convention: Convention,
    joints: Vec<Joint>,
    theta: Vec<f64>,
    a: Vec<f64>,
    d: Vec<f64>,
}

fn param(kind: Length, label: usize, link: usize) -> Expr {
    Expr::factor(Factor::Param {
        kind,
        label: label as u8,
        link: link as u8,
    })
}

/// A DH length as an expression: the symbol, or 0 when the table has 0 (and it is not a variable).
fn length(kind: Length, value: f64, variable: bool, label: usize, link: usize) -> Expr {
    if value == 0.0 && !variable {
        Expr::zero()
    } else {
        param(kind, label, link)
    }
}

/// The symbolic `A_i` of table row `i` (0-based).
fn link_matrix(robot: &Robot, i: usize) -> SymbolicMatrix {
    let l = &robot.links[i];
    let j = i + 1;
    let prismatic = l.joint == Joint::Prismatic;
    let (ct, st) = if prismatic {
        (Expr::constant(l.theta.cos()), Expr::constant(l.theta.sin()))
    } else {
        (Expr::c(&[j as u8]), Expr::s(&[j as u8]))
    };
    let (ca, sa) = (Expr::constant(l.alpha.cos()), Expr::constant(l.alpha.sin()));
    let d = length(Length::D, l.d, prismatic, j, i);
    let (z, one) = (Expr::zero(), Expr::constant(1.0));
    match robot.convention {
        // Rz(theta) Tz(d) Tx(a) Rx(alpha)
        Convention::Standard => {
            let a = length(Length::A, l.a, false, j, i);
            [
                [ct.clone(), st.mul(&ca).scale(-1.0), st.mul(&sa), a.mul(&ct)],
                [st.clone(), ct.mul(&ca), ct.mul(&sa).scale(-1.0), a.mul(&st)],
                [z.clone(), sa.clone(), ca.clone(), d],
                [z.clone(), z.clone(), z, one],
            ]
        }
        // Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta_i) Tz(d_i)
        Convention::Modified => {
            let a = length(Length::A, l.a, false, i, i);
            [
                [ct.clone(), st.scale(-1.0), z.clone(), a],
                [
                    st.mul(&ca),
                    ct.mul(&ca),
                    sa.scale(-1.0),
                    sa.mul(&d).scale(-1.0),
                ],
                [st.mul(&sa), ct.mul(&sa), ca.clone(), ca.mul(&d)],
                [z.clone(), z.clone(), z, one],
            ]
        }
    }
}

/// Product of two symbolic matrices, each entry simplified.
pub fn multiply(x: &SymbolicMatrix, y: &SymbolicMatrix) -> SymbolicMatrix {
    let entry =
        |r: usize, c: usize| (0..4).fold(Expr::zero(), |acc, k| acc.add(&x[r][k].mul(&y[k][c])));
    [0, 1, 2, 3].map(|r| [0, 1, 2, 3].map(|c| entry(r, c)))
}

/// The symbolic forward kinematics of `robot` (see the module docs for the notation); at most
/// [`expr::MAX_JOINTS`] joints.
pub fn symbolic_fkine(robot: &Robot) -> Result<SymbolicFk> {
    if robot.is_general() {
        // a chain from URDF: the symbols are those of its derived standard DH table
        return symbolic_fkine(&robot.dh_description(crate::chain::Convention::Standard)?);
    }
    if robot.dof() > expr::MAX_JOINTS {
        return Err(crate::error::Error::new(
            "robot",
            format!(
                "has {} joints; symbolic forward kinematics handles up to {}",
                robot.dof(),
                expr::MAX_JOINTS
            ),
        ));
    }
    let links: Vec<SymbolicMatrix> = (0..robot.dof()).map(|i| link_matrix(robot, i)).collect();
    let mut total = links[0].clone();
    for (k, m) in links.iter().enumerate().skip(1) {
        total = multiply(&total, m);
        // Twists that are not multiples of 90 degrees make the expansion grow geometrically;
        // stop before it takes seconds (simplification is quadratic in the terms of an entry).
        let widest = total
            .iter()
            .flatten()
            .map(|e| e.terms.len())
            .max()
            .unwrap_or(0);
        if widest > MAX_TERMS {
            return Err(crate::error::Error::new(
                "robot",
                format!("the closed form of 0T{} has {widest} terms in one entry (more than {MAX_TERMS}); symbolic forward kinematics is meant for tables whose twists are multiples of 90 degrees", k + 1),
            ));
        }
    }
    let mut symbols = Vec::new();
    for (i, l) in robot.links.iter().enumerate() {
        let j = i + 1;
        let a_label = if robot.convention == Convention::Modified {
            i
        } else {
            j
        };
        if l.joint == Joint::Revolute {
            symbols.push(Symbol {
                name: format!("theta_{j}"),
                latex: format!("\\theta_{{{j}}}"),
                value: l.theta,
                variable: true,
            });
        }
        if l.a != 0.0 {
            symbols.push(Symbol {
                name: format!("a_{a_label}"),
                latex: format!("a_{{{a_label}}}"),
                value: l.a,
                variable: false,
            });
        }
        if l.d != 0.0 || l.joint == Joint::Prismatic {
            symbols.push(Symbol {
                name: format!("d_{j}"),
                latex: format!("d_{{{j}}}"),
                value: l.d,
                variable: l.joint == Joint::Prismatic,
            });
        }
    }
    Ok(SymbolicFk {
        links,
        total,
        symbols,
        convention: robot.convention,
        joints: robot.links.iter().map(|l| l.joint).collect(),
        theta: robot.links.iter().map(|l| l.theta).collect(),
        a: robot.links.iter().map(|l| l.a).collect(),
        d: robot.links.iter().map(|l| l.d).collect(),
    })
}

impl SymbolicFk {
    /// The DH convention of the chain it was made from.
    pub fn convention(&self) -> Convention {
        self.convention
    }

    /// The values of the symbols at joint vector `q`: `(theta, a, d)` with `theta[j - 1]` the
    /// full angle of joint j (0 for prismatic joints, which have no angle symbol), `a`, `d` by row.
    pub fn values(&self, q: &[f64]) -> Result<(Vec<f64>, Vec<f64>, Vec<f64>)> {
        crate::error::check_len("q", q, self.joints.len())?;
        let mut theta = vec![0.0; q.len()];
        let mut d = self.d.clone();
        for (i, j) in self.joints.iter().enumerate() {
            match j {
                Joint::Revolute => theta[i] = self.theta[i] + q[i],
                Joint::Prismatic => d[i] += q[i],
            }
        }
        Ok((theta, self.a.clone(), d))
    }

    /// A symbolic matrix evaluated at joint vector `q`.
    pub fn evaluate(&self, m: &SymbolicMatrix, q: &[f64]) -> Result<Matrix4<f64>> {
        let (theta, a, d) = self.values(q)?;
        Ok(Matrix4::from_fn(|r, c| m[r][c].value(&theta, &a, &d)))
    }

    /// LaTeX of `A_i` (1-based), written `{}^{i-1}A_{i}`.
    pub fn link_latex(&self, i: usize) -> String {
        render::latex_matrix("A", i - 1, i, &self.links[i - 1])
    }

    /// LaTeX of `{}^{0}T_{n}`.
    pub fn total_latex(&self) -> String {
        render::latex_matrix("T", 0, self.links.len(), &self.total)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::chain::presets::{preset, preset_names};

    fn q_at(k: usize, n: usize) -> Vec<f64> {
        (0..n)
            .map(|i| ((k * 11 + i * 7) as f64 * 0.731).sin() * 2.5)
            .collect()
    }

    #[test]
    fn every_preset_evaluates_to_its_numeric_fkine() {
        for name in preset_names() {
            let r = preset(name).unwrap();
            let fk = symbolic_fkine(&r).unwrap();
            for k in 0..10 {
                let q = q_at(k, r.dof());
                // fkine includes base and tool; 0T_n does not
                let numeric = crate::transform::transform_inverse(&r.base)
                    * r.fkine(&q).unwrap()
                    * crate::transform::transform_inverse(&r.tool);
                let sym = fk.evaluate(&fk.total, &q).unwrap();
                assert!((sym - numeric).abs().max() < 1e-12, "{name} at {q:?}");
                for i in 0..r.dof() {
                    let a = fk.evaluate(&fk.links[i], &q).unwrap();
                    assert!(
                        (a - r.link_transform(i, q[i])).abs().max() < 1e-14,
                        "{name} A{}",
                        i + 1
                    );
                }
            }
        }
    }

    #[test]
    fn general_twists_are_refused_before_they_explode() {
        use crate::chain::Link;
        // ten joints with twists of 0.3 rad: every product doubles the terms
        let links = (0..10)
            .map(|i| Link::revolute(0.1, 0.3 + i as f64 * 0.01, 0.05, 0.0))
            .collect();
        let r = Robot::new(
            "t",
            Convention::Standard,
            links,
            Matrix4::identity(),
            Matrix4::identity(),
        )
        .unwrap();
        let e = symbolic_fkine(&r).unwrap_err();
        assert_eq!(e.arg, "robot");
        assert!(e.message.contains("multiples of 90 degrees"), "{e}");
        // a shorter general chain still works and is exact
        let links = (0..3)
            .map(|i| Link::revolute(0.1, 0.3 + i as f64 * 0.01, 0.05, 0.0))
            .collect();
        let r = Robot::new(
            "t",
            Convention::Standard,
            links,
            Matrix4::identity(),
            Matrix4::identity(),
        )
        .unwrap();
        let fk = symbolic_fkine(&r).unwrap();
        let q = [0.3, -0.4, 1.2];
        assert!(
            (fk.evaluate(&fk.total, &q).unwrap() - r.fkine(&q).unwrap())
                .abs()
                .max()
                < 1e-12
        );
    }

    #[test]
    fn presets_stay_well_inside_the_term_limit() {
        for name in preset_names() {
            let fk = symbolic_fkine(&preset(name).unwrap()).unwrap();
            let widest = fk
                .total
                .iter()
                .flatten()
                .map(|e| e.terms.len())
                .max()
                .unwrap();
            assert!(widest <= 40, "{name}: {widest}");
        }
    }

    #[test]
    fn planar_arm_shows_angle_sums() {
        let fk = symbolic_fkine(&preset("planar3").unwrap()).unwrap();
        assert_eq!(latex(&fk.total[0][0]), "c_{123}");
        assert_eq!(
            latex(&fk.total[1][3]),
            "a_{1} s_{1} + a_{2} s_{12} + a_{3} s_{123}"
        );
        assert_eq!(latex(&fk.total[2][2]), "1");
        assert!(fk.total[2][3].is_zero());
    }

    #[test]
    fn prismatic_joint_variable_is_its_d() {
        let r = preset("rrp").unwrap();
        let fk = symbolic_fkine(&r).unwrap();
        assert_eq!(latex(&fk.total[2][3]), "d_{3}");
        assert!(fk.symbols.iter().any(|s| s.name == "d_3" && s.variable));
        assert!(fk.values(&[0.0]).is_err());
    }
}
