//! Angle expressions in rule files: a number of degrees, a named angle of the condition
//! (`flooding`, `deck_edge`, `vanishing`, `max_gz`), `min(...)`, `max(...)`, `+ - * /` and
//! parentheses, e.g. `"min(40, flooding)"` (IS Code 2008 Part A 2.2.1) or
//! `"min(16, 0.8 * deck_edge)"` (Part A 2.3.1.2). Parsed once when the rule file is loaded,
//! at most [`MAX_EXPR_CHARS`] characters and [`MAX_NESTING`] levels of parentheses and
//! functions; [`AngleExpr::bounds_deg`] then bounds its value over every ship by interval
//! arithmetic on the named angles' ranges, so that a limit that can never be met, or a value
//! that can be undefined, is refused at load.

use std::fmt;

mod bounds;
pub use bounds::deg_text;

/// A named angle of the loading condition, in degrees.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AngleName {
    /// Down-flooding angle φf (IS Code 2008 Part A 2.2.1, 2.3.3); +∞ when the ship has none.
    Flooding,
    /// Deck-edge immersion angle (Part A 2.3.1.2).
    DeckEdge,
    /// Angle of vanishing stability; +∞ when beyond the computed range.
    Vanishing,
    /// Heel of maximum GZ (Part A 2.2.3).
    MaxGz,
}

impl AngleName {
    pub const ALL: [(&'static str, AngleName); 4] = [
        ("flooding", AngleName::Flooding),
        ("deck_edge", AngleName::DeckEdge),
        ("vanishing", AngleName::Vanishing),
        ("max_gz", AngleName::MaxGz),
    ];

    pub fn as_str(self) -> &'static str {
        Self::ALL
            .iter()
            .find(|(_, n)| *n == self)
            .map(|(s, _)| *s)
            .unwrap_or("?")
    }
}

/// The named angles of one condition, in degrees; `None` = not available.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct AngleContext {
    /// `None` = the ship has no down-flooding openings (evaluates to +∞).
    pub flooding_deg: Option<f64>,
    /// `None` = not available (an expression using it cannot be evaluated).
    pub deck_edge_deg: Option<f64>,
    /// `None` = vanishing angle beyond the computed range (evaluates to +∞).
    pub vanishing_deg: Option<f64>,
    /// `None` = not available.
    pub max_gz_deg: Option<f64>,
}

/// Why an expression could not be evaluated for a condition.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AngleEvalError {
    #[error("the {} angle is not available for this condition", .0.as_str())]
    Unavailable(AngleName),
    #[error("expression `{0}` does not give a number")]
    NotANumber(String),
}

/// Longest expression text, in characters.
pub const MAX_EXPR_CHARS: usize = 256;
/// Deepest nesting of parentheses, `min(...)`/`max(...)` and unary minus.
pub const MAX_NESTING: usize = 16;
/// Heels a rule may name, in degrees: the assessment's GZ curve reaches 90°.
pub const RULE_HEEL_RANGE_DEG: [f64; 2] = [0.0, 90.0];

/// The range of an expression's value over every ship, in degrees (`+∞` when it can rest on
/// an absent down-flooding or vanishing angle).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AngleBounds {
    pub lo_deg: f64,
    pub hi_deg: f64,
    /// No named angle: `lo_deg == hi_deg` is the value.
    pub constant: bool,
}

/// Why an expression text is not valid.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("bad angle expression `{text}` at character {position}: {message}")]
pub struct AngleParseError {
    pub text: String,
    pub position: usize,
    pub message: String,
}

#[derive(Debug, Clone, PartialEq)]
enum Node {
    Deg(f64),
    Name(AngleName),
    Neg(Box<Node>),
    Bin(char, Box<Node>, Box<Node>),
    Min(Vec<Node>),
    Max(Vec<Node>),
}

/// A parsed angle expression with its source text.
#[derive(Debug, Clone, PartialEq)]
pub struct AngleExpr {
    text: String,
    node: Node,
}

impl fmt::Display for AngleExpr {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.text)
    }
}

impl AngleExpr {
    /// A constant angle in degrees.
    pub fn degrees(value: f64) -> Self {
        Self {
            text: format!("{value}"),
            node: Node::Deg(value),
        }
    }

