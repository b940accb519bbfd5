// The playground's one-off actions with optional overrides (fire a shot, make the fish jump,
// drop a sphere, dent the water, place a floater): now rows of the core's action table
// (core/action_table.h), whose checks and typed specs (shotWith, fishWith, dropWith,
// floatWith, dentWith) every front end shares. This header keeps the app's old name for
// the values.
#pragma once

#include "core/action_table.h"

namespace sumyeon {

using Overrides = ActionValues;

}  // namespace sumyeon
