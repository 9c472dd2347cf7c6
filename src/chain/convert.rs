//! Re-expressing a chain in the other DH convention with the same `fkine` for every q.
//!
//! The lecture's refactoring slide: in a standard chain
//! `{Rz(t1) Tz(d1) Tx(a1) Rx(al1)} {Rz(t2) Tz(d2) Tx(a2) Rx(al2)} ...` regroup the factors as
//! `{Rz(t1) Tz(d1)} {Tx(a1) Rx(al1) Rz(t2) Tz(d2)} ... {Tx(an) Rx(aln)}`. Since `Tx(a) Rx(al)` =
//! `Rx(al) Tx(a)`, each middle group is a modified-DH link carrying `a_{i-1}, alpha_{i-1}`; the first
//! modified link has `a_0 = alpha_0 = 0`, and the leftover `Tx(an) Rx(aln)` goes into the tool.
//! The reverse direction moves the modified chain's `Rx(alpha_0) Tx(a_0)` into the base.
//! The joint frames change (they sit at different places in the two conventions); the tool pose
//! does not.

use crate::chain::link::{Convention, Link};
use crate::chain::robot::Robot;
use crate::transform::{rot_x4, trans};

impl Robot {
    /// The same arm in `target` convention: `fkine` agrees for every q (frames in between differ).
    pub fn converted(&self, target: Convention) -> Robot {
        if target == self.convention {
            return self.clone();
        }
        let n = self.links.len();
        let (links, base, tool) = match target {
            Convention::Modified => {
                let links: Vec<Link> = (0..n)
                    .map(|i| {
                        let (a, alpha) = if i == 0 {
                            (0.0, 0.0)
                        } else {
                            (self.links[i - 1].a, self.links[i - 1].alpha)
                        };
                        Link {
                            a,
                            alpha,
                            ..self.links[i].clone()
                        }
                    })
                    .collect();
                let last = &self.links[n - 1];
                (
                    links,
                    self.base,
                    trans(last.a, 0.0, 0.0) * rot_x4(last.alpha) * self.tool,
                )
            }
            Convention::Standard => {
                let links: Vec<Link> = (0..n)
                    .map(|i| {
                        let (a, alpha) = if i + 1 < n {
                            (self.links[i + 1].a, self.links[i + 1].alpha)
                        } else {
                            (0.0, 0.0)
                        };
                        Link {
                            a,
                            alpha,
                            ..self.links[i].clone()
                        }
                    })
                    .collect();
                let first = &self.links[0];
                (
                    links,
                    self.base * rot_x4(first.alpha) * trans(first.a, 0.0, 0.0),
                    self.tool,
                )
            }
        };
        let mut r = Robot::new(&self.name, target, links, base, tool)
            .expect("conversion of a valid robot is valid");
        r.configurations = self.configurations.clone();
        r.source = self.source.clone();
        r
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::chain::presets::preset;

    #[test]
    fn conversion_keeps_fkine_for_every_preset_both_ways() {
        for name in crate::chain::presets::preset_names() {
            let r = preset(name).unwrap();
            let other = if r.convention == Convention::Standard {
                Convention::Modified
            } else {
                Convention::Standard
            };
            let c = r.converted(other);
            let back = c.converted(r.convention);
            for k in 0..20 {
                let q: Vec<f64> = (0..r.dof())
                    .map(|i| ((k * 7 + i * 3) as f64 * 0.77).sin() * 1.5)
                    .collect();
                let t = r.fkine(&q).unwrap();
                assert!((c.fkine(&q).unwrap() - t).abs().max() < 1e-12, "{name}");
                assert!((back.fkine(&q).unwrap() - t).abs().max() < 1e-12, "{name}");
            }
        }
    }
}
