//! Errors raised while reading a rule file; every one names the file and the line.

use std::path::PathBuf;

/// A rule file that cannot be used. Nothing is assessed against a rule set that produced one.
#[derive(Debug, thiserror::Error)]
pub enum RuleError {
    #[error("{}: cannot read rule file: {source}", path.display())]
    Io {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    #[error("{}:{line}:{column}: {message}", path.display())]
    Syntax {
        path: PathBuf,
        line: usize,
        column: usize,
        message: String,
    },
    #[error("{}:{line}: unknown criterion kind `{kind}`; known kinds: {}", path.display(), known.join(", "))]
    UnknownKind {
        path: PathBuf,
        line: usize,
        kind: String,
        known: Vec<&'static str>,
    },
    #[error("{}:{line}: unknown key `{key}` in {context}; known keys: {}", path.display(), known.join(", "))]
    UnknownKey {
        path: PathBuf,
        line: usize,
        key: String,
        context: String,
        known: Vec<&'static str>,
    },
    #[error("{}:{line}: {context}: missing key `{key}`", path.display())]
    MissingKey {
        path: PathBuf,
        line: usize,
        key: String,
        context: String,
    },
    #[error("{}:{line}: {context}: key `{key}`: {message}", path.display())]
    BadValue {
        path: PathBuf,
        line: usize,
        key: String,
        context: String,
        message: String,
    },
    #[error("{}:{line}: criterion id `{id}` is already defined at {}:{first_line}", path.display(), first_path.display())]
    DuplicateId {
        path: PathBuf,
        line: usize,
        id: String,
        first_path: PathBuf,
        first_line: usize,
    },
    #[error("{}:{line}: include cycle: `{}` is already being read", path.display(), included.display())]
    IncludeCycle {
        path: PathBuf,
        line: usize,
        included: PathBuf,
    },
    #[error("{}:{line}: `{}` would be included {depth} files deep, more than the {max} allowed", path.display(), included.display())]
    IncludeTooDeep {
        path: PathBuf,
        line: usize,
        included: PathBuf,
        depth: usize,
        max: usize,
    },
    #[error("{}:{line}: `{}` is listed twice in `include`", path.display(), included.display())]
    IncludedTwice {
        path: PathBuf,
        line: usize,
        included: PathBuf,
    },
    #[error("{}: the rule set defines no criteria", path.display())]
    NoCriteria { path: PathBuf },
    #[error("{name}: no built-in rule set of that name; built in: {} (`intact rules list`)", known.join(", "))]
    UnknownBuiltin {
        name: String,
        known: Vec<&'static str>,
    },
    #[error(
        "{name} is the parametric-roll rule data of `intact paramroll`, not a criteria rule set"
    )]
    NotCriteria { name: String },
}
