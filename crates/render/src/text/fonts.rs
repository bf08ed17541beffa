//! Loaded fonts and encodings, each read once per rendering. A font file is indexed (names,
//! metrics, Unicode values, kerning and where each outline is); a glyph's outline is parsed and
//! its prepared figure built on first use, the figure shared by all the glyph's instances. A
//! scene that uses 50 glyphs of DejaVu Sans reads 50 of its 2,102 outlines.

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::{Arc, OnceLock};

use prismtext_ppf::{Encoding, Font, Glyph, OutlineRef};
use prismtext_prism::{Placement, PreparedFigure, PrismInstance};

use super::error::TextError;
use super::fallback;
use super::search::SearchPaths;

/// A font with lookup tables and its per-glyph outline and figure caches.
pub struct LoadedFont {
    /// The font's glyph names, metrics and Unicode values, and its kerning. For a font read
    /// from a file the glyphs here have no contours: [`LoadedFont::glyph`] has the outlines.
    pub font: Font,
    /// Where it was read from.
    pub path: PathBuf,
    /// The file's text and where each glyph's outline is in it (`None`: `font` is complete).
    source: Option<(String, Vec<OutlineRef>)>,
    outlines: Vec<OnceLock<Result<Glyph, TextError>>>,
    by_name: HashMap<String, usize>,
    by_unicode: HashMap<u32, usize>,
    kerning: HashMap<(usize, usize), f64>,
    figures: Vec<OnceLock<Result<Arc<PreparedFigure>, TextError>>>,
}

impl LoadedFont {
    /// Wraps a parsed font.
    pub fn new(font: Font, path: PathBuf) -> Self {
        Self::with_source(font, path, None)
    }

    /// Reads a font file's index; outlines are read when first used.
    pub fn read(path: &Path) -> Result<Self, TextError> {
        let (text, index) =
            prismtext_ppf::read_ppf_index(path).map_err(|e| TextError::Read(Arc::new(e)))?;
        Ok(Self::with_source(
            index.font,
            path.to_path_buf(),
            Some((text, index.outlines)),
        ))
    }

    fn with_source(font: Font, path: PathBuf, source: Option<(String, Vec<OutlineRef>)>) -> Self {
        let mut by_name = HashMap::new();
        let mut by_unicode = HashMap::new();
        for (i, g) in font.glyphs.iter().enumerate() {
            // The first definition wins, as in the original (legacy fonts repeat
            // /periodcentered).
            by_name.entry(g.name.clone()).or_insert(i);
            for &u in &g.unicodes {
                by_unicode.entry(u).or_insert(i);
            }
        }
        let mut kerning = HashMap::new();
        for k in &font.kerning {
            if let (Some(&l), Some(&r)) = (by_name.get(&k.left), by_name.get(&k.right)) {
                kerning.entry((l, r)).or_insert(k.value);
            }
        }
        let figures = (0..font.glyphs.len()).map(|_| OnceLock::new()).collect();
        let outlines = (0..font.glyphs.len()).map(|_| OnceLock::new()).collect();
        LoadedFont {
            font,
            path,
            source,
            outlines,
            by_name,
            by_unicode,
            kerning,
            figures,
        }
    }

    /// Index of the glyph with this name.
    pub fn glyph_by_name(&self, name: &str) -> Option<usize> {
        self.by_name.get(name).copied()
    }

    /// Index of the glyph for a character: the font's own Unicode values, then the standard
    /// PostScript names of the character.
    pub fn glyph_for_char(&self, c: u32) -> Option<usize> {
        self.by_unicode.get(&c).copied().or_else(|| {
            fallback::names_for(c)
                .iter()
                .find_map(|n| self.glyph_by_name(n))
        })
    }

    /// Kerning between two glyphs, em units (0 without a pair).
    pub fn kerning(&self, left: usize, right: usize) -> f64 {
        self.kerning.get(&(left, right)).copied().unwrap_or(0.0)
    }

