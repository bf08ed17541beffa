//! The stack of media a ray is inside, for the refraction indices on both sides of a surface.

/// Refraction indices of the media a ray is inside, innermost last (air = 1 below the stack;
/// past eight nested media the innermost is replaced).
#[derive(Clone, Copy, Debug)]
pub(super) struct Media {
    iors: [f64; 8],
    len: usize,
}

impl Media {
    /// Air alone.
    pub const AIR: Media = Media {
        iors: [1.0; 8],
        len: 0,
    };

    /// The index of the medium the ray is in.
    pub fn current(&self) -> f64 {
        if self.len == 0 {
            1.0
        } else {
            self.iors[self.len - 1]
        }
    }

    /// The index of the medium around the current one.
    pub fn outer(&self) -> f64 {
        if self.len <= 1 {
            1.0
        } else {
            self.iors[self.len - 2]
        }
    }

    /// The stack after entering a medium of index `ior`.
    pub fn push(mut self, ior: f64) -> Media {
        if self.len < self.iors.len() {
            self.iors[self.len] = ior;
            self.len += 1;
        } else {
            self.iors[self.len - 1] = ior;
        }
        self
    }

    /// The stack after leaving the current medium.
    pub fn pop(mut self) -> Media {
        self.len = self.len.saturating_sub(1);
        self
    }
}
