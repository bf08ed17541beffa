//! The fixed tables behind RTrace's noise (spec §8.3): the hash permutation drawn from the
//! random stream, the value table made of CRC-16/ARC checksums of floating-point bytes, and the
//! sine table of the cycloidal function.

use super::random::RtraceRandom;

/// Entries of the hash permutation (its indices are taken modulo this).
pub const HASH_SIZE: usize = 4096;
/// Entries of the value table: indices up to 255 + 11 are read.
pub const VALUE_COUNT: usize = 267;
/// Entries of the sine table (one period).
pub const SINE_COUNT: usize = 1000;

/// The hash permutation: the identity, then for `i` from 4095 down to 1 swapped with a slot
/// drawn over the **whole** table (`int(4096·RANDOM)`, not a Fisher–Yates range). 4095 draws.
pub fn hash_permutation(random: &mut RtraceRandom) -> Box<[u16; HASH_SIZE]> {
    let mut table = Box::new([0u16; HASH_SIZE]);
    for (i, slot) in table.iter_mut().enumerate() {
        *slot = i as u16;
    }
    for i in (1..HASH_SIZE).rev() {
        let j = ((random.next_f64() * HASH_SIZE as f64) as usize).min(HASH_SIZE - 1);
        table.swap(i, j);
    }
    table
}

/// CRC-16/ARC: reflected polynomial 0x8005 (0xA001 reflected), initial value 0, no final xor,
/// computed bit by bit.
pub fn crc16_arc(bytes: &[u8]) -> u16 {
    const REFLECTED_POLY: u16 = 0xA001;
    let mut crc: u16 = 0;
    for &byte in bytes {
        crc ^= u16::from(byte);
        for _ in 0..8 {
            crc = if crc & 1 != 0 {
                (crc >> 1) ^ REFLECTED_POLY
            } else {
                crc >> 1
            };
        }
    }
    crc
}

/// The value table: entry `i` hashes the point `(i·0.12345)` repeated three times, laid out as
/// RTrace's point structure (three little-endian doubles, 24 bytes), and maps the checksum to
/// `crc/32768 − 1` in `[−1, 1)`.
pub fn value_table() -> [f64; VALUE_COUNT] {
    let mut values = [0.0; VALUE_COUNT];
    for (i, value) in values.iter_mut().enumerate() {
        let c = i as f64 * 0.12345;
        let mut bytes = [0u8; 24];
        for axis in bytes.chunks_exact_mut(8) {
            axis.copy_from_slice(&c.to_le_bytes());
        }
        *value = f64::from(crc16_arc(&bytes)) / 32768.0 - 1.0;
    }
    values
}

/// One period of the sine, `sin((i/1000)·2·π)` evaluated in that order.
pub fn sine_table() -> Box<[f64; SINE_COUNT]> {
    let mut table = Box::new([0.0; SINE_COUNT]);
    for (i, s) in table.iter_mut().enumerate() {
        *s = (i as f64 / SINE_COUNT as f64 * 2.0 * std::f64::consts::PI).sin();
    }
    table
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn crc16_arc_check_value() {
        // The catalogue check value of CRC-16/ARC.
        assert_eq!(crc16_arc(b"123456789"), 0xBB3D);
        assert_eq!(crc16_arc(b""), 0);
    }

    /// RTrace's table-driven CRC (`crc = (crc >> 8) ^ T[(crc ^ byte) & 0xff]`) gives the same
    /// result when `T` is built from the polynomial: a second, independent evaluation.
    #[test]
    fn crc16_arc_agrees_with_the_table_driven_form() {
        let table: Vec<u16> = (0..=255u8).map(|b| crc16_arc(&[b])).collect();
        // Two known entries of the standard ARC table.
        assert_eq!(table[1], 0xC0C1);
        assert_eq!(table[255], 0x4040);
        let data: Vec<u8> = (0..200u32).map(|i| (i * 37 + 11) as u8).collect();
        let mut crc: u16 = 0;
        for &b in &data {
            crc = (crc >> 8) ^ table[usize::from((crc ^ u16::from(b)) as u8)];
        }
        assert_eq!(crc, crc16_arc(&data));
    }

    #[test]
    fn value_table_entries() {
        let v = value_table();
        // Entry 0 hashes 24 zero bytes: checksum 0, value −1.
        assert_eq!(v[0], -1.0);
        for (i, &x) in v.iter().enumerate() {
            assert!((-1.0..1.0).contains(&x), "entry {i} = {x}");
            // Each value is k/32768 − 1 for an integer k.
            let k = (x + 1.0) * 32768.0;
            assert_eq!(k, k.round());
        }
        // Entry 1 from the bytes of 0.12345 written out by hand (0x3FBF9A6B50B0F27C).
        let one: [u8; 8] = [0x7C, 0xF2, 0xB0, 0x50, 0x6B, 0x9A, 0xBF, 0x3F];
        assert_eq!(one, 0.12345f64.to_le_bytes());
        let bytes: Vec<u8> = one.iter().cycle().take(24).copied().collect();
        assert_eq!(v[1], f64::from(crc16_arc(&bytes)) / 32768.0 - 1.0);
    }

    #[test]
    fn hash_permutation_is_a_permutation() {
        let mut r = RtraceRandom::seeded();
        let h = hash_permutation(&mut r);
        let mut seen = vec![false; HASH_SIZE];
        for &x in h.iter() {
            assert!(!seen[usize::from(x)]);
            seen[usize::from(x)] = true;
        }
        assert!(h.iter().enumerate().any(|(i, &x)| usize::from(x) != i));
    }

    #[test]
    fn hash_permutation_follows_the_swaps() {
        // The swaps replayed on a plain vector from an independent copy of the stream.
        let mut draws = RtraceRandom::seeded();
        let mut expected: Vec<u16> = (0..4096).collect();
        for i in (1..4096).rev() {
            let j = (draws.next_f64() * 4096.0).floor() as usize;
            expected.swap(i, j);
        }
        let h = hash_permutation(&mut RtraceRandom::seeded());
        assert_eq!(&h[..], &expected[..]);
    }

    #[test]
    fn sine_table_is_one_period() {
        let s = sine_table();
        assert_eq!(s[0], 0.0);
        assert!((s[250] - 1.0).abs() < 1e-15);
        assert!((s[750] + 1.0).abs() < 1e-15);
        for (i, &x) in s.iter().enumerate() {
            assert!((x - (i as f64 * std::f64::consts::TAU / 1000.0).sin()).abs() < 1e-15);
        }
    }
}
