//! Time histories of the rotors' hub loads under a speed schedule, and discrete gusts: the input
//! `u(t)` of a transient simulation ([`crate::dynamics::time_response`]).
//!
//! # Rotor loads following the speed
//! A schedule gives, per rotor (or group), the speed `f(t)` (Hz) at knots `(t_i, f_i)`, linear
//! between knots and held before the first and after the last. The rotor's azimuth is the
//! integral of the speed, `ψ(t) = 2π ∫₀ᵗ f(τ) dτ` (exact for the piecewise-linear speed: a
//! quadratic per segment), and its harmonic of order `h` (1 for 1P, `N_b` for blade passage)
//! is the real load
//!
//! `L_c(t) = s(t) · Re(L̂_c e^{i h ψ(t)})`
//!
//! with `L̂_c` the line's complex amplitude in vehicle axes from the scenario's operation model
//! ([`OperationSpec::lines_of`]: the flight condition's incidence, hub loads, `hub_to_vehicle`
//! rotation and rotor phase, the same line the frequency-domain report uses). At a constant speed
//! `f` this is `Re(L̂_c e^{i 2π h f t})`, the report's steady line at `h f`. The amplitude factor
//! `s(t)` is 1 while the rotor turns (`f > 0`) and 0 when stopped ([`AmplitudeScaling::Constant`]),
//! or `(f(t)/f_ref)²` with `f_ref` the rotor's speed in the flight condition
//! ([`AmplitudeScaling::SpeedSquared`]: aerodynamic loads scale with the dynamic pressure of the
//! blade, ∝ Ω², so a stopping rotor's loads fade out smoothly). Rotors the schedule does not name
//! keep their flight-condition speed (and give nothing if stopped there).
//!
//! # Discrete gust
//! A `1 − cos` pulse (the discrete-gust shape of CS-25.341 / FAR 25.341):
//! `F(t) = (F_max/2)(1 − cos(2π (t − t_s)/T))` for `t_s ≤ t ≤ t_s + T`, else 0, as a force and
//! moment in vehicle axes at a node.

use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

use crate::model::operation::{Harmonic, OperationSpec, RotorState};
use crate::model::validate::fmt_num;

/// Most knots of one speed profile and most entries of a schedule's lists.
pub const MAX_SCHEDULE_POINTS: usize = 10_000;
/// Highest scheduled speed, Hz (rev/s): 60 000 rpm.
pub const MAX_SPEED_HZ: f64 = 1_000.0;
/// Longest time a schedule may name, s (one day).
pub const MAX_TIME_S: f64 = 86_400.0;

/// How the hub-load amplitudes follow the speed (module docs).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum AmplitudeScaling {
    /// The flight condition's amplitude while turning, zero when stopped.
    #[default]
    Constant,
    /// `(f(t)/f_ref)²` times the flight condition's amplitude.
    SpeedSquared,
}

/// A rotor's (or group's) speed against time.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RotorSpeedSchedule {
    /// A rotor name or a group name (rotor names are matched first).
    pub select: String,
    /// Knots `[t_s, speed_hz]`, strictly increasing in time, speeds ≥ 0.
    pub speed_hz: Vec<[f64; 2]>,
}

/// A `1 − cos` gust load at a node (module docs).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GustSpec {
    /// `"<component>/<node>"`.
    pub node: String,
    /// Peak force `[F_x, F_y, F_z]` in vehicle axes, N.
    #[serde(default)]
    pub force_n: [f64; 3],
    /// Peak moment `[M_x, M_y, M_z]` in vehicle axes, N m.
    #[serde(default)]
    pub moment_n_m: [f64; 3],
    /// Start time, s.
    pub start_s: f64,
    /// Length `T` of the pulse, s.
    pub duration_s: f64,
}

/// A schedule file (docs/time-domain.md).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScheduleSpec {
    /// Flight condition giving incidences and hub loads (default: the first).
    #[serde(default)]
    pub flight: Option<String>,
    /// Simulated time, s (default: 5 s after the last knot or gust).
    #[serde(default)]
    pub duration_s: Option<f64>,
    /// Amplitude scaling with speed.
    #[serde(default)]
    pub amplitude: AmplitudeScaling,
    /// Speed schedules; later entries override earlier ones for the rotors they select.
    #[serde(default)]
    pub rotors: Vec<RotorSpeedSchedule>,
    /// Discrete gusts.
    #[serde(default)]
    pub gusts: Vec<GustSpec>,
}

