//! The controller FMU's documentation page (`documentation/index.html`): the
//! layer's page of the variable table, followed by the `solver_status` codes
//! and how the clocks and ticks work.

use fmi_layer::{ModelInfo, TableError};

use crate::status;

/// The page: the variable table of `info` (or why it is invalid) and the
/// controller's own sections.
pub(crate) fn page(info: Result<&ModelInfo, &TableError>) -> String {
    let table = match info {
        Ok(i) => fmi_layer::default_documentation_html(i),
        Err(e) => format!("<p>invalid variable table: {e}</p>"),
    };
    let mut s = String::from(
        "<h2>solver_status codes</h2>\n<table border=\"1\"><tr><th>code</th><th>meaning</th></tr>\n",
    );
    for (c, t) in status::CODES {
        s.push_str(&format!("<tr><td>{c}</td><td>{t}</td></tr>\n"));
    }
    s.push_str("</table>\n<p>Codes 0-2: tau is the law's output. Other codes: tau is the safe output (the last law torque, clamped to the torque box; zero before the first; after 0.1 s of safe ticks in a row, gravity compensation only), never NaN; the first tick of each episode with a non-zero status is logged as a warning, the return to 0 as an event.</p>\n");
    s.push_str("<h2>Clocks and ticks</h2>\n<ul>\n\
<li><code>joints_clock</code>: periodic (fixed, interval = <code>sample_period</code>, answered by fmi3GetIntervalDecimal/Fraction in Initialization Mode). At a tick set <code>q</code> and <code>n_g</code>, read <code>tau</code> (this tick's value), then call fmi3UpdateDiscreteStates, which commits the tick exactly once. Inputs changed after <code>tau</code> was read are handled by recomputing the tick from the committed state.</li>\n\
<li><code>contacts_clock</code>: triggered. <code>p_fc</code> and <code>contact_valid</code> are latched at fmi3UpdateDiscreteStates and used by the following control ticks; a contacts tick in the same Event Mode as a joints tick is used by that tick. Before the first sample the contacts count as invalid (status 22).</li>\n\
<li><code>tau_hold</code> and the diagnostics are readable in Step Mode; clocked variables are not (fmi3Error).</li>\n\
<li>The controller's hand model is the nominal Allegro hand at <code>length_scale</code> and <code>mass_scale</code> (index, middle, thumb; n = 3, m = 9), in the palm frame P. Set both to 1 for the real hand.</li>\n\
<li>FMU state: parameters, the controller state (PID sum and previous error, reference, last torques, safe-output counter), latched contacts, held outputs, tick count and the pending tick: constant size, no history; a restore gives identical outputs.</li>\n</ul>\n");
    table.replacen("</body>", &format!("{s}</body>"), 1)
}
