//! Teaching notes behind the (?) buttons, written for a student.

use eframe::egui;

/// A concept with an explanation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Topic {
    /// Frequency weighting.
    Weighting,
    /// Resonance and modes.
    Modes,
    /// The comfort scale.
    ComfortScale,
    /// Beating of engines out of sync.
    Beating,
    /// Seat vs floor.
    SeatFloor,
    /// The occupant model.
    Occupant,
    /// The seat.
    Seat,
    /// The cushion.
    Cushion,
    /// Engine loads.
    Engines,
    /// Flight condition.
    Flight,
    /// Wings and airframe.
    Structure,
    /// Measured records.
    Measured,
}

impl Topic {
    /// Title and text.
    pub fn text(self) -> (&'static str, &'static str) {
        match self {
            Topic::Weighting => (
                "Frequency weighting",
                "People do not feel all frequencies alike. Seated, we are most sensitive to \
                 vertical vibration between about 4 and 8 Hz (the abdomen and spine resonate there) \
                 and to fore-aft and lateral vibration between 1 and 2 Hz. ISO 2631-1 turns this \
                 into filters: Wk for vertical, Wd for horizontal at the seat. The measured \
                 acceleration is passed through the filter and only then averaged (RMS), so a \
                 100 Hz buzz counts far less than the same amplitude at 5 Hz.",
            ),
            Topic::Modes => (
                "Resonance and modes",
                "Every structure has natural frequencies at which it likes to vibrate, each with a \
                 shape (a mode): the wings flapping together, the tail boom bending, the pilot \
                 bouncing on the cushion. When an engine pushes at a frequency close to one of \
                 them, a small force makes a large motion (resonance); damping limits how large. \
                 The peaks of the response plot sit at the modes; the mode table says which part \
                 of the vehicle moves most in each.",
            ),
            Topic::ComfortScale => (
                "The comfort scale",
                "ISO 2631-1 Annex C gives approximate reactions to the overall weighted \
                 acceleration a_v in public transport: below 0.315 m/s² not uncomfortable, \
                 0.315-0.63 a little uncomfortable, 0.5-1 fairly uncomfortable, 0.8-1.6 \
                 uncomfortable, 1.25-2.5 very uncomfortable, above 2 extremely uncomfortable. The \
                 bands overlap on purpose: people differ. The paper uses three levels: comfortable \
                 below 0.03 g (0.29 m/s²), low comfort up to 0.13 g, uncomfortable above.",
            ),
            Topic::Beating => (
                "Beating",
                "Two engines at slightly different speeds (say 10.0 and 10.2 Hz) add up to a \
                 vibration whose amplitude swells and fades 0.2 times a second: beating. Averaged \
                 over a long ride, the mean square is simply the sum of the two (a_w does not \
                 depend on their phase), but the loudest second is much worse than the average. \
                 The running RMS and the MTVV (its maximum) show what the occupant feels at the \
                 peaks of the beat.",
            ),
            Topic::SeatFloor => (
                "Seat vs floor",
                "The seat and cushion are a filter between the floor and the body: below their \
                 resonance they pass the floor's motion unchanged, near it they amplify it, above \
                 it they isolate. The ratio seat/floor (the transmissibility) tells whether a \
                 seat helps at the engine frequency; its weighted RMS ratio is the SEAT value \
                 (ISO 10326-1): below 1 the seat helps, above 1 it makes things worse.",
            ),
            Topic::Occupant => (
                "The occupant",
                "A seated person is not a rigid mass: pelvis, viscera, chest and head move on \
                 each other through soft tissue. The Wan-Schimmels model (the paper's Table 3) \
                 captures this with four masses on springs and dampers; it resonates near 4-6 Hz \
                 like real people. Switching to a rigid mass shows how much the body itself \
                 changes the seat response (the paper's Fig. 8 comparison).",
            ),
            Topic::Seat => (
                "The seat",
                "The seat's frame and suspension: a mass on a spring and damper above the floor. \
                 A softer spring lowers the seat's resonance and isolates more at the engine \
                 frequency, but lets the occupant bounce more at low frequency; more damping \
                 flattens the resonance peak but passes more high-frequency vibration.",
            ),
            Topic::Cushion => (
                "The cushion",
                "The cushion sits between seat and occupant. Its stiffness and damping move and \
                 damp the body's bounce mode. The topology says how it is combined with the \
                 occupant's own pelvis-tissue spring: in series (the paper's reading), replacing \
                 it, or in parallel; the choice moves the seat mode between about 2.1 and 2.5 Hz.",
            ),
            Topic::Engines => (
                "Engine loads",
                "Each rotor pushes with a small vibratory thrust once per revolution (1P: mass \
                 imbalance and the uneven inflow in edgewise flight), and N_b times per revolution \
                 (blade passage). The paper assumes 10 % of the static thrust, 160 N at 10 Hz. \
                 Engines in sync add their responses with their phases; engines at different \
                 speeds add in mean square and beat.",
            ),
            Topic::Flight => (
                "Flight condition",
                "The thrust vector tilts with the nacelles: 10° above the forward axis in cruise, \
                 45° in the transition from hover. The same vibratory thrust then shakes the \
                 vehicle more fore-aft (cruise) or more vertically (transition), which the body \
                 weights differently.",
            ),
            Topic::Structure => (
                "Wings and airframe",
                "The wings are beams carrying the engines; their bending stiffness EI and mass \
                 set the wing modes near the engine frequency. The airframe is a modal model: its \
                 elastic modes with a damping ratio each. Stiffer wings move their modes up and \
                 away from 10 Hz; more damping lowers every peak.",
            ),
            Topic::Measured => (
                "Measured records",
                "Drop a CSV of accelerometer data (time in s and ax, ay, az in m/s²) onto the page: \
                 it is rated like the model (ISO 2631-1 weighting, RMS, MTVV, VDV) so that a \
                 flight test can be put next to the prediction. A universal file (.unv) may hold \
                 such a record, or a measured FRF or transmissibility (dataset 58): that one is \
                 drawn over the model's response from the input to the output you choose. FRAC \
                 (frequency response assurance criterion) is 1 when the two curves have the same \
                 shape, peaks and phase included, and falls towards 0 as a resonance moves.",
            ),
        }
    }
}

thread_local! {
    static OPEN: std::cell::Cell<Option<Topic>> = const { std::cell::Cell::new(None) };
}

/// A small "(?)" button that opens the topic's note.
pub fn button(ui: &mut egui::Ui, topic: Topic) {
    let (title, _) = topic.text();
    if ui
        .small_button("(?)")
        .on_hover_text(format!("what is this? — {title}"))
        .clicked()
    {
        OPEN.with(|o| o.set(Some(topic)));
    }
}

/// The open note, as a window (call once per frame).
pub fn window(ctx: &egui::Context) {
    let Some(topic) = OPEN.with(std::cell::Cell::get) else {
        return;
    };
    let (title, text) = topic.text();
    let mut open = true;
    egui::Window::new(title)
        .open(&mut open)
        .collapsible(false)
        .default_width(380.0)
        .show(ctx, |ui| {
            ui.label(text);
        });
    if !open {
        OPEN.with(|o| o.set(None));
    }
}

/// Opens a topic (from the Help menu).
pub fn open(topic: Topic) {
    OPEN.with(|o| o.set(Some(topic)));
}
