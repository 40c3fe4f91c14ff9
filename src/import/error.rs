//! The error of every reader: file, line, field and reason.

/// A reader's error: `file:line: field: reason` (line 0: the file as a whole).
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{}", self.describe())]
pub struct ImportError {
    /// File name as the user gave it.
    pub file: String,
    /// Line number, from 1 (0: not a line: a missing block, the file as a whole).
    pub line: usize,
    /// Field, card or dataset the error is in (e.g. `GRID 12 field 4 (X1)`).
    pub field: String,
    /// Why.
    pub reason: String,
}

impl ImportError {
    /// An error at `line` of `file`.
    pub fn new(
        file: &str,
        line: usize,
        field: impl Into<String>,
        reason: impl Into<String>,
    ) -> Self {
        Self {
            file: crate::model::message::sanitize(file),
            line,
            field: field.into(),
            reason: reason.into(),
        }
    }

    fn describe(&self) -> String {
        if self.line == 0 {
            format!("{}: {}: {}", self.file, self.field, self.reason)
        } else {
            format!(
                "{}:{}: {}: {}",
                self.file, self.line, self.field, self.reason
            )
        }
    }
}
