//! The checks of a variable table (spec 2.4.7, the FMI 3.0 rules the layer
//! supports): value references in their groups, unique names and references,
//! legal causality/variability/initial combinations, units and enumerations
//! declared, start values that fit, clocks the layer can run, and the
//! FMI-LS-BUS network terminals ([`FmuDescription::bus_terminals`]: members
//! that exist with the types, causalities, clocks and MIME type the layered
//! standard asks for). [`validated`] is the one way from an
//! [`FmuDescription`] to a [`ModelInfo`].

use std::collections::{HashMap, HashSet};

use model_description as md;

use crate::core::table::{BUS_NOTIFICATION_MEMBER, CAN_MIME_TYPE};
use crate::core::table::{
    BusTerminal, Causality, ClockSpec, FmuDescription, Initial, IntervalVariability, ModelInfo,
    Start, VarType, Variability, Variable, rows_with_time,
};

/// Errors found when validating a table.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TableError {
    #[error("duplicate value reference {vr}: {first:?} and {second:?}")]
    DuplicateValueReference {
        vr: u32,
        first: String,
        second: String,
    },
    #[error("duplicate variable name {0:?}")]
    DuplicateName(String),
    #[error(
        "variable {name:?}: value reference {vr} outside its group {group} (1xxx clocks, 2xxx inputs, 3xxx outputs, 4xxx parameters, 5xxx locals)"
    )]
    WrongGroup {
        name: String,
        vr: u32,
        group: &'static str,
    },
    #[error("variable {name:?}: {reason}")]
    Invalid { name: String, reason: String },
    #[error("rendering the model description failed: {0}")]
    Render(String),
    /// An FMI-LS-BUS network terminal ([`FmuDescription::bus_terminals`])
    /// that the layered standard does not allow.
    #[error("bus terminal {terminal:?}: {reason}")]
    BusTerminal { terminal: String, reason: String },
}

fn invalid(v: &Variable, reason: impl Into<String>) -> TableError {
    TableError::Invalid {
        name: v.name.clone(),
        reason: reason.into(),
    }
}

/// Checks the table and builds its lookups: a [`ModelInfo`] without a model
/// description (`xml` and `instantiation_token` empty; the FMI 3.0 front end's
/// `ModelInfo::build` renders them).
pub fn validated(description: FmuDescription) -> Result<ModelInfo, TableError> {
    let variables = rows_with_time(&description);
    validate(&description, &variables)?;
    Ok(ModelInfo::indexed(description, variables))
}

/// The value-reference group of a variable: its name and range.
fn group_of(v: &Variable) -> (&'static str, std::ops::RangeInclusive<u32>) {
    if matches!(v.ty, VarType::Clock(_)) {
        return ("clocks 1xxx", 1000..=1999);
    }
    match v.causality {
        Causality::Independent => ("independent 0", 0..=0),
        Causality::Input => ("inputs 2xxx", 2000..=2999),
        Causality::Output => ("outputs 3xxx", 3000..=3999),
        Causality::Parameter | Causality::CalculatedParameter | Causality::StructuralParameter => {
            ("parameters 4xxx", 4000..=4999)
        }
        Causality::Local => ("locals 5xxx", 5000..=5999),
    }
}

