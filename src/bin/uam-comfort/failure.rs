//! Why a command failed, and whose fault it is: the input's (exit 2) or the program's (exit 70,
//! `EX_SOFTWARE` of BSD `sysexits.h`). Every library error reaches the CLI through [`Fault`],
//! which says which of the two it is; there is no blanket conversion from any printable value.

use std::fmt::Display;

/// Exit code of a failure caused by the input (file, option, name).
pub const EXIT_USER: u8 = 2;
/// Exit code of a failure of the program itself (a solver that did not converge, inconsistent
/// internal dimensions, output that cannot be serialised).
pub const EXIT_INTERNAL: u8 = 70;

/// A failed command.
#[derive(Debug, Clone, PartialEq)]
pub enum CliError {
    /// The input is at fault; the message names the file, line, field or option and why.
    User(String),
    /// The program is at fault; the message names the step that failed.
    Internal(String),
}

impl CliError {
    /// The process exit code of this failure.
    pub fn exit_code(&self) -> u8 {
        match self {
            CliError::User(_) => EXIT_USER,
            CliError::Internal(_) => EXIT_INTERNAL,
        }
    }

    /// The stderr line (without sanitising; `main` escapes it).
    pub fn message(&self) -> String {
        match self {
            CliError::User(m) => format!("error: {m}"),
            CliError::Internal(m) => format!(
                "internal error: {m} (a fault of uam-comfort, not of the input; please report it \
                 with the scenario)"
            ),
        }
    }
}

/// The subcommand modules' way to say "the input is at fault": `UserError(message)` builds a
/// [`CliError::User`], and `UserError` names the error type in their signatures.
pub type UserError = CliError;

/// Builds a [`CliError::User`] (keeps the tuple-struct form `UserError(message)`).
#[allow(non_snake_case)]
pub fn UserError(message: String) -> CliError {
    CliError::User(message)
}

/// `e` as a [`CliError`] of its kind, its message prefixed with `place` (a file or an option).
pub fn at<E: Fault>(place: impl Display, e: E) -> CliError {
    match CliError::from(e) {
        CliError::User(m) => CliError::User(format!("{place}: {m}")),
        CliError::Internal(m) => CliError::Internal(format!("{place}: {m}")),
    }
}

/// A library error, classified: [`Fault::is_internal`] is true when the program is at fault.
pub trait Fault: Display {
    /// True for a failure of the program rather than of the input.
    fn is_internal(&self) -> bool {
        false
    }
}

impl<E: Fault> From<E> for CliError {
    fn from(e: E) -> Self {
        if e.is_internal() {
            CliError::Internal(e.to_string())
        } else {
            CliError::User(e.to_string())
        }
    }
}

/// Errors that only the input can cause.
macro_rules! user_faults {
    ($($t:ty),* $(,)?) => { $(impl Fault for $t {})* };
}

user_faults!(
    uam_comfort::model::validate::ScenarioError,
    uam_comfort::model::budget::ReadError,
    uam_comfort::iso2631::signal_csv::CsvError,
    uam_comfort::iso2631::evaluation::EvaluationError,
    uam_comfort::iso2631::rating::RatingError,
    uam_comfort::iso2631::time_domain::TimeDomainError,
    uam_comfort::iso2631::digital_filter::FilterError,
    uam_comfort::iso2631::metrics::MetricsError,
    uam_comfort::iso2631::beating::BeatingError,
    uam_comfort::dynamics::signals::SignalError,
    uam_comfort::import::matrix_files::MatrixFileError,
);

impl Fault for uam_comfort::dynamics::diagnostics::LoadError {
    fn is_internal(&self) -> bool {
        self.is_internal()
    }
}

impl Fault for uam_comfort::dynamics::assembly::AssemblyError {
    fn is_internal(&self) -> bool {
        self.is_internal()
    }
}

impl Fault for uam_comfort::dynamics::state_space::AnalysisError {
    fn is_internal(&self) -> bool {
        self.is_internal()
    }
}

impl Fault for uam_comfort::analyses::AnalysesError {
    fn is_internal(&self) -> bool {
        self.is_internal()
    }
}

impl Fault for uam_comfort::dynamics::linalg::LinalgError {
    fn is_internal(&self) -> bool {
        self.is_internal()
    }
}

/// Serialising the program's own result cannot fail on valid data: the program's fault.
impl Fault for serde_json::Error {
    fn is_internal(&self) -> bool {
        true
    }
}

/// Formatting into a `String` only fails if a `Display` implementation does: the program's.
impl Fault for std::fmt::Error {
    fn is_internal(&self) -> bool {
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use uam_comfort::dynamics::assembly::AssemblyError;
    use uam_comfort::dynamics::diagnostics::LoadError;
    use uam_comfort::dynamics::linalg::LinalgError;
    use uam_comfort::dynamics::state_space::AnalysisError;

    #[test]
    fn numerical_failures_are_internal_with_their_own_exit_code() {
        let internal: Vec<CliError> = vec![
            AnalysisError::NoConvergence.into(),
            LoadError::Analysis(AnalysisError::NoConvergence).into(),
            LoadError::Assembly(AssemblyError::Numerical {
                component: "wing".into(),
                source: LinalgError::NoConvergence,
            })
            .into(),
            uam_comfort::analyses::AnalysesError::Analysis(AnalysisError::Dimension {
                name: "B".into(),
                rows: 1,
                cols: 2,
                expected_rows: 3,
                expected_cols: 4,
            })
            .into(),
        ];
        for e in internal {
            assert_eq!(e.exit_code(), EXIT_INTERNAL, "{e:?}");
            assert!(e.message().starts_with("internal error: "), "{e:?}");
            assert!(e.message().contains("not of the input"), "{e:?}");
        }
    }

    #[test]
    fn faults_of_the_model_stay_user_errors() {
        let user: Vec<CliError> = vec![
            AnalysisError::SingularAtFrequency { freq_hz: 0.5 }.into(),
            AnalysisError::MassNotPositiveDefinite.into(),
            LoadError::Assembly(AssemblyError::NotConnected("seat".into())).into(),
            LinalgError::NotPositiveDefinite("mass").into(),
            UserError("--points: must be at least 2".into()),
        ];
        for e in user {
            assert_eq!(e.exit_code(), EXIT_USER, "{e:?}");
            assert!(e.message().starts_with("error: "), "{e:?}");
        }
    }
}
