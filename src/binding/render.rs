//! No JS API for rendering yet: the page draws in JavaScript (see [`crate::render`] for why).
