//! Deterministic hashing for the jitter of area lights: a sample's random numbers depend only
//! on where it is (pixel point, ray depth, light, sample index), never on which thread computes
//! it, so the picture does not depend on the thread count.

/// A deterministic hash (splitmix64's finaliser).
#[inline]
pub fn hash64(mut x: u64) -> u64 {
    x = x.wrapping_add(0x9E37_79B9_7F4A_7C15);
    x = (x ^ (x >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    x = (x ^ (x >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    x ^ (x >> 31)
}

/// The top 53 bits of a hash as a number in `[0, 1)`.
#[inline]
pub fn unit_f64(h: u64) -> f64 {
    (h >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
}

/// The hash of one choice at a shading point: `seed` (the camera sample's), the ray's `depth`,
/// the `light`'s index and `salt` (a sample index, or a tag for a per-point choice).
#[inline]
pub fn point_hash(seed: u64, depth: u32, light: usize, salt: u64) -> u64 {
    hash64(seed ^ hash64(((depth as u64) << 48) ^ ((light as u64) << 32) ^ salt))
}