/// Every check of the table `vars` (`time` included) of `d`.
fn validate(d: &FmuDescription, vars: &[Variable]) -> Result<(), TableError> {
    if d.model_identifier.is_empty()
        || !d
            .model_identifier
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '_')
    {
        return Err(TableError::Invalid {
            name: d.model_identifier.clone(),
            reason: "modelIdentifier must be a non-empty C identifier".into(),
        });
    }
    let mut by_vr: HashMap<u32, &Variable> = HashMap::new();
    let mut names = HashSet::new();
    for v in vars {
        if let Some(first) = by_vr.insert(v.value_reference, v) {
            return Err(TableError::DuplicateValueReference {
                vr: v.value_reference,
                first: first.name.clone(),
                second: v.name.clone(),
            });
        }
        if v.name.is_empty() || !names.insert(v.name.as_str()) {
            return Err(TableError::DuplicateName(v.name.clone()));
        }
    }
    let units: HashSet<&str> = d.units.iter().map(|u| u.name.as_str()).collect();
    let enums: HashMap<&str, &md::EnumerationType> = d
        .type_definitions
        .iter()
        .filter_map(|t| match t {
            md::TypeDefinition::EnumerationType(e) => Some((e.name.as_str(), e)),
            _ => None,
        })
        .collect();
    let independents = vars
        .iter()
        .filter(|v| v.causality == Causality::Independent)
        .count();
    if independents != 1 {
        return Err(TableError::Invalid {
            name: "time".into(),
            reason: format!("exactly one independent variable required, found {independents}"),
        });
    }
    for v in vars {
        let (group, range) = group_of(v);
        if !range.contains(&v.value_reference) {
            return Err(TableError::WrongGroup {
                name: v.name.clone(),
                vr: v.value_reference,
                group,
            });
        }
        legal_combination(v)?;
        if let Some(eu) = &v.element_units {
            if eu.len() != v.element_count()
                || !matches!(v.ty, VarType::Float64)
                || v.unit.is_some()
            {
                return Err(invalid(
                    v,
                    "element_units needs a Float64 array without unit, one unit per element",
                ));
            }
            if let Some(u) = eu.iter().find(|u| !units.contains(u.as_str())) {
                return Err(invalid(v, format!("unit {u:?} is not in UnitDefinitions")));
            }
        }
        if let Some(deps) = &v.dependencies {
            if v.causality != Causality::Output {
                return Err(invalid(v, "only outputs declare dependencies"));
            }
            if let Some(d) = deps.iter().find(|d| {
                !by_vr
                    .get(d)
                    .is_some_and(|x| x.causality == Causality::Input && x.clock_spec().is_none())
            }) {
                return Err(invalid(
                    v,
                    format!("dependencies refer to {d}, which is not an input variable"),
                ));
            }
        }
        if let Some(u) = &v.unit {
            if !units.contains(u.as_str()) {
                return Err(invalid(v, format!("unit {u:?} is not in UnitDefinitions")));
            }
            if !matches!(v.ty, VarType::Float64) {
                return Err(invalid(v, "only Float64 variables carry a unit"));
            }
        }
        if v.dimensions.contains(&0) {
            return Err(invalid(v, "array dimensions must be at least 1"));
        }
        if let VarType::Enumeration(t) = &v.ty {
            let Some(e) = enums.get(t.as_str()) else {
                return Err(invalid(
                    v,
                    format!("declaredType {t:?} is not an EnumerationType"),
                ));
            };
            if let Some(Start::Int64(s)) = &v.start
                && let Some(bad) = s.iter().find(|x| !e.items.iter().any(|i| i.value == **x))
            {
                return Err(invalid(v, format!("start {bad} is not an item of {t:?}")));
            }
        }
        for c in &v.clocks {
            match by_vr.get(c) {
                Some(cv) if matches!(cv.ty, VarType::Clock(_)) => {}
                _ => {
                    return Err(invalid(
                        v,
                        format!("clocks= refers to {c}, which is not a Clock"),
                    ));
                }
            }
        }
        if !v.clocks.is_empty() && !matches!(v.variability, Variability::Discrete) {
            return Err(invalid(v, "clocked variables must be discrete"));
        }
        if let Some(p) = v.previous
            && (v.clocks.is_empty() || !by_vr.contains_key(&p))
        {
            return Err(invalid(
                v,
                "previous= needs a clocked variable and an existing value reference",
            ));
        }
        if let Some(c) = v.clock_spec() {
            if !v.dimensions.is_empty() || v.start.is_some() || !v.clocks.is_empty() {
                return Err(invalid(v, "a Clock is a scalar without start or clocks"));
            }
            check_clock(v, c, &by_vr)?;
            continue;
        }
        let needs_start = v.causality == Causality::Input
            || matches!(
                v.effective_initial(),
                Some(Initial::Exact | Initial::Approx)
            );
        match &v.start {
            Some(s) => {
                if !s.fits(&v.ty) {
                    return Err(invalid(
                        v,
                        format!("start values do not fit type {}", v.ty.name()),
                    ));
                }
                if s.len() != v.element_count() {
                    return Err(invalid(
                        v,
                        format!(
                            "{} start values for {} elements",
                            s.len(),
                            v.element_count()
                        ),
                    ));
                }
                if v.effective_initial() == Some(Initial::Calculated) {
                    return Err(invalid(v, "initial=calculated must not have a start value"));
                }
                if let Start::Float64(x) = s
                    && let Some(bad) = x.iter().find(|x| {
                        !x.is_finite()
                            || v.min.is_some_and(|m| **x < m)
                            || v.max.is_some_and(|m| **x > m)
                    })
                {
                    return Err(invalid(
                        v,
                        format!("start {bad} is not finite or out of range"),
                    ));
                }
                if let (
                    Start::Binary(b),
                    VarType::Binary {
                        max_size: Some(m), ..
                    },
                ) = (s, &v.ty)
                    && b.iter().any(|x| x.len() > *m)
                {
                    return Err(invalid(v, "binary start longer than maxSize"));
                }
            }
            None if needs_start => return Err(invalid(v, "a start value is required")),
            None => {}
        }
    }
    check_bus_terminals(&d.bus_terminals, vars)
}