/// A schedule value that cannot be used, with its place in the file.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{path}: {reason}")]
pub struct ScheduleError {
    /// Where, e.g. `rotors[0].speed_hz[3][1]`.
    pub path: String,
    /// Why.
    pub reason: String,
}

fn err<T>(path: String, reason: String) -> Result<T, ScheduleError> {
    Err(ScheduleError { path, reason })
}

/// Parses a schedule file's text (unknown fields refused with their path).
pub fn parse_schedule(text: &str) -> Result<ScheduleSpec, ScheduleError> {
    let mut de = serde_json::Deserializer::from_str(text);
    serde_path_to_error::deserialize::<_, ScheduleSpec>(&mut de).map_err(|e| ScheduleError {
        path: {
            let p = e.path().to_string();
            if p == "." { "schedule".into() } else { p }
        },
        reason: e.into_inner().to_string(),
    })
}

/// A piecewise-linear speed profile with its exact azimuth integral (module docs).
#[derive(Clone, Debug, PartialEq)]
pub struct SpeedProfile {
    t_s: Vec<f64>,
    f_hz: Vec<f64>,
    /// `∫_{t_0}^{t_i} f dτ`, revolutions.
    cum_rev: Vec<f64>,
    /// `∫_{t_0}^{0} f dτ`, so that the azimuth is 0 at t = 0.
    rev_at_zero: f64,
}

impl SpeedProfile {
    /// A constant speed.
    pub fn constant(f_hz: f64) -> Self {
        Self::new(&[[0.0, f_hz]])
    }

    /// From knots already checked by [`check_knots`].
    fn new(knots: &[[f64; 2]]) -> Self {
        let t_s: Vec<f64> = knots.iter().map(|k| k[0]).collect();
        let f_hz: Vec<f64> = knots.iter().map(|k| k[1]).collect();
        let mut cum_rev = vec![0.0; knots.len()];
        for i in 1..knots.len() {
            cum_rev[i] = cum_rev[i - 1] + 0.5 * (f_hz[i - 1] + f_hz[i]) * (t_s[i] - t_s[i - 1]);
        }
        let mut p = Self {
            t_s,
            f_hz,
            cum_rev,
            rev_at_zero: 0.0,
        };
        p.rev_at_zero = p.revolutions_from_first(0.0);
        p
    }

    fn segment(&self, t: f64) -> usize {
        self.t_s.partition_point(|&x| x <= t).saturating_sub(1)
    }

    /// Speed at `t`, Hz.
    pub fn speed_hz(&self, t: f64) -> f64 {
        let (first, last) = (self.t_s[0], self.t_s[self.t_s.len() - 1]);
        if t <= first {
            return self.f_hz[0];
        }
        if t >= last {
            return self.f_hz[self.f_hz.len() - 1];
        }
        let i = self.segment(t);
        let w = (t - self.t_s[i]) / (self.t_s[i + 1] - self.t_s[i]);
        self.f_hz[i] + w * (self.f_hz[i + 1] - self.f_hz[i])
    }

    fn revolutions_from_first(&self, t: f64) -> f64 {
        let first = self.t_s[0];
        if t <= first {
            return self.f_hz[0] * (t - first);
        }
        let i = self.segment(t);
        let tau = t - self.t_s[i];
        if i + 1 == self.t_s.len() {
            return self.cum_rev[i] + self.f_hz[i] * tau;
        }
        let slope = (self.f_hz[i + 1] - self.f_hz[i]) / (self.t_s[i + 1] - self.t_s[i]);
        self.cum_rev[i] + self.f_hz[i] * tau + 0.5 * slope * tau * tau
    }

    /// Revolutions turned since t = 0, `∫₀ᵗ f dτ`.
    pub fn revolutions(&self, t: f64) -> f64 {
        self.revolutions_from_first(t) - self.rev_at_zero
    }

    /// Highest speed of the profile, Hz.
    pub fn max_speed_hz(&self) -> f64 {
        self.f_hz.iter().copied().fold(0.0, f64::max)
    }

    /// Time of the last knot, s.
    pub fn last_knot_s(&self) -> f64 {
        self.t_s[self.t_s.len() - 1]
    }
}

