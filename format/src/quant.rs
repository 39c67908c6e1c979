//! Quantization of the columns that the paper stores in 16 bits.
//!
//! Each function pair is exact in one direction: `dequantize(quantize(x))` is within half a
//! step of `x`, and `quantize(dequantize(q)) == q` for every stored `q`, so a ray read back
//! and written again is bit-identical.

/// Steps of a unit-vector component: `i16` in `[-32767, 32767]` for `[-1, 1]` (step 3.05e-5).
pub const NORMAL_SCALE: f32 = 32767.0;
/// Steps of a value in `[0, 1]` stored as `u16` (step 1/65535 = 1.53e-5).
pub const UNIT_SCALE: f32 = 65535.0;

/// A unit vector's components as `i16`. Non-finite components become 0.
pub fn quantize_normal(n: [f32; 3]) -> [i16; 3] {
    n.map(|c| {
        let c = if c.is_finite() {
            c.clamp(-1.0, 1.0)
        } else {
            0.0
        };
        // In range by the clamp: |c * 32767| <= 32767.
        (c * NORMAL_SCALE).round() as i16
    })
}

/// The unit vector (to quantization) back from [`quantize_normal`].
pub fn dequantize_normal(q: [i16; 3]) -> [f32; 3] {
    q.map(|c| f32::from(c) / NORMAL_SCALE)
}

/// A value in `[0, 1]` as `u16`; values outside are clamped, NaN becomes 0.
pub fn quantize_unit(x: f32) -> u16 {
    let x = if x.is_nan() { 0.0 } else { x.clamp(0.0, 1.0) };
    (x * UNIT_SCALE).round() as u16
}

/// The value back from [`quantize_unit`].
pub fn dequantize_unit(q: u16) -> f32 {
    f32::from(q) / UNIT_SCALE
}

/// A colour normalized so that its channels sum to 1, then quantized per channel. A colour
/// with no energy (all zero or not finite) is stored as all zero.
pub fn quantize_colour(channels: &[f32], out: &mut Vec<u16>) {
    out.clear();
    let sum: f32 = channels.iter().filter(|c| c.is_finite() && **c > 0.0).sum();
    if sum > 0.0 {
        out.extend(
            channels
                .iter()
                .map(|&c| quantize_unit(if c > 0.0 { c / sum } else { 0.0 })),
        );
    } else {
        out.extend(channels.iter().map(|_| 0));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_stored_value_round_trips() {
        for q in -32767..=32767i16 {
            assert_eq!(quantize_normal(dequantize_normal([q, 0, 0]))[0], q);
        }
        for q in 0..=u16::MAX {
            assert_eq!(quantize_unit(dequantize_unit(q)), q);
        }
    }

    #[test]
    fn error_is_within_half_a_step() {
        for i in 0..=10_000 {
            let x = i as f32 / 10_000.0;
            assert!((dequantize_unit(quantize_unit(x)) - x).abs() <= 0.5 / UNIT_SCALE + 1e-7);
            let n = 2.0 * x - 1.0;
            let back = dequantize_normal(quantize_normal([n, 0.0, 0.0]))[0];
            assert!((back - n).abs() <= 0.5 / NORMAL_SCALE + 1e-7);
        }
    }

    #[test]
    fn colour_is_normalized() {
        let mut q = Vec::new();
        quantize_colour(&[2.0, 1.0, 1.0], &mut q);
        assert_eq!(q, [32768, 16384, 16384]);
        quantize_colour(&[0.0, 0.0], &mut q);
        assert_eq!(q, [0, 0]);
        quantize_colour(&[f32::NAN, 1.0], &mut q);
        assert_eq!(q, [0, 65535]);
    }
}
