//! The JS binding.