    /// Parses an expression; numbers are degrees.
    pub fn parse(text: &str) -> Result<Self, AngleParseError> {
        let n = text.chars().count();
        if n > MAX_EXPR_CHARS {
            return Err(AngleParseError {
                text: text.chars().take(24).collect::<String>() + "…",
                position: MAX_EXPR_CHARS + 1,
                message: format!(
                    "the expression is {n} characters long, more than the {MAX_EXPR_CHARS} allowed"
                ),
            });
        }
        let mut p = Parser {
            text,
            chars: text.char_indices().collect(),
            pos: 0,
            depth: 0,
        };
        let node = p.expr()?;
        p.skip_ws();
        if p.pos < p.chars.len() {
            return Err(p.error("unexpected text after the expression"));
        }
        Ok(Self {
            text: text.trim().to_string(),
            node,
        })
    }

    /// The expression's text as written in the rule file.
    pub fn text(&self) -> &str {
        &self.text
    }

    /// The range of the value over every ship: the named angles range over
    /// [`RULE_HEEL_RANGE_DEG`], down-flooding and vanishing angles up to `+∞` (absent). An
    /// expression that can be undefined (a division by a value that can be zero, `∞ − ∞`,
    /// `0 × ∞`) or infinite without resting on an absent angle is an error.
    pub fn bounds_deg(&self) -> Result<AngleBounds, String> {
        let r = bounds::bounds(&self.node)?;
        Ok(AngleBounds {
            lo_deg: r.lo,
            hi_deg: r.hi,
            constant: !bounds::has_name(&self.node),
        })
    }

    /// Value in degrees (may be +∞ when it rests on an absent down-flooding angle).
    pub fn eval_deg(&self, ctx: &AngleContext) -> Result<f64, AngleEvalError> {
        let v = eval(&self.node, ctx)?;
        if v.is_nan() {
            return Err(AngleEvalError::NotANumber(self.text.clone()));
        }
        Ok(v)
    }
}

fn eval(n: &Node, ctx: &AngleContext) -> Result<f64, AngleEvalError> {
    Ok(match n {
        Node::Deg(v) => *v,
        Node::Name(name) => match name {
            AngleName::Flooding => ctx.flooding_deg.unwrap_or(f64::INFINITY),
            AngleName::Vanishing => ctx.vanishing_deg.unwrap_or(f64::INFINITY),
            AngleName::DeckEdge => ctx
                .deck_edge_deg
                .ok_or(AngleEvalError::Unavailable(*name))?,
            AngleName::MaxGz => ctx
                .max_gz_deg
                .filter(|v| v.is_finite())
                .ok_or(AngleEvalError::Unavailable(*name))?,
        },
        Node::Neg(a) => -eval(a, ctx)?,
        Node::Bin(op, a, b) => {
            let (a, b) = (eval(a, ctx)?, eval(b, ctx)?);
            match op {
                '+' => a + b,
                '-' => a - b,
                '*' => a * b,
                _ => a / b,
            }
        }
        Node::Min(args) => args
            .iter()
            .map(|a| eval(a, ctx))
            .try_fold(f64::INFINITY, |m, v| v.map(|v| m.min(v)))?,
        Node::Max(args) => args
            .iter()
            .map(|a| eval(a, ctx))
            .try_fold(f64::NEG_INFINITY, |m, v| v.map(|v| m.max(v)))?,
    })
}

struct Parser<'a> {
    text: &'a str,
    chars: Vec<(usize, char)>,
    pos: usize,
    /// Current nesting of parentheses, functions and unary minus.
    depth: usize,
}

