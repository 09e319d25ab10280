//! `f64::sin_cos` remembered: a direct-mapped table, one per thread, of the
//! last angle seen in each of its slots and its (sin, cos).
//!
//! An adaptive quadrature on a fixed interval (the exact engine's
//! theta in [0, pi/2], halved at pi/4 and bisected from there) visits the
//! same nodes on every integral, so after the first few integrals of a run
//! nearly every node's sin_cos is a lookup: the angle's bits hashed to a
//! slot (a multiply and a shift), compared, and the pair read, where libm's
//! sin_cos takes about a hundred instructions. A miss computes it and takes
//! the slot. The values are `theta.sin_cos()`'s bits whatever the table
//! held before: a memo of a pure function.

use std::cell::RefCell;

/// log2 of the slots (1024: the ~300 nodes of a run's panels, with room
/// against collisions).
const BITS: u32 = 10;

/// A slot: the angle's bits (the empty slot's key, NaN's, is never looked up
/// as an angle's: a NaN angle is computed, not cached) and its (sin, cos).
type Slot = (u64, f64, f64);

const EMPTY: Slot = (u64::MAX, f64::NAN, f64::NAN);

thread_local! {
    static SLOTS: RefCell<Box<[Slot]>> = RefCell::new(vec![EMPTY; 1 << BITS].into_boxed_slice());
}

/// (sin theta, cos theta), the same bits as `theta.sin_cos()`.
#[inline]
pub fn sin_cos(theta: f64) -> (f64, f64) {
    let key = theta.to_bits();
    if theta.is_nan() {
        return theta.sin_cos();
    }
    // Fibonacci hashing: the high bits of key times 2^64 / golden ratio
    let slot = (key.wrapping_mul(0x9E37_79B9_7F4A_7C15) >> (64 - BITS)) as usize;
    SLOTS.with_borrow_mut(|slots| {
        let s = &mut slots[slot];
        if s.0 != key {
            let (sin, cos) = theta.sin_cos();
            *s = (key, sin, cos);
        }
        (s.1, s.2)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Hits, misses and collisions all give sin_cos's bits: angles that share
    /// slots (far more of them than slots) looked up in turn and again.
    #[test]
    fn the_memo_is_sin_cos_bit_for_bit() {
        let angles: Vec<f64> = (0..5000).map(|k| k as f64 * 3.1e-4 - 0.2).collect();
        for _ in 0..2 {
            for &t in &angles {
                let (s, c) = sin_cos(t);
                let (s0, c0) = t.sin_cos();
                assert_eq!(
                    (s.to_bits(), c.to_bits()),
                    (s0.to_bits(), c0.to_bits()),
                    "{t}"
                );
            }
        }
        assert!(sin_cos(f64::NAN).0.is_nan());
    }
}