    /// Whether the font has advance widths (converted fonts do, the 1992 fonts do not).
    pub fn has_metrics(&self) -> bool {
        self.font.glyphs.iter().any(|g| g.advance.is_some())
    }

    /// Glyph `index` with its outline, read on first use (the error names the file, line and
    /// column).
    pub fn glyph(&self, index: usize) -> Result<&Glyph, TextError> {
        let Some((text, refs)) = &self.source else {
            return Ok(&self.font.glyphs[index]);
        };
        self.outlines[index]
            .get_or_init(|| {
                let header = &self.font.glyphs[index];
                let contours =
                    prismtext_ppf::read_outline(&self.path, text, refs[index], &header.name)
                        .map_err(|e| TextError::Outline(Arc::new(e)))?;
                Ok(Glyph {
                    contours,
                    ..header.clone()
                })
            })
            .as_ref()
            .map_err(Clone::clone)
    }

    /// The prepared figure of glyph `index`, built on first use.
    pub fn figure(&self, index: usize) -> Result<Arc<PreparedFigure>, TextError> {
        self.figures[index]
            .get_or_init(|| {
                let g = self.glyph(index)?;
                PreparedFigure::new(g, self.font.info.fill_rule)
                    .map(Arc::new)
                    .map_err(|source| self.glyph_error(index, source))
            })
            .clone()
    }

    /// Glyph `index` placed by `placement`: its shared figure in a prism instance. This is how
    /// every glyph of a scene, a text or a sheet becomes geometry.
    pub fn instance(&self, index: usize, placement: Placement) -> Result<PrismInstance, TextError> {
        let figure = self.figure(index)?;
        PrismInstance::new(figure, placement).map_err(|source| self.glyph_error(index, source))
    }

    fn glyph_error(&self, index: usize, source: prismtext_prism::Error) -> TextError {
        TextError::Glyph {
            font: self.path.clone(),
            glyph: self.font.glyphs[index].name.clone(),
            source,
        }
    }

    /// Number of figures prepared so far and their total memory, bytes.
    pub fn prepared(&self) -> (usize, usize) {
        self.figures
            .iter()
            .filter_map(|f| f.get().and_then(|r| r.as_ref().ok()))
            .fold((0, 0), |(n, b), f| (n + 1, b + f.memory_bytes()))
    }
}

/// Every font and encoding a scene uses, by resolved path.
#[derive(Default)]
pub struct FontLibrary {
    search: SearchPaths,
    fonts: HashMap<PathBuf, Arc<LoadedFont>>,
    encodings: HashMap<PathBuf, Arc<Encoding>>,
}

impl FontLibrary {
    /// An empty library searching the given places.
    pub fn new(search: SearchPaths) -> Self {
        FontLibrary {
            search,
            ..Default::default()
        }
    }

    /// The search paths.
    pub fn search(&self) -> &SearchPaths {
        &self.search
    }

    /// Finds and loads a font by the name a scene gives. The error names every place that was
    /// tried, or is the parse error.
    pub fn font(&mut self, name: &str) -> Result<Arc<LoadedFont>, TextError> {
        let path = self
            .search
            .font(name)
            .ok_or_else(|| TextError::FontNotFound {
                name: name.to_string(),
                tried: self.search.tried(name, "fonts"),
            })?;
        self.font_at(&path)
    }

    /// Loads a font from a path.
    pub fn font_at(&mut self, path: &Path) -> Result<Arc<LoadedFont>, TextError> {
        let key = path.canonicalize().unwrap_or_else(|_| path.to_path_buf());
        if let Some(f) = self.fonts.get(&key) {
            return Ok(f.clone());
        }
        let f = Arc::new(LoadedFont::read(path)?);
        self.fonts.insert(key, f.clone());
        Ok(f)
    }

