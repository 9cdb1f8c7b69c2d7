// The scenario layer, one stage per file:
//   spec.h      the Scenario struct, its choices and defaults
//   keys.h      the key table: parser, run record and `sliderlab keys` from one list
//   load.h      sources merged by precedence, bound through the key table
//   sections.h  a file's [case NAME] and [claim NAME] sections, split from its own keys
//   cases.h     the cases a file offers (its own, else the built-ins), as load overrides
//   validate.h  ranges, tick counts, coefficients, designs
//   build.h     designs, friction model and the simulation of a validated scenario
#pragma once

#include "scenario/build.h"
#include "scenario/keys.h"
#include "scenario/load.h"
#include "scenario/spec.h"
