//! The tracer's random numbers: PCG32 streams keyed by (run seed, chunk index).
//!
//! Each chunk of rays draws from its own stream, so a chunk traces the same whichever
//! thread runs it and whenever: the ray map is identical for any thread count.
//!
//! The rule for a whole map (`docs/format.md`, "Random streams"): chunk `c` of a run draws
//! from stream (run seed, `c`). A new map's run seed is `--seed` or the scene's; an appended
//! run without `--seed` gets [`appended_run_seed`] of the scene's seed and its first ray id,
//! so every run of a map draws new samples, and the chunks of one run (whichever thread,
//! process or machine traces them) draw those of the run traced whole.

/// PCG-XSH-RR 32-bit generator (O'Neill 2014) with a per-chunk stream.
#[derive(Debug, Clone)]
pub struct Rng {
    state: u64,
    inc: u64,
}

const MULT: u64 = 6364136223846793005;

fn splitmix(mut x: u64) -> u64 {
    x = x.wrapping_add(0x9E3779B97F4A7C15);
    x = (x ^ (x >> 30)).wrapping_mul(0xBF58476D1CE4E5B9);
    x = (x ^ (x >> 27)).wrapping_mul(0x94D049BB133111EB);
    x ^ (x >> 31)
}

/// The seed of a run appended at `first_ray_id` to a map of a scene seeded `scene_seed`,
/// when the user gives none. Distinct first ray ids give unrelated seeds (splitmix64 is a
/// bijection, so two first ids never give the same seed for one scene seed).
pub fn appended_run_seed(scene_seed: u64, first_ray_id: u64) -> u64 {
    splitmix(scene_seed ^ splitmix(first_ray_id ^ 0x5851_F42D_4C95_7F2D))
}

impl Rng {
    /// The stream of chunk `chunk` of a run seeded with `seed`.
    pub fn for_chunk(seed: u64, chunk: u64) -> Self {
        let mut r = Rng {
            state: 0,
            inc: (splitmix(chunk ^ 0xA076_1D64_78BD_642F) << 1) | 1,
        };
        r.next_u32();
        r.state = r.state.wrapping_add(splitmix(seed));
        r.next_u32();
        r
    }

    pub fn next_u32(&mut self) -> u32 {
        let old = self.state;
        self.state = old.wrapping_mul(MULT).wrapping_add(self.inc);
        let xorshifted = (((old >> 18) ^ old) >> 27) as u32;
        let rot = (old >> 59) as u32;
        xorshifted.rotate_right(rot)
    }

    /// Uniform in `[0, 1)` with 53 random bits.
    pub fn uniform(&mut self) -> f64 {
        let hi = u64::from(self.next_u32()) >> 5; // 27 bits
        let lo = u64::from(self.next_u32()) >> 6; // 26 bits
        ((hi << 26) | lo) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// Two uniforms in `[0, 1)`.
    pub fn uniform2(&mut self) -> [f64; 2] {
        [self.uniform(), self.uniform()]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn streams_are_reproducible_and_distinct() {
        let a: Vec<u32> = (0..4)
            .map({
                let mut r = Rng::for_chunk(1, 0);
                move |_| r.next_u32()
            })
            .collect();
        let b: Vec<u32> = (0..4)
            .map({
                let mut r = Rng::for_chunk(1, 0);
                move |_| r.next_u32()
            })
            .collect();
        let c: Vec<u32> = (0..4)
            .map({
                let mut r = Rng::for_chunk(1, 1);
                move |_| r.next_u32()
            })
            .collect();
        let d: Vec<u32> = (0..4)
            .map({
                let mut r = Rng::for_chunk(2, 0);
                move |_| r.next_u32()
            })
            .collect();
        assert_eq!(a, b);
        assert_ne!(a, c);
        assert_ne!(a, d);
    }

    #[test]
    fn appended_seeds_differ_by_first_ray_id_and_scene_seed() {
        let seeds: std::collections::HashSet<u64> = (0..1000u64)
            .flat_map(|first| [appended_run_seed(1, first), appended_run_seed(2, first)])
            .collect();
        assert_eq!(seeds.len(), 2000);
        assert_ne!(appended_run_seed(1, 5_000_000), 1);
    }

    #[test]
    fn uniform_mean_and_range() {
        let mut r = Rng::for_chunk(9, 9);
        let n = 200_000;
        let mut sum = 0.0;
        for _ in 0..n {
            let u = r.uniform();
            assert!((0.0..1.0).contains(&u));
            sum += u;
        }
        // Mean 1/2, standard error sqrt(1/12 / n) = 6.5e-4; 4 sigma.
        assert!((sum / n as f64 - 0.5).abs() < 4.0 * (1.0 / 12.0 / n as f64).sqrt());
    }
}
