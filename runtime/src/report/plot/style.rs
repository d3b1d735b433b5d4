//! The one house style: palette, fonts and sizes, text metrics and marker shapes.

use plotters::prelude::*;

const PALETTE: [RGBColor; 10] = [
    RGBColor(0x1F, 0x77, 0xB4),
    RGBColor(0xFF, 0x7F, 0x0E),
    RGBColor(0x2C, 0xA0, 0x2C),
    RGBColor(0x94, 0x67, 0xBD),
    RGBColor(0x8C, 0x56, 0x4B),
    RGBColor(0xE3, 0x77, 0xC2),
    RGBColor(0x17, 0xBE, 0xCF),
    RGBColor(0xBC, 0xBD, 0x22),
    RGBColor(0x39, 0x3B, 0x79),
    RGBColor(0x8C, 0x6D, 0x31),
];
pub(super) const TEXT: RGBColor = RGBColor(0x22, 0x22, 0x22);
pub(super) const TEXT_SOFT: RGBColor = RGBColor(0x55, 0x55, 0x55);
pub(super) const AXIS: RGBColor = RGBColor(0x44, 0x44, 0x44);
pub(super) const GRID: RGBColor = RGBColor(0xE4, 0xE4, 0xE4);
pub(super) const GUIDE: RGBColor = RGBColor(0x99, 0x99, 0x99);
pub(super) const FLUTTER: RGBColor = RGBColor(0xD6, 0x27, 0x28);
pub(super) const FLUTTER_EDGE: RGBColor = RGBColor(0x7A, 0x10, 0x10);
pub(super) const DIVERGENCE: RGBColor = RGBColor(0x22, 0x22, 0x22);
pub(super) const BOX_EDGE: RGBColor = RGBColor(0xBB, 0xBB, 0xBB);

/// Blend towards white by `t` (0 = unchanged, 1 = white).
pub(super) fn lighten(c: RGBColor, t: f64) -> RGBColor {
    let f = |v: u8| (v as f64 + (255.0 - v as f64) * t).round() as u8;
    RGBColor(f(c.0), f(c.1), f(c.2))
}

pub(super) fn colour(i: usize) -> RGBColor {
    PALETTE[i % PALETTE.len()]
}

/// Em width of `c`, DejaVu Sans-like and on the generous side (plotters' own SVG
/// estimate, 0.7 em for every character, is too crude to lay out legends and labels).
fn char_em(c: char) -> f64 {
    match c {
        'i' | 'j' | 'l' | '.' | ',' | ':' | ';' | '\'' | '|' | '!' => 0.30,
        ' ' | 'I' | 'f' | 't' | 'r' | '(' | ')' | '[' | ']' | '-' => 0.40,
        'm' | 'w' | 'M' | 'W' | '%' | '…' => 0.95,
        '−' | '+' | '=' | '×' | '→' => 0.84,
        '0'..='9' => 0.64,
        c if c.is_uppercase() => 0.74,
        _ => 0.62,
    }
}

/// Estimated width of `s` in px.
pub(super) fn text_w(s: &str, f: Font) -> f64 {
    let k = if f.bold { 1.08 } else { 1.0 };
    s.chars().map(char_em).sum::<f64>() * f.px * k
}

#[derive(Clone, Copy)]
pub(super) struct Font {
    pub(super) px: f64,
    pub(super) color: RGBColor,
    pub(super) bold: bool,
    pub(super) italic: bool,
}

impl Font {
    pub(super) fn color(self, color: RGBColor) -> Self {
        Font { color, ..self }
    }
    pub(super) fn line_h(&self) -> f64 {
        self.px * 1.25
    }
}

/// Sizes of the one house style, scaled with the canvas.
pub(super) struct Style {
    pub(super) s: f64,
}

impl Style {
    pub(super) fn new(width: u32, height: u32) -> Self {
        let s = (width as f64 / 900.0).min(height as f64 / 600.0);
        Style {
            s: s.clamp(0.6, 3.0),
        }
    }
    pub(super) fn px(&self, v: f64) -> f64 {
        v * self.s
    }
    pub(super) fn stroke(&self, v: f64) -> u32 {
        (v * self.s).round().max(1.0) as u32
    }
    fn font(&self, px: f64) -> Font {
        Font {
            px: px * self.s,
            color: TEXT,
            bold: false,
            italic: false,
        }
    }
    pub(super) fn title(&self) -> Font {
        Font {
            bold: true,
            ..self.font(17.0)
        }
    }
    pub(super) fn axis(&self) -> Font {
        self.font(13.5)
    }
    pub(super) fn tick(&self) -> Font {
        self.font(12.0).color(TEXT_SOFT)
    }
    pub(super) fn legend(&self) -> Font {
        self.font(12.0)
    }
    pub(super) fn annot(&self) -> Font {
        self.font(11.5)
    }
    pub(super) fn note(&self) -> Font {
        Font {
            italic: true,
            ..self.font(11.0).color(TEXT_SOFT)
        }
    }
}

/// Marker shapes, drawn by hand: plotters has only a circle, a cross and an equilateral triangle.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub(super) enum Marker {
    Circle,
    Square,
    TriangleUp,
    Diamond,
    TriangleDown,
}

pub(super) const MARKERS: [Marker; 5] = [
    Marker::Circle,
    Marker::Square,
    Marker::TriangleUp,
    Marker::Diamond,
    Marker::TriangleDown,
];
