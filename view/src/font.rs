//! Text in the pictures: DejaVu Sans (a subset embedded from `view/fonts/`, its licence in
//! `view/fonts/LICENSE`), its outlines rasterized to coverage by `ab_glyph`. The same text
//! at the same place gives the same pixels: the rasterizer is plain f32 arithmetic, no
//! hinting and no system fonts.

use std::sync::OnceLock;

use ab_glyph::{Font, FontRef, GlyphId, PxScale, ScaleFont, point};

static FONT_FILE: &[u8] = include_bytes!("../fonts/DejaVuSans-subset.ttf");

fn font() -> &'static FontRef<'static> {
    static FONT: OnceLock<FontRef<'static>> = OnceLock::new();
    FONT.get_or_init(|| {
        // The file is part of the source, checked by the tests: it parses.
        FontRef::try_from_slice(FONT_FILE).expect("the embedded font parses")
    })
}

/// The glyph of `c`, or of a question mark for a character the subset lacks (rather than
/// the font's empty box, which reads as a fault in a report).
fn glyph_id(f: &FontRef<'static>, c: char) -> GlyphId {
    match f.glyph_id(c) {
        GlyphId(0) => f.glyph_id('?'),
        id => id,
    }
}

/// Draw `text` with the top of its line at `(x, y)` and its line `size` pixels high (the
/// font's ascent to descent): `plot(px, py, coverage)` for every pixel a glyph covers,
/// coverage in (0, 1]. Returns the advance: the width the text takes.
pub(crate) fn draw(
    text: &str,
    x: f32,
    y: f32,
    size: f32,
    mut plot: impl FnMut(i64, i64, f32),
) -> f32 {
    let f = font();
    let scaled = f.as_scaled(PxScale::from(size));
    let baseline = y + scaled.ascent();
    let mut pen = x;
    let mut last: Option<GlyphId> = None;
    for c in text.chars() {
        let id = glyph_id(f, c);
        if let Some(prev) = last {
            pen += scaled.kern(prev, id);
        }
        let glyph = id.with_scale_and_position(scaled.scale, point(pen, baseline));
        if let Some(outlined) = f.outline_glyph(glyph) {
            let b = outlined.px_bounds();
            outlined.draw(|gx, gy, coverage| {
                if coverage > 0.0 {
                    plot(
                        b.min.x as i64 + i64::from(gx),
                        b.min.y as i64 + i64::from(gy),
                        coverage.min(1.0),
                    );
                }
            });
        }
        pen += scaled.h_advance(id);
        last = Some(id);
    }
    pen - x
}

/// The width `text` takes at `size` (as [`draw`] would return it).
#[cfg(test)]
pub(crate) fn width(text: &str, size: f32) -> f32 {
    draw(text, 0.0, 0.0, size, |_, _, _| {})
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_embedded_font_has_every_character_the_labels_use() {
        let f = font();
        for c in (' '..='~').chain("°µ±×λ–—≤≥…".chars()) {
            assert_ne!(f.glyph_id(c), GlyphId(0), "{c:?} is not in the subset");
        }
    }

    #[test]
    fn text_covers_pixels_inside_its_line_and_wider_text_takes_more_room() {
        let mut box_ = (i64::MAX, i64::MAX, i64::MIN, i64::MIN);
        let mut ink = 0.0;
        let advance = draw("W/m^2 1.234e-3", 10.0, 20.0, 14.0, |x, y, c| {
            box_ = (box_.0.min(x), box_.1.min(y), box_.2.max(x), box_.3.max(y));
            ink += c;
        });
        assert!(
            box_.0 >= 10 && box_.1 >= 20 && box_.3 <= 20 + 14,
            "{box_:?}"
        );
        assert!(box_.2 as f32 - 10.0 <= advance + 1.0, "{box_:?} {advance}");
        assert!(ink > 20.0, "{ink}");
        assert!(width("mmmm", 14.0) > width("iiii", 14.0));
        assert!((width("ab", 28.0) - 2.0 * width("ab", 14.0)).abs() < 0.5);
    }
}