/// The FMI-LS-BUS 1.0 rules of the network terminals (§4.3 "Variables",
/// §4.4.1 "Bus Terminal"): one terminal per network (distinct, non-empty
/// names); Event Mode (`hasEventMode`, which the layer declares when the table
/// has clocks); `Rx_Data` a Binary input and `Tx_Data` a Binary output, each
/// scalar, of the CAN 1.0.0 MIME type and clocked by exactly its terminal's
/// clock; `Rx_Clock` a triggered input clock; `Tx_Clock` a triggered output
/// clock or a time-based input clock; the bus notification parameter
/// (member `BusNotifications`) a scalar Boolean fixed parameter (the CAN
/// section's "Bus Notification Parameter"); no variable in two terminals (or
/// twice in one).
fn check_bus_terminals(terminals: &[BusTerminal], vars: &[Variable]) -> Result<(), TableError> {
    if terminals.is_empty() {
        return Ok(());
    }
    let by_name: HashMap<&str, &Variable> = vars.iter().map(|v| (v.name.as_str(), v)).collect();
    let has_event_mode = vars.iter().any(|v| v.clock_spec().is_some());
    // variable name -> (terminal, member) of its first use
    let mut used: HashMap<&str, (&str, &str)> = HashMap::new();
    let mut names = HashSet::new();
    for t in terminals {
        let fail = |reason: String| TableError::BusTerminal {
            terminal: t.name.clone(),
            reason,
        };
        if t.name.is_empty() {
            return Err(fail("the terminal needs a name (the network's)".into()));
        }
        if !names.insert(t.name.as_str()) {
            return Err(fail("two terminals of this name: one per network".into()));
        }
        if !has_event_mode {
            return Err(fail(
                "a bus terminal needs Event Mode (hasEventMode = true), but the table declares no clock"
                    .into(),
            ));
        }
        let mut members: Vec<(&str, &str)> = t.members().to_vec();
        if let Some(n) = &t.bus_notification {
            members.push((BUS_NOTIFICATION_MEMBER, n.as_str()));
        }
        let mut found: HashMap<&str, &Variable> = HashMap::new();
        for &(member, name) in &members {
            let Some(v) = by_name.get(name) else {
                return Err(fail(format!("member {member}: no variable named {name:?}")));
            };
            if let Some((t0, m0)) = used.insert(name, (t.name.as_str(), member)) {
                return Err(fail(format!(
                    "member {member}: variable {name:?} is already member {m0} of terminal {t0:?} \
                     (a variable belongs to one terminal, once)"
                )));
            }
            found.insert(member, v);
        }
        let member = |m: &str| {
            found
                .get(m)
                .copied()
                .ok_or_else(|| fail(format!("no member {m}")))
        };
        let rx_clock = member("Rx_Clock")?;
        let tx_clock = member("Tx_Clock")?;
        let wrong = |m: &str, v: &Variable, want: &str| {
            fail(format!(
                "member {m}: {:?} is {} {} (causality {}), it must be {want}",
                v.name,
                v.ty.name(),
                if v.dimensions.is_empty() {
                    "scalar"
                } else {
                    "array"
                },
                causality_attribute(v.causality)
            ))
        };
        match rx_clock.clock_spec() {
            Some(c)
                if rx_clock.causality == Causality::Input
                    && c.interval_variability == IntervalVariability::Triggered => {}
            _ => return Err(wrong("Rx_Clock", rx_clock, "a triggered input Clock")),
        }
        match tx_clock.clock_spec() {
            Some(c)
                if (tx_clock.causality == Causality::Output
                    && c.interval_variability == IntervalVariability::Triggered)
                    || (tx_clock.causality == Causality::Input && c.is_periodic()) => {}
            _ => {
                return Err(wrong(
                    "Tx_Clock",
                    tx_clock,
                    "a triggered output Clock or a time-based input Clock",
                ));
            }
        }
        for (m, causality, clock) in [
            ("Rx_Data", Causality::Input, rx_clock),
            ("Tx_Data", Causality::Output, tx_clock),
        ] {
            let v = member(m)?;
            let want = format!("a scalar Binary {}", causality_attribute(causality));
            let VarType::Binary { mime_type, .. } = &v.ty else {
                return Err(wrong(m, v, &want));
            };
            if v.causality != causality || !v.dimensions.is_empty() {
                return Err(wrong(m, v, &want));
            }
            if mime_type.as_deref() != Some(CAN_MIME_TYPE) {
                return Err(fail(format!(
                    "member {m}: {:?} has mimeType {mime_type:?}, it must be {CAN_MIME_TYPE:?}",
                    v.name
                )));
            }
            if v.clocks != [clock.value_reference] {
                return Err(fail(format!(
                    "member {m}: {:?} is clocked by {:?}, it must be clocked by {:?} ({}) alone",
                    v.name, v.clocks, clock.name, clock.value_reference
                )));
            }
        }
        if let Some(v) = found.get(BUS_NOTIFICATION_MEMBER).copied()
            && (v.ty != VarType::Boolean
                || v.causality != Causality::Parameter
                || v.variability != Variability::Fixed
                || !v.dimensions.is_empty())
        {
            return Err(wrong(
                BUS_NOTIFICATION_MEMBER,
                v,
                "a scalar Boolean parameter of variability fixed",
            ));
        }
    }
    Ok(())
}

