//! Generated scenes: `prismtext text` (a string on a ground plane, framed automatically) and
//! `prismtext sheet` (every glyph of a font in a labelled grid).
