//! RTrace's random stream (spec §8.2): a 31-bit linear congruential generator read through a
//! 97-entry Bays–Durham shuffle. The texture tables are the first values drawn from it after
//! seeding, so reproducing RTrace's noise means reproducing this stream exactly.

/// Multiplier of the congruential step.
const MULTIPLIER: u32 = 1_103_515_245;
/// Increment of the congruential step.
const INCREMENT: u32 = 12_345;
/// The state is kept modulo 2³¹.
const MASK: u32 = 0x7fff_ffff;
/// 2³¹, the divisor that makes a state a number in `[0, 1)`.
const TWO_TO_31: f64 = 2_147_483_648.0;
/// Slots of the shuffle table (RTrace uses slots 1..=97 of 98).
const SLOTS: usize = 97;
/// Values thrown away when the shuffle table is first filled.
const WARM_UP: usize = 197;

/// The congruential generator: `x' = (a·x + b) mod 2³¹`, with `a`, `b` as the last seeding left
/// them (all zero before the first seeding, so an unseeded stream gives zeros).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
struct Congruential {
    state: u32,
    multiplier: u32,
    increment: u32,
}

impl Congruential {
    /// RTrace's seeding: the generator is set one step past `seed` from the unit state, so
    /// seed 1 gives the state `1103515245 + 12345`.
    fn seed(&mut self, seed: u32) {
        self.multiplier = MULTIPLIER & MASK;
        self.increment = INCREMENT & MASK;
        self.state = self.step_from(seed);
    }

    fn step_from(&self, x: u32) -> u32 {
        self.multiplier.wrapping_mul(x).wrapping_add(self.increment) & MASK
    }

    /// The current state as a number in `[0, 1)`, then one step.
    fn next_unit(&mut self) -> f64 {
        let value = f64::from(self.state) / TWO_TO_31;
        self.state = self.step_from(self.state);
        value
    }
}

/// The shuffle in front of the generator: filled from the generator on the first draw only.
#[derive(Clone, Debug, PartialEq)]
struct Shuffle {
    slots: [f64; SLOTS],
    last: f64,
}

/// RTrace's `RANDOM`: the shuffled stream, with its seeding (`psrand`) apart from its draws so
/// the draws RTrace makes before seeding can be replayed.
#[derive(Clone, Debug, PartialEq)]
pub struct RtraceRandom {
    generator: Congruential,
    shuffle: Option<Shuffle>,
}

impl RtraceRandom {
    /// The stream at program start: never seeded, shuffle not yet filled.
    pub fn unseeded() -> Self {
        RtraceRandom {
            generator: Congruential::default(),
            shuffle: None,
        }
    }

    /// The stream as RTrace has it when a frame starts: seeded with 1 and never drawn from.
    #[cfg(test)]
    pub fn seeded() -> Self {
        let mut r = RtraceRandom::unseeded();
        r.seed(1);
        r
    }

    /// RTrace's `psrand(seed)`: resets the generator only; a shuffle table already filled stays.
    pub fn seed(&mut self, seed: u32) {
        self.generator.seed(seed);
    }