impl Parser<'_> {
    fn error(&self, message: &str) -> AngleParseError {
        AngleParseError {
            text: self.text.to_string(),
            position: self.pos + 1,
            message: message.to_string(),
        }
    }

    fn skip_ws(&mut self) {
        while self.pos < self.chars.len() && self.chars[self.pos].1.is_whitespace() {
            self.pos += 1;
        }
    }

    fn peek(&mut self) -> Option<char> {
        self.skip_ws();
        self.chars.get(self.pos).map(|c| c.1)
    }

    fn expect(&mut self, c: char) -> Result<(), AngleParseError> {
        if self.peek() == Some(c) {
            self.pos += 1;
            Ok(())
        } else {
            Err(self.error(&format!("expected `{c}`")))
        }
    }

    fn expr(&mut self) -> Result<Node, AngleParseError> {
        let mut left = self.term()?;
        while let Some(op @ ('+' | '-')) = self.peek() {
            self.pos += 1;
            left = Node::Bin(op, Box::new(left), Box::new(self.term()?));
        }
        Ok(left)
    }

    fn term(&mut self) -> Result<Node, AngleParseError> {
        let mut left = self.factor()?;
        while let Some(op @ ('*' | '/')) = self.peek() {
            self.pos += 1;
            left = Node::Bin(op, Box::new(left), Box::new(self.factor()?));
        }
        Ok(left)
    }

    fn factor(&mut self) -> Result<Node, AngleParseError> {
        // `depth` counts the factors being read: the outermost one is not nested.
        self.depth += 1;
        if self.depth > MAX_NESTING + 1 {
            return Err(self.error(&format!(
                "nested more than {MAX_NESTING} levels deep (parentheses, min/max, unary minus)"
            )));
        }
        let r = self.factor_inner();
        self.depth -= 1;
        r
    }

    fn factor_inner(&mut self) -> Result<Node, AngleParseError> {
        match self.peek() {
            None => Err(self.error("expected a number, an angle name, min(...) or max(...)")),
            Some('-') => {
                self.pos += 1;
                Ok(Node::Neg(Box::new(self.factor()?)))
            }
            Some('(') => {
                self.pos += 1;
                let n = self.expr()?;
                self.expect(')')?;
                Ok(n)
            }
            Some(c) if c.is_ascii_digit() || c == '.' => self.number(),
            Some(c) if c.is_ascii_alphabetic() || c == '_' => self.word(),
            Some(_) => Err(self.error("unexpected character")),
        }
    }

    fn number(&mut self) -> Result<Node, AngleParseError> {
        let start = self.pos;
        while self.pos < self.chars.len() {
            let c = self.chars[self.pos].1;
            let exp_sign = (c == '+' || c == '-')
                && self.pos > start
                && matches!(self.chars[self.pos - 1].1, 'e' | 'E');
            if c.is_ascii_digit() || c == '.' || c == 'e' || c == 'E' || exp_sign {
                self.pos += 1;
            } else {
                break;
            }
        }
        let s: String = self.chars[start..self.pos].iter().map(|c| c.1).collect();
        match s.parse::<f64>() {
            Ok(v) if v.is_finite() => Ok(Node::Deg(v)),
            _ => {
                self.pos = start;
                Err(self.error(&format!("`{s}` is not a number")))
            }
        }
    }

    fn word(&mut self) -> Result<Node, AngleParseError> {
        let start = self.pos;
        while self.pos < self.chars.len()
            && (self.chars[self.pos].1.is_ascii_alphanumeric() || self.chars[self.pos].1 == '_')
        {
            self.pos += 1;
        }
        let w: String = self.chars[start..self.pos].iter().map(|c| c.1).collect();
        if w == "min" || w == "max" {
            self.expect('(')?;
            let mut args = vec![self.expr()?];
            while self.peek() == Some(',') {
                self.pos += 1;
                args.push(self.expr()?);
            }
            self.expect(')')?;
            return Ok(if w == "min" {
                Node::Min(args)
            } else {
                Node::Max(args)
            });
        }
        match AngleName::ALL.iter().find(|(s, _)| *s == w) {
            Some((_, n)) => Ok(Node::Name(*n)),
            None => {
                self.pos = start;
                let known: Vec<&str> = AngleName::ALL.iter().map(|(s, _)| *s).collect();
                Err(self.error(&format!(
                    "unknown name `{w}`; known names: {}, and the functions min, max",
                    known.join(", ")
                )))
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ctx() -> AngleContext {
        AngleContext {
            flooding_deg: Some(35.0),
            deck_edge_deg: Some(18.0),
            vanishing_deg: None,
            max_gz_deg: Some(32.0),
        }
    }

    fn ev(s: &str, c: &AngleContext) -> f64 {
        AngleExpr::parse(s).unwrap().eval_deg(c).unwrap()
    }

    #[test]
    fn evaluates_rule_expressions() {
        let c = ctx();
        assert_eq!(ev("30", &c), 30.0);
        assert_eq!(ev("min(40, flooding)", &c), 35.0);
        assert!((ev("min(16, 0.8 * deck_edge)", &c) - 14.4).abs() < 1e-12);
        assert_eq!(ev("max(max_gz, 25) - 2*(1+1.5)", &c), 27.0);
        assert_eq!(ev("-10 / 4", &c), -2.5);
        assert_eq!(ev("1.5e1", &c), 15.0);
        assert_eq!(ev("vanishing", &c), f64::INFINITY);
    }

    #[test]
    fn absent_flooding_is_infinite_for_min() {
        let c = AngleContext {
            flooding_deg: None,
            ..ctx()
        };
        assert_eq!(ev("min(40, flooding)", &c), 40.0);
    }

    #[test]
    fn missing_deck_edge_is_an_error() {
        let c = AngleContext {
            deck_edge_deg: None,
            ..ctx()
        };
        let e = AngleExpr::parse("min(16, 0.8*deck_edge)")
            .unwrap()
            .eval_deg(&c)
            .unwrap_err();
        assert_eq!(e, AngleEvalError::Unavailable(AngleName::DeckEdge));
    }

    #[test]
    fn nesting_and_length_are_bounded() {
        let ok = format!("{}30{}", "(".repeat(MAX_NESTING), ")".repeat(MAX_NESTING));
        assert_eq!(ev(&ok, &ctx()), 30.0);
        let deep = format!(
            "{}30{}",
            "(".repeat(MAX_NESTING + 1),
            ")".repeat(MAX_NESTING + 1)
        );
        let e = AngleExpr::parse(&deep).unwrap_err();
        assert!(e.message.contains("nested more than 16"), "{e}");
        // far deeper than any stack: refused before recursing
        let bomb = format!("{}30", "min(".repeat(100_000));
        assert!(AngleExpr::parse(&bomb)
            .unwrap_err()
            .message
            .contains("characters long"));
        let bomb = "-".repeat(200) + "1";
        assert!(AngleExpr::parse(&bomb)
            .unwrap_err()
            .message
            .contains("nested"));
        // a long flat sum within the length limit evaluates
        let sum = vec!["1"; 128].join("+");
        assert_eq!(ev(&sum, &ctx()), 128.0);
    }

    fn bounds(s: &str) -> Result<AngleBounds, String> {
        AngleExpr::parse(s).unwrap().bounds_deg()
    }

    #[test]
    fn bounds_over_every_ship() {
        let b = bounds("min(40, flooding)").unwrap();
        assert_eq!((b.lo_deg, b.hi_deg, b.constant), (0.0, 40.0, false));
        let b = bounds("min(16, 0.8 * deck_edge)").unwrap();
        assert_eq!((b.lo_deg, b.hi_deg), (0.0, 16.0));
        let b = bounds("max(max_gz, 25) - 2*(1+1.5)").unwrap();
        assert_eq!((b.lo_deg, b.hi_deg), (20.0, 85.0));
        let b = bounds("flooding + 10").unwrap();
        assert_eq!((b.lo_deg, b.hi_deg), (10.0, f64::INFINITY));
        let b = bounds("-10 / 4").unwrap();
        assert_eq!((b.lo_deg, b.hi_deg, b.constant), (-2.5, -2.5, true));
        let b = bounds("deck_edge / -2").unwrap();
        assert_eq!((b.lo_deg, b.hi_deg), (-45.0, 0.0));
        for bad in [
            "30 / 0",
            "30 / (deck_edge - 10)",
            "flooding - vanishing",
            "0 * vanishing",
            "flooding / vanishing",
            "1e300 * 1e300",
            "30 / (0 * 5)",
        ] {
            assert!(bounds(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn refuses_bad_text() {
        for bad in [
            "",
            "min(40, floding)",
            "40 degrees",
            "min(40,",
            "3..5",
            "(30",
            "40 $",
        ] {
            assert!(AngleExpr::parse(bad).is_err(), "{bad:?} was accepted");
        }
        let e = AngleExpr::parse("min(40, floding)").unwrap_err();
        assert_eq!(e.position, 9);
        assert!(e.message.contains("flooding"));
    }
}
