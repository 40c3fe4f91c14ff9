//! Comfort scales: ISO 2631-1 Annex C (six overlapping bands) and the paper's three levels.
//!
//! ISO 2631-1:1997 Annex C (public transport, approximate reactions to the overall vibration total
//! value a_v, m/s²); the bands overlap on purpose:
//!
//! | a_v, m/s² | reaction |
//! |---|---|
//! | < 0.315 | not uncomfortable |
//! | 0.315 – 0.63 | a little uncomfortable |
//! | 0.5 – 1 | fairly uncomfortable |
//! | 0.8 – 1.6 | uncomfortable |
//! | 1.25 – 2.5 | very uncomfortable |
//! | > 2 | extremely uncomfortable |
//!
//! Band membership is `lo ≤ a_v < hi` (so 0.315 is "a little uncomfortable", 0.63 only "fairly");
//! "extremely uncomfortable" is `a_v > 2`. In an overlap both reactions are named:
//! "a little uncomfortable to fairly uncomfortable".
//!
//! The paper's levels (its §4): comfortable `a < 0.03 g`, low comfort `0.03 g ≤ a ≤ 0.13 g`,
//! uncomfortable `a > 0.13 g`, with g = 9.80665 m/s² (standard gravity). The paper's Table 1 labels
//! differ from the standard's; see `docs/iso2631.md`.

use serde::{Deserialize, Serialize};

/// Standard gravity, m/s² (ISO 80000-3).
pub const STANDARD_GRAVITY_M_S2: f64 = 9.80665;

/// One of the six reactions of ISO 2631-1 Annex C.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub enum IsoReaction {
    /// a_v < 0.315 m/s².
    NotUncomfortable,
    /// 0.315 ≤ a_v < 0.63 m/s².
    ALittleUncomfortable,
    /// 0.5 ≤ a_v < 1 m/s².
    FairlyUncomfortable,
    /// 0.8 ≤ a_v < 1.6 m/s².
    Uncomfortable,
    /// 1.25 ≤ a_v < 2.5 m/s².
    VeryUncomfortable,
    /// a_v > 2 m/s².
    ExtremelyUncomfortable,
}

impl IsoReaction {
    /// All reactions, mildest first.
    pub const ALL: [IsoReaction; 6] = [
        IsoReaction::NotUncomfortable,
        IsoReaction::ALittleUncomfortable,
        IsoReaction::FairlyUncomfortable,
        IsoReaction::Uncomfortable,
        IsoReaction::VeryUncomfortable,
        IsoReaction::ExtremelyUncomfortable,
    ];

    /// The wording of Annex C.
    pub fn label(self) -> &'static str {
        match self {
            IsoReaction::NotUncomfortable => "not uncomfortable",
            IsoReaction::ALittleUncomfortable => "a little uncomfortable",
            IsoReaction::FairlyUncomfortable => "fairly uncomfortable",
            IsoReaction::Uncomfortable => "uncomfortable",
            IsoReaction::VeryUncomfortable => "very uncomfortable",
            IsoReaction::ExtremelyUncomfortable => "extremely uncomfortable",
        }
    }

    /// Whether `a_v_m_s2` lies in this reaction's band.
    pub fn contains(self, a_v_m_s2: f64) -> bool {
        let a = a_v_m_s2;
        match self {
            IsoReaction::NotUncomfortable => a < 0.315,
            IsoReaction::ALittleUncomfortable => (0.315..0.63).contains(&a),
            IsoReaction::FairlyUncomfortable => (0.5..1.0).contains(&a),
            IsoReaction::Uncomfortable => (0.8..1.6).contains(&a),
            IsoReaction::VeryUncomfortable => (1.25..2.5).contains(&a),
            IsoReaction::ExtremelyUncomfortable => a > 2.0,
        }
    }
}

/// The Annex C rating of an overall value: one reaction, or two where the bands overlap.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct IsoComfort {
    /// The mildest matching reaction.
    pub mildest: IsoReaction,
    /// The most severe matching reaction (equal to `mildest` outside the overlaps).
    pub most_severe: IsoReaction,
}

impl IsoComfort {
    /// Rates `a_v_m_s2` (m/s², comfort factors). Negative or NaN values are rated as the mildest
    /// band only if `< 0.315`; callers pass non-negative finite values.
    pub fn rate(a_v_m_s2: f64) -> IsoComfort {
        let mut matching = IsoReaction::ALL
            .into_iter()
            .filter(|r| r.contains(a_v_m_s2));
        let first = matching.next().unwrap_or(IsoReaction::NotUncomfortable);
        let last = matching.next_back().unwrap_or(first);
        IsoComfort {
            mildest: first,
            most_severe: last,
        }
    }