/// The `causality` attribute's value in the XML.
fn causality_attribute(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::StructuralParameter => "structuralParameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
        Causality::Independent => "independent",
    }
}

/// The clock attributes the layer supports (spec 2.4.7.4, 2.2.8).
fn check_clock(
    v: &Variable,
    c: &ClockSpec,
    by_vr: &HashMap<u32, &Variable>,
) -> Result<(), TableError> {
    use IntervalVariability as I;
    match (v.causality, c.interval_variability) {
        (Causality::Input, I::Constant) => {
            if !c.interval_decimal.is_some_and(|x| x.is_finite() && x > 0.0) {
                return Err(invalid(v, "a constant clock needs intervalDecimal > 0"));
            }
        }
        (Causality::Input, I::Fixed) => match (c.interval_decimal, c.interval_parameter) {
            (Some(x), None) if x.is_finite() && x > 0.0 => {}
            (None, Some(p)) => match by_vr.get(&p) {
                Some(pv)
                    if pv.ty == VarType::Float64
                        && pv.causality == Causality::Parameter
                        && pv.variability == Variability::Fixed
                        && pv.dimensions.is_empty() => {}
                _ => {
                    return Err(invalid(
                        v,
                        format!("interval parameter {p} must be a scalar fixed Float64 parameter"),
                    ));
                }
            },
            _ => {
                return Err(invalid(
                    v,
                    "a fixed clock needs either intervalDecimal > 0 or an interval parameter",
                ));
            }
        },
        (Causality::Input | Causality::Output, I::Triggered) => {
            if c.interval_decimal.is_some() || c.interval_parameter.is_some() {
                return Err(invalid(v, "a triggered clock has no interval"));
            }
        }
        (cz, iv) => {
            return Err(invalid(
                v,
                format!(
                    "clocks with causality {cz} and intervalVariability {iv:?} are not supported"
                ),
            ));
        }
    }
    if v.variability != Variability::Discrete {
        return Err(invalid(v, "clocks have variability discrete"));
    }
    if !(c.shift_decimal.is_finite() && c.shift_decimal >= 0.0) {
        return Err(invalid(v, "shiftDecimal must be finite and >= 0"));
    }
    if c.resolution == Some(0) {
        return Err(invalid(v, "resolution must be > 0"));
    }
    Ok(())
}