    /// Finds and loads an encoding by the name a scene gives.
    pub fn encoding(&mut self, name: &str) -> Result<Arc<Encoding>, TextError> {
        let path = self
            .search
            .encoding(name)
            .ok_or_else(|| TextError::EncodingNotFound {
                name: name.to_string(),
                tried: self.search.tried(name, "encodings"),
            })?;
        let key = path.canonicalize().unwrap_or_else(|_| path.clone());
        if let Some(e) = self.encodings.get(&key) {
            return Ok(e.clone());
        }
        let enc =
            Arc::new(prismtext_ppf::read_ppe(&path).map_err(|e| TextError::Read(Arc::new(e)))?);
        self.encodings.insert(key, enc.clone());
        Ok(enc)
    }

    /// Distinct prepared figures over all fonts and their memory, bytes.
    pub fn prepared(&self) -> (usize, usize) {
        self.fonts
            .values()
            .map(|f| f.prepared())
            .fold((0, 0), |(a, b), (c, d)| (a + c, b + d))
    }
}

#[cfg(test)]
mod tests {
    use std::error::Error as _;

    use glam::DVec3;
    use prismtext_prism::Placement;

    use super::*;

    /// Writes `text` as a font file in a fresh directory and reads its index.
    fn font(name: &str, text: &str) -> LoadedFont {
        let dir = std::env::temp_dir().join(format!(
            "prismtext-render-fonts-{}-{name}",
            std::process::id()
        ));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join(format!("{name}.ppf"));
        std::fs::write(&path, text).unwrap();
        LoadedFont::read(&path).unwrap()
    }

    fn upright() -> Placement {
        Placement {
            origin: DVec3::ZERO,
            x_axis: DVec3::X,
            y_axis: DVec3::Y,
            z_axis: DVec3::Z,
        }
    }

    #[test]
    fn a_glyph_too_small_to_prepare_names_font_and_glyph_with_the_cause() {
        let f = font("tiny", "/A\n1\n3\nl 0 0\nl 1e-40 0\nl 0 1e-40\n");
        let e = f.instance(0, upright()).expect_err("1e-40 em is refused");
        let TextError::Glyph {
            font,
            glyph,
            source,
        } = &e
        else {
            panic!("{e:?}")
        };
        assert!(font.ends_with("tiny.ppf"));
        assert_eq!(glyph, "A");
        assert!(matches!(
            source,
            prismtext_prism::Error::FigureOutOfRange { .. }
        ));
        assert_eq!(e.to_string(), format!("{}: glyph 'A'", f.path.display()));
        assert_eq!(e.source().unwrap().to_string(), source.to_string());
    }

    #[test]
    fn a_flat_placement_is_refused_by_the_instance_helper() {
        let f = font("square", "/B\n1\n4\nl 0 0\nl 1 0\nl 1 1\nl 0 1\n");
        let flat = Placement {
            z_axis: DVec3::X,
            ..upright()
        };
        let e = f.instance(0, flat).expect_err("dependent axes");
        assert!(matches!(
            &e,
            TextError::Glyph {
                glyph,
                source: prismtext_prism::Error::DependentAxes { .. },
                ..
            } if glyph == "B"
        ));
        // The same glyph upright is fine, and shares the figure prepared for the failed try.
        let inst = f.instance(0, upright()).unwrap();
        assert!(Arc::ptr_eq(inst.figure(), &f.figure(0).unwrap()));
    }

    #[test]
    fn a_broken_outline_is_reported_when_the_glyph_is_used() {
        let f = font("broken", "/C\n1\n3\nl 0 0\nl 0.1x 0\nl 0 1\n");
        let e = f.glyph(0).expect_err("'0.1x' is not a number");
        let TextError::Outline(inner) = &e else {
            panic!("{e:?}")
        };
        let prismtext_ppf::Error::Parse(p) = inner.as_ref() else {
            panic!("{inner:?}")
        };
        assert_eq!((p.location.line, p.location.column), (5, 3));
        assert!(e.to_string().contains("broken.ppf:5:3"), "{e}");
        // The failure is cached: the figure reports the same error.
        assert_eq!(f.figure(0).err().unwrap().to_string(), e.to_string());
    }
}
