//! [`Choice`]: one value, or a weighted choice among several, and how a
//! case draws it from its own random stream.

use rand::Rng;

/// A value of a case: fixed, or drawn among weighted options.
#[derive(Debug, Clone, PartialEq)]
pub struct Choice<T> {
    /// The options with their weights (whole numbers), in file order. One
    /// option: the value is fixed.
    pub options: Vec<(u32, T)>,
}

impl<T> Choice<T> {
    /// A fixed value.
    pub fn fixed(value: T) -> Self {
        Self {
            options: vec![(1, value)],
        }
    }

    /// The options that can be drawn (weight above 0).
    fn live(&self) -> impl Iterator<Item = &(u32, T)> {
        self.options.iter().filter(|(w, _)| *w > 0)
    }

    /// Draws one option: options of weight 0 are never drawn; with one left
    /// nothing is drawn, with two one Bernoulli draw (the first with
    /// probability w₁ / (w₁ + w₂)), with more a whole number uniform in
    /// 0..(sum of the weights), the options taking their weights' share in
    /// file order. `None` when every weight is 0.
    pub fn draw<R: Rng + ?Sized>(&self, rng: &mut R) -> Option<&T> {
        let live: Vec<&(u32, T)> = self.live().collect();
        match live.as_slice() {
            [] => None,
            [(_, only)] => Some(only),
            [(a, first), (b, second)] => {
                let p = f64::from(*a) / (f64::from(*a) + f64::from(*b));
                Some(if rng.random_bool(p) { first } else { second })
            }
            _ => {
                let total: u32 = live.iter().map(|(w, _)| *w).sum();
                let mut pick = rng.random_range(0..total);
                for (w, value) in &live {
                    if pick < *w {
                        return Some(value);
                    }
                    pick -= w;
                }
                live.last().map(|(_, v)| v)
            }
        }
    }

    /// Every option's value, in file order.
    pub fn values(&self) -> impl Iterator<Item = &T> {
        self.options.iter().map(|(_, v)| v)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    #[test]
    fn the_draws_are_those_of_a_bernoulli_and_a_uniform_integer() {
        let three = Choice {
            options: vec![(1, "a"), (1, "b"), (1, "c")],
        };
        let two = Choice {
            options: vec![(1, "in"), (2, "out")],
        };
        let mut ours = ChaCha8Rng::seed_from_u64(5);
        let mut plain = ChaCha8Rng::seed_from_u64(5);
        for _ in 0..50 {
            let i: usize = plain.random_range(0..3);
            assert_eq!(three.draw(&mut ours), Some(&["a", "b", "c"][i]));
            let first = plain.random_bool(1.0 / 3.0);
            assert_eq!(
                two.draw(&mut ours),
                Some(if first { &"in" } else { &"out" })
            );
        }
        let weighted = Choice {
            options: vec![(1, 0), (1, 1), (1, 2), (1, 3), (2, 4)],
        };
        for _ in 0..50 {
            let i: i32 = plain.random_range(0..6);
            assert_eq!(weighted.draw(&mut ours), Some(&(i.min(4) as usize)));
        }
    }

    #[test]
    fn fixed_and_zero_weights_draw_nothing() {
        let mut a = ChaCha8Rng::seed_from_u64(1);
        let mut b = ChaCha8Rng::seed_from_u64(1);
        assert_eq!(Choice::fixed(7).draw(&mut a), Some(&7));
        let one_live = Choice {
            options: vec![(0, 1), (3, 2)],
        };
        assert_eq!(one_live.draw(&mut a), Some(&2));
        assert_eq!(a.random::<u64>(), b.random::<u64>(), "nothing was drawn");
        let none: Choice<u8> = Choice {
            options: vec![(0, 1)],
        };
        assert_eq!(none.draw(&mut a), None);
    }
}
