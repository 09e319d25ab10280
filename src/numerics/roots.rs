//! Bracketing root finders.

/// The boundary between `pred` true (at a) and false (at b) by bisection,
/// to adjacent floats or after `halvings` halvings, whichever comes first;
/// the end on b's side. (Near 0 adjacent floats can be ~1075 halvings
/// away: a caller that needs them there asks for that many.)
pub fn boundary(mut a: f64, mut b: f64, pred: impl Fn(f64) -> bool, halvings: usize) -> f64 {
    for _ in 0..halvings {
        let m = 0.5 * (a + b);
        if m == a || m == b {
            break;
        }
        if pred(m) { a = m } else { b = m }
    }
    b
}

/// The root of a rising q in (lo, hi), if q changes sign there (at a jump
/// over 0, the jump), to `tol` relative: Illinois regula falsi (superlinear,
/// keeps the bracket).
pub fn rising_root(q: impl Fn(f64) -> f64, lo: f64, hi: f64, tol: f64) -> Option<f64> {
    let (mut a, mut b) = (lo, hi);
    let (mut qa, mut qb) = (q(a), q(b));
    if qa >= 0.0 || qb <= 0.0 {
        return None;
    }
    let mut side = 0;
    for _ in 0..100 {
        let z = (a * qb - b * qa) / (qb - qa);
        let qz = q(z);
        if qz == 0.0 || (b - a) <= tol * (1.0 + z.abs()) {
            return Some(z);
        }
        if qz < 0.0 {
            (a, qa) = (z, qz);
            if side == -1 {
                qb *= 0.5;
            }
            side = -1;
        } else {
            (b, qb) = (z, qz);
            if side == 1 {
                qa *= 0.5;
            }
            side = 1;
        }
    }
    Some(0.5 * (a + b))
}
