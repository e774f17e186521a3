//! The tangential springs of the particles' wall contacts.
//!
//! A spring belongs to the contact, tagged with the contact's normal, not to a
//! wall face, so it survives the contact point moving onto a neighbouring
//! face. The springs of the last step are one short list ordered by particle
//! index, not a slot per particle: few particles touch a wall, and the wall
//! pass walks the list in step with the particles near walls, reading only
//! what it needs.

use crate::math::Vec3;

/// The springs of the wall contacts at the last step, ordered by particle
/// index (a particle's own in the order its contacts were found).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct WallSprings {
    /// Index of the particle of each contact.
    pub particle: Vec<u32>,
    /// Normal of each contact at the last step.
    pub normal: Vec<Vec3>,
    /// Tangential spring of each contact [m].
    pub xi: Vec<Vec3>,
}

impl WallSprings {
    /// Number of springs.
    pub fn len(&self) -> usize {
        self.particle.len()
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.particle.is_empty()
    }

    /// Forget them all.
    pub fn clear(&mut self) {
        self.particle.clear();
        self.normal.clear();
        self.xi.clear();
    }

    /// Append the spring of a contact of `particle`, at or after those of
    /// every lower index.
    pub fn push(&mut self, particle: u32, normal: Vec3, xi: Vec3) {
        debug_assert!(self.particle.last().is_none_or(|&q| q <= particle));
        self.particle.push(particle);
        self.normal.push(normal);
        self.xi.push(xi);
    }

    /// The position of the first spring of a particle of index `i` or higher.
    pub fn first_at(&self, i: u32) -> usize {
        self.particle.partition_point(|&q| q < i)
    }

    /// Give each spring's particle its new index, `None` for a particle that
    /// is gone (its springs go too), and restore the order by particle.
    pub fn renumber(&mut self, new_index: impl Fn(u32) -> Option<u32>) {
        let kept: Vec<(u32, Vec3, Vec3)> = (0..self.len())
            .filter_map(|k| new_index(self.particle[k]).map(|i| (i, self.normal[k], self.xi[k])))
            .collect();
        self.replace(kept);
    }

    /// Replace them all by `springs` as (particle, normal, ξ), in any order
    /// of particles (a particle's own keep theirs).
    pub fn replace(&mut self, mut springs: Vec<(u32, Vec3, Vec3)>) {
        // (stable: a particle's springs keep their order)
        springs.sort_by_key(|s| s.0);
        self.clear();
        for (i, n, xi) in springs {
            self.push(i, n, xi);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn renumbering_keeps_each_particles_springs_in_order() {
        let mut s = WallSprings::default();
        for (i, x) in [(0, 1.0), (2, 2.0), (2, 3.0), (5, 4.0)] {
            s.push(i, Vec3::z(), Vec3::new(x, 0.0, 0.0));
        }
        assert_eq!((s.first_at(1), s.first_at(2), s.first_at(3)), (1, 1, 3));
        // 0 -> 3, 2 -> 0, 5 gone
        s.renumber(|i| match i {
            0 => Some(3),
            2 => Some(0),
            _ => None,
        });
        assert_eq!(s.particle, vec![0, 0, 3]);
        let x: Vec<f64> = s.xi.iter().map(|v| v.x).collect();
        assert_eq!(x, vec![2.0, 3.0, 1.0]);
    }
}
