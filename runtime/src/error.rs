//! Errors: bad input (exit status 2) and failures of the analysis (exit status 1).

use std::fmt;
use std::path::{Path, PathBuf};

/// A problem with a case file or a command-line value, located as precisely
/// as we can: the file, the dotted key and the line.
#[derive(Debug, Clone, PartialEq)]
pub struct InputError {
    pub file: PathBuf,
    pub key: Option<String>,
    pub line: Option<usize>,
    pub message: String,
}

impl InputError {
    pub fn new(
        file: &Path,
        key: Option<&str>,
        line: Option<usize>,
        message: impl Into<String>,
    ) -> Self {
        InputError {
            file: file.to_path_buf(),
            key: key.map(str::to_string),
            line,
            message: message.into(),
        }
    }
}

impl fmt::Display for InputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.file.display())?;
        if let Some(line) = self.line {
            write!(f, ", line {line}")?;
        }
        if let Some(key) = &self.key {
            write!(f, ", key `{key}`")?;
        }
        let msg = self.message.trim_end_matches('.');
        write!(f, ": {msg}.")
    }
}

impl std::error::Error for InputError {}

/// A failure of the analysis itself (a singular matrix, no convergence, I/O).
#[derive(Debug, Clone, PartialEq)]
pub struct AnalysisError(pub String);

impl fmt::Display for AnalysisError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.0.trim_end_matches('.'))?;
        write!(f, ".")
    }
}

impl std::error::Error for AnalysisError {}

/// Either kind, for the command line.
#[derive(Debug, Clone, PartialEq)]
pub enum Error {
    Input(InputError),
    Analysis(AnalysisError),
}

impl Error {
    /// The process exit status the command-line contract gives this error.
    pub fn exit_code(&self) -> i32 {
        match self {
            Error::Input(_) => 2,
            Error::Analysis(_) => 1,
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Input(e) => e.fmt(f),
            Error::Analysis(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for Error {}

impl From<InputError> for Error {
    fn from(e: InputError) -> Self {
        Error::Input(e)
    }
}

impl From<AnalysisError> for Error {
    fn from(e: AnalysisError) -> Self {
        Error::Analysis(e)
    }
}
