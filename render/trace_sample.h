// Reading a trace between its rows, as the README's "Outputs" defines a row: row k is the
// state at t_k and the forces over [t_k, t_k + dt).
//
//   states (t, r_p, r_v, v_ref, p, v; p_motor, p_load, x_anchor): interpolated linearly
//     between the rows around t
//   forces (u, u_delayed, F, F_hat, a_hat, d, F_comp): held from the row at or before t
//
// so a sample never shows a force the run did not apply (a ±6 N chatter reads ±6, never 0).
#pragma once

#include "report/trace.h"

namespace sliderlab::render {

// True for the columns that are piecewise constant over a tick (held, not interpolated).
bool is_held(double sim::TraceRow::*field);

// The trace at time t (s): states interpolated, forces held, as above; before the first row
// it is the first row, after the last row the last. A t within a billionth of a tick of a
// row counts as that row, so frame times that land on a row read it. The trace must have
// rows.
sim::TraceRow sample_at(const sim::Trace& trace, double t);

}  // namespace sliderlab::render
