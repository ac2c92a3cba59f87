// SPDX-License-Identifier: MIT
// The pump of a vertex (theory paper, Section 7; the experimental paper's PUMP), one concept
// per header:
//   criterion.hpp        the quality criterion: name, score in every number type, enclosure
//   critical_weight.hpp  pi(p, c) = |p - z_c|^2 - Z_c^2, the key of the sweep
//   prestar.hpp          C and its boundary (the star of p is the cone over it)
//   sweep.hpp            pump_vertex, the prestar sweep and its skyline
//   replay.hpp           the sweep's combinatorial replay
//   weight_choice.hpp    weight_inside, a double strictly inside the chosen interval
//   star_surgery.hpp     replace_region, apply_pump
//   weight_reset.hpp     reset_weight_to_zero, undo_reset (beyond the papers: polish)
// This header includes those its users call.
#pragma once
#include "exudation/criterion.hpp"
#include "exudation/star_surgery.hpp"
#include "exudation/sweep.hpp"
#include "exudation/weight_choice.hpp"
#include "exudation/weight_reset.hpp"
