//! Inputs far from a head-disk contact, and the unit slip they most likely
//! are (docs/MODEL.md section 8). Each check returns its warning's text
//! (without "warning: "), naming the input as the front end spells it (the
//! `name` it is given: `--area` on the command line, `area` in Python). The
//! CLI and Python share these rules, so they warn alike.

/// Impact speeds above this [m/s] draw a warning: head-disk contacts happen
/// at mm/s to m/s, so 40 is more likely meant as mm/s than as m/s.
pub const FAST: f64 = 10.0;

/// Nominal areas above this [m^2] draw a warning: larger than a slider's
/// air-bearing surface (a pico slider is 1.25 x 1 mm).
pub const LARGE_AREA: f64 = 1e-6;

/// Slider masses outside this range [kg] draw a warning (a pico slider is 1.6e-6 kg).
pub const MASS_RANGE: (f64, f64) = (1e-9, 1e-3);

/// `x` to 6 significant digits, in the shortest form (`1e-8`, not
/// `1.0000000000000002e-8`).
fn short(x: f64) -> String {
    let rounded: f64 = format!("{x:.5e}").parse().unwrap_or(x);
    format!("{rounded:e}")
}

/// A speed `v` [m/s], given as `name`, above [`FAST`]: mm/s typed as m/s?
pub fn speed_slip(name: &str, v: f64) -> Option<String> {
    (v > FAST).then(|| {
        format!(
            "{name} {v} is in m/s, far above head-disk impact speeds (about 1e-3 to 1 m/s); {v} mm/s would be {name} {}",
            v / 1000.0
        )
    })
}

/// A nominal area `a` [m^2], given as `name`, above `LARGE_AREA`: the pad's
/// side typed as its area?
pub fn area_slip(name: &str, a: f64) -> Option<String> {
    (a > LARGE_AREA).then(|| {
        format!(
            "{name} {} is in m^2, larger than a slider (about {} m^2; the default pad is 1e-8 m^2); if {} m is the pad's side, its area is {name} {}",
            short(a),
            short(LARGE_AREA),
            short(a),
            short(a * a)
        )
    })
}

/// A slider mass `m` \[kg\], given as `name`, outside `MASS_RANGE`: grams
/// typed as kg?
pub fn mass_slip(name: &str, m: f64) -> Option<String> {
    let (lo, hi) = MASS_RANGE;
    if m > hi {
        Some(format!(
            "{name} {} is in kg, heavier than any slider ({} to {} kg; a pico slider is 1.6e-6 kg); {} g would be {name} {}",
            short(m),
            short(lo),
            short(hi),
            short(m),
            short(m / 1000.0)
        ))
    } else if m < lo {
        Some(format!(
            "{name} {} is in kg, lighter than any slider ({} to {} kg; a pico slider is 1.6e-6 kg); {} mg would be {name} {}",
            short(m),
            short(lo),
            short(hi),
            short(m),
            short(m * 1e-6)
        ))
    } else {
        None
    }
}

/// Measured speeds [m/s] whose median is above [`FAST`]: mm/s typed as m/s?
/// `None` for an empty list.
pub fn measured_speeds_slip(what: &str, speeds: &[f64]) -> Option<String> {
    let mut v: Vec<f64> = speeds.iter().copied().filter(|x| x.is_finite()).collect();
    if v.is_empty() {
        return None;
    }
    v.sort_by(f64::total_cmp);
    let n = v.len();
    let median = if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    };
    (median > FAST).then(|| {
        format!(
            "the median speed of {what} is {} m/s, far above head-disk impact speeds (about 1e-3 to 1 m/s): speeds in mm/s? (divide them by 1000)",
            short(median)
        )
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each slip warns with the likely correction; the defaults and
    /// ordinary inputs do not.
    #[test]
    fn slips_name_the_likely_correction() {
        let area = area_slip("--area", 100e-6).unwrap();
        assert!(area.ends_with("its area is --area 1e-8"), "{area}");
        assert_eq!(area_slip("--area", 1e-8), None);
        assert_eq!(area_slip("--area", 1e-6), None);
        let heavy = mass_slip("mass", 1.6e-3).unwrap();
        assert!(heavy.ends_with("1.6e-3 g would be mass 1.6e-6"), "{heavy}");
        assert!(mass_slip("mass", 1.6e-12).unwrap().contains("lighter"));
        assert_eq!(mass_slip("mass", 1.6e-6), None);
        assert!(
            speed_slip("--velocity", 50.0)
                .unwrap()
                .ends_with("--velocity 0.05")
        );
        assert_eq!(speed_slip("--velocity", 10.0), None);
        let mm: Vec<f64> = (0..100).map(|k| 5.0 + 5.0 * k as f64).collect();
        assert!(
            measured_speeds_slip("the data", &mm)
                .unwrap()
                .contains("mm/s")
        );
        let m: Vec<f64> = mm.iter().map(|v| v / 1000.0).collect();
        assert_eq!(measured_speeds_slip("the data", &m), None);
        assert_eq!(measured_speeds_slip("the data", &[]), None);
    }
}