    /// Whether the value lies in an overlap of two bands.
    pub fn is_overlap(self) -> bool {
        self.mildest != self.most_severe
    }

    /// "fairly uncomfortable", or "a little uncomfortable to fairly uncomfortable" in an overlap.
    pub fn label(self) -> String {
        if self.is_overlap() {
            format!("{} to {}", self.mildest.label(), self.most_severe.label())
        } else {
            self.mildest.label().to_string()
        }
    }
}

/// The paper's three comfort levels.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum PaperLevel {
    /// a < 0.03 g.
    Comfortable,
    /// 0.03 g ≤ a ≤ 0.13 g.
    LowComfort,
    /// a > 0.13 g.
    Uncomfortable,
}

impl PaperLevel {
    /// Rates a weighted acceleration (m/s²).
    pub fn rate(a_m_s2: f64) -> PaperLevel {
        let a_g = a_m_s2 / STANDARD_GRAVITY_M_S2;
        if a_g < 0.03 {
            PaperLevel::Comfortable
        } else if a_g <= 0.13 {
            PaperLevel::LowComfort
        } else {
            PaperLevel::Uncomfortable
        }
    }

    /// The paper's wording.
    pub fn label(self) -> &'static str {
        match self {
            PaperLevel::Comfortable => "comfortable",
            PaperLevel::LowComfort => "low comfort",
            PaperLevel::Uncomfortable => "uncomfortable",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const EPS: f64 = 1e-9;

    /// Annex C edges: just below and just above each band limit gives the published reaction(s).
    #[test]
    fn iso_band_edges() {
        let cases = [
            (0.315 - EPS, "not uncomfortable"),
            (0.315 + EPS, "a little uncomfortable"),
            (0.5 - EPS, "a little uncomfortable"),
            (0.5 + EPS, "a little uncomfortable to fairly uncomfortable"),
            (0.63 - EPS, "a little uncomfortable to fairly uncomfortable"),
            (0.63 + EPS, "fairly uncomfortable"),
            (0.8 - EPS, "fairly uncomfortable"),
            (0.8 + EPS, "fairly uncomfortable to uncomfortable"),
            (1.0 - EPS, "fairly uncomfortable to uncomfortable"),
            (1.0 + EPS, "uncomfortable"),
            (1.25 - EPS, "uncomfortable"),
            (1.25 + EPS, "uncomfortable to very uncomfortable"),
            (1.6 - EPS, "uncomfortable to very uncomfortable"),
            (1.6 + EPS, "very uncomfortable"),
            (2.0 - EPS, "very uncomfortable"),
            (2.0 + EPS, "very uncomfortable to extremely uncomfortable"),
            (2.5 - EPS, "very uncomfortable to extremely uncomfortable"),
            (2.5 + EPS, "extremely uncomfortable"),
            (0.0, "not uncomfortable"),
            (10.0, "extremely uncomfortable"),
        ];
        for (a, label) in cases {
            assert_eq!(IsoComfort::rate(a).label(), label, "a_v = {a}");
        }
    }

    /// Band membership at the exact limits: lower limits inclusive, upper exclusive, "> 2" strict.
    #[test]
    fn iso_exact_limits() {
        assert_eq!(IsoComfort::rate(0.315).label(), "a little uncomfortable");
        assert_eq!(IsoComfort::rate(0.63).label(), "fairly uncomfortable");
        assert_eq!(IsoComfort::rate(2.0).label(), "very uncomfortable");
    }

    /// The paper's levels at 0.03 g and 0.13 g, g = 9.80665 m/s².
    #[test]
    fn paper_level_edges() {
        let g = STANDARD_GRAVITY_M_S2;
        assert_eq!(PaperLevel::rate(0.03 * g - EPS), PaperLevel::Comfortable);
        assert_eq!(PaperLevel::rate(0.03 * g + EPS), PaperLevel::LowComfort);
        assert_eq!(PaperLevel::rate(0.13 * g - EPS), PaperLevel::LowComfort);
        assert_eq!(PaperLevel::rate(0.13 * g + EPS), PaperLevel::Uncomfortable);
        assert_eq!(PaperLevel::rate(0.0), PaperLevel::Comfortable);
    }
}
