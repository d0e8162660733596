//! Printed numbers: a value that rounds to zero at its printed precision reads `0.000`, never
//! `-0.000` (formatting keeps the sign of −0.0 and of −1e-12, e.g. a KN or a trim that is zero
//! up to round-off).

/// `text` with the sign taken off every number that prints as a negative zero (`-0`, `-0.0`,
/// `-0.000`, …: all its digits zero). A space takes the sign's place, so columns keep their
/// width. Only whole numbers are touched: not `-0.05`, `x-0.0`, `1e-0` or `-0.0e5`.
pub fn without_negative_zeros(text: &str) -> String {
    let b = text.as_bytes();
    let mut out = String::with_capacity(text.len());
    let mut last = 0;
    for i in 0..b.len() {
        if b[i] == b'-' && starts_number(b, i) {
            if let Some(end) = zero_end(b, i + 1) {
                if !continues_number(b.get(end).copied()) {
                    out.push_str(&text[last..i]);
                    out.push(' ');
                    last = i + 1;
                }
            }
        }
    }
    out.push_str(&text[last..]);
    out
}

/// A `-` at `i` can start a number: nothing before it, or a character that ends no word or
/// number.
fn starts_number(b: &[u8], i: usize) -> bool {
    i == 0
        || !matches!(b[i - 1], b'0'..=b'9' | b'a'..=b'z' | b'A'..=b'Z' | b'.' | b'_' | b'-' | b'/' | b'\\')
}

/// The end of `0`, `0.`… with only zeros after the point, starting at `i`.
fn zero_end(b: &[u8], i: usize) -> Option<usize> {
    if b.get(i) != Some(&b'0') {
        return None;
    }
    let mut j = i + 1;
    if b.get(j) == Some(&b'.') && b.get(j + 1) == Some(&b'0') {
        j += 1;
        while b.get(j) == Some(&b'0') {
            j += 1;
        }
    }
    Some(j)
}

/// The character after the zeros carries the number on (more digits, a point, an exponent or
/// a word), so it was not a zero after all.
fn continues_number(c: Option<u8>) -> bool {
    matches!(
        c,
        Some(b'0'..=b'9' | b'a'..=b'z' | b'A'..=b'Z' | b'.' | b'_')
    )
}

#[cfg(test)]
mod tests {
    use super::without_negative_zeros as f;

    #[test]
    fn negative_zeros_lose_their_sign_and_keep_the_width() {
        assert_eq!(f("  -0.000   1.302"), "   0.000   1.302");
        assert_eq!(f("trim -0.0000 m"), "trim  0.0000 m");
        assert_eq!(f("-0.00°"), " 0.00°");
        assert_eq!(f("(-0.0, -0)"), "( 0.0,  0)");
        assert_eq!(f("[-0.0]\n-0.000"), "[ 0.0]\n 0.000");
        assert_eq!(f(format!("{:.3}", -1e-12).as_str()), " 0.000");
    }

    #[test]
    fn other_numbers_and_words_are_left_alone() {
        for s in [
            "-0.05",
            "-0.0001",
            "-01",
            "x-0.0",
            "1e-0",
            "-0.0e5",
            "--0.0",
            "a/-0.0",
            "0.000",
            "-0.",
            "-0x1",
            "ship-0.0.toml",
            "é-0.5",
        ] {
            assert_eq!(f(s), s, "{s}");
        }
        assert_eq!(f("Δ −0.0"), "Δ −0.0", "a minus sign is text, not a hyphen");
    }
}
