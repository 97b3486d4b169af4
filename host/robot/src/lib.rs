//! A robot host (being written).
