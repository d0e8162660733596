//! Interval arithmetic over an angle expression: the range of its value over every ship,
//! from the ranges of the named angles, and whether it can be undefined.

use super::{AngleName, Node, RULE_HEEL_RANGE_DEG};

/// An interval of values, endpoints may be infinite.
#[derive(Debug, Clone, Copy)]
pub(super) struct Interval {
    pub lo: f64,
    pub hi: f64,
}

impl Interval {
    fn point(v: f64) -> Self {
        Self { lo: v, hi: v }
    }
    fn contains(self, v: f64) -> bool {
        self.lo <= v && v <= self.hi
    }
    fn infinite(self) -> bool {
        self.lo.is_infinite() || self.hi.is_infinite()
    }
}

pub(super) fn has_name(n: &Node) -> bool {
    match n {
        Node::Deg(_) => false,
        Node::Name(_) => true,
        Node::Neg(a) => has_name(a),
        Node::Bin(_, a, b) => has_name(a) || has_name(b),
        Node::Min(v) | Node::Max(v) => v.iter().any(has_name),
    }
}

pub(super) fn bounds(n: &Node) -> Result<Interval, String> {
    let [lo, hi] = RULE_HEEL_RANGE_DEG;
    Ok(match n {
        Node::Deg(v) => Interval::point(*v),
        Node::Name(AngleName::Flooding | AngleName::Vanishing) => Interval {
            lo,
            hi: f64::INFINITY,
        },
        Node::Name(AngleName::DeckEdge | AngleName::MaxGz) => Interval { lo, hi },
        Node::Neg(a) => {
            let a = bounds(a)?;
            Interval {
                lo: -a.hi,
                hi: -a.lo,
            }
        }
        Node::Bin(op, a, b) => {
            let (a, b) = (bounds(a)?, bounds(b)?);
            let b = if *op == '-' {
                Interval {
                    lo: -b.hi,
                    hi: -b.lo,
                }
            } else {
                b
            };
            match op {
                '+' | '-' => {
                    if (a.hi == f64::INFINITY && b.lo == f64::NEG_INFINITY)
                        || (a.lo == f64::NEG_INFINITY && b.hi == f64::INFINITY)
                    {
                        return Err("it can be ∞ − ∞ (undefined) when an angle is absent".into());
                    }
                    Interval {
                        lo: a.lo + b.lo,
                        hi: a.hi + b.hi,
                    }
                }
                '*' => {
                    if (a.contains(0.0) && b.infinite()) || (b.contains(0.0) && a.infinite()) {
                        return Err("it can be 0 × ∞ (undefined) when an angle is absent".into());
                    }
                    corners(a, b, |x, y| x * y)
                }
                _ => {
                    if b.contains(0.0) {
                        return Err(if b.lo == b.hi {
                            "it divides by zero".to_string()
                        } else {
                            format!(
                                "it divides by a value that can be zero (between {} and {})",
                                deg_text(b.lo),
                                deg_text(b.hi)
                            )
                        });
                    }
                    if a.infinite() && b.infinite() {
                        return Err("it can be ∞ / ∞ (undefined) when an angle is absent".into());
                    }
                    corners(a, b, |x, y| x / y)
                }
            }
        }
        Node::Min(args) | Node::Max(args) => {
            let is_min = matches!(n, Node::Min(_));
            let mut r: Option<Interval> = None;
            for a in args {
                let a = bounds(a)?;
                r = Some(match r {
                    None => a,
                    Some(r) if is_min => Interval {
                        lo: r.lo.min(a.lo),
                        hi: r.hi.min(a.hi),
                    },
                    Some(r) => Interval {
                        lo: r.lo.max(a.lo),
                        hi: r.hi.max(a.hi),
                    },
                });
            }
            r.unwrap_or(Interval::point(0.0))
        }
    })
    .and_then(|r| {
        // Only an absent angle may make a value infinite; a constant part that overflows may not.
        let from_names = has_name(n);
        if r.lo.is_nan() || r.hi.is_nan() || (!from_names && r.infinite()) {
            Err("it does not give a finite number of degrees".into())
        } else {
            Ok(r)
        }
    })
}

/// The range of `f` over two intervals, from their end points (monotone in each argument).
fn corners(a: Interval, b: Interval, f: impl Fn(f64, f64) -> f64) -> Interval {
    let v = [f(a.lo, b.lo), f(a.lo, b.hi), f(a.hi, b.lo), f(a.hi, b.hi)];
    Interval {
        lo: v.iter().copied().fold(f64::INFINITY, f64::min),
        hi: v.iter().copied().fold(f64::NEG_INFINITY, f64::max),
    }
}

/// An angle for a message: `{v}°`, or "no upper bound" words instead of printing infinity.
pub fn deg_text(v: f64) -> String {
    if v == f64::INFINITY {
        "unbounded".into()
    } else if v == f64::NEG_INFINITY {
        "unbounded below".into()
    } else {
        format!("{v}°")
    }
}
