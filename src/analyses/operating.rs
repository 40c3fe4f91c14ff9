//! The loads of the operating deflection shape: the hub loads of a flight condition at the
//! frequency of its first 1P line, from every rotor whose line falls at that frequency, summed
//! per node of the assembled system. Two rotors on one hub add (superposition of linear loads);
//! rotors at other speeds do not contribute to a single-frequency shape.

use num_complex::Complex64;

use crate::dynamics::SecondOrderSystem;
use crate::model::VehicleSpec;
use crate::model::operation::Harmonic;

/// Complex 6-component loads at nodes of the assembled system: `(node index, [F; M])`.
pub type NodalLoads = Vec<(usize, [Complex64; 6])>;

/// The hub loads of flight `flight` of `spec`'s operation at the frequency of its first 1P line,
/// summed per node of `system`, and that frequency; `None` when the flight has no 1P line or a
/// rotor's hub is not a node of `system`.
pub fn operating_loads(
    spec: &VehicleSpec,
    system: &SecondOrderSystem,
    flight: usize,
) -> Option<(NodalLoads, f64)> {
    let op = spec.operation_or_default();
    let lines = op.lines(flight);
    let freq_hz = lines
        .iter()
        .find(|l| l.harmonic == Harmonic::OneP)
        .map(|l| l.freq_hz)?;
    let mut loads: NodalLoads = Vec::new();
    for l in lines
        .iter()
        .filter(|l| (l.freq_hz - freq_hz).abs() <= 1e-12 * freq_hz)
    {
        let (c, n) = op.rotors.get(l.rotor)?.node.split_once('/')?;
        let k = system
            .nodes
            .iter()
            .position(|nd| nd.component == c && nd.node == n)?;
        match loads.iter_mut().find(|(j, _)| *j == k) {
            Some((_, sum)) => sum.iter_mut().zip(l.load).for_each(|(s, v)| *s += v),
            None => loads.push((k, l.load)),
        }
    }
    Some((loads, freq_hz))
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::dynamics::assembly::assemble;

    /// Index in `sys.nodes` of the hub `component/node` of `rotor` of `op`.
    fn hub_index(
        sys: &SecondOrderSystem,
        op: &crate::model::operation::OperationSpec,
        rotor: usize,
    ) -> usize {
        let (c, n) = op.rotors[rotor].node.split_once('/').unwrap();
        sys.nodes
            .iter()
            .position(|nd| nd.component == c && nd.node == n)
            .unwrap()
    }

    /// The paper vehicle's first flight condition: four rotors at one speed on four distinct hub
    /// nodes, so the loads are the four 1P lines themselves, each at its rotor's hub node, at the
    /// rotor speed (exact: the lines are passed through).
    #[test]
    fn paper_cruise_loads_are_the_four_one_p_lines_at_their_hubs() {
        let json = include_str!("../../assets/scenarios/paper-uam.json");
        let spec: VehicleSpec = serde_json::from_str(json).unwrap();
        let sys = assemble(&spec).unwrap().system;
        let op = spec.operation_or_default();
        let flight = 0;
        let (loads, f) = operating_loads(&spec, &sys, flight).unwrap();
        let one_p: Vec<_> = op
            .lines(flight)
            .into_iter()
            .filter(|l| l.harmonic == Harmonic::OneP)
            .collect();
        assert!((f - one_p[0].freq_hz).abs() < 1e-12);
        assert_eq!(loads.len(), 4);
        for l in &one_p {
            let k = hub_index(&sys, &op, l.rotor);
            let (_, got) = loads.iter().find(|(j, _)| *j == k).unwrap();
            assert_eq!(*got, l.load);
        }
    }

    /// Two rotors on one hub add: the paper vehicle with its first rotor's node given to the
    /// second rotor has three loaded nodes, and the shared one carries the sum of both lines.
    #[test]
    fn rotors_on_one_hub_add() {
        let json = include_str!("../../assets/scenarios/paper-uam.json");
        let mut spec: VehicleSpec = serde_json::from_str(json).unwrap();
        let sys = assemble(&spec).unwrap().system;
        let mut op = spec.operation_or_default();
        op.rotors[1].node = op.rotors[0].node.clone();
        spec.operation = Some(op.clone());
        let (loads, _) = operating_loads(&spec, &sys, 0).unwrap();
        assert_eq!(loads.len(), 3);
        let lines = op.lines(0);
        let on_first: Vec<_> = lines
            .iter()
            .filter(|l| l.harmonic == Harmonic::OneP && l.rotor <= 1)
            .collect();
        let want: [Complex64; 6] =
            std::array::from_fn(|i| on_first.iter().map(|l| l.load[i]).sum());
        let k = hub_index(&sys, &op, 0);
        let (_, got) = loads.iter().find(|(j, _)| *j == k).unwrap();
        for i in 0..6 {
            assert!((got[i] - want[i]).norm() <= 1e-12 * (1.0 + want[i].norm()));
        }
    }
}
