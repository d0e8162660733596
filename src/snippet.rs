//! What of a user's file an error message may show.
//!
//! Policy, the same for every reader (STL, offsets, ship file, rule file, decay CSV, compare
//! JSON):
//! * before a file is recognised as its format (the `x,y,z` header of an offsets table, the
//!   named columns of a decay record, `solid` of an ASCII STL, UTF-8 text for TOML and JSON),
//!   nothing of its content is quoted: the message gives the line, the size, and what was
//!   expected. A binary file, or a file of another kind, is never dumped;
//! * once recognised, a message may quote the one token at fault (a field, a word, a key),
//!   through [`quote_token`]: at most [`MAX_TOKEN_CHARS`] characters, control characters
//!   escaped;
//! * a TOML or JSON parser's own message may quote a short piece of the user's input (a key,
//!   a value) for a file read as that format; it is cut to [`MAX_PARSER_MESSAGE_CHARS`] by
//!   [`bounded_message`].

/// Longest quoted token, in characters.
pub const MAX_TOKEN_CHARS: usize = 32;
/// Longest parser message, in characters.
pub const MAX_PARSER_MESSAGE_CHARS: usize = 300;

/// `"token"` with control characters escaped, cut to [`MAX_TOKEN_CHARS`] characters (`…`
/// marks a cut).
pub fn quote_token(token: &str) -> String {
    let mut out = String::from("\"");
    for (n, c) in token.chars().enumerate() {
        if n == MAX_TOKEN_CHARS {
            out.push('…');
            break;
        }
        out.extend(c.escape_debug());
    }
    out.push('"');
    out
}

/// A parser's message on one line (control characters escaped), cut to
/// [`MAX_PARSER_MESSAGE_CHARS`] characters.
pub fn bounded_message(message: &str) -> String {
    let mut out = String::new();
    for (n, c) in message.trim_end().chars().enumerate() {
        if n == MAX_PARSER_MESSAGE_CHARS {
            out.push('…');
            break;
        }
        match c {
            '\n' => out.push_str("; "),
            c if c.is_control() => out.extend(c.escape_debug()),
            c => out.push(c),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tokens_are_short_and_escaped() {
        assert_eq!(quote_token("abc"), "\"abc\"");
        assert_eq!(quote_token("a\u{0}b\tc"), "\"a\\0b\\tc\"");
        let long = "x".repeat(1000);
        let q = quote_token(&long);
        assert_eq!(q.chars().count(), MAX_TOKEN_CHARS + 3);
        assert!(q.ends_with("…\""));
    }

    #[test]
    fn parser_messages_are_one_bounded_line() {
        assert_eq!(bounded_message("bad\nvalue\n"), "bad; value");
        let m = bounded_message(&"y".repeat(5000));
        assert_eq!(m.chars().count(), MAX_PARSER_MESSAGE_CHARS + 1);
    }
}
