//! [`Scratch`]: a small buffer of numbers on the stack, on the heap only when it outgrows it.

/// `len` numbers: on the stack up to `N` (64 by default: joint values, or a Jacobian of up to 10
/// joints), else on the heap. For the per-call buffers of the binding's readers and of the closed
/// forms' checks, which a solve at a time would otherwise allocate and free.
pub struct Scratch<const N: usize = 64> {
    small: [f64; N],
    large: Vec<f64>,
    len: usize,
}

impl<const N: usize> Scratch<N> {
    /// `len` zeros.
    pub fn zeros(len: usize) -> Scratch<N> {
        Scratch {
            small: [0.0; N],
            large: if len > N { vec![0.0; len] } else { Vec::new() },
            len,
        }
    }
}

impl<const N: usize> std::ops::Deref for Scratch<N> {
    type Target = [f64];
    fn deref(&self) -> &[f64] {
        if self.len > N {
            &self.large
        } else {
            &self.small[..self.len]
        }
    }
}

impl<const N: usize> std::ops::DerefMut for Scratch<N> {
    fn deref_mut(&mut self) -> &mut [f64] {
        if self.len > N {
            &mut self.large
        } else {
            &mut self.small[..self.len]
        }
    }
}

#[cfg(test)]
mod tests {
    use super::Scratch;

    #[test]
    fn holds_len_numbers_on_either_side_of_its_stack_size() {
        for len in [0, 1, 4, 5, 64] {
            let mut s = Scratch::<4>::zeros(len);
            assert_eq!(s.len(), len);
            assert!(s.iter().all(|&x| x == 0.0));
            for (i, x) in s.iter_mut().enumerate() {
                *x = i as f64;
            }
            assert_eq!(
                s.iter().sum::<f64>(),
                (len * len.saturating_sub(1) / 2) as f64
            );
        }
        assert_eq!(Scratch::<64>::zeros(65).len(), 65);
    }
}
