//! Generated scenes: `prismtext text` (a string standing on a ground plane, framed
//! automatically) and `prismtext sheet` (every glyph of a font in a labelled grid).

mod items;
mod label;
mod sheet;
mod text_scene;

pub use items::{parse_items, ItemError};
pub use label::{draw_label, label_width};
pub use sheet::{sheet_world, SheetCell, SheetLayout, SheetOptions};
pub use text_scene::{text_world, TextScene, TextSceneOptions};