/// Checks knots: at least one, at most [`MAX_SCHEDULE_POINTS`], finite, times strictly
/// increasing within ±[`MAX_TIME_S`], speeds in `[0, MAX_SPEED_HZ]`.
pub fn check_knots(path: &str, knots: &[[f64; 2]]) -> Result<(), ScheduleError> {
    if knots.is_empty() {
        return err(
            path.into(),
            "at least one [t_s, speed_hz] knot is needed".into(),
        );
    }
    if knots.len() > MAX_SCHEDULE_POINTS {
        return err(
            path.into(),
            format!("{} knots, at most {MAX_SCHEDULE_POINTS}", knots.len()),
        );
    }
    for (i, [t, f]) in knots.iter().enumerate() {
        if !(t.is_finite() && t.abs() <= MAX_TIME_S) {
            return err(
                format!("{path}[{i}][0]"),
                format!(
                    "time must be finite, within ±{} s, got {}",
                    fmt_num(MAX_TIME_S),
                    fmt_num(*t)
                ),
            );
        }
        if !(f.is_finite() && *f >= 0.0 && *f <= MAX_SPEED_HZ) {
            return err(
                format!("{path}[{i}][1]"),
                format!(
                    "speed must be finite, >= 0 and at most {} Hz, got {}",
                    fmt_num(MAX_SPEED_HZ),
                    fmt_num(*f)
                ),
            );
        }
        if i > 0 && *t <= knots[i - 1][0] {
            return err(
                format!("{path}[{i}][0]"),
                format!(
                    "time not strictly increasing ({} s after {} s)",
                    fmt_num(*t),
                    fmt_num(knots[i - 1][0])
                ),
            );
        }
    }
    Ok(())
}

/// One harmonic of one rotor as a time-varying load (module docs).
#[derive(Clone, Debug, PartialEq)]
pub struct ScheduledLine {
    /// Index into the operation's rotors.
    pub rotor: usize,
    /// Harmonic order `h` (1 or `N_b`).
    pub order: f64,
    /// `L̂` in vehicle axes, N and N m.
    pub load: [num_complex::Complex64; 6],
    /// Hub node `"<component>/<node>"`.
    pub node: String,
}

/// A rotor's speed profile and its amplitude reference.
#[derive(Clone, Debug, PartialEq)]
pub struct RotorTrack {
    /// Speed against time.
    pub profile: SpeedProfile,
    /// `f_ref`, Hz (the flight condition's speed).
    pub reference_speed_hz: f64,
}

/// The load history of a schedule: every rotor line and gust, sampled by [`LoadHistory::load_at`].
#[derive(Clone, Debug, PartialEq)]
pub struct LoadHistory {
    /// Per rotor of the operation; `None` for a rotor that gives no load.
    pub tracks: Vec<Option<RotorTrack>>,
    /// Lines of the rotors with a track.
    pub lines: Vec<ScheduledLine>,
    /// Gusts.
    pub gusts: Vec<GustSpec>,
    /// Amplitude scaling.
    pub amplitude: AmplitudeScaling,
    /// Simulated time, s.
    pub duration_s: f64,
}

fn check_gust(i: usize, g: &GustSpec) -> Result<(), ScheduleError> {
    let path = format!("gusts[{i}]");
    for (k, v) in g.force_n.iter().chain(&g.moment_n_m).enumerate() {
        if !(v.is_finite() && v.abs() <= 1e9) {
            let field = if k < 3 { "force_n" } else { "moment_n_m" };
            return err(
                format!("{path}.{field}[{}]", k % 3),
                format!(
                    "must be finite and at most 1e9 in magnitude, got {}",
                    fmt_num(*v)
                ),
            );
        }
    }
    if !(g.start_s.is_finite() && g.start_s.abs() <= MAX_TIME_S) {
        return err(
            format!("{path}.start_s"),
            format!("must be finite, got {}", fmt_num(g.start_s)),
        );
    }
    if !(g.duration_s.is_finite() && g.duration_s > 0.0 && g.duration_s <= MAX_TIME_S) {
        return err(
            format!("{path}.duration_s"),
            format!("must be finite and > 0 s, got {}", fmt_num(g.duration_s)),
        );
    }
    Ok(())
}

