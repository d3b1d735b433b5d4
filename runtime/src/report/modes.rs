//! The terminal table of `aeroflutter modes`.

use crate::case::Case;
use crate::modes::Mode;
use crate::operating::rad_s_to_rpm;

/// The modes at rotor speed Ω (rad/s; 0 for a wing).
pub fn table(case: &Case, omega: f64, modes: &[Mode]) -> String {
    let mut out = format!("{}\n", case.title);
    if omega > 0.0 {
        out.push_str(&format!(
            "rotor speed {:.2} rpm ({:.3} rad/s)\n",
            rad_s_to_rpm(omega),
            omega
        ));
    }
    out.push_str(&format!(
        "{:>5} {:>14} {:>12} {:>9} {:>12}\n",
        "mode", "ω (rad/s)", "f (Hz)", "kind", "flap share"
    ));
    for m in modes {
        out.push_str(&format!(
            "{:>5} {:>14.3} {:>12.4} {:>9} {:>11.0}%\n",
            m.index,
            m.frequency,
            m.frequency_hz(),
            m.kind.name(),
            100.0 * m.flap_share
        ));
    }
    out
}