    /// One draw in `[0, 1)` (RTrace's `prand`).
    pub fn next_f64(&mut self) -> f64 {
        let generator = &mut self.generator;
        let shuffle = self.shuffle.get_or_insert_with(|| {
            for _ in 0..WARM_UP {
                generator.next_unit();
            }
            let mut slots = [0.0; SLOTS];
            for s in &mut slots {
                *s = generator.next_unit();
            }
            Shuffle {
                slots,
                last: generator.next_unit(),
            }
        });
        // The previous output picks the slot (slot k of RTrace's 1-based table is index k - 1).
        let slot = ((SLOTS as f64 * shuffle.last) as usize).min(SLOTS - 1);
        shuffle.last = shuffle.slots[slot];
        shuffle.slots[slot] = generator.next_unit();
        shuffle.last
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The LCG from its definition, in 64-bit arithmetic with an explicit modulus.
    fn lcg(x: u64) -> u64 {
        (1_103_515_245 * x + 12_345) % (1 << 31)
    }

    #[test]
    fn seeding_with_one_is_the_first_step_from_one() {
        let mut g = Congruential::default();
        g.seed(1);
        assert_eq!(g.state, 1_103_527_590);
        assert_eq!(u64::from(g.state), lcg(1));
    }

    #[test]
    fn generator_follows_the_congruence() {
        let mut g = Congruential::default();
        g.seed(1);
        let mut x = lcg(1);
        for _ in 0..10_000 {
            assert_eq!(g.next_unit(), x as f64 / 2f64.powi(31));
            x = lcg(x);
        }
    }

    #[test]
    fn unseeded_generator_gives_zeros() {
        let mut g = Congruential::default();
        for _ in 0..5 {
            assert_eq!(g.next_unit(), 0.0);
        }
    }

    /// The shuffle as the spec words it, 1-based: discard 197 values, fill v[1..=97], set z;
    /// each draw takes j = 1 + int(97·z), returns z := v[j] and refills v[j].
    fn reference_draws(n: usize) -> Vec<f64> {
        let mut x = lcg(1);
        let mut pranf = || {
            let r = x as f64 / 2147483648.0;
            x = lcg(x);
            r
        };
        for _ in 0..197 {
            pranf();
        }
        let mut v = vec![0.0; 98];
        for slot in v.iter_mut().skip(1) {
            *slot = pranf();
        }
        let mut z = pranf();
        (0..n)
            .map(|_| {
                let j = 1 + (97.0 * z) as usize;
                z = v[j];
                v[j] = pranf();
                z
            })
            .collect()
    }

    #[test]
    fn shuffled_draws_match_the_definition() {
        let mut r = RtraceRandom::seeded();
        for (k, expected) in reference_draws(5000).into_iter().enumerate() {
            assert_eq!(r.next_f64(), expected, "draw {k}");
        }
    }

    #[test]
    fn first_draw_is_slot_chosen_by_the_value_after_the_table() {
        // By hand: the 295th generator output (after 197 + 97) picks the slot; the draw is the
        // generator output that filled that slot.
        let mut xs = vec![lcg(1)];
        for _ in 0..300 {
            let last = *xs.last().unwrap();
            xs.push(lcg(last));
        }
        let unit = |k: usize| xs[k] as f64 / 2147483648.0;
        let z = unit(197 + 97);
        let j = (97.0 * z) as usize; // 0-based slot
        assert_eq!(RtraceRandom::seeded().next_f64(), unit(197 + j));
    }

    #[test]
    fn reseeding_keeps_the_shuffle_table() {
        let mut a = RtraceRandom::seeded();
        a.next_f64();
        let table = a.shuffle.clone();
        a.seed(1);
        assert_eq!(a.shuffle, table);
        assert_eq!(u64::from(a.generator.state), lcg(1));
    }

    /// `TextureTables::rtrace` replays one pre-seeding draw for any count from 1 on.
    #[test]
    fn any_number_of_draws_before_seeding_leaves_the_same_stream() {
        let after = |draws: usize| {
            let mut r = RtraceRandom::unseeded();
            for _ in 0..draws {
                r.next_f64();
            }
            r.seed(1);
            (0..5000).map(|_| r.next_f64()).collect::<Vec<_>>()
        };
        let one = after(1);
        assert_eq!(after(2), one);
        assert_eq!(after(37), one);
        assert_ne!(after(0), one);
    }

    #[test]
    fn draws_before_seeding_fill_the_table_with_zeros() {
        let mut r = RtraceRandom::unseeded();
        assert_eq!(r.next_f64(), 0.0);
        r.seed(1);
        // Every slot holds 0 and the last output is 0: slot 1 is drawn (0), refilled with the
        // first seeded value, which the next draw returns.
        assert_eq!(r.next_f64(), 0.0);
        assert_eq!(r.next_f64(), lcg(1) as f64 / 2147483648.0);
        for x in r.shuffle.as_ref().unwrap().slots[1..].iter() {
            assert_eq!(*x, 0.0);
        }
    }
}