/// Legal causality/variability/initial combinations (spec 2.4.7.4-5, the table of
/// combinations; as checked by fmpy's validation).
fn legal_combination(v: &Variable) -> Result<(), TableError> {
    use Causality as C;
    use Variability as V;
    if matches!(v.ty, VarType::Clock(_)) {
        return Ok(());
    }
    let i = v.effective_initial();
    let ok = match (v.causality, v.variability, i) {
        (C::Parameter | C::StructuralParameter, V::Fixed | V::Tunable, Some(Initial::Exact)) => {
            true
        }
        (
            C::CalculatedParameter,
            V::Fixed | V::Tunable,
            Some(Initial::Calculated | Initial::Approx),
        ) => true,
        (C::Input, V::Discrete | V::Continuous, Some(Initial::Exact)) => true,
        (C::Output, V::Constant, Some(Initial::Exact)) => true,
        (C::Output, V::Discrete | V::Continuous, Some(_)) => true,
        (C::Local, V::Constant, Some(Initial::Exact)) => true,
        (C::Local, V::Fixed | V::Tunable, Some(Initial::Calculated | Initial::Approx)) => true,
        (C::Local, V::Discrete | V::Continuous, Some(_)) => true,
        (C::Independent, V::Continuous, None) => v.ty == VarType::Float64,
        _ => false,
    };
    if !ok {
        return Err(invalid(
            v,
            format!(
                "illegal combination causality={} variability={:?} initial={i:?}",
                v.causality, v.variability
            ),
        ));
    }
    if v.variability == V::Continuous && v.ty != VarType::Float64 {
        return Err(invalid(v, "only Float64 variables can be continuous"));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A valid table with one CAN terminal: VR 1001/1002 the clocks, 2001
    /// Rx_Data, 3001 Tx_Data, 4001 BusNotification.
    fn bus_table() -> FmuDescription {
        let mut d = FmuDescription::new("Bus", "Bus");
        d.variables = vec![
            Variable::clock("CAN.Rx_Clock", 1001, ClockSpec::triggered()),
            Variable::clock("CAN.Tx_Clock", 1002, ClockSpec::triggered()).output(),
            Variable::binary("CAN.Rx_Data", 2001, Some(CAN_MIME_TYPE), None)
                .input()
                .discrete()
                .clocked_by(&[1001])
                .start(Start::Binary(vec![vec![]])),
            Variable::binary("CAN.Tx_Data", 3001, Some(CAN_MIME_TYPE), None)
                .output()
                .discrete()
                .clocked_by(&[1002]),
            Variable::boolean("CAN.BusNotification", 4001)
                .parameter()
                .start(Start::Boolean(vec![false])),
            Variable::float64("period", 4002)
                .parameter()
                .start_f64(&[0.01]),
            Variable::clock("tick", 1003, ClockSpec::fixed_from_parameter(4002)),
            Variable::binary("other", 2002, None, None)
                .input()
                .discrete()
                .start(Start::Binary(vec![vec![]])),
        ];
        d.bus_terminals = vec![BusTerminal {
            name: "CAN".into(),
            description: None,
            rx_data: "CAN.Rx_Data".into(),
            rx_clock: "CAN.Rx_Clock".into(),
            tx_data: "CAN.Tx_Data".into(),
            tx_clock: "CAN.Tx_Clock".into(),
            bus_notification: Some("CAN.BusNotification".into()),
        }];
        d
    }

    /// The reason of the bus-terminal refusal of `d` (panics on any other
    /// outcome).
    fn refusal(d: FmuDescription) -> String {
        match validated(d) {
            Err(TableError::BusTerminal { terminal, reason }) => {
                assert_eq!(terminal, "CAN");
                reason
            }
            other => panic!("expected a bus-terminal refusal, got {other:?}"),
        }
    }

    fn var<'a>(d: &'a mut FmuDescription, name: &str) -> &'a mut Variable {
        d.variables
            .iter_mut()
            .find(|v| v.name == name)
            .expect("variable")
    }

    #[test]
    fn a_valid_terminal_is_accepted_also_without_configuration_and_with_a_time_based_tx_clock() {
        validated(bus_table()).expect("valid");
        let mut d = bus_table();
        d.bus_terminals[0].bus_notification = None;
        validated(d).expect("no configuration terminal");
        // Tx_Clock a time-based input clock (§4.3.1.1)
        let mut d = bus_table();
        let tx = var(&mut d, "CAN.Tx_Clock");
        *tx = Variable::clock("CAN.Tx_Clock", 1002, ClockSpec::constant(0.001));
        validated(d).expect("time-based input Tx_Clock");
    }

    #[test]
    fn a_missing_member_variable_is_refused_by_name() {
        for (set, name) in [
            (0, "CAN.Rx_Datum"),
            (1, "CAN.Rx_Clk"),
            (2, "CAN.TxData"),
            (3, "CAN.Tx_Clk"),
            (4, "CAN.Notification"),
        ] {
            let mut d = bus_table();
            let t = &mut d.bus_terminals[0];
            match set {
                0 => t.rx_data = name.into(),
                1 => t.rx_clock = name.into(),
                2 => t.tx_data = name.into(),
                3 => t.tx_clock = name.into(),
                _ => t.bus_notification = Some(name.into()),
            }
            let r = refusal(d);
            assert!(r.contains(&format!("no variable named {name:?}")), "{r}");
        }
    }

    #[test]
    fn rx_data_must_be_a_scalar_binary_input() {
        let mut d = bus_table();
        d.bus_terminals[0].rx_data = "other".into();
        // Binary input, but unclocked and without the MIME type
        let r = refusal(d);
        assert!(
            r.contains("member Rx_Data") && r.contains("mimeType None"),
            "{r}"
        );
        let mut d = bus_table();
        d.bus_terminals[0].rx_data = "period".into();
        let r = refusal(d);
        assert!(r.contains("it must be a scalar Binary input"), "{r}");
        let mut d = bus_table();
        d.bus_terminals[0].rx_data = "CAN.Tx_Data".into();
        d.bus_terminals[0].tx_data = "CAN.Rx_Data".into();
        let r = refusal(d);
        assert!(
            r.contains("member Rx_Data") && r.contains("it must be a scalar Binary input"),
            "{r}"
        );
    }

    #[test]
    fn tx_data_must_be_a_scalar_binary_output() {
        let mut d = bus_table();
        let tx = var(&mut d, "CAN.Tx_Data");
        *tx = Variable::binary("CAN.Tx_Data", 5001, Some(CAN_MIME_TYPE), None)
            .local()
            .discrete()
            .clocked_by(&[1002]);
        let r = refusal(d);
        assert!(
            r.contains("member Tx_Data") && r.contains("it must be a scalar Binary output"),
            "{r}"
        );
        let mut d = bus_table();
        let tx = var(&mut d, "CAN.Tx_Data");
        tx.dimensions = vec![2];
        let r = refusal(d);
        assert!(r.contains("is Binary array"), "{r}");
    }

    #[test]
    fn the_data_members_need_the_can_mime_type() {
        for (name, mime) in [
            ("CAN.Rx_Data", None),
            ("CAN.Tx_Data", Some("application/octet-stream")),
            (
                "CAN.Tx_Data",
                Some("application/org.fmi-standard.fmi-ls-bus.can; version=\"1.0.0-rc.1\""),
            ),
        ] {
            let mut d = bus_table();
            if let VarType::Binary { mime_type, .. } = &mut var(&mut d, name).ty {
                *mime_type = mime.map(str::to_string);
            }
            let r = refusal(d);
            assert!(
                r.contains(&format!(
                    "{name:?} has mimeType {mime:?}, it must be {CAN_MIME_TYPE:?}"
                )),
                "{r}"
            );
        }
    }

    #[test]
    fn the_data_members_must_be_clocked_by_their_clock_alone() {
        for (name, clocks) in [
            ("CAN.Rx_Data", vec![1002]),
            ("CAN.Rx_Data", vec![1001, 1003]),
            ("CAN.Tx_Data", vec![1001]),
        ] {
            let mut d = bus_table();
            var(&mut d, name).clocks = clocks.clone();
            let r = refusal(d);
            assert!(
                r.contains(&format!("{name:?} is clocked by {clocks:?}")) && r.contains("alone"),
                "{r}"
            );
        }
        let mut d = bus_table();
        var(&mut d, "CAN.Tx_Data").clocks.clear();
        let r = refusal(d);
        assert!(r.contains("is clocked by []"), "{r}");
    }

    #[test]
    fn rx_clock_must_be_a_triggered_input_clock() {
        let mut d = bus_table();
        d.bus_terminals[0].rx_clock = "tick".into();
        var(&mut d, "CAN.Rx_Data").clocks = vec![1003];
        let r = refusal(d);
        assert!(r.contains("it must be a triggered input Clock"), "{r}");
        let mut d = bus_table();
        d.bus_terminals[0].rx_clock = "CAN.Tx_Clock".into();
        d.bus_terminals[0].tx_clock = "CAN.Rx_Clock".into();
        let r = refusal(d);
        assert!(
            r.contains("member Rx_Clock") && r.contains("causality output"),
            "{r}"
        );
        let mut d = bus_table();
        d.bus_terminals[0].rx_clock = "period".into();
        let r = refusal(d);
        assert!(r.contains("\"period\" is Float64 scalar"), "{r}");
    }

    #[test]
    fn tx_clock_must_be_a_triggered_output_or_time_based_input_clock() {
        // a triggered input clock is neither
        let mut d = bus_table();
        let tx = var(&mut d, "CAN.Tx_Clock");
        *tx = Variable::clock("CAN.Tx_Clock", 1002, ClockSpec::triggered());
        let r = refusal(d);
        assert!(
            r.contains("member Tx_Clock")
                && r.contains("a triggered output Clock or a time-based input Clock"),
            "{r}"
        );
        let mut d = bus_table();
        d.bus_terminals[0].tx_clock = "other".into();
        let r = refusal(d);
        assert!(
            r.contains("member Tx_Clock") && r.contains("is Binary"),
            "{r}"
        );
    }

    #[test]
    fn bus_notification_must_be_a_boolean_parameter() {
        let mut d = bus_table();
        d.bus_terminals[0].bus_notification = Some("period".into());
        let r = refusal(d);
        assert!(
            r.contains("member BusNotifications") && r.contains("a scalar Boolean parameter"),
            "{r}"
        );
        let mut d = bus_table();
        d.variables.push(
            Variable::boolean("flag", 2003)
                .input()
                .discrete()
                .start(Start::Boolean(vec![false])),
        );
        d.bus_terminals[0].bus_notification = Some("flag".into());
        let r = refusal(d);
        assert!(r.contains("causality input"), "{r}");
        // tunable: the standard's parameter is fixed
        let mut d = bus_table();
        var(&mut d, "CAN.BusNotification").variability = Variability::Tunable;
        let r = refusal(d);
        assert!(r.contains("of variability fixed"), "{r}");
    }

    #[test]
    fn no_variable_in_two_terminals_or_twice_in_one() {
        let mut d = bus_table();
        let mut second = d.bus_terminals[0].clone();
        second.name = "CAN2".into();
        second.bus_notification = None;
        d.bus_terminals.push(second);
        match validated(d) {
            Err(TableError::BusTerminal { terminal, reason }) => {
                assert_eq!(terminal, "CAN2");
                assert!(
                    reason.contains("member Rx_Clock: variable \"CAN.Rx_Clock\" is already member Rx_Clock of terminal \"CAN\""),
                    "{reason}"
                );
            }
            other => panic!("{other:?}"),
        }
        let mut d = bus_table();
        d.bus_terminals[0].bus_notification = Some("CAN.Rx_Data".into());
        let r = refusal(d);
        assert!(
            r.contains(
                "member BusNotifications: variable \"CAN.Rx_Data\" is already member Rx_Data"
            ),
            "{r}"
        );
    }

    #[test]
    fn terminal_names_are_distinct_and_not_empty() {
        let mut d = bus_table();
        let mut second = d.bus_terminals[0].clone();
        second.rx_data = "x".into();
        d.bus_terminals.push(second);
        let r = refusal(d);
        assert!(r.contains("two terminals of this name"), "{r}");
        let mut d = bus_table();
        d.bus_terminals[0].name = String::new();
        match validated(d) {
            Err(TableError::BusTerminal { terminal, reason }) => {
                assert_eq!(terminal, "");
                assert!(reason.contains("needs a name"), "{reason}");
            }
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn a_terminal_needs_event_mode() {
        let mut d = FmuDescription::new("NoClocks", "NoClocks");
        d.variables = vec![
            Variable::binary("CAN.Rx_Data", 2001, Some(CAN_MIME_TYPE), None)
                .input()
                .discrete()
                .start(Start::Binary(vec![vec![]])),
        ];
        d.bus_terminals = bus_table().bus_terminals;
        let r = refusal(d);
        assert!(r.contains("hasEventMode = true"), "{r}");
    }
}
