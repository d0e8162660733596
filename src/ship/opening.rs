//! Down-flooding openings (`[[opening]]`) and the deck-at-side line (`[deck_edge]`).

use nalgebra::Point3;
use serde::Serialize;

/// A down-flooding point (IS Code 2008 Part A 2.2.1 φf). With `both_sides` (the default) the
/// mirror point (x, −y, z) is an opening too, so heel to either side is covered.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Opening {
    pub name: String,
    pub x_m: f64,
    pub y_m: f64,
    pub z_m: f64,
    pub both_sides: bool,
}

impl Opening {
    /// The point as written in the file, ship frame.
    pub fn position(&self) -> Point3<f64> {
        Point3::new(self.x_m, self.y_m, self.z_m)
    }

    /// Every opening point: the given one and, with `both_sides` and y ≠ 0, its mirror image.
    pub fn points(&self) -> Vec<Point3<f64>> {
        let p = self.position();
        if self.both_sides && self.y_m != 0.0 {
            vec![p, Point3::new(self.x_m, -self.y_m, self.z_m)]
        } else {
            vec![p]
        }
    }
}

/// Port deck-at-side line and its starboard mirror image, for deck-edge immersion (is-code §2.7).
pub fn deck_edge_both_sides(port: &[Point3<f64>]) -> Vec<Point3<f64>> {
    port.iter()
        .copied()
        .chain(port.iter().map(|p| Point3::new(p.x, -p.y, p.z)))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn both_sides_adds_the_mirror_point() {
        let mut o = Opening {
            name: "vent".into(),
            x_m: 30.0,
            y_m: 5.0,
            z_m: 20.0,
            both_sides: true,
        };
        assert_eq!(
            o.points(),
            vec![Point3::new(30.0, 5.0, 20.0), Point3::new(30.0, -5.0, 20.0)]
        );
        o.both_sides = false;
        assert_eq!(o.points().len(), 1);
        o.both_sides = true;
        o.y_m = 0.0;
        assert_eq!(
            o.points().len(),
            1,
            "a centreline opening has no distinct mirror"
        );
    }
}
