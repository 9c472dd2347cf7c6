//! Time budgets: the clock a caller hands the solvers and samplers, and the deadline their loops
//! check.
//!
//! The core reads no clock of its own on wasm32: `std::time::Instant` panics there, and the only
//! clocks are JavaScript's, which the core knows nothing of. A caller hands it a [`Clock`], a plain
//! function returning milliseconds (the JS binding passes one that calls `Date.now()`); natively
//! [`Clock::system`] (`std::time::Instant`) is the default.
//!
//! Loops do not read the clock at every step: they charge the work they do to a deadline in
//! *work units* of about 10 ns natively (one joint of forward kinematics and Jacobian is 4 units),
//! and the clock is read once every [`CHECK_EVERY`] units, about every 0.1 ms natively (0.2 ms in
//! the browser). A budget of B ms therefore returns within about B + 1 ms; the design target is
//! B + 5 ms, which leaves room for the one step in progress and the report.

use crate::error::{Error, Result};
use std::fmt;

/// Work units between two readings of the clock (about 0.1 ms of work natively). Reading
/// `Instant` costs ~35 ns and a `Date.now()` from wasm well under a microsecond, so the clock
/// takes well under 1% of the time.
pub const CHECK_EVERY: usize = 10_000;

/// A clock: a plain function returning milliseconds since any fixed origin (only differences
/// are used), never decreasing.
///
/// ```
/// use armature::clock::Clock;
/// fn zero() -> f64 { 0.0 }
/// let frozen = Clock::new(zero);
/// assert_eq!(frozen.now_ms(), 0.0);
/// ```
#[derive(Clone, Copy)]
pub struct Clock(fn() -> f64);

impl Clock {
    /// The clock that `now_ms` reads (milliseconds, any origin).
    pub const fn new(now_ms: fn() -> f64) -> Clock {
        Clock(now_ms)
    }

    /// The current time in milliseconds.
    pub fn now_ms(self) -> f64 {
        (self.0)()
    }

    /// The platform's monotonic clock (`std::time::Instant`): `Some` natively, `None` on wasm32,
    /// where only JavaScript has a clock and the caller must hand one in.
    ///
    /// ```
    /// # #[cfg(not(target_arch = "wasm32"))] {
    /// let c = armature::clock::Clock::system().unwrap();
    /// assert!(c.now_ms() <= c.now_ms());
    /// # }
    /// ```
    pub fn system() -> Option<Clock> {
        #[cfg(not(target_arch = "wasm32"))]
        return Some(Clock(system_now_ms));
        #[cfg(target_arch = "wasm32")]
        return None;
    }
}

#[cfg(not(target_arch = "wasm32"))]
fn system_now_ms() -> f64 {
    static ORIGIN: std::sync::OnceLock<std::time::Instant> = std::sync::OnceLock::new();
    ORIGIN
        .get_or_init(std::time::Instant::now)
        .elapsed()
        .as_secs_f64()
        * 1e3
}

impl fmt::Debug for Clock {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("Clock(..)")
    }
}

impl PartialEq for Clock {
    /// The same function (by address: a function may have more than one address across codegen
    /// units, so two clocks of the same function can compare unequal, never the reverse in
    /// practice).
    fn eq(&self, other: &Clock) -> bool {
        self.0 as usize == other.0 as usize
    }
}

/// A time limit in milliseconds and the clock that measures it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TimeBudget {
    /// The limit, milliseconds (positive, finite).
    pub ms: f64,
    /// The clock it is measured by.
    pub clock: Clock,
}

impl TimeBudget {
    /// A budget of `ms` milliseconds measured by `clock`; the error names `timeBudgetMs`.
    ///
    /// ```
    /// # #[cfg(not(target_arch = "wasm32"))] {
    /// use armature::clock::{Clock, TimeBudget};
    /// let clock = Clock::system().unwrap();
    /// assert!(TimeBudget::new(5.0, clock).is_ok());
    /// assert_eq!(TimeBudget::new(-1.0, clock).unwrap_err().arg, "timeBudgetMs");
    /// # }
    /// ```
    pub fn new(ms: f64, clock: Clock) -> Result<TimeBudget> {
        if !(ms.is_finite() && ms > 0.0) {
            return Err(Error::new(
                "timeBudgetMs",
                format!("is {ms} (must be a positive number of milliseconds)"),
            ));
        }
        Ok(TimeBudget { ms, clock })
    }
}

/// The end of a time budget, checked by a loop as it works (see the module docs).
#[derive(Debug)]
pub(crate) struct Deadline {
    budget: Option<TimeBudget>,
    end_ms: f64,
    /// Work charged since the clock was last read.
    work: usize,
    expired: bool,
}

impl Deadline {
    /// A deadline `budget.ms` from now; `None` never expires (and never reads a clock).
    pub(crate) fn start(budget: Option<TimeBudget>) -> Deadline {
        let end_ms = budget.map_or(f64::INFINITY, |b| b.clock.now_ms() + b.ms);
        Deadline {
            budget,
            end_ms,
            work: 0,
            expired: false,
        }
    }

    /// Charges `units` of work done; reads the clock once every [`CHECK_EVERY`] units.
    #[inline(always)]
    pub(crate) fn charge(&mut self, units: usize) {
        if self.budget.is_some() {
            self.work += units;
            if self.work >= CHECK_EVERY {
                self.check_now();
            }
        }
    }

    /// Reads the clock now (between attempts or samples, where a reading is cheap by comparison).
    pub(crate) fn check_now(&mut self) {
        if let Some(b) = self.budget {
            self.work = 0;
            if b.clock.now_ms() > self.end_ms {
                self.expired = true;
            }
        }
    }

    /// True once a reading of the clock has found the budget spent.
    #[inline(always)]
    pub(crate) fn expired(&self) -> bool {
        self.expired
    }

    /// The budget, milliseconds, if there is one.
    pub(crate) fn budget_ms(&self) -> Option<f64> {
        self.budget.map(|b| b.ms)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::atomic::{AtomicU64, Ordering};

    static NOW: AtomicU64 = AtomicU64::new(0);
    fn fake_now() -> f64 {
        NOW.load(Ordering::Relaxed) as f64
    }

    #[test]
    fn the_deadline_reads_the_clock_only_every_check_every_units() {
        NOW.store(100, Ordering::Relaxed);
        let mut d = Deadline::start(Some(TimeBudget::new(5.0, Clock::new(fake_now)).unwrap()));
        NOW.store(200, Ordering::Relaxed);
        d.charge(CHECK_EVERY - 1);
        assert!(!d.expired(), "no reading yet");
        d.charge(1);
        assert!(d.expired());
        let mut never = Deadline::start(None);
        never.charge(10 * CHECK_EVERY);
        never.check_now();
        assert!(!never.expired() && never.budget_ms().is_none());
    }

    #[test]
    fn a_budget_must_be_a_positive_number_of_milliseconds() {
        let c = Clock::new(fake_now);
        for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            assert_eq!(TimeBudget::new(bad, c).unwrap_err().arg, "timeBudgetMs");
        }
        assert_eq!(c, Clock::new(fake_now));
    }
}