impl LoadHistory {
    /// Compiles `schedule` against the operation `op` (checks every field, naming it).
    pub fn new(op: &OperationSpec, schedule: &ScheduleSpec) -> Result<Self, ScheduleError> {
        let flight = match &schedule.flight {
            None => 0,
            Some(name) => op.flight_index(name).ok_or_else(|| ScheduleError {
                path: "flight".into(),
                reason: format!(
                    "no flight condition '{name}' (the scenario has {})",
                    op.flights
                        .iter()
                        .map(|f| f.name.as_str())
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
            })?,
        };
        if op.flights.is_empty() {
            return err(
                "flight".into(),
                "the scenario's operation has no flight condition".into(),
            );
        }
        if schedule.rotors.len() > MAX_SCHEDULE_POINTS || schedule.gusts.len() > MAX_SCHEDULE_POINTS
        {
            return err(
                "schedule".into(),
                format!("more than {MAX_SCHEDULE_POINTS} rotor schedules or gusts"),
            );
        }
        let states = op.rotor_states(flight);
        let mut profiles: Vec<Option<SpeedProfile>> = vec![None; op.rotors.len()];
        for (i, s) in schedule.rotors.iter().enumerate() {
            let path = format!("rotors[{i}]");
            let selected = op.select(&s.select);
            if selected.is_empty() {
                return err(
                    format!("{path}.select"),
                    format!("'{}' names no rotor and no group", s.select),
                );
            }
            check_knots(&format!("{path}.speed_hz"), &s.speed_hz)?;
            for r in selected {
                profiles[r] = Some(SpeedProfile::new(&s.speed_hz));
            }
        }
        for (i, g) in schedule.gusts.iter().enumerate() {
            check_gust(i, g)?;
        }
        let mut tracks = Vec::with_capacity(states.len());
        let mut lines = Vec::new();
        for s in &states {
            let track = track_of(s, profiles[s.rotor].take(), schedule.amplitude, op)?;
            if track.is_some() {
                lines.extend(lines_of_rotor(op, s));
            }
            tracks.push(track);
        }
        let last = tracks
            .iter()
            .flatten()
            .map(|t| t.profile.last_knot_s())
            .chain(schedule.gusts.iter().map(|g| g.start_s + g.duration_s))
            .fold(0.0, f64::max);
        let duration_s = match schedule.duration_s {
            Some(d) if d.is_finite() && d > 0.0 && d <= MAX_TIME_S => d,
            Some(d) => {
                return err(
                    "duration_s".into(),
                    format!(
                        "must be finite, > 0 and at most {} s, got {}",
                        fmt_num(MAX_TIME_S),
                        fmt_num(d)
                    ),
                );
            }
            None => last + 5.0,
        };
        Ok(Self {
            tracks,
            lines,
            gusts: schedule.gusts.clone(),
            amplitude: schedule.amplitude,
            duration_s,
        })
    }

    /// Highest line frequency over the schedule, Hz: `h · max f` over every line.
    pub fn max_line_freq_hz(&self) -> f64 {
        self.lines
            .iter()
            .filter_map(|l| {
                self.tracks
                    .get(l.rotor)
                    .and_then(Option::as_ref)
                    .map(|t| l.order * t.profile.max_speed_hz())
            })
            .fold(0.0, f64::max)
    }

    /// The six load components of rotor line `line` at time `t_s` (vehicle axes, N and N m).
    pub fn line_load_at(&self, line: &ScheduledLine, t_s: f64) -> [f64; 6] {
        let Some(Some(track)) = self.tracks.get(line.rotor) else {
            return [0.0; 6];
        };
        let f = track.profile.speed_hz(t_s);
        let s = match self.amplitude {
            AmplitudeScaling::Constant if f > 0.0 => 1.0,
            AmplitudeScaling::Constant => 0.0,
            AmplitudeScaling::SpeedSquared => (f / track.reference_speed_hz).powi(2),
        };
        let psi = 2.0 * PI * line.order * track.profile.revolutions(t_s);
        let rot = num_complex::Complex64::from_polar(1.0, psi);
        std::array::from_fn(|c| s * (line.load[c] * rot).re)
    }
}

/// The `1 − cos` pulse's value (0 to 1) at `t_s` (module docs).
pub fn gust_shape(g: &GustSpec, t_s: f64) -> f64 {
    let x = (t_s - g.start_s) / g.duration_s;
    if (0.0..=1.0).contains(&x) {
        0.5 * (1.0 - (2.0 * PI * x).cos())
    } else {
        0.0
    }
}

fn track_of(
    s: &RotorState,
    profile: Option<SpeedProfile>,
    amplitude: AmplitudeScaling,
    op: &OperationSpec,
) -> Result<Option<RotorTrack>, ScheduleError> {
    let profile = match profile {
        Some(p) => p,
        None if s.turning => SpeedProfile::constant(s.speed_hz),
        None => return Ok(None),
    };
    if amplitude == AmplitudeScaling::SpeedSquared && s.speed_hz <= 0.0 {
        let name = op.rotors.get(s.rotor).map_or("", |r| r.name.as_str());
        return err(
            "amplitude".into(),
            format!(
                "speed_squared needs a reference speed > 0, rotor '{name}' has {} Hz",
                fmt_num(s.speed_hz)
            ),
        );
    }
    Ok(Some(RotorTrack {
        profile,
        reference_speed_hz: s.speed_hz,
    }))
}

/// The rotor's lines as if it turned (the frequency-domain lines of its flight state).
fn lines_of_rotor(op: &OperationSpec, s: &RotorState) -> Vec<ScheduledLine> {
    let turning = RotorState {
        turning: true,
        ..s.clone()
    };
    let Some(r) = op.rotors.get(s.rotor) else {
        return Vec::new();
    };
    op.lines_of(std::slice::from_ref(&turning))
        .into_iter()
        .map(|l| ScheduledLine {
            rotor: l.rotor,
            order: match l.harmonic {
                Harmonic::OneP => 1.0,
                Harmonic::BladePassage => f64::from(r.blades),
            },
            load: l.load,
            node: r.node.clone(),
        })
        .collect()
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    /// The azimuth integral of a linear ramp is the closed form `f₀ t + (f₁ − f₀) t²/(2T)`, and the
    /// speed is held outside the knots (1e-12 relative: the quadratic is evaluated exactly).
    #[test]
    fn azimuth_is_the_exact_integral() {
        let p = SpeedProfile::new(&[[1.0, 10.0], [5.0, 2.0]]);
        assert_eq!(p.speed_hz(-3.0), 10.0);
        assert_eq!(p.speed_hz(9.0), 2.0);
        assert!((p.speed_hz(3.0) - 6.0).abs() < 1e-15);
        for t in [0.5_f64, 1.0, 2.5, 5.0, 7.0] {
            let exact = if t <= 1.0 {
                10.0 * t
            } else if t <= 5.0 {
                10.0 + 10.0 * (t - 1.0) - 8.0 * (t - 1.0).powi(2) / 8.0
            } else {
                10.0 + 24.0 + 2.0 * (t - 5.0)
            };
            assert!((p.revolutions(t) - exact).abs() < 1e-12 * exact, "{t}");
        }
    }

    /// Bad knots are refused naming the element: negative speed, non-monotonic time, NaN.
    #[test]
    fn bad_knots_name_the_element() {
        let e = check_knots("rotors[0].speed_hz", &[[0.0, 1.0], [1.0, -2.0]]).unwrap_err();
        assert_eq!(e.path, "rotors[0].speed_hz[1][1]");
        let e = check_knots("p", &[[0.0, 1.0], [0.0, 2.0]]).unwrap_err();
        assert_eq!(e.path, "p[1][0]");
        assert!(e.reason.contains("strictly increasing"));
        let e = check_knots("p", &[[f64::NAN, 1.0]]).unwrap_err();
        assert_eq!(e.path, "p[0][0]");
        assert!(parse_schedule(r#"{"rotors": [], "bogus": 1}"#).is_err());
    }

    /// The `1 − cos` gust is 0 at its ends, 1 at its middle, 0 outside.
    #[test]
    fn gust_shape_is_one_minus_cosine() {
        let g = GustSpec {
            node: "a/b".into(),
            force_n: [0.0, 0.0, 1.0],
            moment_n_m: [0.0; 3],
            start_s: 2.0,
            duration_s: 0.5,
        };
        assert_eq!(gust_shape(&g, 1.0), 0.0);
        assert!(gust_shape(&g, 2.0).abs() < 1e-15);
        assert!((gust_shape(&g, 2.25) - 1.0).abs() < 1e-15);
        assert!((gust_shape(&g, 2.125) - 0.5).abs() < 1e-15);
        assert_eq!(gust_shape(&g, 3.0), 0.0);
    }
}
